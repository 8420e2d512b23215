/*
** include/humpdyn/catalogue.h: the metrics catalogue, the one list of
** what humpdyn reports about a case.
**
** Each metric has a key (its name in results, journals and the Lua
** tables of hd.sim), a column template (the name of its column in CSV
** files: "{out}" is the output's name without "a_", "{w}" the case's
** weighting in lower case, "{law}" a contact law's element name), its
** unit (SI; for metrics of an output's samples also the unit when the
** case's units are g), the signal it is computed from and a one-line
** description.  The C evaluation (src/evaluate.c) fills values indexed by
** hd_metric; sweep, studies, CSV headers and docs/metrics.md read the
** same entries (through hd.sim.catalogue in Lua; `humpdyn metrics`
** prints them), so adding a metric is one entry here and its formula.
*/
#ifndef HUMPDYN_CATALOGUE_H
#define HUMPDYN_CATALOGUE_H

#include <stddef.h>

typedef enum hd_metric {
  /* an output's samples, the thesis's own evaluation (Appendix A) */
  HD_M_VDV, HD_M_PEAK, HD_M_JERK, HD_M_RMS,
  /* the weighted channel of an output (ISO 2631-1, BS 6841) */
  HD_M_VDV_W, HD_M_RMS_W, HD_M_MTVV_LIN, HD_M_RMQ_W, HD_M_MTVV_EXP, HD_M_PEAK_W, HD_M_CREST, HD_M_EVDV,
  HD_M_JERK_EXACT, HD_M_HGCZ,
  /* the lumbar channel of an output (ISO 2631-5) */
  HD_M_DZ2018, HD_M_DZ2004,
  /* a contact law (a tyre that can leave the road) */
  HD_M_LIFTOFFS, HD_M_AIRBORNE,
  /* a seat's axes together (ISO 2631-1 x, y, z; Directive 2002/44/EC) */
  HD_M_AW_X, HD_M_AW_Y, HD_M_AW_Z, HD_M_VDV_X, HD_M_VDV_Y, HD_M_VDV_Z,
  HD_M_AV, HD_M_AV_HEALTH, HD_M_AW_HEALTH_MAX, HD_M_VDV_TOTAL, HD_M_VDV_HEALTH_MAX,
  HD_M_COMFORT, HD_M_HGCZ_SEAT, HD_M_HGCZ_N, HD_M_EU_ACTION_N, HD_M_EU_LIMIT_N, HD_M_EU_ACTION_N_A8,
  HD_M_EU_LIMIT_N_A8, HD_M_SEAT,
  HD_METRIC_COUNT
} hd_metric;

/* The signal a metric is computed from. */
typedef enum hd_metric_source {
  HD_SRC_OUTPUT,   /* the output's samples, scaled to the case's units (g or SI) */
  HD_SRC_WEIGHTED, /* the output through the case's weighting (Wk by default), integrated with the model */
  HD_SRC_LUMBAR,   /* the output through the ISO 2631-5 lumbar transfer function (and the 2004 network) */
  HD_SRC_CONTACT,  /* a contact law's switching function */
  HD_SRC_SEAT,     /* a seat's weighted channels together: x and y through Wd, z and the floor through Wk */
  HD_SRC_COUNT
} hd_metric_source;

/* What a metric's value is. */
typedef enum hd_metric_kind {
  HD_KIND_REAL,  /* a number */
  HD_KIND_COUNT, /* a whole number */
  HD_KIND_CLASS  /* a class named by hd_metric_class from the metric `from` */
} hd_metric_kind;

typedef struct hd_metric_info {
  const char *key;         /* "vdv_w" */
  const char *column;      /* "vdv_{w}_{out}" */
  const char *unit;        /* SI unit, "" for none */
  const char *unit_g;      /* the unit with the case's units g, NULL where they do not apply */
  hd_metric_source source;
  hd_metric_kind kind;
  int from;                /* HD_KIND_CLASS: the metric it classifies; else -1 */
  const char *standard;    /* where it is defined */
  const char *description; /* one line */
} hd_metric_info;

extern const hd_metric_info hd_metric_catalogue[HD_METRIC_COUNT];

/* The thresholds the metrics are read against, each from the source
   docs/metrics.md quotes: */
/* ISO 2631-1:1997 7.2.3 and 8.2.3: the multiplying factors k of the seated
   person's seat-surface axes, for health (x, y) and for comfort (all) */
#define HD_K_HEALTH_XY 1.4
#define HD_K_COMFORT 1.0
/* ISO 2631-1:1997 Annex B: the health guidance caution zone by VDV (m/s^1.75) */
#define HD_HGCZ_VDV_LOW 8.5
#define HD_HGCZ_VDV_HIGH 17.0
/* Directive 2002/44/EC Article 3(2): the whole-body exposure limit and
   action values, A(8) (m/s^2) or VDV (m/s^1.75); the 8 h reference period */
#define HD_EU_LIMIT_A8 1.15
#define HD_EU_LIMIT_VDV 21.0
#define HD_EU_ACTION_A8 0.5
#define HD_EU_ACTION_VDV 9.1
#define HD_EU_REFERENCE_S 28800.0

/* The name of a source ("output", "weighted", "lumbar", "contact", "seat"). */
const char *hd_metric_source_name(int source);

/* The metric of that key, or -1. */
int hd_metric_find(const char *key);

/* The column of metric id for the output or contact law `subject` and the
   weighting (e.g. "Wk"): the template filled in, into buf (len bytes).
   Returns the length it needs (snprintf's rule), or -1 for a bad id. */
int hd_metric_column(int id, const char *subject, const char *weighting, char *buf, size_t len);

/* The class of a value of the metric a HD_KIND_CLASS entry classifies
   (HD_M_HGCZ, HD_M_HGCZ_SEAT: ISO 2631-1 Annex B's health guidance caution
   zone by VDV, "below" 8.5, "within" up to 17, "above" m/s^1.75;
   HD_M_COMFORT: ISO 2631-1 Annex C's comfort scale of a_v, the highest
   band whose lower end the value reaches: "not uncomfortable" below 0.315,
   "a little uncomfortable" from 0.315, "fairly uncomfortable" from 0.5,
   "uncomfortable" from 0.8, "very uncomfortable" from 1.25, "extremely
   uncomfortable" from 2 m/s^2), or NULL for NaN. */
const char *hd_metric_class(int id, double value);

#endif
