/*
** src/piece.h: a road piece's formula, inline (internal): z, dz/ds and,
** where asked, d2z/ds2 at s.  hd_piece_eval (src/road.c) and the
** simulator's wheel inputs (src/wheels.c) share it (a cubic in its
** polynomial form, hd_piece_read), so the input the integrator sees inside
** a step is the formula the road documents; the
** right-hand side asks for no curvature (half the divisions of an arc),
** the exact second derivative of the state does.
*/
#ifndef HD_PIECE_H
#define HD_PIECE_H

#include <math.h>

#include "humpdyn/road.h"
#include "inline.h"

/* s is clamped to the piece (one-sided limits at its ends); ddz may be
   NULL. */
static HD_ALWAYS_INLINE void hd_piece_formula(const hd_piece *p, double s, double *z, double *dz, double *ddz)
{
  const double *c = p->c;
  if (s < p->s0)
    s = p->s0;
  if (s > p->s1)
    s = p->s1;
  switch (p->kind) {
  case HD_PIECE_LINE:
    *z = c[0] + c[1] * (s - p->s0);
    *dz = c[1];
    if (ddz)
      *ddz = 0.0;
    break;
  case HD_PIECE_ARC: {
    double x = s - c[0];
    double q = c[2] * c[2] - x * x;
    double r = q > 0.0 ? sqrt(q) : 0.0;
    *z = c[1] + c[3] * r;
    if (r > 0.0) {
      *dz = -c[3] * x / r;
      if (ddz)
        *ddz = -c[3] * c[2] * c[2] / (r * r * r);
    } else {
      /* the vertical tangent of a full semicircle: infinite slope */
      *dz = x > 0.0 ? -c[3] * HUGE_VAL : c[3] * HUGE_VAL;
      if (ddz)
        *ddz = -c[3] * HUGE_VAL;
    }
    break;
  }
  case HD_PIECE_SINE: {
    double a = c[1] * (s - p->s0) + c[3];
    double sa = sin(a);
    *z = c[0] * sa + c[2];
    *dz = c[0] * c[1] * cos(a);
    if (ddz)
      *ddz = -c[0] * c[1] * c[1] * sa;
    break;
  }
  case HD_PIECE_CUBIC: {
    double h = p->s1 - p->s0;
    double t = (s - p->s0) / h;
    double t2 = t * t, t3 = t2 * t;
    double h00 = 2 * t3 - 3 * t2 + 1, h10 = t3 - 2 * t2 + t;
    double h01 = -2 * t3 + 3 * t2, h11 = t3 - t2;
    *z = h00 * c[0] + h10 * h * c[1] + h01 * c[2] + h11 * h * c[3];
    *dz = ((6 * t2 - 6 * t) * c[0] + (3 * t2 - 4 * t + 1) * h * c[1] + (-6 * t2 + 6 * t) * c[2] +
           (3 * t2 - 2 * t) * h * c[3]) / h;
    if (ddz)
      *ddz = ((12 * t - 6) * c[0] + (6 * t - 4) * h * c[1] + (-12 * t + 6) * c[2] + (6 * t - 2) * h * c[3]) / (h * h);
    break;
  }
  default:
    *z = *dz = 0.0;
    if (ddz)
      *ddz = 0.0;
  }
}

/* The same, with a cubic read by its polynomial in s - s0 (m, set by
   hd_profile_push): a few multiplications where the Hermite form divides
   by the piece's length; the same cubic, equal to hd_piece_formula's to
   rounding.  The simulator's wheel inputs read pieces by it. */
static HD_ALWAYS_INLINE void hd_piece_read(const hd_piece *p, double s, double *z, double *dz, double *ddz)
{
  if (p->kind != HD_PIECE_CUBIC || !(p->s1 > p->s0)) {
    hd_piece_formula(p, s, z, dz, ddz);
    return;
  }
  const double *m = p->m;
  if (s < p->s0)
    s = p->s0;
  if (s > p->s1)
    s = p->s1;
  double x = s - p->s0;
  *z = m[0] + x * (m[1] + x * (m[2] + x * m[3]));
  *dz = m[1] + x * (2.0 * m[2] + 3.0 * x * m[3]);
  if (ddz)
    *ddz = 2.0 * m[2] + 6.0 * x * m[3];
}

#endif
