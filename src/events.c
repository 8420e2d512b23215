/*
** src/events.c: the switching functions of a model's non-linear laws
** (include/humpdyn/sim.h): where one changes sign inside a step the
** driver redoes the step to end there; contact laws count lift-offs and
** the time spent off the road.
*/
#include <math.h>
#include <string.h>

#include "sim_impl.h"

/* Switching functions at state y, time t (sets the inputs). */
static void eval_events(sim_ctx *s, double t, const double *y, double *g)
{
  sim_eval_inputs(s, t);
  s->m->type->events(y, s->u, s->ud, s->m->w, g);
}

/* The switching functions at time x of the step's interpolant into g
   (the first call checks the step's second derivatives once). */
static void g_interpolated(sim_ctx *s, double x, double *g, double ta, double tb, const double *y0, const double *f0,
                           const double *a0, const double *y1, const double *f1, const double *a1, int *finite)
{
  if (*finite < 0)
    *finite = sim_finite_pair(s->n_state, a0, a1);
  sim_interpolate(s->n_state, ta, tb, x, y0, f0, a0, y1, f1, a1, *finite, s->yi);
  eval_events(s, x, s->yi, g);
}

/* The switching functions at time x of the step's interpolant, kept in a
   path (pt: times, pg: their values, *np of them): a time met again (the
   left and right wheels of a symmetric car take the same iterates) is not
   evaluated again. */
static const double *g_on_path(sim_ctx *s, double x, double *pt, double *pg, int *np, int cap, double ta, double tb,
                               const double *y0, const double *f0, const double *a0, const double *y1,
                               const double *f1, const double *a1, int *finite)
{
  int ne = s->n_event;
  for (int i = *np - 1; i >= 0; i--)
    if (pt[i] == x)
      return pg + (size_t)i * (size_t)ne;
  int i = *np < cap ? (*np)++ : cap - 1; /* full: the last entry is overwritten */
  double *g = pg + (size_t)i * (size_t)ne;
  g_interpolated(s, x, g, ta, tb, y0, f0, a0, y1, f1, a1, finite);
  pt[i] = x;
  return g;
}

/* Bisection of switching function k's crossing in (ta, tb] to the
   bracket's width 1e-13 (1 + |hi|): the first time past the switch.  All
   the bisections of one call start from the same interval, so the
   midpoints of their first iterations are those of the one before it as
   long as their halves were the same (left and right wheels of a
   symmetric car switch together): the switching functions at each
   midpoint of the last path are kept (path_t, path_g, indexed by
   iteration) and taken again where the midpoint is the same number. */
static double bisect(sim_ctx *s, int k, double ta, double tb, const double *y0, const double *f0, const double *a0,
                     const double *y1, const double *f1, const double *a1, int *finite, int *n_path)
{
  double lo = ta, hi = tb;
  int side = s->g0[k] >= 0.0, ne = s->n_event;
  for (int it = 0; it < SIM_BISECTIONS && hi - lo > 1e-13 * (1.0 + fabs(hi)); it++) {
    double mid = 0.5 * (lo + hi), *g = s->path_g + (size_t)it * (size_t)ne;
    if (it >= *n_path || s->path_t[it] != mid) {
      g_interpolated(s, mid, g, ta, tb, y0, f0, a0, y1, f1, a1, finite);
      s->path_t[it] = mid;
      *n_path = it + 1;
    }
    if ((g[k] >= 0.0) == side)
      lo = mid;
    else
      hi = mid;
  }
  return hi;
}

/* A one-sided law's crossing in (ta, tb] by the Illinois method (regula
   falsi whose kept end has its value halved when it is kept twice), to the
   same bracket as bisect's: its switching function is smooth along the
   step (a gap or a force, linear in the interpolated state and the
   inputs), so a handful of evaluations replace bisect's ~35.  Each
   estimate is kept at least half the tolerance inside the bracket and,
   next to the end that moved last, a whole tolerance away from it (so a
   root within the tolerance of that end closes the bracket); where the
   bracket has not halved in two iterations the midpoint is taken
   instead. */
static double illinois(sim_ctx *s, int k, double ta, double tb, const double *y0, const double *f0, const double *a0,
                       const double *y1, const double *f1, const double *a1, int *finite, int *n_ill)
{
  double lo = ta, hi = tb, glo = s->g0[k], ghi = s->g1[k], tol = 1e-13 * (1.0 + fabs(tb));
  double width2 = hi - lo; /* the bracket's width two iterations ago */
  int side = glo >= 0.0, moved = 0; /* -1: lo moved last, +1: hi */
  for (int it = 0; it < SIM_BISECTIONS && hi - lo > tol; it++) {
    double x = lo + glo / (glo - ghi) * (hi - lo);
    if (moved < 0 && x - lo < tol)
      x = lo + tol;
    else if (moved > 0 && hi - x < tol)
      x = hi - tol;
    if (it % 2 == 0) {
      if (it > 0 && hi - lo > 0.5 * width2)
        x = 0.5 * (lo + hi);
      width2 = hi - lo;
    }
    if (!(x > lo + 0.5 * tol))
      x = lo + 0.5 * tol;
    if (!(x < hi - 0.5 * tol))
      x = hi - 0.5 * tol;
    const double *g = g_on_path(s, x, s->ill_t, s->ill_g, n_ill, SIM_BISECTIONS, ta, tb, y0, f0, a0, y1, f1, a1,
                                finite);
    if ((g[k] >= 0.0) == side) {
      lo = x;
      glo = g[k];
      if (moved < 0)
        ghi *= 0.5;
      moved = -1;
    } else {
      hi = x;
      ghi = g[k];
      if (moved > 0)
        glo *= 0.5;
      moved = 1;
    }
  }
  return hi;
}

/* The earliest crossing of an active switching function in (ta, tb], on
   the interpolated state; tb if none.  A one-sided law's (a contact, a
   stop, a contact damper's pull limit: event kinds 1 and 2) is found by
   the Illinois method, a bilinear law's by bisection, both to a bracket of
   1e-13 (1 + |tb|).  (The bilinear laws keep the bisection whose roots
   the thesis-faithful reproduction was checked with: the two methods
   agree to that bracket on a single crossing, not to the bit, and where
   a step holds several crossings of a law they may find different ones.) */
double sim_find_event(sim_ctx *s, double ta, double tb, const double *y0, const double *f0, const double *a0,
                      const double *y1, const double *f1, const double *a1)
{
  const int *kinds = s->m->type->event_kinds;
  double te = tb;
  int finite = -1, ne = s->n_event, n_path = 0, n_ill = 0;
  for (int k = 0; k < ne; k++) {
    if (!s->active[k] || (s->g0[k] >= 0.0) == (s->g1[k] >= 0.0))
      continue;
    double hi = kinds[k] != 0 ? illinois(s, k, ta, tb, y0, f0, a0, y1, f1, a1, &finite, &n_ill)
                              : bisect(s, k, ta, tb, y0, f0, a0, y1, f1, a1, &finite, &n_path);
    if (hi < te)
      te = hi;
  }
  return te;
}

/* At a segment's start: the switching functions with the new segment's
   inputs; a contact lost at the breakpoint itself (the thesis profile
   jumps) counts as a lift-off. */
void sim_segment_events(sim_ctx *s, hd_result *r, double t, const double *y)
{
  if (s->n_event == 0)
    return;
  eval_events(s, t, y, s->gm);
  if (s->events_started) {
    const int *kinds = s->m->type->event_kinds;
    for (int k = 0; k < s->n_event; k++)
      if (kinds[k] == 1 && s->g0[k] >= 0.0 && s->gm[k] < 0.0) {
        r->event_down[k]++;
        if (r->event_first[k] < 0.0)
          r->event_first[k] = t;
      }
  }
  s->events_started = 1;
  memcpy(s->g0, s->gm, (size_t)s->n_event * sizeof(double));
}

/* Contact statistics of one accepted step (g0 at its start, g1 at its
   end).  Where a contact switches in the step, the part of it spent off
   is taken from the crossing of the switching function's chord, at
   g0 / (g0 - g1) of the step: a step cut to end at a located switch has
   g1 next to 0, so it lay wholly on the side it started on; a crossing
   left inside a step (too near an end to cut it there, or a second
   contact switching in a step cut at the first) counts the part its
   chord gives, not half the step. */
void sim_event_stats(sim_ctx *s, hd_result *r, double ta, double tb)
{
  const int *kinds = s->m->type->event_kinds;
  for (int k = 0; k < s->n_event; k++) {
    if (kinds[k] != 1)
      continue;
    double g0 = s->g0[k], g1 = s->g1[k];
    int was = g0 >= 0.0, is = g1 >= 0.0;
    if (was && !is) {
      r->event_down[k]++;
      if (r->event_first[k] < 0.0)
        r->event_first[k] = tb;
    }
    if (!was && !is) {
      r->event_below[k] += tb - ta;
    } else if (was != is) {
      double th = g0 / (g0 - g1); /* g0 and g1 differ: the chord's zero, in [0, 1] */
      if (!(th >= 0.0 && th <= 1.0))
        th = 0.5;
      r->event_below[k] += (was ? 1.0 - th : th) * (tb - ta);
    }
  }
}
