/*
** tests/unit/weighting.c: the frequency weightings and the standards'
** metrics.  The filters' gains against the ISO 8041-1 Annex B factors
** (exact band centres, 4 significant figures; docs/weightings-reference.md
** Table B) and against the product formula evaluated directly; the ISO
** 2631-5 transfer function; and, through the simulator with a model whose
** acceleration is its road input, the ISO 8041 burst test vectors (r.m.s.,
** VDV, MTVV of saw-tooth bursts), the exact VDV, r.m.s. and r.m.q. of a
** sinusoid, the weighted r.m.s. of a steady sinusoid, and the ISO 2631-5
** dose of the standard's worked example.
*/
#include <complex.h>
#include <stdlib.h>
#include <string.h>

#include "humpdyn/evaluate.h"
#include "humpdyn/metrics.h"
#include "humpdyn/sim.h"
#include "humpdyn/weighting.h"
#include "tap.h"

/* ---- the product formula, written out independently */
typedef struct wp { const char *name; double f1, Q1, f2, Q2, f3, f4, Q4, f5, Q5, f6, Q6, K; } wp;
#define Q 0.70710678118654752
static const wp P[] = {
  {"Wk", 0.4, Q, 100, Q, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1},
  {"Wd", 0.4, Q, 100, Q, 2, 2, 0.63, INFINITY, 1, INFINITY, 1, 1},
  {"Wc", 0.4, Q, 100, Q, 8, 8, 0.63, INFINITY, 1, INFINITY, 1, 1},
  {"We", 0.4, Q, 100, Q, 1, 1, 0.63, INFINITY, 1, INFINITY, 1, 1},
  {"Wj", 0.4, Q, 100, Q, INFINITY, INFINITY, 1, 3.75, 0.91, 5.32, 0.91, 1},
  {"Wf", 0.08, Q, 0.63, Q, INFINITY, 0.25, 0.86, 0.0625, 0.8, 0.1, 0.8, 1},
  {"Wb", 0.4, Q, 100, Q, 16, 16, 0.55, 2.5, 0.9, 4, 0.95, 1.024},
};

static double formula(const wp *p, double f)
{
  double complex s = 2 * M_PI * f * I;
  double w1 = 2 * M_PI * p->f1, w2 = 2 * M_PI * p->f2;
  double complex h = s * s / (s * s + w1 * s / p->Q1 + w1 * w1) * w2 * w2 / (s * s + w2 * s / p->Q2 + w2 * w2);
  double complex num = isinf(p->f3) ? 1 : 1 + s / (2 * M_PI * p->f3);
  double complex den = isinf(p->f4) ? 1 : 1 + s / (p->Q4 * 2 * M_PI * p->f4) + (s / (2 * M_PI * p->f4)) * (s / (2 * M_PI * p->f4));
  h *= p->K * num / den;
  if (!isinf(p->f5)) {
    double w5 = 2 * M_PI * p->f5, w6 = 2 * M_PI * p->f6;
    h *= (s * s + w5 * s / p->Q5 + w5 * w5) / (s * s + w6 * s / p->Q6 + w6 * w6);
  }
  return cabs(h);
}

/* ISO 8041-1 Annex B factors at 10^(n/10) Hz, n = -10 ... 26 (Table B of
   docs/weightings-reference.md) for Wk, Wd, Wb */
static const double tab_wk[37] = {0.03121, 0.04931, 0.07756, 0.1207, 0.1832, 0.2644, 0.3504, 0.4188, 0.4588, 0.4767,
  0.4825, 0.4846, 0.4935, 0.5308, 0.6335, 0.8071, 0.9648, 1.039, 1.054, 1.037, 0.9884, 0.8989, 0.7743, 0.6373, 0.5103,
  0.4031, 0.316, 0.2451, 0.1857, 0.1339, 0.08873, 0.05311, 0.02922, 0.01528, 0.007795, 0.003935, 0.001978};
static const double tab_wd[37] = {0.06242, 0.09867, 0.1553, 0.242, 0.3682, 0.533, 0.7097, 0.854, 0.9443, 0.9914,
  1.011, 1.007, 0.9707, 0.8913, 0.7733, 0.6398, 0.5143, 0.4081, 0.3226, 0.255, 0.2017, 0.1597, 0.1266, 0.1004,
  0.07958, 0.06299, 0.04965, 0.03872, 0.02946, 0.0213, 0.01414, 0.008478, 0.004668, 0.002442, 0.001246, 0.0006293,
  0.0003164};
static const double tab_wb[37] = {0.02494, 0.03941, 0.06198, 0.09645, 0.1464, 0.2113, 0.28, 0.3347, 0.3666, 0.3808,
  0.3853, 0.3864, 0.3916, 0.4168, 0.496, 0.6653, 0.885, 1.026, 1.054, 1.026, 0.9745, 0.9042, 0.8144, 0.7088, 0.5973,
  0.4906, 0.395, 0.3118, 0.2389, 0.1734, 0.1154, 0.06929, 0.03818, 0.01999, 0.0102, 0.005154, 0.002591};

static void tables(void)
{
  const char *names[3] = {"Wk", "Wd", "Wb"};
  const double *tabs[3] = {tab_wk, tab_wd, tab_wb};
  for (int w = 0; w < 3; w++) {
    hd_filter F;
    hd_weighting_filter(names[w], &F);
    double worst = 0;
    for (int n = -10; n <= 26; n++) {
      double g, ph;
      hd_weighting_response(&F, pow(10.0, n / 10.0), &g, &ph);
      worst = fmax(worst, fabs(g - tabs[w][n + 10]) / tabs[w][n + 10]);
    }
    tap_ok(worst < 6e-4, "%s: gains = ISO 8041-1 Annex B at 37 third-octave centres, 0.1-400 Hz (max rel. %.1e; 4 s.f.)",
           names[w], worst);
  }
  for (size_t k = 0; k < sizeof P / sizeof P[0]; k++) {
    hd_filter F;
    hd_weighting_filter(P[k].name, &F);
    double worst = 0;
    for (int i = 0; i <= 200; i++) {
      double f = 0.02 * pow(10.0, 4.5 * i / 200.0), g, ph;
      hd_weighting_response(&F, f, &g, &ph);
      worst = fmax(worst, fabs(g - formula(&P[k], f)) / formula(&P[k], f));
    }
    tap_ok(worst < 1e-11, "%s: the state-space filter = the analogue product formula, 0.02-600 Hz (%.1e)", P[k].name,
           worst);
  }
  hd_filter S;
  hd_weighting_filter("ISO2631-5", &S);
  double g0, g10, ph, best = 0, fbest = 0;
  hd_weighting_response(&S, 1e-4, &g0, &ph);
  hd_weighting_response(&S, 10.0, &g10, &ph);
  for (int i = 0; i < 2000; i++) {
    double f = 1 + 9.0 * i / 2000, g;
    hd_weighting_response(&S, f, &g, &ph);
    if (g > best) { best = g; fbest = f; }
  }
  tap_near(g0, 1.0, 1e-6, "ISO 2631-5:2018 lumbar transfer function: gain 1 at 0 Hz");
  tap_ok(fabs(best - 1.586) < 2e-3 && fabs(fbest - 4.71) < 0.02, "ISO 2631-5:2018: peak %.4f at %.3f Hz (1.586 at 4.71 Hz)",
         best, fbest);
  tap_ok(fabs(g10 - 0.82) < 5e-3, "ISO 2631-5:2018: gain %.4f at 10 Hz (0.82)", g10);
}

/* ---- a model whose acceleration is its road input: q'' = u */
static int pre(const double *p, double *w) { (void)p; (void)w; return 0; }
static void geo(const double *p, double *x, double *y) { (void)p; x[0] = 0; y[0] = 0; }
static void rhs(const double *x, const double *u, const double *ud, const double *w, double *f)
{ (void)ud; (void)w; f[0] = x[1]; f[1] = u[0]; }
static void jac(const double *x, const double *u, const double *ud, const double *udd, const double *w, double *J,
                double *ft)
{ (void)x; (void)u; (void)udd; (void)w; J[0] = 0; J[1] = 1; J[2] = 0; J[3] = 0; ft[0] = 0; ft[1] = ud[0]; }
static void sacc(const double *x, const double *u, const double *ud, const double *udd, const double *w,
                 const double *f, double *xdd)
{ (void)x; (void)u; (void)udd; (void)w; xdd[0] = f[1]; xdd[1] = ud[0]; }
static void outs(const double *x, const double *u, const double *ud, const double *w, double *y)
{ (void)x; (void)ud; (void)w; y[0] = u[0]; }
static const char *const dof[] = {"q"}, *const un[] = {"m"}, *const inp[] = {"u"}, *const on[] = {"a"};
static const double noparam[1] = {0};
static const hd_model_type signal_model = {
  .abi = HD_MODEL_ABI, .name = "signal", .title = "q'' = u", .source = "tests/unit/weighting.c", .hash = "",
  .n_dof = 1, .n_input = 1, .n_param = 0, .n_output = 1, .n_work = 1, .dof_names = dof, .dof_units = un,
  .input_names = inp, .param_defaults = noparam, .output_names = on, .output_units = un, .precompute = pre,
  .input_geometry = geo, .rhs = rhs, .jacobian = jac, .state_accel = sacc, .outputs = outs,
};

/* run the signal road through a channel with the given weighting */
static void run_channel(const hd_road *road, double T, const char *wname, double *m)
{
  hd_model mod;
  hd_model_init(&mod, &signal_model, NULL, NULL);
  hd_filter F;
  double coef[1] = {1.0};
  hd_channel ch = {0, coef, NULL, 1, 0};
  if (wname != NULL) {
    hd_weighting_filter(wname, &F);
    ch.filter = &F;
  }
  hd_case c;
  memset(&c, 0, sizeof c);
  c.model = &mod;
  c.road = road;
  c.speed = 1.0; /* distance = time */
  c.t_end = T;
  c.n_samples = (size_t)(T * 2000) + 1;
  hd_solver_default(&c.solver);
  c.solver.rtol = 1e-9;
  c.solver.atol = 1e-12;
  c.channels = &ch;
  c.n_channels = 1;
  hd_result r;
  if (hd_simulate(&c, &r) != 0)
    printf("# simulate: %s\n", r.message);
  hd_channel_evaluate(&r, &ch, 0, 1, 0, m);
  hd_result_free(&r);
  hd_model_free(&mod);
}

/* ISO 8041's saw-tooth at 100 rad/s, amplitude 1 m/s^2, in bursts of n
   cycles from t = 1 s every 10 s (n = 0: continuous), over 60 s */
static void sawtooth_road(hd_road *road, int n)
{
  const double T0 = 2 * M_PI / 100;
  hd_road_init(road);
  double s = 0;
  for (int b = 0; b < 6; b++) {
    double start = n == 0 ? (b == 0 ? 0 : s) : 1.0 + 10.0 * b;
    if (start > s) {
      hd_piece flat = {s, start, HD_PIECE_LINE, {0, 0, 0, 0}, {0, 0, 0, 0}};
      hd_profile_push(&road->track[1], &flat);
      s = start;
    }
    int cycles = n == 0 ? (int)(10.0 / T0) : n;
    for (int k = 0; k < cycles; k++) {
      hd_piece up = {s, s + T0 / 2, HD_PIECE_LINE, {0, 2 / T0, 0, 0}, {0, 0, 0, 0}};
      hd_piece up2 = {s + T0 / 2, s + T0, HD_PIECE_LINE, {-1, 2 / T0, 0, 0}, {0, 0, 0, 0}};
      hd_profile_push(&road->track[1], &up);
      hd_profile_push(&road->track[1], &up2);
      s += T0;
    }
  }
  hd_piece flat = {s, 61.0, HD_PIECE_LINE, {0, 0, 0, 0}, {0, 0, 0, 0}};
  hd_profile_push(&road->track[1], &flat);
}

static void bursts(void)
{
  struct { const char *w; int n; double rms, vdv, lin, ex; } v[] = {
    {"Wk", 1, 0.0299, 0.323, 0.0944, 0.0922}, {"Wk", 16, 0.115, 0.648, 0.363, 0.289},
    {"Wk", 0, 0.362, 1.15, 0.364, 0.363},    {"Wd", 1, 0.00669, 0.0779, 0.0212, 0.0197},
    {"Wd", 16, 0.0197, 0.115, 0.0611, 0.0481}, {"Wb", 1, 0.0314, 0.342, 0.0991, 0.0968},
  };
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++) {
    hd_road road;
    double m[HD_METRIC_COUNT];
    sawtooth_road(&road, v[i].n);
    run_channel(&road, 60.0, v[i].w, m);
    double e = fmax(fmax(fabs(m[HD_M_RMS_W] / v[i].rms - 1), fabs(m[HD_M_VDV_W] / v[i].vdv - 1)),
                    fmax(fabs(m[HD_M_MTVV_LIN] / v[i].lin - 1), fabs(m[HD_M_MTVV_EXP] / v[i].ex - 1)));
    char nm[16];
    snprintf(nm, sizeof nm, "%d cycles", v[i].n);
    tap_ok(e < 0.03, "ISO 8041 Table 8, %s, %s: r.m.s. %.4g, VDV %.4g, MTVV %.4g (linear) %.4g (exp.) within 3%% (%.1f%%)",
           v[i].w, v[i].n ? nm : "continuous", m[HD_M_RMS_W], m[HD_M_VDV_W], m[HD_M_MTVV_LIN], m[HD_M_MTVV_EXP], 100 * e);
    hd_road_free(&road);
  }
}

static void sinusoids(void)
{
  const double A = 3.0, f = 2.0, T = 10.0;
  hd_road road;
  hd_road_init(&road);
  hd_piece p = {0, 100, HD_PIECE_SINE, {A, 2 * M_PI * f, 0, 0}, {0, 0, 0, 0}};
  hd_profile_push(&road.track[1], &p);
  double m[HD_METRIC_COUNT];
  run_channel(&road, T, NULL, m);
  tap_near(m[HD_M_VDV_W], A * pow(3 * T / 8, 0.25), 1e-8, "unweighted VDV of A sin(wt) over whole periods = A (3T/8)^(1/4)");
  tap_near(m[HD_M_RMS_W], A / sqrt(2.0), 1e-8, "unweighted r.m.s. of a sinusoid = A/sqrt(2)");
  tap_near(m[HD_M_RMQ_W], A * pow(3.0 / 8.0, 0.25), 1e-8, "unweighted r.m.q. of a sinusoid = A (3/8)^(1/4)");
  tap_near(m[HD_M_CREST], sqrt(2.0), 1e-6, "crest factor of a sinusoid = sqrt(2)");
  hd_road_free(&road);
  /* a steady sinusoid through Wk: the r.m.s. is |Wk(f)| A / sqrt(2), the
     start-up transient aside (60 s) */
  for (int k = 0; k < 3; k++) {
    double fs[3] = {1.0, 5.0, 16.0};
    hd_road_init(&road);
    hd_piece q = {0, 100, HD_PIECE_SINE, {A, 2 * M_PI * fs[k], 0, 0}, {0, 0, 0, 0}};
    hd_profile_push(&road.track[1], &q);
    run_channel(&road, 60.0, "Wk", m);
    hd_filter F;
    double g, ph;
    hd_weighting_filter("Wk", &F);
    hd_weighting_response(&F, fs[k], &g, &ph);
    tap_ok(fabs(m[HD_M_RMS_W] / (g * A / sqrt(2.0)) - 1) < 3e-3, "Wk-weighted r.m.s. of a %g Hz sinusoid = |Wk| A/sqrt(2) (%.2e)",
           fs[k], m[HD_M_RMS_W] / (g * A / sqrt(2.0)) - 1);
    hd_road_free(&road);
  }
}

static void spine(void)
{
  double pk[5] = {40, 40, 40, 40, 40};
  tap_near(1.07 * hd_dose6(pk, 5), 55.968, 1e-4, "ISO 2631-5:2018 worked example: five 40 m/s^2 peaks, D_z = 55.97 m/s^2");
  double sig[12] = {0.0, 1.0, 3.0, 2.0, -1.0, -4.0, 0.5, 2.5, 2.0, 0.0, 1.0, -2.0};
  double out[8];
  size_t n = hd_positive_peaks(sig, 12, 1, out, 8);
  tap_ok(n == 3 && out[0] == 3.0 && out[1] == 2.5 && out[2] == 1.0, "positive peaks between zero crossings");
  enum { N = 1600 };
  double az[N], alz[N];
  memset(az, 0, sizeof az);
  hd_iso2631_5_2004_lumbar(az, N, alz);
  tap_ok(fabs(alz[N - 1] + 0.022) < 0.002, "ISO 2631-5:2004 network: zero input settles at -0.022 m/s^2 (%.4f)", alz[N - 1]);
}

int main(void)
{
  tables();
  bursts();
  sinusoids();
  spine();
  return tap_done();
}
