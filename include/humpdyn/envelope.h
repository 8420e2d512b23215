/*
** include/humpdyn/envelope.h: the path of a rigid tyre over a road.
**
** The centre of a rigid disc of radius R rolled over a surface z(s) runs
** at the height of the surface dilated by the disc; the `envelope` wheel
** input is that height minus R:
**     e(s) = max over t in [s - R, s + R] of  z(t) + sqrt(R^2 - (t - s)^2) - R,
** with the flat road (z = 0) outside the surface's pieces.  It rounds
** convex edges (the disc pivots about them) and keeps the slope kink at
** concave toes (where the disc touches two points at once).
**
** hd_dilation_at evaluates it exactly: per piece, the maximum of
** z(t) + sqrt(R^2 - (t - s)^2) in closed form for lines and upper arcs
** (both concave in t) and, for the other kinds, by 64 samples refined by
** golden-section search.  hd_envelope_build turns it into a profile of
** cubic Hermite pieces with exact values and slopes at the nodes, a node at
** every kink (located by bisection to 1e-13 m), and cells split until the
** interpolant is within tol of the exact dilation at three interior points
** of every cell; the largest deviation seen is returned as the stated
** error bound.
*/
#ifndef HUMPDYN_ENVELOPE_H
#define HUMPDYN_ENVELOPE_H

#include "humpdyn/road.h"

/* e(s); *slope gets de/ds and *contact the contact point t* (may be NULL).
   The slope is infinite where the contact is at the disc's side,
   |t* - s| = R (the top of a drop higher than R). */
double hd_dilation_at(const hd_profile *surface, double R, double s, double *slope, double *contact);

/* The refinement's budget of cells (a few dilations each): a base and a
   share per surface piece. */
#define HD_ENVELOPE_BUDGET_BASE 20000L
#define HD_ENVELOPE_BUDGET_PER_PIECE 400L

/* The envelope of surface as a profile (zero outside it); returns HD_OK,
   HD_EINPUT (R <= 0, or a road longer than the refinement's budget can
   walk at a spacing of R/8), HD_ENOMEM, HD_EMAXITER (the refinement ran out of
   its budget: a surface with more kinks, closer together, than tol can
   resolve) or HD_EDISCONT (the surface drops by more than R somewhere, so
   the tyre leaves it and the envelope is not continuous: e(s) has a
   vertical tangent there).  *err_bound gets the largest deviation of the
   pieces from the exact dilation found at the check points. */
hd_status hd_envelope_build(const hd_profile *surface, double R, double tol, hd_profile *out, double *err_bound);

#endif
