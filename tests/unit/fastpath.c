/*
** tests/unit/fastpath.c: the simulator's fast paths against the slow ones
** they replaced.
**   - Our Cash-Karp loop (src/rkck.c) gives GSL's rkck, with GSL's step
**     control, to the bit (solver.gsl_only runs GSL's).
**   - The exact discretisation of a weighting filter (src/discretise.c):
**     modal and state-space forms agree, their transfer functions are the
**     filter's, and one interval with a cubic input is GSL's rk8pd at a
**     tight tolerance.
**   - The weighting on the samples (src/channels.c) against the filter
**     states integrated with the model (solver.channel_states) at a tight
**     tolerance, over the exact tyre envelope and over the thesis input
**     (whose jumps the breakpoints split).
**   - The vector kernels (sim_impl.h): a case's samples and channels the
**     same to the bit with the AVX2 ones and with the baseline ones (where
**     the CPU has AVX2; else only the baseline ones exist).
*/
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "humpdyn/case.h"
#include "humpdyn/envelope.h"
#include "humpdyn/weighting.h"
#include "sim_impl.h"
#include "tap.h"

extern const hd_model_type hd_model_full_car_8dof, hd_model_quarter_car;

static int output_index(const hd_model_type *t, const char *name)
{
  for (int i = 0; i < t->n_output; i++)
    if (strcmp(t->output_names[i], name) == 0)
      return i;
  return -1;
}

/* Two results with the same samples, bit for bit. */
static int same_samples(const hd_result *a, const hd_result *b, int no)
{
  if (a->n_samples != b->n_samples || a->n_rhs != b->n_rhs || a->n_steps != b->n_steps ||
      a->n_rejected != b->n_rejected)
    return 0;
  return memcmp(a->out, b->out, a->n_samples * (size_t)no * sizeof(double)) == 0;
}

/* ---- one filter interval with GSL */
typedef struct cubic_sys {
  const hd_filter *f;
  double c[4]; /* the input a(t) = c0 + c1 t + c2 t^2 + c3 t^3 */
} cubic_sys;

static int filter_func(double t, const double x[], double dx[], void *params)
{
  const cubic_sys *cs = params;
  const hd_filter *f = cs->f;
  double a = cs->c[0] + t * (cs->c[1] + t * (cs->c[2] + t * cs->c[3]));
  for (int i = 0; i < f->order; i++) {
    double v = f->B[i] * a;
    for (int j = 0; j < f->order; j++)
      v += f->A[i * HD_WEIGHTING_MAX_ORDER + j] * x[j];
    dx[i] = v;
  }
  return GSL_SUCCESS;
}

/* y after dt from state x (NULL: zero) by GSL's rk8pd at a tight
   tolerance, for the cubic input of cs. */
static double gsl_interval(cubic_sys *cs, const double *x0, double dt)
{
  const hd_filter *f = cs->f;
  double x[HD_WEIGHTING_MAX_ORDER] = {0}, t = 0.0;
  if (x0 != NULL)
    memcpy(x, x0, sizeof x);
  gsl_odeiv2_system sys = {filter_func, NULL, (size_t)f->order, cs};
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, dt / 100, 1e-15, 1e-14);
  gsl_odeiv2_driver_apply(d, &t, dt, x);
  gsl_odeiv2_driver_free(d);
  double y = f->D * (cs->c[0] + dt * (cs->c[1] + dt * (cs->c[2] + dt * cs->c[3])));
  for (int i = 0; i < f->order; i++)
    y += f->C[i] * x[i];
  return y;
}

/* One interval dt of the named filter for the cubic through (a0, j0) and
   (a1, j1): the state-space form from a non-zero state, and both forms
   from zero, against GSL's rk8pd; the modal form's transfer function. */
static void check_interval(const char *name, double dt)
{
  hd_filter f;
  hd_filter_step modal, dense;
  hd_weighting_filter(name, &f);
  hd_filter_discretise(&f, dt, 1, &modal);
  hd_filter_discretise(&f, dt, 0, &dense);
  double a0 = 3.0, j0 = -200.0, a1 = -1.5, j1 = 450.0;
  cubic_sys cs = {&f, {a0, j0, 0, 0}};
  cs.c[2] = 3 * (a1 - a0) / (dt * dt) - (2 * j0 + j1) / dt;
  cs.c[3] = 2 * (a0 - a1) / (dt * dt * dt) + (j0 + j1) / (dt * dt);
  double x[HD_WEIGHTING_MAX_ORDER] = {0}, xd[HD_WEIGHTING_MAX_ORDER];
  for (int i = 0; i < f.order; i++)
    x[i] = 0.1 * (i + 1) * (i % 2 ? -1 : 1);
  for (int from_zero = 0; from_zero < 2; from_zero++) {
    for (int i = 0; i < f.order; i++) {
      double v = dense.K[0][i] * a0 + dense.K[1][i] * j0 + dense.K[2][i] * a1 + dense.K[3][i] * j1;
      for (int c = 0; c < f.order && !from_zero; c++)
        v += dense.Phi[c * HD_WEIGHTING_MAX_ORDER + i] * x[c];
      xd[i] = v;
    }
    double y = f.D * a1, ref = gsl_interval(&cs, from_zero ? NULL : x, dt);
    for (int i = 0; i < f.order; i++)
      y += f.C[i] * xd[i];
    tap_ok(fabs(y - ref) <= 1e-12 * fmax(1.0, fabs(ref)), "%s over %g s from %s: the state-space discretisation is "
           "GSL's rk8pd at 1e-14 (y %.12g, off by %.1e)", name, dt, from_zero ? "rest" : "a state", ref, fabs(y - ref));
  }
  if (modal.n_modes == 0)
    return;
  double ym = modal.D * a1, ref = gsl_interval(&cs, NULL, dt);
  for (int i = 0; i < modal.n_modes; i++) {
    double zr = modal.Wr[0][i] * a0 + modal.Wr[1][i] * j0 + modal.Wr[2][i] * a1 + modal.Wr[3][i] * j1;
    double zi = modal.Wi[0][i] * a0 + modal.Wi[1][i] * j0 + modal.Wi[2][i] * a1 + modal.Wi[3][i] * j1;
    ym += modal.gr[i] * zr - modal.gi[i] * zi;
  }
  tap_ok(fabs(ym - ref) <= 1e-12 * fmax(1.0, fabs(ref)),
         "%s over %g s from rest: the modal discretisation (%d modes) is GSL's rk8pd at 1e-14 (off by %.1e)", name, dt,
         modal.n_modes, fabs(ym - ref));
  double complex s = I * 2 * M_PI * 5.0, h = modal.D;
  for (int i = 0; i < modal.n_modes; i++) {
    double complex p = CMPLX(modal.pr[i], modal.pi[i]), g = CMPLX(modal.gr[i], modal.gi[i]);
    /* g is the residue doubled for a conjugate pair (y = D a + sum Re(g z)) */
    h += cimag(p) != 0.0 ? 0.5 * (g / (s - p) + conj(g) / (s - conj(p))) : g / (s - p);
  }
  double gain, phase;
  hd_weighting_response(&f, 5.0, &gain, &phase);
  tap_ok(fabs(cabs(h) - gain) <= 1e-12 * gain && fabs(carg(h) - phase) <= 1e-10,
         "%s: the modal form's partial fractions have the filter's response at 5 Hz (gain %.6f)", name, gain);
}

/* Channel values of a case, with the channels weighed on the samples or
   integrated with the model. */
static hd_status run_channels(const hd_model_type *T, const hd_road *road, double kmh, double t_end, size_t n,
                              hd_channel *ch, int nch, const hd_solver *so, hd_case_result *out)
{
  hd_case_spec s;
  memset(&s, 0, sizeof s);
  s.type = T;
  s.road = road;
  s.speed = kmh / 3.6;
  s.t_end = t_end;
  s.n_samples = n;
  s.solver = *so;
  s.channels = ch;
  s.n_channels = nch;
  s.scale = 1.0;
  int spine[4] = {0, 1, 0, 1};
  s.spine2004 = spine;
  hd_workspace *ws = hd_workspace_new();
  hd_case_result_init(out);
  hd_status st = hd_case_run(&s, ws, out);
  hd_workspace_free(ws);
  return st;
}

static double worst_diff(const hd_case_result *a, const hd_case_result *b, int rows, const char **which)
{
  static const int keys[] = {HD_M_VDV_W, HD_M_RMS_W, HD_M_RMQ_W, HD_M_MTVV_LIN, HD_M_MTVV_EXP, HD_M_PEAK_W,
                             HD_M_DZ2018, HD_M_DZ2004};
  static const char *names[] = {"vdv_w", "rms_w", "rmq_w", "mtvv", "mtvv_exp", "peak_w", "dz2018", "dz2004"};
  double worst = 0.0;
  for (int r = 0; r < rows; r++)
    for (size_t k = 0; k < sizeof keys / sizeof keys[0]; k++) {
      double x = hd_case_values(a, r)[keys[k]], y = hd_case_values(b, r)[keys[k]];
      if (x != x && y != y)
        continue;
      double d = fabs(x - y) / fmax(fabs(y), 1e-300);
      if (!(d <= worst)) {
        worst = d;
        *which = names[k];
      }
    }
  return worst;
}

/* The weighting on the samples against the integrated reference. */
static void check_weighting(const char *what, const hd_road *road, double kmh, double t_end, size_t n, double tol)
{
  const hd_model_type *T = &hd_model_full_car_8dof;
  hd_filter wk, lumbar;
  hd_weighting_filter("Wk", &wk);
  hd_weighting_filter("ISO2631-5", &lumbar);
  double cd[8] = {0}, cb[8] = {0};
  cd[4] = 1.0; /* the driver: z_D's acceleration */
  cb[5] = 1.0; /* the body: z_G's */
  int od = output_index(T, "a_driver"), ob = output_index(T, "a_body");
  hd_channel ch[4] = {{od, cd, &wk, 1, 0}, {od, cd, &lumbar, 0, 0}, {ob, cb, &wk, 1, 0}, {ob, cb, &lumbar, 0, 0}};
  hd_solver so, ref;
  hd_solver_default(&so);
  ref = so;
  ref.channel_states = 1;
  ref.rtol = 1e-11;
  ref.atol = 1e-14;
  ref.channel_atol = 1e-11;
  so.rtol = 1e-11; /* the model as accurate as the reference: what is left is the weighting's */
  so.atol = 1e-14;
  hd_case_result a, b;
  int ok = run_channels(T, road, kmh, t_end, n, ch, 4, &so, &a) == HD_OK &&
           run_channels(T, road, kmh, t_end, n, ch, 4, &ref, &b) == HD_OK;
  const char *which = "?";
  double d = ok ? worst_diff(&a, &b, 4, &which) : 1.0;
  tap_ok(ok && d < tol, "%s, %g km/h: every weighted and lumbar metric on the samples within %g of the filter states "
                        "integrated with the model (worst %.2e, %s)", what, kmh, tol, d, which);
  hd_case_result_free(&a);
  hd_case_result_free(&b);
}

/* Whether two arrays of n doubles hold the same bits. */
static int same_bits(const double *a, const double *b, size_t n)
{
  return (a == NULL && b == NULL) || (a != NULL && b != NULL && memcmp(a, b, n * sizeof *a) == 0);
}

/* A case's samples, its outputs and its channels (in modal form Wk, 4
   modes, the lumbar filter, 6, and We, 3: an odd count; Wm in state-space
   form; on the driver and the body) with the AVX2 kernels and with the
   baseline ones: the same bits.  (Skipped on a CPU without AVX2.) */
static void check_vector_kernels(const char *what, const hd_road *road, double kmh, double t_end, size_t n)
{
  enum { NCH = 8 };
  sim_vector_force(1);
  int avx2 = sim_vector_avx2();
  sim_vector_force(-1);
  if (!avx2) {
    tap_ok(1, "%s, %g km/h: # SKIP the CPU has no AVX2, so only the baseline vector kernels run", what, kmh);
    return;
  }
  const hd_model_type *T = &hd_model_full_car_8dof;
  hd_filter wk, lumbar, wm, we;
  hd_weighting_filter("Wk", &wk);
  hd_weighting_filter("ISO2631-5", &lumbar);
  hd_weighting_filter("Wm", &wm);
  hd_weighting_filter("We", &we);
  double cd[8] = {0}, cb[8] = {0};
  cd[4] = 1.0, cb[5] = 1.0;
  int od = output_index(T, "a_driver"), ob = output_index(T, "a_body");
  hd_channel ch[NCH] = {{od, cd, &wk, 1, 0},     {od, cd, &lumbar, 0, 0}, {ob, cb, &wk, 1, 0},
                        {ob, cb, &lumbar, 0, 0}, {od, cd, &wm, 1, 0},     {ob, cb, &wm, 0, 0},
                        {od, cd, &we, 1, 0},     {ob, cb, &we, 0, 0}};
  hd_model m;
  hd_model_init(&m, T, NULL, NULL);
  hd_case c = {&m, road, kmh / 3.6, t_end, n, {0}, 0, ch, NCH};
  hd_solver_default(&c.solver);
  hd_result r[2];
  hd_status st[2];
  for (int v = 0; v < 2; v++) {
    sim_vector_force(v);
    st[v] = hd_simulate(&c, &r[v]);
  }
  sim_vector_force(-1);
  size_t ns = r[0].n_samples;
  int same = st[0] == HD_OK && st[1] == HD_OK && ns == r[1].n_samples && r[0].n_steps == r[1].n_steps &&
             r[0].n_rhs == r[1].n_rhs && same_bits(r[0].t, r[1].t, ns) &&
             same_bits(r[0].out, r[1].out, ns * (size_t)T->n_output) &&
             same_bits(r[0].chan, r[1].chan, ns * NCH * HD_CH_COUNT);
  tap_ok(same, "%s, %g km/h: the same samples, outputs and channels to the bit with the AVX2 vector kernels and the "
         "baseline ones (%ld steps)", what, kmh, r[0].n_steps);
  hd_result_free(&r[0]);
  hd_result_free(&r[1]);
  hd_model_free(&m);
}

/* A standards case at the default tolerance against rk8pd at 1e-12
   (the filters integrated with it): the thesis's metrics of the outputs and
   the weighted ones within what the integrator's tolerance gives. */
static void check_accuracy(const hd_road *road, double kmh, double t_end, size_t n)
{
  const hd_model_type *T = &hd_model_full_car_8dof;
  hd_filter wk, lumbar;
  hd_weighting_filter("Wk", &wk);
  hd_weighting_filter("ISO2631-5", &lumbar);
  double cd[8] = {0}, cb[8] = {0};
  cd[4] = 1.0, cb[5] = 1.0;
  int od = output_index(T, "a_driver"), ob = output_index(T, "a_body"), outs[2] = {od, ob};
  hd_channel ch[4] = {{od, cd, &wk, 1, 0}, {od, cd, &lumbar, 0, 0}, {ob, cb, &wk, 1, 0}, {ob, cb, &lumbar, 0, 0}};
  int spine[4] = {0, 1, 0, 1};
  hd_case_spec s;
  memset(&s, 0, sizeof s);
  s.type = T, s.road = road, s.speed = kmh / 3.6, s.t_end = t_end, s.n_samples = n, s.scale = 1.0;
  s.outputs = outs, s.n_outputs = 2, s.channels = ch, s.n_channels = 4, s.spine2004 = spine;
  hd_solver_default(&s.solver);
  hd_case_spec r = s;
  r.solver.stepper = HD_RK8PD, r.solver.rtol = 1e-12, r.solver.atol = 1e-15;
  r.solver.channel_states = 1, r.solver.channel_atol = 1e-12;
  hd_workspace *ws = hd_workspace_new();
  hd_case_result a, b;
  hd_case_result_init(&a);
  hd_case_result_init(&b);
  hd_case_run(&s, ws, &a);
  hd_case_run(&r, ws, &b);
  double out_worst = 0, jerk_worst = 0, w_worst = 0;
  for (int q = 0; q < 2; q++) {
    int keys[3] = {HD_M_VDV, HD_M_RMS, HD_M_PEAK};
    for (int k = 0; k < 3; k++) {
      double x = hd_case_values(&a, q)[keys[k]], y = hd_case_values(&b, q)[keys[k]];
      out_worst = fmax(out_worst, fabs(x - y) / fabs(y));
    }
    double x = hd_case_values(&a, q)[HD_M_JERK], y = hd_case_values(&b, q)[HD_M_JERK];
    jerk_worst = fmax(jerk_worst, fabs(x - y) / fabs(y));
  }
  const char *which = "?";
  hd_case_result aw = a, bw = b;
  aw.values += 2 * HD_METRIC_COUNT, bw.values += 2 * HD_METRIC_COUNT;
  w_worst = worst_diff(&aw, &bw, 4, &which);
  tap_ok(out_worst < 1e-6 && jerk_worst < 1e-5 && w_worst < 1e-6,
         "%g km/h at the default tolerance against rk8pd at 1e-12: VDV, r.m.s. and peak within %.1e, the forward-"
         "difference jerk within %.1e, every weighted and lumbar metric within %.1e (%s)", kmh, out_worst, jerk_worst,
         w_worst, which);
  hd_case_result_free(&a);
  hd_case_result_free(&b);
  hd_workspace_free(ws);
}

int main(void)
{
  /* our Cash-Karp loop = GSL's, bit for bit, on the thesis road */
  const hd_model_type *T = &hd_model_full_car_8dof;
  hd_road road;
  hd_road_init(&road);
  double S = hd_critical_spacing(0.10, 0.381);
  hd_profile_thesis_circular(&road.track[0], 10, 0.10, 0.381, 2 * S);
  hd_profile_thesis_circular(&road.track[1], 10, 0.10, 0.381, 2 * S);
  hd_model m;
  hd_model_init(&m, T, NULL, NULL);
  for (int k = 0; k < 3; k++) {
    double kmh[3] = {5, 20, 90};
    hd_case c = {&m, &road, kmh[k] / 3.6, 2.0, 1002, {0}, 0, NULL, 0};
    hd_solver_default(&c.solver);
    hd_result ours, gsl;
    hd_simulate(&c, &ours);
    c.solver.gsl_only = 1;
    hd_simulate(&c, &gsl);
    tap_ok(same_samples(&ours, &gsl, T->n_output),
           "%g km/h, 10 humps: our Cash-Karp loop gives GSL's rkck to the bit (%ld steps, %ld rejected)", kmh[k],
           ours.n_steps, ours.n_rejected);
    hd_result_free(&ours);
    hd_result_free(&gsl);
  }
  hd_model_free(&m);

  /* the exact discretisation, one interval */
  check_interval("Wk", 1e-3);
  check_interval("ISO2631-5", 1e-3);
  check_interval("Wm", 2e-3);
  check_interval("Wb", 0.5e-3);
  hd_filter wm;
  hd_filter_step st;
  hd_weighting_filter("Wm", &wm);
  hd_filter_discretise(&wm, 1e-3, 1, &st);
  tap_ok(st.n_modes == 0, "Wm's a-v transition has a double pole (Q = 1/2): the state-space form is used");
  hd_filter we;
  hd_weighting_filter("We", &we);
  hd_filter_discretise(&we, 1e-3, 1, &st);
  tap_ok(st.n_modes % 2 == 1, "We has an odd number of modes (%d; the vector kernels' check below uses it)",
         st.n_modes);

  /* the weighting on the samples: over the thesis input, which jumps at
     every hump edge, and over a rigid tyre's envelope of 5 humps of 10 cm,
     whose curvature jumps where the contact moves from road to hump */
  check_vector_kernels("the thesis input, 10 humps at 2 S_cr", &road, 20, 6.0, 6001);
  check_weighting("the thesis input, 10 humps at 2 S_cr", &road, 20, 6.0, 6001, 2e-6);
  check_weighting("the thesis input, 10 humps at 2 S_cr", &road, 90, 3.0, 3001, 2e-6);
  hd_profile surface;
  hd_profile_init(&surface);
  for (int k = 0; k < 5; k++) {
    double s0 = 0.5 * k;
    hd_piece flat = {s0, s0 + 0.3, HD_PIECE_LINE, {0, 0, 0, 0}, {0, 0, 0, 0}};
    hd_piece cap = {s0 + 0.3, s0 + 0.5, HD_PIECE_ARC, {s0 + 0.4, 0.0, 0.1, 1.0}, {0, 0, 0, 0}};
    hd_profile_push(&surface, &flat);
    hd_profile_push(&surface, &cap);
  }
  hd_road env;
  hd_road_init(&env);
  double err = 0;
  hd_status es = hd_envelope_build(&surface, 0.381, 1e-9, &env.track[0], &err);
  hd_envelope_build(&surface, 0.381, 1e-9, &env.track[1], &err);
  hd_road_align(&env);
  tap_ok(es == HD_OK, "the envelope of 5 humps for R = 0.381 m (%zu pieces, error bound %.1e m)", env.track[0].n, err);
  check_vector_kernels("the envelope of 5 humps", &env, 20, 5.0, 5001);
  check_vector_kernels("the envelope of 5 humps", &env, 92, 3.0, 3001);
  check_weighting("the envelope of 5 humps", &env, 20, 5.0, 5001, 2e-6);
  check_weighting("the envelope of 5 humps", &env, 92, 3.0, 3001, 2e-6);
  check_accuracy(&env, 20, 5.0, 5001);
  check_accuracy(&env, 88, 3.0, 3001);
  hd_road_free(&env);
  hd_profile_free(&surface);
  hd_road_free(&road);
  return tap_failed != 0;
}
