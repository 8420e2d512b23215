/*
** src/maxsearch.c: the sampled maximum with golden-section refinement
** (src/maxsearch.h).
*/
#include <math.h>

#include "maxsearch.h"

void hd_max_sampled(hd_max_fn g, const void *ctx, double a, double b, double g_out[3], double t_out[3])
{
  enum { N = 64 };
  double h = (b - a) / N, tb = a, gb = -HUGE_VAL;
  for (int k = 0; k <= N; k++) {
    double t = a + h * k, gt = g(t, ctx);
    if (gt > gb) {
      gb = gt;
      tb = t;
    }
  }
  double lo = fmax(a, tb - h), hi = fmin(b, tb + h);
  const double phi = 0.6180339887498949;
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double g1 = g(x1, ctx), g2 = g(x2, ctx);
  for (int it = 0; it < 80 && hi - lo > 1e-14 * (1.0 + fabs(lo)); it++) {
    if (g1 > g2) {
      hi = x2;
      x2 = x1;
      g2 = g1;
      x1 = hi - phi * (hi - lo);
      g1 = g(x1, ctx);
    } else {
      lo = x1;
      x1 = x2;
      g1 = g2;
      x2 = lo + phi * (hi - lo);
      g2 = g(x2, ctx);
    }
  }
  g_out[0] = gb, t_out[0] = tb;
  g_out[1] = g1, t_out[1] = x1;
  g_out[2] = g2, t_out[2] = x2;
}
