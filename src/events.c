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

/* The earliest crossing of an active switching function in (ta, tb], by
   bisection on the interpolated state; tb if none.  Every bisection of a
   call starts from the same interval, so the midpoints of its first
   iterations are those of the one before it as long as their halves were
   the same (left and right wheels of a symmetric car switch together):
   the switching functions at each midpoint of the last path are kept
   (path_t, path_g) and taken again where the midpoint is the same number,
   the same values they would be computed to. */
double sim_find_event(sim_ctx *s, double ta, double tb, const double *y0, const double *f0, const double *a0,
                      const double *y1, const double *f1, const double *a1)
{
  double te = tb;
  int finite = -1, ne = s->n_event, n_path = 0;
  for (int k = 0; k < ne; k++) {
    if (!s->active[k] || (s->g0[k] >= 0.0) == (s->g1[k] >= 0.0))
      continue;
    double lo = ta, hi = tb;
    int side = s->g0[k] >= 0.0;
    for (int it = 0; it < SIM_BISECTIONS && hi - lo > 1e-13 * (1.0 + fabs(hi)); it++) {
      double mid = 0.5 * (lo + hi), *g = s->path_g + (size_t)it * (size_t)ne;
      if (it >= n_path || s->path_t[it] != mid) {
        if (finite < 0)
          finite = sim_finite_pair(s->n_state, a0, a1);
        sim_interpolate(s->n_state, ta, tb, mid, y0, f0, a0, y1, f1, a1, finite, s->yi);
        eval_events(s, mid, s->yi, g);
        s->path_t[it] = mid;
        n_path = it + 1;
      }
      if ((g[k] >= 0.0) == side)
        lo = mid;
      else
        hi = mid;
    }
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
   end).  A step cut to end at a located switch (at_switch) crosses it at
   its end: it lay wholly on the side it started on.  Otherwise a crossing
   inside the step counts half the step. */
void sim_event_stats(sim_ctx *s, hd_result *r, double ta, double tb, int at_switch)
{
  const int *kinds = s->m->type->event_kinds;
  for (int k = 0; k < s->n_event; k++) {
    if (kinds[k] != 1)
      continue;
    int was = s->g0[k] >= 0.0, is = s->g1[k] >= 0.0;
    if (was && !is) {
      r->event_down[k]++;
      if (r->event_first[k] < 0.0)
        r->event_first[k] = tb;
    }
    if (!was && !is)
      r->event_below[k] += tb - ta;
    else if (was != is)
      r->event_below[k] += at_switch ? (was ? 0.0 : tb - ta) : 0.5 * (tb - ta);
  }
}
