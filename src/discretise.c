/*
** src/discretise.c: a weighting filter over a sample interval, exactly
** (include/humpdyn/weighting.h, hd_filter_discretise).
**
** Between two samples t_k and t_k + dt the filter's input is taken to be
** the cubic through the samples' values a and derivatives j (Hermite), so
** it is as smooth as the acceleration the integrator produced (C1 across
** samples).  For such an input the linear filter x' = A x + B a has a
** closed-form solution: with the input's derivatives as extra states
** (q0 = a, q1 = a', q2 = a'', q3 = a''' = const) the whole system is linear
** and time-invariant, so one matrix exponential of the augmented matrix
** (Van Loan 1978) gives
**     x_{k+1} = Phi x_k + K0 a_k + K1 j_k + K2 a_{k+1} + K3 j_{k+1}.
** The exponential is a Pade(6, 6) approximant with scaling and squaring
** (the scaled matrix has norm <= 1/2: the approximant's error is below
** 1e-16 there).  The filters are cascades of second-order sections, so
** Phi is block lower triangular: the entries that must be zero are set to
** zero, and each column keeps the range of its non-zero rows.
**
** Where every pole is simple (all the weightings but Wm, whose a-v
** transition has Q = 1/2) the filter is split into partial fractions
** instead, H(s) = D + sum r_i / (s - p_i), poles from each section's
** quadratic and residues from the product of the sections, so each mode is
** a scalar z' = p z + a with the closed form
**     z(dt) = e^{p dt} z(0) + int_0^dt e^{p (dt - s)} a(s) ds,
** the integral of the cubic being a combination of the functions
** phi_k(x) = sum_n x^n / (n + k)!: O(order) work per sample instead of
** O(order^2).
*/
#include <complex.h>
/* clang 14 has no __builtin_complex, so glibc's complex.h defines no
   CMPLX there (make fuzz and check-asan builds with clang): the sum is
   exact for the finite parts used here */
#ifndef CMPLX
#define CMPLX(x, y) ((double complex)((double)(x) + I * (double)(y)))
#endif
#include <math.h>
#include <string.h>

#include "humpdyn/weighting.h"

enum { NA = HD_WEIGHTING_MAX_ORDER + 4 }; /* the augmented size at most */

/* C = A B, n x n, row-major with stride NA. */
static void mat_mul(int n, const double *A, const double *B, double *C)
{
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      double s = 0.0;
      for (int k = 0; k < n; k++)
        s += A[i * NA + k] * B[k * NA + j];
      C[i * NA + j] = s;
    }
}

/* Solve D X = N in place (N becomes X) by Gaussian elimination with
   partial pivoting; returns -1 if D is singular (it cannot be for a
   scaled Pade denominator, whose eigenvalues are far from zero). */
static int solve(int n, double *D, double *N)
{
  for (int c = 0; c < n; c++) {
    int p = c;
    for (int r = c + 1; r < n; r++)
      if (fabs(D[r * NA + c]) > fabs(D[p * NA + c]))
        p = r;
    if (D[p * NA + c] == 0.0)
      return -1;
    if (p != c)
      for (int j = 0; j < n; j++) {
        double t = D[c * NA + j];
        D[c * NA + j] = D[p * NA + j];
        D[p * NA + j] = t;
        t = N[c * NA + j];
        N[c * NA + j] = N[p * NA + j];
        N[p * NA + j] = t;
      }
    for (int r = c + 1; r < n; r++) {
      double q = D[r * NA + c] / D[c * NA + c];
      if (q == 0.0)
        continue;
      for (int j = c; j < n; j++)
        D[r * NA + j] -= q * D[c * NA + j];
      for (int j = 0; j < n; j++)
        N[r * NA + j] -= q * N[c * NA + j];
    }
  }
  for (int c = n - 1; c >= 0; c--)
    for (int j = 0; j < n; j++) {
      double s = N[c * NA + j];
      for (int k = c + 1; k < n; k++)
        s -= D[c * NA + k] * N[k * NA + j];
      N[c * NA + j] = s / D[c * NA + c];
    }
  return 0;
}

/* E = exp(X), n x n (stride NA). */
static int expm(int n, const double *X, double *E)
{
  static const double c[7] = {1.0, 0.5, 5.0 / 44.0, 1.0 / 66.0, 1.0 / 792.0, 1.0 / 15840.0, 1.0 / 665280.0};
  double S[NA * NA], X2[NA * NA], X4[NA * NA], X6[NA * NA], T[NA * NA], U[NA * NA], V[NA * NA];
  double norm = 0.0;
  for (int j = 0; j < n; j++) {
    double col = 0.0;
    for (int i = 0; i < n; i++)
      col += fabs(X[i * NA + j]);
    if (col > norm)
      norm = col;
  }
  int sq = 0;
  while (norm > 0.5 && sq < 60) {
    norm *= 0.5;
    sq++;
  }
  double scale = ldexp(1.0, -sq);
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      S[i * NA + j] = X[i * NA + j] * scale;
  mat_mul(n, S, S, X2);
  mat_mul(n, X2, X2, X4);
  mat_mul(n, X4, X2, X6);
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      int d = i == j;
      T[i * NA + j] = c[1] * d + c[3] * X2[i * NA + j] + c[5] * X4[i * NA + j];
      V[i * NA + j] = c[0] * d + c[2] * X2[i * NA + j] + c[4] * X4[i * NA + j] + c[6] * X6[i * NA + j];
    }
  mat_mul(n, S, T, U);
  /* D = V - U, N = V + U, E = D^-1 N */
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      E[i * NA + j] = V[i * NA + j] + U[i * NA + j];
      T[i * NA + j] = V[i * NA + j] - U[i * NA + j];
    }
  if (solve(n, T, E) != 0)
    return -1;
  for (int k = 0; k < sq; k++) {
    mat_mul(n, E, E, T);
    memcpy(E, T, sizeof T);
  }
  return 0;
}

/* Which entries of exp(A t) can be non-zero: the transitive closure of
   A's pattern (with the diagonal). */
static void closure(int m, const double *A, unsigned char *reach)
{
  int N = HD_WEIGHTING_MAX_ORDER;
  for (int i = 0; i < m; i++)
    for (int j = 0; j < m; j++)
      reach[i * N + j] = i == j || A[i * N + j] != 0.0;
  for (int k = 0; k < m; k++)
    for (int i = 0; i < m; i++)
      if (reach[i * N + k])
        for (int j = 0; j < m; j++)
          reach[i * N + j] |= reach[k * N + j];
}

/* phi_0 .. phi_4 at x: where |x| < 2 phi_4 by its series and the others by the
   backward recurrence phi_k = 1/k! + x phi_{k+1}, which loses nothing near
   0; else phi_0 = e^x and the forward recurrence phi_{k+1} = (phi_k -
   1/k!)/x. */
static void phi_functions(double complex x, double complex phi[5])
{
  static const double inv_fact[5] = {1.0, 1.0, 0.5, 1.0 / 6.0, 1.0 / 24.0};
  /* |x| < 2, decided by |x|^2 where it is clear by far more than the
     rounding of either (hypot, which cabs calls, costs more than the rest
     of a small x's weights), else by cabs as always */
  double r2 = creal(x) * creal(x) + cimag(x) * cimag(x);
  int small = r2 < 4.0 * (1.0 - 1e-12) ? 1 : r2 > 4.0 * (1.0 + 1e-12) ? 0 : cabs(x) < 2.0;
  if (small) {
    /* the terms fall faster than 2^-n: stop below the last bit of 1/24 */
    double complex term = 1.0 / 24.0, sum = 0.0;
    for (int n = 0; n < 40 && creal(term) * creal(term) + cimag(term) * cimag(term) > 1e-36; n++) {
      sum += term;
      term *= x / (double)(n + 5);
    }
    phi[4] = sum;
    for (int k = 3; k >= 0; k--)
      phi[k] = inv_fact[k] + x * phi[k + 1];
    return;
  }
  phi[0] = cexp(x);
  for (int k = 0; k < 4; k++)
    phi[k + 1] = (phi[k] - inv_fact[k]) / x;
}

void hd_mode_weights(double pr, double pi, double h, double E[2], double W[4][2])
{
  double complex x = CMPLX(pr * h, pi * h), phi[5];
  phi_functions(x, phi);
  double complex w[4] = {h * (phi[1] - 6.0 * phi[3] + 12.0 * phi[4]), h * h * (phi[2] - 4.0 * phi[3] + 6.0 * phi[4]),
                         h * (6.0 * phi[3] - 12.0 * phi[4]), h * h * (-2.0 * phi[3] + 6.0 * phi[4])};
  E[0] = creal(phi[0]), E[1] = cimag(phi[0]);
  for (int k = 0; k < 4; k++)
    W[k][0] = creal(w[k]), W[k][1] = cimag(w[k]);
}

/* The roots of s^2 + a1 s + a0 (the first in the upper half-plane or the
   larger real one); returns 0, or -1 for a double root. */
static int section_roots(double a1, double a0, double complex *p, double complex *q)
{
  double disc = a1 * a1 - 4.0 * a0;
  if (fabs(disc) <= 1e-9 * (a1 * a1 + fabs(a0)))
    return -1;
  if (disc < 0.0) {
    *p = CMPLX(-0.5 * a1, 0.5 * sqrt(-disc));
    *q = conj(*p);
  } else {
    double t = -0.5 * (a1 + (a1 >= 0.0 ? sqrt(disc) : -sqrt(disc)));
    *p = t;
    *q = a0 / t;
  }
  return 0;
}

static double complex eval_quadratic(const double *sec, double complex s, int num)
{
  return num ? (sec[0] * s + sec[1]) * s + sec[2] : (s + sec[3]) * s + sec[4];
}

/* The modal form of f: its distinct poles p (one of each conjugate
   pair, weight 2, or a real pole, weight 1) with residues r, and the
   direct term; returns the number of modes, or -1 when a pole is not
   simple (or f has no sections). */
static int modal_form(const hd_filter *f, double complex *p, double complex *r, double *w, double *D)
{
  int n = 0;
  double complex poles[HD_WEIGHTING_MAX_ORDER], other[HD_WEIGHTING_MAX_ORDER];
  int owner[HD_WEIGHTING_MAX_ORDER];
  if (f->n_sections == 0 || 2 * f->n_sections != f->order)
    return -1;
  *D = f->gain;
  for (int k = 0; k < f->n_sections; k++) {
    const double *sec = f->sec[k];
    double complex a, b;
    *D *= sec[0];
    if (section_roots(sec[3], sec[4], &a, &b) != 0)
      return -1;
    int pair = cimag(a) != 0.0;
    poles[n] = a, other[n] = b, owner[n] = k, w[n] = pair ? 2.0 : 1.0, n++;
    if (!pair)
      poles[n] = b, other[n] = a, owner[n] = k, w[n] = 1.0, n++;
  }
  for (int i = 0; i < n; i++)
    for (int j = 0; j < i; j++)
      if (cabs(poles[i] - poles[j]) <= 1e-8 * (cabs(poles[i]) + cabs(poles[j])) ||
          cabs(poles[i] - conj(poles[j])) <= 1e-8 * (cabs(poles[i]) + cabs(poles[j])))
        return -1;
  for (int i = 0; i < n; i++) {
    double complex s = poles[i], res = f->gain;
    for (int k = 0; k < f->n_sections; k++) {
      if (k == owner[i])
        res *= eval_quadratic(f->sec[k], s, 1) / (s - other[i]);
      else
        res *= eval_quadratic(f->sec[k], s, 1) / eval_quadratic(f->sec[k], s, 0);
    }
    p[i] = s;
    r[i] = res;
  }
  return n;
}

/* The modal discretisation (see the file's comment). */
static void modal_step(int n, const double complex *p, const double complex *r, const double *w, double dt,
                       hd_filter_step *st)
{
  st->n_modes = n;
  st->CB = 0.0;
  for (int i = 0; i < n; i++) {
    double complex g = w[i] * r[i], h = g * p[i];
    double E[2], W[4][2];
    hd_mode_weights(creal(p[i]), cimag(p[i]), dt, E, W);
    st->pr[i] = creal(p[i]), st->pi[i] = cimag(p[i]);
    st->Er[i] = E[0], st->Ei[i] = E[1];
    for (int k = 0; k < 4; k++)
      st->Wr[k][i] = W[k][0], st->Wi[k][i] = W[k][1];
    st->gr[i] = creal(g), st->gi[i] = cimag(g);
    st->hr[i] = creal(h), st->hi_[i] = cimag(h);
    st->CB += creal(g);
  }
}

hd_status hd_filter_discretise(const hd_filter *f, double dt, int modal, hd_filter_step *st)
{
  int m = f->order, N = HD_WEIGHTING_MAX_ORDER, n = m + 4;
  double X[NA * NA], E[NA * NA];
  memset(st, 0, sizeof *st);
  st->order = m;
  st->dt = dt;
  st->D = f->D;
  if (!(dt > 0.0) || m < 0 || m > N)
    return HD_EINPUT;
  /* y' = C x' + D a' = (C A) x + (C B) a + D j */
  for (int j = 0; j < m; j++) {
    double s = 0.0;
    for (int i = 0; i < m; i++)
      s += f->C[i] * f->A[i * N + j];
    st->CA[j] = s;
    st->C[j] = f->C[j];
  }
  st->CB = 0.0;
  for (int i = 0; i < m; i++)
    st->CB += f->C[i] * f->B[i];
  if (m == 0)
    return HD_OK;
  if (modal) {
    double complex p[HD_WEIGHTING_MAX_ORDER], r[HD_WEIGHTING_MAX_ORDER];
    double w[HD_WEIGHTING_MAX_ORDER], D;
    int n = modal_form(f, p, r, w, &D);
    if (n > 0) {
      st->D = D;
      modal_step(n, p, r, w, dt, st);
      return HD_OK;
    }
  }
  /* in time units of dt: [x; q0..q3]' = [[A dt, B dt e0'], [0, shift]] */
  memset(X, 0, sizeof X);
  for (int i = 0; i < m; i++) {
    for (int j = 0; j < m; j++)
      X[i * NA + j] = f->A[i * N + j] * dt;
    X[i * NA + m] = f->B[i] * dt;
  }
  for (int k = 0; k < 3; k++)
    X[(m + k) * NA + m + k + 1] = 1.0;
  if (expm(n, X, E) != 0)
    return HD_ENUMERIC;
  unsigned char reach[HD_WEIGHTING_MAX_ORDER * HD_WEIGHTING_MAX_ORDER];
  closure(m, f->A, reach);
  for (int c = 0; c < m; c++) {
    st->lo[c] = m;
    st->hi[c] = 0;
    for (int i = 0; i < m; i++) {
      st->Phi[c * N + i] = reach[i * N + c] ? E[i * NA + c] : 0.0;
      if (reach[i * N + c]) {
        if (i < st->lo[c])
          st->lo[c] = i;
        st->hi[c] = i + 1;
      }
    }
  }
  for (int i = 0; i < m; i++) {
    /* the cubic through (a_k, dt j_k) and (a_k+1, dt j_k+1) in the unit
       interval: q0 = a_k, q1 = dt j_k, q2 = 6 (a1 - a0) - dt (4 j0 + 2 j1),
       q3 = 12 (a0 - a1) + 6 dt (j0 + j1) */
    double g0 = E[i * NA + m], g1 = E[i * NA + m + 1], g2 = E[i * NA + m + 2], g3 = E[i * NA + m + 3];
    st->K[0][i] = g0 - 6.0 * g2 + 12.0 * g3;
    st->K[1][i] = dt * (g1 - 4.0 * g2 + 6.0 * g3);
    st->K[2][i] = 6.0 * g2 - 12.0 * g3;
    st->K[3][i] = dt * (-2.0 * g2 + 6.0 * g3);
  }
  return HD_OK;
}
