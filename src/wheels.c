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
#include "piece.h"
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

/* The piece of a segment's input at s, where the segment's piece `first`
   starts a run of a soft profile's pieces joined smoothly (first .. last:
   the segment goes on across those joins, sim_segment_ends): the piece
   hd_profile_find picks, clamped to the run (past its end, by rounding at
   the segment's end: its last piece).  The search walks from the piece it
   found last (*hint), a step or two away at the integration's nearby
   times; on sorted, contiguous pieces it ends where hd_profile_find's
   bisection does (the first piece with s <= s1, n - 1 for a NaN). */
static const hd_piece *run_piece(const hd_profile *tr, const hd_piece *first, const hd_piece *last,
                                 const hd_piece **hint, double s)
{
  const hd_piece *p0 = tr->pieces, *pn = tr->pieces + tr->n - 1, *k;
  if (s < p0->s0) {
    k = first;
  } else if (!(s <= pn->s1)) {
    k = pn;
  } else {
    k = *hint;
    while (k < pn && s > k->s1)
      k++;
    while (k > p0 && s <= k[-1].s1)
      k--;
    *hint = k;
  }
  if (k < first)
    return first;
  if (k <= last)
    return k;
  while (k > first && !hd_profile_soft_join(tr, (size_t)(k - p0)))
    k--; /* past the run's end */
  return k;
}

/* The last piece of the run of smoothly joined pieces that `piece` starts,
   or NULL when it starts none (it is read by its own formula, clamped). */
static const hd_piece *soft_run_last(const hd_profile *tr, const hd_piece *piece)
{
  if (piece == NULL || !tr->soft)
    return NULL;
  size_t k = (size_t)(piece - tr->pieces);
  if (!hd_profile_soft_join(tr, k + 1))
    return NULL;
  while (hd_profile_soft_join(tr, k + 1))
    k++;
  return &tr->pieces[k];
}

/* The piece under s of a profile read by position (no segment), NULL off
   the road. */
static const hd_piece *profile_piece(const hd_profile *tr, double s)
{
  long k = hd_profile_find(tr, s);
  return k < 0 ? NULL : &tr->pieces[k];
}

/* z, v dz/ds and (udd not NULL) v^2 d2z/ds2 of one input at s on piece p
   (NULL: off the road, z = 0); deriv: the input is the profile's
   derivative (dz, v d2z/ds2 and 0: the third derivative, which only the
   Jacobian's df/dt would use, is not kept). */
static inline void input_value(const hd_piece *p, int deriv, double v, double s, double *u, double *ud, double *udd)
{
  double z = 0.0, dz = 0.0, ddz = 0.0;
  if (p != NULL)
    hd_piece_read(p, s, &z, &dz, udd != NULL || deriv ? &ddz : NULL);
  if (deriv) {
    *u = dz;
    *ud = v * ddz;
    if (udd != NULL)
      *udd = 0.0;
    return;
  }
  *u = z;
  *ud = v * dz;
  if (udd != NULL)
    *udd = v * v * ddz;
}

/* Inputs at time t (u and ud; udd too when `all`).  In a segment the plan
   of sim_select_pieces is followed: only the inputs on a piece whose value
   changes are evaluated, those that read the same piece at the same place
   as an earlier one (the left and right wheels of an axle on a road whose
   tracks are alike) copy its values, and those off the road or on a flat
   keep the constant values set at the segment's start.  A live entry
   -(j + 1) is an input read through input_value (an effective slope taken
   as the height's derivative, or a run of a soft profile's pieces read by
   position: run_piece).
   (Called for every right-hand side: the pointers are read once.) */
static inline void eval_inputs(sim_ctx *s, double t, int all)
{
  const double v = s->v, *off = s->off;
  double *restrict u = s->u, *restrict ud = s->ud, *restrict udd = s->udd;
  if (s->global) {
    for (int j = 0; j < s->n_input; j++) {
      double sj = v * t - off[j];
      input_value(profile_piece(s->track[j], sj), derivative_of_height(s->m, s->c->road, j, s->track[j]), v, sj,
                  &u[j], &ud[j], all ? &udd[j] : NULL);
    }
    return;
  }
  const int n_live = s->n_live, n_copy = s->n_copy, *live = s->live, *copy = s->copy;
  const hd_piece *const *piece = s->piece, *const *run_last = s->run_last;
  for (int k = 0; k < n_live; k++) {
    int j = live[k];
    if (j < 0) {
      j = -j - 1;
      double sj = v * t - off[j];
      const hd_piece *p = run_last[j] != NULL ? run_piece(s->track[j], piece[j], run_last[j], &s->hint[j], sj) : piece[j];
      input_value(p, s->deriv[j], v, sj, &u[j], &ud[j], all ? &udd[j] : NULL);
      continue;
    }
    double z, dz, ddz;
    hd_piece_read(piece[j], v * t - off[j], &z, &dz, all ? &ddz : NULL);
    u[j] = z;
    ud[j] = v * dz;
    if (all)
      udd[j] = v * v * ddz;
  }
  for (int k = 0; k < n_copy; k++) {
    int j = copy[2 * k], i = copy[2 * k + 1];
    u[j] = u[i];
    ud[j] = ud[i];
    if (all)
      udd[j] = udd[i];
  }
}

void sim_eval_inputs(sim_ctx *s, double t)
{
  eval_inputs(s, t, 0);
}

void sim_eval_inputs_all(sim_ctx *s, double t)
{
  eval_inputs(s, t, 1);
}

/* Two pieces with the same formula, bit for bit (so even the sign of a
   zero is the same). */
static int same_bits(double x, double y)
{
  return memcmp(&x, &y, sizeof x) == 0;
}

/* Two pieces with the same formula over the same interval, bit for bit
   (so that one input's value can be copied to the other). */
static int same_piece(const hd_piece *a, const hd_piece *b)
{
  if (a == b)
    return 1;
  if (a->kind != b->kind || !same_bits(a->s0, b->s0) || !same_bits(a->s1, b->s1))
    return 0;
  for (int k = 0; k < 4; k++)
    if (!same_bits(a->c[k], b->c[k]))
      return 0;
  return 1;
}

/* An input whose value does not change over the segment: off the road,
   or on a level flat (z = c0 + 0 (s - s0) is the same number all along,
   as s is clamped to the piece; its derivative is 0 all along too). */
static int constant_piece(const hd_piece *p)
{
  return p == NULL || (p->kind == HD_PIECE_LINE && p->c[1] == 0.0);
}

/* Two runs of soft pieces (first .. last each) with the same formulas, bit
   for bit: read at the same place they give the same values. */
static int same_run(const hd_piece *a, const hd_piece *a_last, const hd_piece *b, const hd_piece *b_last)
{
  if (a_last - a != b_last - b)
    return 0;
  for (; a <= a_last; a++, b++)
    if (!same_piece(a, b))
      return 0;
  return 1;
}

/* same_run for input j, remembering its last answer: the segments of a
   case meet the same two runs again and again (a run spans many of them),
   and comparing two long runs piece by piece at every segment is what the
   answer saves. */
static int runs_alike(sim_ctx *s, int j, const hd_piece *a, const hd_piece *a_last, const hd_piece *b,
                      const hd_piece *b_last)
{
  sim_run_cache *rc = &s->runs[j];
  if (rc->cmp_a != a || rc->cmp_b != b) {
    rc->cmp_a = a, rc->cmp_b = b;
    rc->cmp_alike = same_run(a, a_last, b, b_last);
  }
  return rc->cmp_alike;
}

/* The segment's plan (see eval_inputs), with the constant inputs' values
   set, at time tm inside it.  Inputs are copied only from one of the same
   kind (height or derivative) that reads the same piece, or the same run
   of soft pieces, at the same place (the left and right tracks of a
   tandem or fitted profile are separate profiles, alike piece for piece
   on a road whose tracks are). */
static void plan_inputs(sim_ctx *s, double tm)
{
  s->n_live = s->n_copy = 0;
  for (int j = 0; j < s->n_input; j++) {
    const hd_piece *pj = s->piece[j], *lj = s->run_last[j];
    int deriv = derivative_of_height(s->m, s->c->road, j, s->track[j]);
    s->deriv[j] = deriv;
    s->hint[j] = pj;
    if (constant_piece(pj) && lj == NULL) {
      input_value(pj, deriv, s->v, s->v * tm - s->off[j], &s->u[j], &s->ud[j], &s->udd[j]);
      continue;
    }
    int from = -1;
    for (int k = 0; k < s->n_live && from < 0; k++) {
      int i = s->live[k] < 0 ? -s->live[k] - 1 : s->live[k];
      const hd_piece *li = s->run_last[i];
      if (same_bits(s->off[i], s->off[j]) && s->deriv[i] == deriv && (li == NULL) == (lj == NULL) &&
          (lj == NULL ? same_piece(s->piece[i], pj) : runs_alike(s, j, s->piece[i], li, pj, lj)))
        from = i;
    }
    if (from >= 0) {
      s->copy[2 * s->n_copy] = j;
      s->copy[2 * s->n_copy + 1] = from;
      s->n_copy++;
    } else {
      s->live[s->n_live++] = deriv || lj != NULL ? -(j + 1) : j;
    }
  }
}

void sim_setup_offsets(sim_ctx *s)
{
  double x_front = front_axle(s->m);
  for (int j = 0; j < s->n_input; j++)
    s->track[j] = input_track(s->m, s->c->road, j, x_front, &s->off[j]);
  s->n_live = s->n_copy = 0;
}

void hd_inputs_at(const hd_model *m, const hd_road *road, double v, double t, double *u, double *ud, double *udd)
{
  double x_front = front_axle(m);
  for (int j = 0; j < m->type->n_input; j++) {
    double off;
    const hd_profile *tr = input_track(m, road, j, x_front, &off);
    input_value(profile_piece(tr, v * t - off), derivative_of_height(m, road, j, tr), v, v * t - off, &u[j], &ud[j],
                &udd[j]);
  }
}

/* Point each input at the piece under time tm (a segment's midpoint), or
   at the start of the run of smoothly joined pieces it belongs to. */
void sim_select_pieces(sim_ctx *s, double tm)
{
  for (int j = 0; j < s->n_input; j++) {
    const hd_profile *pr = s->track[j];
    long k = hd_profile_find(pr, s->v * tm - s->off[j]);
    sim_run_cache *rc = &s->runs[j];
    const hd_piece *pk = k < 0 ? NULL : &pr->pieces[k];
    if (pk != NULL && pr->soft && rc->first != NULL && pk >= rc->first && pk <= rc->last) {
      /* in the run the last segment found (runs are maximal: the same run) */
      s->piece[j] = rc->first;
      s->run_last[j] = rc->first == rc->last ? NULL : rc->last;
      continue;
    }
    while (k > 0 && hd_profile_soft_join(pr, (size_t)k))
      k--; /* the start of a run of smoothly joined pieces (run_piece) */
    s->piece[j] = k < 0 ? NULL : &pr->pieces[k];
    s->run_last[j] = soft_run_last(pr, s->piece[j]);
    if (s->piece[j] != NULL && pr->soft)
      rc->first = s->piece[j], rc->last = s->run_last[j] != NULL ? s->run_last[j] : s->piece[j];
  }
  plan_inputs(s, tm);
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
