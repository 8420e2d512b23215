/*
** include/humpdyn/tandem.h: enveloping tyre inputs, the road as a tyre
** that deforms over its contact patch feels it.
**
** The tandem two-point follower (Schmeitz, PhD thesis, TU Delft, 2004;
** Pacejka, Tire and Vehicle Dynamics, ch. 10): cams of the shape
**     (x / a_e)^c_e + (z / b_e)^c_e = 1
** (a super-ellipse: semi-axes a_e along the road and b_e vertical,
** exponent c_e >= 1; c_e = 2 is an ellipse) glide over the surface, each
** lowered until its lower contour touches it.  The height of one cam's
** lowest point at X is
**     w(X) = max over t in [X - a_e, X + a_e] of  z(t) - lift(t - X),
**     lift(d) = b_e (1 - (1 - |d / a_e|^c_e)^(1 / c_e))
** (the contour's height above its lowest point), with the flat road
** (z = 0) outside the surface's pieces.  Schmeitz's tandem has two cams a
** distance l_s apart (the tandem base), front at s + l_s/2 and rear at
** s - l_s/2: the effective road height is their mean and the effective
** slope (the tangent of the effective road plane's angle) their
** difference over l_s.  With n cams spread evenly over l_s the height is
** their mean and the slope the least-squares slope of their heights
** against their positions (n = 2 is the tandem; n = 1 is one cam, whose
** slope is its height's derivative: with a_e = b_e = R and c_e = 2 that
** is the rigid disc of envelope.h exactly).
**
** The fixed-footprint filter, for comparison: the surface averaged over
** a contact length L, w(s) = (1/L) integral of z over [s - L/2, s + L/2],
** in closed form per piece kind; its slope is dw/ds.
**
** Both are built as profiles of cubic Hermite pieces with exact values
** and derivatives at the nodes, a node at every kink (the contact point
** of a cam jumping, located by bisection to 1e-13 m; for the footprint
** every surface breakpoint +- L/2), cells split until the interpolant is
** within tol of the exact function at three interior points; the
** effective slope is a second profile on the same nodes.
*/
#ifndef HUMPDYN_TANDEM_H
#define HUMPDYN_TANDEM_H

#include "humpdyn/road.h"

/* The most cams of one tyre (a parameter range, checked by hd_cam_check). */
#define HD_CAM_MAX 32

typedef struct hd_cam {
  double a;  /* a_e: semi-axis along the road (m) */
  double b;  /* b_e: vertical semi-axis (m) */
  double c;  /* c_e: exponent, >= 1 */
  double ls; /* l_s: the tandem base, from the first cam to the last (m) */
  int n;     /* cams, 1 .. HD_CAM_MAX (2: Schmeitz's tandem) */
} hd_cam;

/* NULL when the cam parameters are valid for a tyre of contact length L
   (m), else the name of the first one out of range: "a_e" (not
   positive), "b_e" (not positive), "c_e" (below 1), "cams" (n outside 1
   .. HD_CAM_MAX), "l_s" (negative, zero with two cams or more, or larger
   than the contact length L allows), "contact_length" (not positive). */
const char *hd_cam_check(const hd_cam *cam, double L);

/* lift(d), the cam contour's height above its lowest point at horizontal
   offset d (HUGE_VAL beyond |d| > a_e); *dlift gets dlift/dd (may be NULL;
   infinite at the cam's side |d| = a_e). */
double hd_cam_lift(const hd_cam *cam, double d, double *dlift);

/* One cam's height w(X) over the surface; *slope gets dw/dX and *contact
   the contact point t* (either may be NULL).  The slope is infinite where
   the contact is at the cam's side (a wall higher than b_e). */
double hd_cam_height(const hd_profile *surface, const hd_cam *cam, double X, double *slope, double *contact);

/* The tandem at s: out[0] the effective height, out[1] its derivative
   d/ds, out[2] the effective slope, out[3] its derivative d/ds. */
void hd_tandem_at(const hd_profile *surface, const hd_cam *cam, double s, double out[4]);

/* The fixed-footprint filter at s for contact length L > 0; *dw gets
   dw/ds (may be NULL). */
double hd_footprint_at(const hd_profile *surface, double L, double s, double *dw);

/* The refinements' budget of cells, as the envelope's. */
#define HD_TANDEM_BUDGET_BASE 20000L
#define HD_TANDEM_BUDGET_PER_PIECE 400L

/* The tandem's effective height and slope as two profiles on the same
   nodes (zero outside the surface's reach).  Returns HD_OK, HD_EINPUT
   (hd_cam_check fails with L = infinity, or a road longer than the
   refinement's budget can walk in cells of a/8), HD_ENOMEM, HD_EMAXITER (the
   refinement ran out of its budget) or HD_EDISCONT (a wall higher than
   b_e: a cam's side meets it and the height jumps).  *err_bound gets the
   largest deviation found at the check points (height and slope). */
hd_status hd_tandem_build(const hd_profile *surface, const hd_cam *cam, double tol, hd_profile *height,
                          hd_profile *slope, double *err_bound);

/* The fixed-footprint filter as a profile; returns HD_OK, HD_EINPUT
   (L <= 0, or a road longer than the budget can walk in cells of L/4),
   HD_ENOMEM or HD_EMAXITER. */
hd_status hd_footprint_build(const hd_profile *surface, double L, double tol, hd_profile *height, double *err_bound);

#endif
