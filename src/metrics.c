/*
** src/metrics.c: evaluation of sampled signals (include/humpdyn/metrics.h).
*/
#include <math.h>

#include "humpdyn/metrics.h"

double hd_vdv_trapz(const double *t, const double *a, size_t n, size_t stride)
{
  double s = 0.0;
  for (size_t k = 0; k + 1 < n; k++) {
    double a0 = a[k * stride], a1 = a[(k + 1) * stride];
    double q0 = a0 * a0, q1 = a1 * a1;
    s += 0.5 * (t[k + 1] - t[k]) * (q0 * q0 + q1 * q1);
  }
  return sqrt(sqrt(s));
}

/* Appendix A: if abs(max) > abs(min) the max, else the min. */
static double signed_extreme(double mx, double mn)
{
  return fabs(mx) > fabs(mn) ? mx : mn;
}

double hd_signed_peak(const double *a, size_t n, size_t stride)
{
  double mx = -HUGE_VAL, mn = HUGE_VAL;
  for (size_t k = 0; k < n; k++) {
    double x = a[k * stride];
    if (x > mx)
      mx = x;
    if (x < mn)
      mn = x;
  }
  return n > 0 ? signed_extreme(mx, mn) : 0.0;
}

double hd_peak_forward_jerk(const double *t, const double *a, size_t n, size_t stride)
{
  double mx = -HUGE_VAL, mn = HUGE_VAL;
  for (size_t k = 0; k + 1 < n; k++) {
    double j = (a[(k + 1) * stride] - a[k * stride]) / (t[k + 1] - t[k]);
    if (j > mx)
      mx = j;
    if (j < mn)
      mn = j;
  }
  return n > 1 ? signed_extreme(mx, mn) : 0.0;
}

double hd_rms_trapz(const double *t, const double *a, size_t n, size_t stride)
{
  double s = 0.0;
  if (n < 2 || !(t[n - 1] > t[0]))
    return 0.0;
  for (size_t k = 0; k + 1 < n; k++) {
    double a0 = a[k * stride], a1 = a[(k + 1) * stride];
    s += 0.5 * (t[k + 1] - t[k]) * (a0 * a0 + a1 * a1);
  }
  return sqrt(s / (t[n - 1] - t[0]));
}

double hd_mtvv_linear(const double *t, const double *q2, size_t n, size_t stride, double tau)
{
  if (n < 2)
    return 0.0;
  double T = t[n - 1] - t[0];
  if (T <= tau)
    return T > 0.0 ? sqrt(fmax(q2[(n - 1) * stride] - q2[0], 0.0) / T) : 0.0;
  double best = 0.0;
  size_t j = 0;
  for (size_t k = 0; k < n; k++) {
    double t0 = t[k] - tau;
    if (t0 < t[0])
      continue;
    while (j + 1 < n && t[j + 1] <= t0)
      j++;
    /* q2 at t0 by linear interpolation (q2 is smooth: its derivative is a_w^2) */
    double q0 = q2[j * stride];
    if (j + 1 < n && t[j + 1] > t[j])
      q0 += (q2[(j + 1) * stride] - q2[j * stride]) * (t0 - t[j]) / (t[j + 1] - t[j]);
    double v = (q2[k * stride] - q0) / tau;
    if (v > best)
      best = v;
  }
  return sqrt(best);
}

size_t hd_positive_peaks(const double *a, size_t n, size_t stride, double *peaks, size_t cap)
{
  size_t count = 0;
  double run = 0.0;
  int in = 0;
  for (size_t k = 0; k <= n; k++) {
    double x = k < n ? a[k * stride] : 0.0;
    if (x > 0.0) {
      if (!in || x > run)
        run = x;
      in = 1;
    } else if (in) {
      if (count < cap)
        peaks[count] = run;
      count++;
      in = 0;
    }
  }
  return count;
}

double hd_dose6(const double *peaks, size_t n)
{
  double s = 0.0;
  for (size_t i = 0; i < n; i++) {
    double p2 = peaks[i] * peaks[i];
    s += p2 * p2 * p2;
  }
  return pow(s, 1.0 / 6.0);
}

/* Nicol et al.'s network as published with ISO 2631-5:2004 (the weights of
   Project Chrono's ChISO2631_5_Wz; docs/weightings-reference.md 4.1) */
static const double rnn_w[13][7] = {
  {0.00130, 0.01841, -0.00336, 0.01471, 0.00174, 0.00137, 0.00145},
  {-0.00646, -0.00565, -0.00539, 0.01544, -0.00542, 0.00381, 0.00497},
  {-0.00091, -0.02073, 0.00708, -0.00091, 0.00255, -0.00216, 0.01001},
  {0.00898, -0.02626, 0.00438, -0.00595, -0.00774, -0.00034, 0.0128},
  {0.00201, 0.00579, 0.00330, -0.00065, -0.00459, -0.00417, -0.00468},
  {0.00158, 0.00859, 0.00166, 0.00490, -0.00546, 0.00057, -0.00797},
  {0.00361, 0.00490, 0.00452, 0.00079, -0.00604, -0.00638, -0.00529},
  {0.00167, -0.00098, 0.00743, 0.00795, -0.01095, 0.00627, -0.00341},
  {-0.00078, -0.00261, 0.00771, 0.00600, -0.00908, 0.00504, 0.00135},
  {-0.00405, -0.00210, 0.00520, 0.00176, -0.00465, -0.00198, 0.00451},
  {-0.00563, 0.00218, -0.00105, 0.00195, 0.00296, -0.00190, 0.00306},
  {-0.00372, 0.00037, -0.00045, -0.00197, 0.00289, -0.00448, 0.00216},
  {-0.31088, -0.95883, -0.67105, 0.14423, 0.04063, 0.07029, 1.03300},
};
static const double rnn_W[8] = {57.96539, 52.32773, 49.78227, 53.16885, 56.02619, -27.79550, 72.34446, 21.51959};

/* tanh from one exponential, 1 - 2 / (e^{2|x|} + 1) with the sign of x:
   libm's tanh costs three times as much, and the difference (below 1e-16
   absolute, the network's weights are below 73) does not show in a dose. */
static double fast_tanh(double x)
{
  double t = 1.0 - 2.0 / (exp(2.0 * fabs(x)) + 1.0);
  return x < 0.0 ? -t : t;
}

/* Each neuron's sum runs over the bias, the four previous outputs and the
   eight previous inputs in that order; a value before t = 0 is 0, which
   the sum may add (s + 0 w is s), so the loops have no branches: the
   first 8 steps read a zero-padded history.  The sums of the seven neurons
   advance together, element by element (the compiler vectorises them). */
void hd_iso2631_5_2004_lumbar(const double *az, size_t n, double *alz)
{
  enum { NH = 7, LAG = 8 };
  double hz[LAG + 1] = {0}, ho[LAG + 1] = {0}; /* the zero-padded start of az and alz */
  for (size_t t = 0; t < n; t++) {
    const double *zin, *zout; /* zin[-k] = az[t - k], zout[-k] = alz[t - k] */
    if (t < LAG) {
      for (size_t k = 1; k <= LAG; k++) {
        hz[LAG - k] = t >= k ? az[t - k] : 0.0;
        ho[LAG - k] = t >= k ? alz[t - k] : 0.0;
      }
      zin = hz + LAG;
      zout = ho + LAG;
    } else {
      zin = az + t;
      zout = alz + t;
    }
    double s[NH];
    for (int j = 0; j < NH; j++)
      s[j] = rnn_w[12][j];
    for (int k = 1; k <= 4; k++) /* the previous outputs */
      for (int j = 0; j < NH; j++)
        s[j] += rnn_w[k - 1][j] * zout[-k];
    for (int k = 5; k <= 12; k++) /* the inputs a_z(t - k + 4): t-1 ... t-8 */
      for (int j = 0; j < NH; j++)
        s[j] += rnn_w[k - 1][j] * zin[-(k - 4)];
    double out = rnn_W[7];
    for (int j = 0; j < NH; j++)
      out += rnn_W[j] * fast_tanh(s[j]);
    alz[t] = out;
  }
}

size_t hd_resample_160(const double *t, const double *a, size_t n, size_t stride, double *out, size_t cap)
{
  size_t m = 0, j = 0;
  if (n < 2)
    return 0;
  for (size_t k = 0; m < cap; k++) {
    double tk = t[0] + (double)k / 160.0;
    if (tk > t[n - 1])
      break;
    while (j + 2 < n && t[j + 1] <= tk)
      j++;
    double h = t[j + 1] - t[j], u = (tk - t[j]) / h;
    double p0 = a[(j > 0 ? j - 1 : j) * stride], p1 = a[j * stride], p2 = a[(j + 1) * stride];
    double p3 = a[(j + 2 < n ? j + 2 : j + 1) * stride];
    double m1 = 0.5 * (p2 - p0), m2 = 0.5 * (p3 - p1);
    double u2 = u * u, u3 = u2 * u;
    out[m++] = (2 * u3 - 3 * u2 + 1) * p1 + (u3 - 2 * u2 + u) * m1 + (-2 * u3 + 3 * u2) * p2 + (u3 - u2) * m2;
  }
  return m;
}
