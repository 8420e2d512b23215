/*
** src/bench.c: the measurements behind `humpdyn bench`
** (include/humpdyn/bench.h).
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "humpdyn/bench.h"
#include "humpdyn/handwritten.h"
#include "humpdyn/thesis.h"

enum { NSTATES = 1024 };

/* The calling thread's CPU time (s): what a measurement on a shared
   machine can trust (wall time counts the other engineers' jobs too). */
static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* A fixed set of states and inputs (xorshift, so every run sees the same). */
static void fill_states(double *x, int nx, double *u, int nu)
{
  unsigned long long s = 0x9E3779B97F4A7C15ULL;
  for (int k = 0; k < NSTATES; k++) {
    for (int i = 0; i < nx; i++) {
      s ^= s << 13;
      s ^= s >> 7;
      s ^= s << 17;
      double r = (double)(s >> 11) / 9007199254740992.0 - 0.5;
      x[(size_t)k * nx + i] = i < nx / 2 ? 0.2 * r : 4.0 * r;
    }
    for (int j = 0; j < nu; j++) {
      s ^= s << 13;
      s ^= s >> 7;
      s ^= s << 17;
      u[(size_t)k * nu + j] = 0.1 * (double)(s >> 11) / 9007199254740992.0;
    }
  }
}

static volatile double sink;

double hd_bench_rhs_ns(const hd_model *m, long calls)
{
  int nx = 2 * m->type->n_dof, nu = m->type->n_input;
  double *x = malloc((size_t)NSTATES * nx * sizeof *x), *u = malloc((size_t)NSTATES * (nu + 1) * sizeof *u);
  double *ud = calloc((size_t)nu + 1, sizeof *ud), *f = malloc((size_t)nx * sizeof *f);
  if (x == NULL || u == NULL || ud == NULL || f == NULL) {
    free(x);
    free(u);
    free(ud);
    free(f);
    return NAN;
  }
  fill_states(x, nx, u, nu);
  /* the function a case at these parameters runs (hd_model_bilinear_off) */
  void (*rhs)(const double *, const double *, const double *, const double *, double *) =
      hd_model_bilinear_off(m) ? m->type->rhs_bilinear_off : m->type->rhs;
  double acc = 0.0, t0 = now();
  for (long c = 0; c < calls; c++) {
    int k = (int)(c & (NSTATES - 1));
    rhs(x + (size_t)k * nx, u + (size_t)k * nu, ud, m->w, f);
    acc += f[nx - 1];
  }
  double dt = now() - t0;
  sink = acc;
  free(x);
  free(u);
  free(ud);
  free(f);
  return 1e9 * dt / (double)calls;
}

double hd_bench_handwritten_rhs_ns(long calls)
{
  hd_appendix_b_params p;
  hd_appendix_b_defaults(&p);
  double *x = malloc((size_t)NSTATES * 16 * sizeof *x), *u = malloc((size_t)NSTATES * 4 * sizeof *u), f[16];
  if (x == NULL || u == NULL) {
    free(x);
    free(u);
    return NAN;
  }
  fill_states(x, 16, u, 4);
  void (*rhs)(const double *, const double *, const hd_appendix_b_params *, double *) = hd_appendix_b_rhs;
  double acc = 0.0, t0 = now();
  for (long c = 0; c < calls; c++) {
    int k = (int)(c & (NSTATES - 1));
    rhs(x + (size_t)k * 16, u + (size_t)k * 4, &p, f);
    acc += f[15];
  }
  double dt = now() - t0;
  sink = acc;
  free(x);
  free(u);
  return 1e9 * dt / (double)calls;
}

/* The timing loops of the three right-hand sides are written out, one per
   signature, on purpose: an adapter shared by them would put another call
   into what is timed, and the generated code would be compared with the
   hand-written one through different call paths. */
double hd_bench_handwritten_best_rhs_ns(long calls)
{
  hd_appendix_b_params p;
  double w[HD_HANDWRITTEN_NWORK];
  hd_appendix_b_defaults(&p);
  hd_handwritten_work(&p, w);
  double *x = malloc((size_t)NSTATES * 16 * sizeof *x), *u = malloc((size_t)NSTATES * 4 * sizeof *u), f[16];
  if (x == NULL || u == NULL) {
    free(x);
    free(u);
    return NAN;
  }
  fill_states(x, 16, u, 4);
  void (*rhs)(const double *, const double *, const double *, double *) = hd_handwritten_rhs;
  double acc = 0.0, t0 = now();
  for (long c = 0; c < calls; c++) {
    int k = (int)(c & (NSTATES - 1));
    rhs(x + (size_t)k * 16, u + (size_t)k * 4, w, f);
    acc += f[15];
  }
  double dt = now() - t0;
  sink = acc;
  free(x);
  free(u);
  return 1e9 * dt / (double)calls;
}

typedef struct hw_ctx {
  const hd_road *road;
  double v;
  hd_appendix_b_params p;
  long nrhs;
} hw_ctx;

/* The thesis's LE_8DOF_f: road heights looked up by position at t. */
static int hw_func(double t, const double y[], double f[], void *params)
{
  hw_ctx *c = params;
  double zf, zr, d1, d2;
  hd_profile_eval(&c->road->track[1], c->v * t, &zf, &d1, &d2);
  hd_profile_eval(&c->road->track[1], c->v * t - HD_THESIS_WHEELBASE, &zr, &d1, &d2);
  double yin[4] = {zf, zf, zr, zr};
  hd_appendix_b_rhs(y, yin, &c->p, f);
  c->nrhs++;
  return GSL_SUCCESS;
}

hd_status hd_bench_handwritten_case(const hd_road *road, double v, double t_end, size_t n, int stepper, double rtol,
                              double atol, double *t, double *a_driver, double *a_body, long *nrhs)
{
  hw_ctx c;
  c.road = road;
  c.v = v;
  c.nrhs = 0;
  hd_appendix_b_defaults(&c.p);
  gsl_odeiv2_system sys = {hw_func, NULL, 16, &c};
  const gsl_odeiv2_step_type *T = stepper == HD_RK8PD ? gsl_odeiv2_step_rk8pd
                                 : stepper == HD_RKCK ? gsl_odeiv2_step_rkck : gsl_odeiv2_step_rkf45;
  gsl_odeiv2_driver *d = gsl_odeiv2_driver_alloc_y_new(&sys, T, 1e-4, atol, rtol);
  if (d == NULL)
    return HD_ENOMEM;
  double y[16] = {0}, f[16], tt = 0.0;
  hd_status rc = HD_OK;
  for (size_t k = 0; k < n; k++) {
    double tk = k + 1 == n ? t_end : (double)k * t_end / (double)(n - 1);
    if (k > 0 && gsl_odeiv2_driver_apply(d, &tt, tk, y) != GSL_SUCCESS) {
      rc = HD_ENUMERIC;
      break;
    }
    /* Appendix A: the accelerations from the state */
    long keep = c.nrhs;
    hw_func(tk, y, f, &c);
    c.nrhs = keep;
    t[k] = tk;
    a_driver[k] = f[12];
    a_body[k] = f[13];
  }
  gsl_odeiv2_driver_free(d);
  *nrhs = c.nrhs;
  return rc;
}
