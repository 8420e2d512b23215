/*
** src/catalogue.c: the metrics catalogue (include/humpdyn/catalogue.h).
** The order of the entries is the order of sweep's columns.
*/
#include <stdio.h>
#include <string.h>

#include "humpdyn/catalogue.h"

#define REAL HD_KIND_REAL, -1
#define SEAT_CLASS(from) HD_SRC_SEAT, HD_KIND_CLASS, from
const hd_metric_info hd_metric_catalogue[HD_METRIC_COUNT] = {
  [HD_M_VDV] = {"vdv", "vdv_{out}", "m/s^1.75", "g s^(1/4)", HD_SRC_OUTPUT, REAL, "thesis Appendix A",
                "vibration dose value (integral of a^4 dt)^(1/4), trapezoidal rule on the samples"},
  [HD_M_PEAK] = {"peak", "amax_{out}", "m/s^2", "g", HD_SRC_OUTPUT, REAL, "thesis Appendix A",
                 "signed peak: the extreme of largest magnitude with its sign (the minimum on a tie)"},
  [HD_M_JERK] = {"jerk", "jmax_{out}", "m/s^3", "g/s", HD_SRC_OUTPUT, REAL, "thesis Appendix A",
                 "signed peak of the forward-difference jerk of the samples"},
  [HD_M_RMS] = {"rms", "rms_{out}", "m/s^2", "g", HD_SRC_OUTPUT, REAL, "",
                "root mean square over the window, trapezoidal rule on the samples"},
  [HD_M_VDV_W] = {"vdv_w", "vdv_{w}_{out}", "m/s^1.75", NULL, HD_SRC_WEIGHTED, REAL, "ISO 2631-1 Eq. (5)",
                  "weighted vibration dose value, exact quadrature of a_w^4 (the weighting run over the samples, exact for their cubic)"},
  [HD_M_RMS_W] = {"rms_w", "rms_{w}_{out}", "m/s^2", NULL, HD_SRC_WEIGHTED, REAL, "ISO 2631-1 Eq. (1)",
                  "weighted r.m.s. over the window, exact quadrature of a_w^2"},
  [HD_M_MTVV_LIN] = {"mtvv_lin", "mtvv_{w}_{out}", "m/s^2", NULL, HD_SRC_WEIGHTED, REAL, "ISO 2631-1 Eq. (2), (4)",
                     "maximum transient vibration value: the largest linear running r.m.s. over 1 s windows"},
  [HD_M_RMQ_W] = {"rmq_w", "rmq_{out}", "m/s^2", NULL, HD_SRC_WEIGHTED, REAL, "BS 6841",
                  "weighted root mean quad, VDV / T^(1/4)"},
  [HD_M_MTVV_EXP] = {"mtvv_exp", "mtvv_exp_{w}_{out}", "m/s^2", NULL, HD_SRC_WEIGHTED, REAL, "ISO 2631-1 Eq. (3), (4)",
                     "MTVV by the exponential running r.m.s. (tau = 1 s), its one-pole mean exact over each sample"},
  [HD_M_PEAK_W] = {"peak_w", "peak_{w}_{out}", "m/s^2", NULL, HD_SRC_WEIGHTED, REAL, "",
                   "signed peak of the weighted signal"},
  [HD_M_CREST] = {"crest", "crest_{w}_{out}", "", NULL, HD_SRC_WEIGHTED, REAL, "ISO 2631-1 6.2.1",
                  "crest factor |peak_w| / rms_w"},
  [HD_M_EVDV] = {"evdv", "evdv_{w}_{out}", "m/s^1.75", NULL, HD_SRC_WEIGHTED, REAL, "BS 6841",
                 "estimated VDV, 1.4 rms_w T^(1/4)"},
  [HD_M_JERK_EXACT] = {"jerk_exact", "jmax_exact_{out}", "m/s^3", NULL, HD_SRC_WEIGHTED, REAL, "",
                       "signed peak of the exact jerk of the unweighted signal (the model's third derivative)"},
  [HD_M_HGCZ] = {"hgcz", "hgcz_{out}", "", NULL, HD_SRC_WEIGHTED, HD_KIND_CLASS, HD_M_VDV_W, "ISO 2631-1 Annex B",
                 "health guidance caution zone by vdv_w: below (< 8.5), within (to 17) or above m/s^1.75"},
  [HD_M_DZ2018] = {"dz2018", "dz2018_{out}", "m/s^2", NULL, HD_SRC_LUMBAR, REAL, "ISO 2631-5:2018",
                   "spinal dose 1.07 (sum of the lumbar response's positive peaks^6)^(1/6)"},
  [HD_M_DZ2004] = {"dz2004", "dz2004_{out}", "m/s^2", NULL, HD_SRC_LUMBAR, REAL, "ISO 2631-5:2004",
                   "spinal dose (sum of peaks^6)^(1/6) of the neural network's lumbar response at 160 Hz"},
  [HD_M_LIFTOFFS] = {"liftoffs", "liftoffs_{law}", "", NULL, HD_SRC_CONTACT, HD_KIND_COUNT, -1, "",
                     "times the contact law lost contact (a tyre leaving the road)"},
  [HD_M_AIRBORNE] = {"airborne_s", "airborne_s_{law}", "s", NULL, HD_SRC_CONTACT, REAL, "",
                     "time the contact law spent off the road"},
#define SEAT HD_SRC_SEAT, REAL
  [HD_M_AW_X] = {"aw_x", "aw_x_{out}", "m/s^2", NULL, SEAT, "ISO 2631-1 Eq. (1), Table 2",
                 "Wd-weighted r.m.s. of the seat's fore-aft (x) acceleration, before any k factor"},
  [HD_M_AW_Y] = {"aw_y", "aw_y_{out}", "m/s^2", NULL, SEAT, "ISO 2631-1 Eq. (1), Table 2",
                 "Wd-weighted r.m.s. of the seat's lateral (y) acceleration, before any k factor"},
  [HD_M_AW_Z] = {"aw_z", "aw_z_{out}", "m/s^2", NULL, SEAT, "ISO 2631-1 Eq. (1), Table 2",
                 "Wk-weighted r.m.s. of the seat's vertical (z) acceleration"},
  [HD_M_VDV_X] = {"vdv_x", "vdv_x_{out}", "m/s^1.75", NULL, SEAT, "ISO 2631-1 Eq. (5)",
                  "VDV of the Wd-weighted x acceleration, before any k factor"},
  [HD_M_VDV_Y] = {"vdv_y", "vdv_y_{out}", "m/s^1.75", NULL, SEAT, "ISO 2631-1 Eq. (5)",
                  "VDV of the Wd-weighted y acceleration, before any k factor"},
  [HD_M_VDV_Z] = {"vdv_z", "vdv_z_{out}", "m/s^1.75", NULL, SEAT, "ISO 2631-1 Eq. (5)",
                  "VDV of the Wk-weighted z acceleration"},
  [HD_M_AV] = {"av", "av_{out}", "m/s^2", NULL, SEAT, "ISO 2631-1 Eq. (10), 8.2.3 (comfort)",
               "comfort: vibration total value (kx^2 aw_x^2 + ky^2 aw_y^2 + kz^2 aw_z^2)^(1/2), k = 1, 1, 1"},
  [HD_M_AV_HEALTH] = {"av_health", "av_health_{out}", "m/s^2", NULL, SEAT, "ISO 2631-1 Eq. (10), 7.2.3 (health)",
                      "health: vibration total value with k = 1.4, 1.4, 1"},
  [HD_M_AW_HEALTH_MAX] = {"aw_health_max", "awmax_health_{out}", "m/s^2", NULL, SEAT,
                          "ISO 2631-1 7.2.3; 2002/44/EC Annex B",
                          "health: the highest axis, max(1.4 aw_x, 1.4 aw_y, aw_z)"},
  [HD_M_VDV_TOTAL] = {"vdv_total", "vdv_total_{out}", "m/s^1.75", NULL, SEAT, "ISO 2631-1 7.2.3 (health k)",
                      "health: total VDV ((1.4 vdv_x)^4 + (1.4 vdv_y)^4 + vdv_z^4)^(1/4)"},
  [HD_M_VDV_HEALTH_MAX] = {"vdv_health_max", "vdvmax_health_{out}", "m/s^1.75", NULL, SEAT,
                           "ISO 2631-1 7.2.3; 2002/44/EC Annex B",
                           "health: the highest axis's VDV, max(1.4 vdv_x, 1.4 vdv_y, vdv_z)"},
  [HD_M_COMFORT] = {"comfort", "comfort_{out}", "", NULL, SEAT_CLASS(HD_M_AV), "ISO 2631-1 Annex C",
                    "comfort: Annex C's reaction to av (the highest band whose lower end av reaches)"},
  [HD_M_HGCZ_SEAT] = {"hgcz_seat", "hgcz_seat_{out}", "", NULL, SEAT_CLASS(HD_M_VDV_HEALTH_MAX), "ISO 2631-1 Annex B",
                      "health: caution zone by vdvmax_health: below (< 8.5), within (to 17) or above m/s^1.75"},
  [HD_M_HGCZ_N] = {"hgcz_n", "hgcz_crossings_{out}", "1/day", NULL, SEAT, "ISO 2631-1 Annex B",
                   "health: crossings a day whose total VDV reaches the caution zone, (8.5 / vdvmax_health)^4"},
  [HD_M_EU_ACTION_N] = {"eu_action_n", "eu_action_crossings_{out}", "1/day", NULL, SEAT, "2002/44/EC Art. 3(2)(b)",
                        "health: crossings a day whose daily VDV reaches the action value, (9.1 / vdvmax_health)^4"},
  [HD_M_EU_LIMIT_N] = {"eu_limit_n", "eu_limit_crossings_{out}", "1/day", NULL, SEAT, "2002/44/EC Art. 3(2)(a)",
                       "health: crossings a day whose daily VDV reaches the limit value, (21 / vdvmax_health)^4"},
  [HD_M_EU_ACTION_N_A8] = {"eu_action_n_a8", "eu_action_crossings_a8_{out}", "1/day", NULL, SEAT,
                           "2002/44/EC Art. 3(2)(b), Annex B",
                           "health: crossings a day whose A(8) reaches 0.5 m/s^2 (highest k-weighted axis)"},
  [HD_M_EU_LIMIT_N_A8] = {"eu_limit_n_a8", "eu_limit_crossings_a8_{out}", "1/day", NULL, SEAT,
                          "2002/44/EC Art. 3(2)(a), Annex B",
                          "health: crossings a day whose A(8) reaches 1.15 m/s^2 (highest k-weighted axis)"},
  [HD_M_SEAT] = {"seat", "seat_{out}", "%", NULL, SEAT, "van Niekerk et al. 2003",
                 "seat effective amplitude transmissibility 100 vdv_z(seat) / vdv_z(floor under it), Wk"},
#undef SEAT
};

static const char *const source_names[HD_SRC_COUNT] = {"output", "weighted", "lumbar", "contact", "seat"};

const char *hd_metric_source_name(int source)
{
  return source >= 0 && source < HD_SRC_COUNT ? source_names[source] : "?";
}

int hd_metric_find(const char *key)
{
  for (int i = 0; i < HD_METRIC_COUNT; i++)
    if (strcmp(hd_metric_catalogue[i].key, key) == 0)
      return i;
  return -1;
}

/* Copy the template, replacing each {name} by its value: {out} the
   subject without an "a_" prefix, {law} the subject, {w} the weighting in
   lower case; the output is always terminated when len > 0. */
int hd_metric_column(int id, const char *subject, const char *weighting, char *buf, size_t len)
{
  if (id < 0 || id >= HD_METRIC_COUNT)
    return -1;
  size_t n = 0;
#define PUT(ch)                                                                                                       \
  do {                                                                                                                \
    if (n + 1 < len)                                                                                                  \
      buf[n] = (ch);                                                                                                  \
    n++;                                                                                                              \
  } while (0)
  for (const char *p = hd_metric_catalogue[id].column; *p != '\0'; p++) {
    const char *value = NULL;
    int lower = 0;
    if (strncmp(p, "{out}", 5) == 0) {
      value = strncmp(subject, "a_", 2) == 0 ? subject + 2 : subject;
      p += 4;
    } else if (strncmp(p, "{law}", 5) == 0) {
      value = subject;
      p += 4;
    } else if (strncmp(p, "{w}", 3) == 0) {
      value = weighting;
      lower = 1;
      p += 2;
    }
    if (value == NULL) {
      PUT(*p);
      continue;
    }
    for (const char *v = value; *v != '\0'; v++)
      PUT(lower && *v >= 'A' && *v <= 'Z' ? (char)(*v - 'A' + 'a') : *v);
  }
#undef PUT
  if (len > 0)
    buf[n < len ? n : len - 1] = '\0';
  return (int)n;
}

const char *hd_metric_class(int id, double value)
{
  if (value != value)
    return NULL;
  if (id == HD_M_HGCZ || id == HD_M_HGCZ_SEAT) {
    if (value < HD_HGCZ_VDV_LOW)
      return "below";
    return value <= HD_HGCZ_VDV_HIGH ? "within" : "above";
  }
  if (id == HD_M_COMFORT) {
    static const struct {
      double from;
      const char *reaction;
    } scale[] = {{2.0, "extremely uncomfortable"}, {1.25, "very uncomfortable"}, {0.8, "uncomfortable"},
                 {0.5, "fairly uncomfortable"}, {0.315, "a little uncomfortable"}};
    for (size_t k = 0; k < sizeof scale / sizeof *scale; k++)
      if (value >= scale[k].from)
        return scale[k].reaction;
    return "not uncomfortable";
  }
  return NULL;
}
