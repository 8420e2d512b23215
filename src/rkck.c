/*
** src/rkck.c: the default stepper, the Cash-Karp 4(5) pair, in our own
** loop (src/sim_impl.h).
**
** GSL's rkck stepper and its standard step control, as the driver used
** them, cost more than the model: six calls through function pointers per
** step, copies of the state into the stepper's own buffers, and loops the
** compiler cannot keep in registers.  This is the same method with the
** same arithmetic, operation for operation (each stage's sum in GSL's
** order, the step-size rule of gsl_odeiv2_control_standard with a_y = 1,
** a_dydt = 0), so it gives the same bits as GSL's: the reproduction's
** numbers do not move.  tests/unit/fastpath.c checks it against GSL, to
** the bit.  Other steppers still run through GSL.
**
** Cash, J. R. and Karp, A. H. (1990), ACM TOMS 16, 201-222.
*/
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "sim_impl.h"

/* The Cash-Karp tableau: nodes, stage weights, the fifth-order weights
   and the difference of the fifth- and fourth-order ones (the error). */
static const double ah[5] = {1.0 / 5.0, 0.3, 3.0 / 5.0, 1.0, 7.0 / 8.0};
static const double b21 = 1.0 / 5.0;
static const double b3[2] = {3.0 / 40.0, 9.0 / 40.0};
static const double b4[3] = {0.3, -0.9, 1.2};
static const double b5[4] = {-11.0 / 54.0, 2.5, -70.0 / 27.0, 35.0 / 27.0};
static const double b6[5] = {1631.0 / 55296.0, 175.0 / 512.0, 575.0 / 13824.0, 44275.0 / 110592.0, 253.0 / 4096.0};
static const double c1 = 37.0 / 378.0, c3 = 250.0 / 621.0, c4 = 125.0 / 594.0, c6 = 512.0 / 1771.0;
static const double ec1 = 37.0 / 378.0 - 2825.0 / 27648.0, ec3 = 250.0 / 621.0 - 18575.0 / 48384.0,
                    ec4 = 125.0 / 594.0 - 13525.0 / 55296.0, ec5 = -277.0 / 14336.0, ec6 = 512.0 / 1771.0 - 0.25;

/* One step of size h from (t, y) with k1 = f(t, y): the new state into
   yout, the error estimate into yerr.  k holds five stage derivatives and
   a stage state (6 n doubles).  The body of sim_rkck_step's two callers
   (sim_impl.h, HD_KERNEL). */
static HD_KERNEL void rkck_step(sim_ctx *s, double t, double h, const double *restrict y,
                                const double *restrict k1, double *restrict yout, double *restrict yerr,
                                double *restrict k)
{
  int n = s->n_state;
  double *restrict k2 = k, *restrict k3 = k + n, *restrict k4 = k + 2 * n, *restrict k5 = k + 3 * n;
  double *restrict k6 = k + 4 * n, *restrict ytmp = k + 5 * n;
  for (int i = 0; i < n; i++)
    ytmp[i] = y[i] + b21 * h * k1[i];
  sim_deriv(s, t + ah[0] * h, ytmp, k2);
  for (int i = 0; i < n; i++)
    ytmp[i] = y[i] + h * (b3[0] * k1[i] + b3[1] * k2[i]);
  sim_deriv(s, t + ah[1] * h, ytmp, k3);
  for (int i = 0; i < n; i++)
    ytmp[i] = y[i] + h * (b4[0] * k1[i] + b4[1] * k2[i] + b4[2] * k3[i]);
  sim_deriv(s, t + ah[2] * h, ytmp, k4);
  for (int i = 0; i < n; i++)
    ytmp[i] = y[i] + h * (b5[0] * k1[i] + b5[1] * k2[i] + b5[2] * k3[i] + b5[3] * k4[i]);
  sim_deriv(s, t + ah[3] * h, ytmp, k5);
  for (int i = 0; i < n; i++)
    ytmp[i] = y[i] + h * (b6[0] * k1[i] + b6[1] * k2[i] + b6[2] * k3[i] + b6[3] * k4[i] + b6[4] * k5[i]);
  sim_deriv(s, t + ah[4] * h, ytmp, k6);
  for (int i = 0; i < n; i++) {
    const double d = c1 * k1[i] + c3 * k3[i] + c4 * k4[i] + c6 * k6[i];
    yout[i] = y[i] + h * d;
    yerr[i] = h * (ec1 * k1[i] + ec3 * k3[i] + ec4 * k4[i] + ec5 * k5[i] + ec6 * k6[i]);
  }
}

#if HD_HAVE_AVX2
HD_TARGET_AVX2 static void rkck_step_avx2(sim_ctx *s, double t, double h, const double *restrict y,
                                          const double *restrict k1, double *restrict yout,
                                          double *restrict yerr, double *restrict k)
{
  rkck_step(s, t, h, y, k1, yout, yerr, k);
}
#endif

void sim_rkck_step(sim_ctx *s, double t, double h, const double *restrict y, const double *restrict k1,
                   double *restrict yout, double *restrict yerr, double *restrict k)
{
#if HD_HAVE_AVX2
  if (sim_vector_avx2()) {
    rkck_step_avx2(s, t, h, y, k1, yout, yerr, k);
    return;
  }
#endif
  rkck_step(s, t, h, y, k1, yout, yerr, k);
}

typedef double v4d __attribute__((vector_size(32)));
typedef long long v4i __attribute__((vector_size(32)));

/* The largest ratio of |yerr| to D0 = rtol (a_y |y| + a_dydt |h yp|) + atol,
   GSL's standard control's measure (a_y = 1, a_dydt = 0: the second term
   is kept, so a non-finite yp makes that element's ratio NaN as in GSL).
   Four elements at a time: the ratios are the same quotients, and a
   maximum does not depend on the order it is taken in; a NaN ratio is
   passed over, as by GSL's `r > rmax`.  The body of error_ratio's callers
   (sim_impl.h, HD_KERNEL). */
static HD_KERNEL double error_ratio(int n, double atol, double rtol, double h_old, const double *y,
                                    const double *yerr, const double *yp)
{
  const double a_y = 1.0, a_dydt = 0.0;
  const v4i sign = {INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX};
  v4d vmax = {DBL_MIN, DBL_MIN, DBL_MIN, DBL_MIN};
  const v4d vrt = {rtol, rtol, rtol, rtol}, vat = {atol, atol, atol, atol}, vh = {h_old, h_old, h_old, h_old};
  const v4d vay = {a_y, a_y, a_y, a_y}, vad = {a_dydt, a_dydt, a_dydt, a_dydt};
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    v4d vy, ve, vp;
    memcpy(&vy, y + i, sizeof vy), memcpy(&ve, yerr + i, sizeof ve), memcpy(&vp, yp + i, sizeof vp);
    const v4d ay = (v4d)((v4i)vy & sign), hp = (v4d)((v4i)(vh * vp) & sign);
    const v4d D0 = vrt * (vay * ay + vad * hp) + vat;
    const v4d r = (v4d)((v4i)ve & sign) / (v4d)((v4i)D0 & sign);
    const v4i gt = r > vmax;
    vmax = (v4d)(((v4i)r & gt) | ((v4i)vmax & ~gt));
  }
  double rmax = DBL_MIN;
  for (int k = 0; k < 4; k++)
    rmax = vmax[k] > rmax ? vmax[k] : rmax;
  for (; i < n; i++) {
    const double D0 = rtol * (a_y * fabs(y[i]) + a_dydt * fabs(h_old * yp[i])) + atol;
    const double r = fabs(yerr[i]) / fabs(D0);
    rmax = r > rmax ? r : rmax;
  }
  return rmax;
}

#if HD_HAVE_AVX2
HD_TARGET_AVX2 static double error_ratio_avx2(int n, double atol, double rtol, double h_old, const double *y,
                                              const double *yerr, const double *yp)
{
  return error_ratio(n, atol, rtol, h_old, y, yerr, yp);
}
#endif

/* The step-size rule of GSL's standard control for a method of order ord
   (5 for Cash-Karp): the largest ratio of the error to rtol |y| + atol
   decides (error_ratio); returns GSL_ODEIV_HADJ_DEC (the step is
   rejected, *h is the smaller one to try), _INC (*h may grow) or _NIL.
   yp is dy/dt at the step's start (weight 0 here, kept so the sum is
   GSL's). */
int sim_std_hadjust(int n, unsigned ord, double atol, double rtol, const double *y, const double *yerr,
                    const double *yp, double *h)
{
  const double S = 0.9, h_old = *h;
  double rmax;
#if HD_HAVE_AVX2
  if (sim_vector_avx2())
    rmax = error_ratio_avx2(n, atol, rtol, h_old, y, yerr, yp);
  else
#endif
    rmax = error_ratio(n, atol, rtol, h_old, y, yerr, yp);
  /* the factor is clamped to [0.2, 5] where S / rmax^(1/q) lies outside:
     far enough outside (by a relative 1e-6, above any rounding of pow and
     the division) the clamp is known without calling pow (ord 5 only) */
  const int cash_karp = ord == 5;
  if (cash_karp && rmax > 1845.28125 * (1.0 + 1e-6)) { /* (S / 0.2)^5 */
    *h = 0.2 * h_old;
    return GSL_ODEIV_HADJ_DEC;
  }
  if (cash_karp && rmax < 3.4012224e-05 * (1.0 - 1e-6)) { /* (S / 5)^6 */
    *h = 5.0 * h_old;
    return GSL_ODEIV_HADJ_INC;
  }
  if (rmax > 1.1) {
    double r = S / pow(rmax, 1.0 / ord);
    if (r < 0.2)
      r = 0.2;
    *h = r * h_old;
    return GSL_ODEIV_HADJ_DEC;
  }
  if (rmax < 0.5) {
    double r = S / pow(rmax, 1.0 / (ord + 1.0));
    if (r > 5.0)
      r = 5.0;
    if (r < 1.0)
      r = 1.0;
    *h = r * h_old;
    return GSL_ODEIV_HADJ_INC;
  }
  return GSL_ODEIV_HADJ_NIL;
}
