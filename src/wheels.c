/*
** src/wheels.c: the wheel inputs of a case (include/humpdyn/sim.h).
**
** Input j reads its track's profile (or, on a road built for the model's
** inputs, its own) at s = v t - off_j, off_j being how far behind the
** front axle it is plus the track's own offset.  Inside a
** segment (between breakpoints) each input reads one fixed piece, so the
** right-hand side is smooth there; the segment ends are every piece
** boundary of every input, in time.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"
#include "sim_impl.h"

/* An effective slope input (model.h's input_kinds). */
static int is_slope(const hd_model *m, int j)
{
  return m->type->input_kinds != NULL && m->type->input_kinds[j] == 1;
}

/* The track input j of model m reads and its offset behind the front
   axle (x_front: the largest input position): its own profile on a road
   built for the model's inputs (road.h), else its side's track; for an
   effective slope the slope profile beside that one, or (where there is
   none) the height profile, whose derivative is the slope. */
static const hd_profile *input_track(const hd_model *m, const hd_road *road, int j, double x_front, double *off)
{
  if ((size_t)j < road->n_inputs) {
    *off = x_front - m->input_x[j];
    if (is_slope(m, j) && road->input_slopes != NULL && road->input_slopes[j].n > 0)
      return &road->input_slopes[j];
    return &road->inputs[j];
  }
  int tr = m->input_y[j] < 0.0 ? 0 : 1;
  *off = (x_front - m->input_x[j]) + road->track_offset[tr];
  if (is_slope(m, j) && road->slope[tr].n > 0)
    return &road->slope[tr];
  return &road->track[tr];
}

/* Input j reads its height profile's derivative (a slope input on a
   track without a slope profile). */
static int derivative_of_height(const hd_model *m, const hd_road *road, int j, const hd_profile *tr)
{
  return is_slope(m, j) && (tr == &road->track[0] || tr == &road->track[1] ||
                            ((size_t)j < road->n_inputs && tr == &road->inputs[j]));
}

static double front_axle(const hd_model *m)
{
  double x_front = -HUGE_VAL;
  for (int j = 0; j < m->type->n_input; j++)
    if (m->input_x[j] > x_front)
      x_front = m->input_x[j];
  return x_front;
}

/* The piece of a segment's input at s.  A segment's piece is the one it
   reads (its own formula, clamped) unless it starts a run of a soft
   profile's pieces joined smoothly (the segment goes on across those
   joins: sim_segment_ends), which is read by position within the run. */
static const hd_piece *soft_run_piece(const hd_profile *tr, const hd_piece *piece, double s)
{
  size_t k0 = (size_t)(piece - tr->pieces);
  if (!tr->soft || !hd_profile_soft_join(tr, k0 + 1))
    return piece;
  long k = hd_profile_find(tr, s);
  if (k < 0)
    k = s < tr->pieces[0].s0 ? (long)k0 : (long)tr->n - 1;
  if (k < (long)k0)
    k = (long)k0;
  while (k > (long)k0 && !hd_profile_soft_join(tr, (size_t)k))
    k--; /* past the run's end (rounding at the segment's end): its last piece */
  return &tr->pieces[k];
}

/* z, v dz/ds and v^2 d2z/ds2 of one input at s; deriv: the input is the
   profile's derivative (dz, v d2z/ds2 and 0: the third derivative, which
   only the Jacobian's df/dt would use, is not kept). */
static void input_value(const hd_profile *tr, const hd_piece *piece, int global, int deriv, double v, double s,
                        double *u, double *ud, double *udd)
{
  double z = 0.0, dz = 0.0, ddz = 0.0;
  if (global)
    hd_profile_eval(tr, s, &z, &dz, &ddz);
  else if (piece != NULL)
    hd_piece_eval(soft_run_piece(tr, piece, s), s, &z, &dz, &ddz);
  if (deriv) {
    *u = dz;
    *ud = v * ddz;
    *udd = 0.0;
    return;
  }
  *u = z;
  *ud = v * dz;
  *udd = v * v * ddz;
}

/* Inputs at time t: piece-local inside a segment, or global. */
void sim_eval_inputs(sim_ctx *s, double t)
{
  for (int j = 0; j < s->n_input; j++)
    input_value(s->track[j], s->global ? NULL : s->piece[j], s->global,
                derivative_of_height(s->m, s->c->road, j, s->track[j]), s->v, s->v * t - s->off[j], &s->u[j],
                &s->ud[j], &s->udd[j]);
}

void sim_setup_offsets(sim_ctx *s)
{
  double x_front = front_axle(s->m);
  for (int j = 0; j < s->n_input; j++)
    s->track[j] = input_track(s->m, s->c->road, j, x_front, &s->off[j]);
}

void hd_inputs_at(const hd_model *m, const hd_road *road, double v, double t, double *u, double *ud, double *udd)
{
  double x_front = front_axle(m);
  for (int j = 0; j < m->type->n_input; j++) {
    double off;
    const hd_profile *tr = input_track(m, road, j, x_front, &off);
    input_value(tr, NULL, 1, derivative_of_height(m, road, j, tr), v, v * t - off, &u[j], &ud[j], &udd[j]);
  }
}

/* Point each input at the piece under time tm (a segment's midpoint), or
   at the start of the run of smoothly joined pieces it belongs to. */
void sim_select_pieces(sim_ctx *s, double tm)
{
  for (int j = 0; j < s->n_input; j++) {
    const hd_profile *pr = s->track[j];
    long k = hd_profile_find(pr, s->v * tm - s->off[j]);
    while (k > 0 && hd_profile_soft_join(pr, (size_t)k))
      k--; /* the start of a run of smoothly joined pieces (soft_run_piece) */
    s->piece[j] = k < 0 ? NULL : &pr->pieces[k];
  }
}

static int cmp_double(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* Append t to the breakpoints; returns 0 or -1 when out of memory. */
static int push_end(hd_workspace *ws, size_t *n, double t)
{
  double *e = hd_grow(ws->ends, &ws->ends_cap, *n + 1, sizeof *e);
  if (e == NULL)
    return -1;
  ws->ends = e;
  e[(*n)++] = t;
  return 0;
}

/* Sorted segment ends in (0, t_end], the last one t_end, into ws->ends;
   returns their count, 0 when out of memory. */
size_t sim_segment_ends(const sim_ctx *s, hd_workspace *ws)
{
  size_t n = 0;
  if (!s->global) {
    for (int j = 0; j < s->n_input; j++) {
      const hd_profile *pr = s->track[j];
      for (size_t k = 0; k <= pr->n && pr->n > 0; k++) {
        if (hd_profile_soft_join(pr, k))
          continue; /* a smooth join of a fitted profile: not a breakpoint */
        double sb = k < pr->n ? pr->pieces[k].s0 : pr->pieces[pr->n - 1].s1;
        double tb = (sb + s->off[j]) / s->v;
        if (tb > 0.0 && tb < s->c->t_end && push_end(ws, &n, tb) != 0)
          return 0;
      }
    }
    if (n > 0)
      qsort(ws->ends, n, sizeof *ws->ends, cmp_double);
  }
  /* merge breakpoints closer than rounding, append t_end */
  double *t = ws->ends;
  size_t m = 0;
  for (size_t k = 0; k < n; k++) {
    if (m > 0 && t[k] - t[m - 1] <= 1e-12 * (1.0 + t[k]))
      continue;
    t[m++] = t[k];
  }
  if (m > 0 && s->c->t_end - t[m - 1] <= 1e-12 * (1.0 + s->c->t_end))
    m--;
  if (push_end(ws, &m, s->c->t_end) != 0)
    return 0;
  return m;
}
