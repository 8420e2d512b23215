/*
** tests/unit/quarter.c: the simulator against exact responses of the
** generated quarter car, x' = A x + B u: a step and a haversine (raised
** cosine) input, from the eigen-decomposition of A; and the measured
** convergence order of the fixed-step steppers.
*/
#include <complex.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_linalg.h>

#include "humpdyn/sim.h"
#include "tap.h"

extern const hd_model_type hd_model_quarter_car;

/* The exact response: x(t) = xs(t) + sum c_i exp(l_i t) v_i with x(0) = 0,
   for u(t) = U0 + U1 cos(w t); xs the steady response. */
typedef struct exact {
  double complex l[4], v[4][4], c[4];
  double complex X1[4]; /* steady amplitude of the cosine part: x = Re(X1 e^{iwt}) */
  double x0[4];         /* steady response to U0 */
  double w;
} exact;

static void solve_complex(double complex A[4][4], double complex b[4], double complex x[4])
{
  gsl_matrix_complex *M = gsl_matrix_complex_alloc(4, 4);
  gsl_vector_complex *B = gsl_vector_complex_alloc(4), *X = gsl_vector_complex_alloc(4);
  gsl_permutation *p = gsl_permutation_alloc(4);
  int s;
  for (int i = 0; i < 4; i++) {
    for (int j = 0; j < 4; j++) gsl_matrix_complex_set(M, i, j, gsl_complex_rect(creal(A[i][j]), cimag(A[i][j])));
    gsl_vector_complex_set(B, i, gsl_complex_rect(creal(b[i]), cimag(b[i])));
  }
  gsl_linalg_complex_LU_decomp(M, p, &s);
  gsl_linalg_complex_LU_solve(M, p, B, X);
  for (int i = 0; i < 4; i++) {
    gsl_complex z = gsl_vector_complex_get(X, i);
    x[i] = GSL_REAL(z) + I * GSL_IMAG(z);
  }
  gsl_matrix_complex_free(M);
  gsl_vector_complex_free(B);
  gsl_vector_complex_free(X);
  gsl_permutation_free(p);
}

static void setup(exact *ex, const hd_model *m, double U0, double U1, double w)
{
  double A[16] = {0}, Bv[4], x[4] = {0}, f[4], u = 0, ud = 0, udd = 0, dfdt[4]; /* A: the pattern is written */
  m->type->jacobian(x, &u, &ud, &udd, m->w, A, dfdt);
  u = 1.0;
  m->type->rhs(x, &u, &ud, m->w, Bv); /* B = f(0, u = 1) */
  gsl_matrix_view Av = gsl_matrix_view_array(A, 4, 4);
  gsl_matrix *Ac = gsl_matrix_alloc(4, 4);
  gsl_matrix_memcpy(Ac, &Av.matrix);
  gsl_vector_complex *ev = gsl_vector_complex_alloc(4);
  gsl_matrix_complex *V = gsl_matrix_complex_alloc(4, 4);
  gsl_eigen_nonsymmv_workspace *ws = gsl_eigen_nonsymmv_alloc(4);
  gsl_eigen_nonsymmv(Ac, ev, V, ws);
  double complex Vm[4][4], Mw[4][4], rhs[4];
  for (int i = 0; i < 4; i++) {
    gsl_complex z = gsl_vector_complex_get(ev, i);
    ex->l[i] = GSL_REAL(z) + I * GSL_IMAG(z);
    for (int j = 0; j < 4; j++) {
      gsl_complex q = gsl_matrix_complex_get(V, j, i);
      ex->v[i][j] = GSL_REAL(q) + I * GSL_IMAG(q);
      Vm[j][i] = ex->v[i][j];
    }
  }
  /* steady parts: A x0 + B U0 = 0; (iw - A) X1 = B U1 */
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++) Mw[i][j] = -A[i * 4 + j];
  for (int i = 0; i < 4; i++) rhs[i] = Bv[i] * U0;
  double complex xs[4];
  solve_complex(Mw, rhs, xs);
  for (int i = 0; i < 4; i++) ex->x0[i] = creal(xs[i]);
  for (int i = 0; i < 4; i++)
    for (int j = 0; j < 4; j++) Mw[i][j] = (i == j ? I * w : 0) - A[i * 4 + j];
  for (int i = 0; i < 4; i++) rhs[i] = Bv[i] * U1;
  solve_complex(Mw, rhs, ex->X1);
  ex->w = w;
  /* x(0) = 0: V c = -(x0 + Re X1) */
  for (int i = 0; i < 4; i++) rhs[i] = -(ex->x0[i] + creal(ex->X1[i]));
  solve_complex(Vm, rhs, ex->c);
  (void)f;
  gsl_eigen_nonsymmv_free(ws);
  gsl_matrix_complex_free(V);
  gsl_vector_complex_free(ev);
  gsl_matrix_free(Ac);
}

static double exact_state(const exact *ex, int k, double t)
{
  double complex s = ex->x0[k] + ex->X1[k] * cexp(I * ex->w * t);
  for (int i = 0; i < 4; i++) s += ex->c[i] * cexp(ex->l[i] * t) * ex->v[i][k];
  return creal(s);
}

/* A one-piece road: a step of height U (line) or a raised cosine of
   amplitude U and wavelength L, from s = 0 on. */
static void road_piece(hd_road *r, int kind, double U, double L)
{
  hd_piece p = {0.0, 1e6, kind, {0, 0, 0, 0}, {0, 0, 0, 0}};
  hd_road_init(r);
  if (kind == HD_PIECE_LINE)
    p.c[0] = U;
  else { /* U (1 - cos(2 pi s / L)) / 2 */
    p.c[0] = U / 2;
    p.c[1] = 2 * M_PI / L;
    p.c[2] = U / 2;
    p.c[3] = -M_PI / 2;
  }
  hd_profile_push(&r->track[0], &p);
  hd_profile_push(&r->track[1], &p);
}

/* Largest error of z_s, z_u over the samples (last_only: at t_end only,
   where a step ends, for the order of the stepper itself). */
static double run_error_at(const hd_model *m, const hd_road *road, const exact *ex, double v, hd_solver sol,
                           double t_end, int *nrhs, int last_only)
{
  hd_case c = {m, road, v, t_end, 201, sol, 1, NULL, 0};
  hd_result r;
  if (hd_simulate(&c, &r) != 0) {
    printf("# simulate failed: %s\n", r.message);
    hd_result_free(&r);
    return HUGE_VAL;
  }
  double worst = 0;
  for (size_t k = last_only ? r.n_samples - 1 : 0; k < r.n_samples; k++)
    for (int i = 0; i < 2; i++) worst = fmax(worst, fabs(r.x[k * 4 + i] - exact_state(ex, i, r.t[k])));
  if (nrhs) *nrhs = (int)r.n_rhs;
  hd_result_free(&r);
  return worst;
}

static double run_error(const hd_model *m, const hd_road *road, const exact *ex, double v, hd_solver sol,
                        double t_end, int *nrhs)
{
  return run_error_at(m, road, ex, v, sol, t_end, nrhs, 0);
}

int main(void)
{
  hd_model m;
  hd_model_init(&m, &hd_model_quarter_car, NULL, NULL);
  hd_road road;
  exact ex;
  hd_solver sol;
  hd_solver_default(&sol);
  sol.rtol = 1e-10;
  sol.atol = 1e-13;

  /* step of 1 cm */
  road_piece(&road, HD_PIECE_LINE, 0.01, 0);
  setup(&ex, &m, 0.01, 0.0, 0.0);
  double e = run_error(&m, &road, &ex, 10.0, sol, 3.0, NULL);
  tap_ok(e < 1e-9, "step response = exact (eigen-decomposition), max error %.2g m", e);
  tap_near(exact_state(&ex, 0, 200.0), 0.01, 1e-9, "step response settles at the step height");
  hd_road_free(&road);

  /* raised cosine u = A (1 - cos(2 pi s / L)) / 2 at 10 m/s, L = 2 m: 5 Hz */
  const double Ah = 0.02, L = 2.0, v = 10.0, w = 2 * M_PI * v / L;
  road_piece(&road, HD_PIECE_SINE, Ah, L);
  setup(&ex, &m, Ah / 2, -Ah / 2, w);
  e = run_error(&m, &road, &ex, v, sol, 3.0, NULL);
  tap_ok(e < 1e-9, "sine response = exact, transient and steady state, max error %.2g m", e);
  for (int s = 0; s < HD_STEPPER_COUNT; s++) {
    hd_solver o = sol;
    o.stepper = s;
    double tol = 1e-6;
    if (s == HD_RK1IMP) { /* first order: a looser tolerance, a looser check */
      o.rtol = 1e-5;
      o.atol = 1e-8;
      tol = 1e-3;
    }
    if (s == HD_BSIMP) tol = 1e-5;
    int nrhs = 0;
    double err = run_error(&m, &road, &ex, v, o, 3.0, &nrhs);
    tap_ok(err < tol, "%s (rtol %g): sine response within %g m of exact, samples included (%.2g m, %d RHS calls)",
           hd_stepper_name(s), o.rtol, tol, err, nrhs);
  }

  /* convergence order with fixed steps */
  /* GSL's embedded pairs propagate the higher-order solution: rk2 is a
     (2,3) pair, rkf45 and rkck (4,5), rk8pd (8,9).  On this linear,
     constant-coefficient problem Cash-Karp's leading error constant is
     small (its stability polynomial's z^6 coefficient is 1/800 against
     exp's 1/720), so higher terms dominate down to round-off and it
     converges faster than order 5 (measured 6.4 at h = 1e-2): the check is
     that every method converges at least at its nominal order, and at most
     1.5 above it. */
  struct { int s; double order, h; } orders[] = {
    {HD_RK2, 3, 2e-3}, {HD_RK4, 4, 1e-2}, {HD_RKF45, 5, 2.5e-3}, {HD_RKCK, 5, 1e-2}, {HD_RK8PD, 8, 1e-2},
    {HD_RK1IMP, 1, 1e-3}, {HD_RK2IMP, 2, 4e-3}, {HD_RK4IMP, 4, 1e-2},
  };
  for (size_t k = 0; k < sizeof orders / sizeof orders[0]; k++) {
    hd_solver o = sol;
    o.stepper = orders[k].s;
    o.hfixed = orders[k].h;
    double e1 = run_error_at(&m, &road, &ex, v, o, 1.0, NULL, 1);
    o.hfixed = orders[k].h / 2;
    double e2 = run_error_at(&m, &road, &ex, v, o, 1.0, NULL, 1);
    double p = log2(e1 / e2);
    tap_ok(p > orders[k].order - 0.5 && p < orders[k].order + 1.5, "%s: measured order %.2f (nominal %g)",
           hd_stepper_name(orders[k].s), p, orders[k].order);
  }
  hd_road_free(&road);
  hd_model_free(&m);
  return tap_done();
}
