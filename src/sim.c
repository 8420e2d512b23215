/*
** src/sim.c: the driver of one case (include/humpdyn/sim.h).
**
** The window [0, t_end] is cut at every breakpoint of every wheel input
** into segments (src/wheels.c).  In a segment each wheel reads one fixed
** piece of its profile (the piece under the segment's midpoint), so the
** right-hand side is smooth there and the stepper's error control is
** honest; at a breakpoint the derivative is re-evaluated with the next
** pieces and the integration restarts.  Single-step methods run in our own
** loop over gsl_odeiv2_step_apply with gsl_odeiv2_control_hadjust, reusing
** the derivative at the end of an accepted step as the next step's first
** stage; the multistep methods (msadams, msbdf) run through
** gsl_odeiv2_evolve.  Output samples come from the quintic Hermite
** interpolant of the state between the ends of each accepted step
** (src/dense.c); the channels' states (src/channels.c) and the switching
** functions (src/events.c) ride along.  All scratch memory, the GSL driver
** included, lives in an hd_workspace kept from case to case.
*/
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "grow.h"
#include "sim_impl.h"

/* ------------------------------------------------------ the whole state */

int sim_func(double t, const double y[], double f[], void *params)
{
  sim_deriv(params, t, y, f);
  return GSL_SUCCESS;
}

/* The Jacobian of the whole state: the model's, with the channels' rows
   below it when channels are appended. */
static int jac(double t, const double y[], double *dfdy, double dfdt[], void *params)
{
  sim_ctx *s = params;
  sim_eval_inputs_all(s, t);
  if (!s->cs.states) {
    /* the model writes its sparsity pattern only: the matrix (the
       stepper's, which only reads it) is cleared when first seen in a case */
    if (dfdy != s->jac_cleared) {
      memset(dfdy, 0, (size_t)s->n_model * (size_t)s->n_model * sizeof(double));
      s->jac_cleared = dfdy;
    }
    s->m->type->jacobian(y, s->u, s->ud, s->udd, s->m->w, dfdy, dfdt);
  } else {
    int N = s->n_state, nm = s->n_model;
    if (s->jbuf != s->jac_cleared) {
      memset(s->jbuf, 0, (size_t)nm * (size_t)nm * sizeof(double));
      s->jac_cleared = s->jbuf;
    }
    s->m->type->jacobian(y, s->u, s->ud, s->udd, s->m->w, s->jbuf, dfdt);
    memset(dfdy, 0, (size_t)N * N * sizeof(double));
    for (int i = 0; i < nm; i++)
      memcpy(dfdy + (size_t)i * N, s->jbuf + (size_t)i * nm, (size_t)nm * sizeof(double));
    double *f = s->jbuf + (size_t)nm * nm;
    s->rhs(y, s->u, s->ud, s->m->w, f);
    sim_channel_jacobian(&s->cs, y, f, dfdy, dfdt);
  }
  s->n_jac++;
  return GSL_SUCCESS;
}

/* The exact second derivative of the state at t (the inputs' curvature
   is evaluated here: the right-hand side does not need it). */
void sim_second_derivative(sim_ctx *s, double t, const double *y, const double *f, double *xdd)
{
  sim_eval_inputs_all(s, t);
  s->state_accel(y, s->u, s->ud, s->udd, s->m->w, f, xdd);
  if (s->cs.states)
    sim_channel_accel(&s->cs, y, f, xdd);
  s->n_accel++;
}

static hd_status failed(hd_result *r, hd_status st, const char *msg)
{
  r->status = st;
  snprintf(r->message, sizeof r->message, "%s", msg);
  return st;
}

/* The channels' inputs at a breakpoint t for sim_weigh_samples: side 0
   opens record s->n_brk (the end of a segment: the state y and its second
   derivative xdd with the pieces before t), side 1 completes it (the
   start of the next segment).  a is the output, as at the samples, j the
   exact jerk; both at time te (t itself, or beside a contact's switch at
   t: note_switch).  Returns HD_OK or HD_ENOMEM. */
static hd_status note_breakpoint(sim_ctx *s, double t, double te, const double *y, const double *xdd, int side)
{
  const sim_channels *cs = &s->cs;
  hd_workspace *ws = s->ws;
  size_t rec = 1 + 4 * (size_t)cs->n;
  if (side == 0) {
    double *b = hd_grow(ws->brk, &ws->brk_cap, (s->n_brk + 1) * rec, sizeof *b);
    if (b == NULL)
      return HD_ENOMEM;
    ws->brk = b;
    b[s->n_brk * rec] = t;
    s->n_brk++;
  }
  double *b = ws->brk + (s->n_brk - 1) * rec, *out = s->bout;
  sim_eval_inputs(s, te);
  s->outputs(y, s->u, s->ud, s->m->w, out);
  for (int c = 0; c < cs->n; c++) {
    b[1 + 4 * c + 2 * side] = out[cs->ch[c].output];
    b[2 + 4 * c + 2 * side] = sim_channel_input(cs, &cs->ch[c], xdd);
  }
  return HD_OK;
}

/* Whether a law that is located switches between g0 and g1. */
static int switched(const sim_ctx *s)
{
  const int *kinds = s->m->type->event_kinds;
  for (int k = 0; k < s->n_event; k++)
    if ((s->active[k] || kinds[k] == 1) && (s->g0[k] >= 0.0) != (s->g1[k] >= 0.0))
      return 1;
  return 0;
}

/* Whether every law that switches between g0 and the state yr (a state
   just past a located switch) is on g0's side at yl (just before it),
   and at least one does: gl and gr are scratch for the switching
   functions there. */
static int switch_between(sim_ctx *s, double tl, const double *yl, double tr, const double *yr, double *gl,
                          double *gr)
{
  const int *kinds = s->m->type->event_kinds;
  sim_eval_inputs(s, tl);
  s->m->type->events(yl, s->u, s->ud, s->m->w, gl);
  sim_eval_inputs(s, tr);
  s->m->type->events(yr, s->u, s->ud, s->m->w, gr);
  int any = 0;
  for (int k = 0; k < s->n_event; k++) {
    if (!s->active[k] && kinds[k] != 1)
      continue;
    int was = s->g0[k] >= 0.0;
    if ((gr[k] >= 0.0) == was)
      continue;
    if ((gl[k] >= 0.0) != was)
      return 0;
    any = 1;
  }
  return any;
}

/* A step cut to end at a located switch ts (the state there y, with
   derivative f), the channels weighed on the samples afterwards.  Where a
   law switches the acceleration has a kink (a bilinear damper, a stop) or
   a jump (a one-sided contact's damper acts at once where it lands), and
   the state at ts lies on either side of the switch by rounding; the
   samples' interpolant and the weighting's cubic through the samples
   would smear it.  So both one-sided limits are taken: each is the model
   at y -+ d f (time ts -+ d), d the smallest of a few that puts every
   switching law on that side (d f moves the state by d^2 times its
   second derivative, below the integrator's error, and the acceleration
   by d times the jerk).  They end the sampled step (s->fl, s->al), start
   the next one (s->fr, s->ar: have_left, have_right) and make a
   breakpoint of sim_weigh_samples; the right limits are also the next
   step's first stage (run_segment_step).  No d fits (a graze): nothing is
   noted.  A switch at a
   segment's ends (t0, t1: already breakpoints) or at the last
   breakpoint's time is left out. */
static hd_status note_switch(sim_ctx *s, double ts, double t0, double t1, const double *y, const double *f)
{
  double eps = 1e-12 * (1.0 + fabs(ts));
  if (ts - t0 <= eps || t1 - ts <= eps || ts >= s->c->t_end ||
      (s->n_brk > 0 && ts - s->ws->brk[(s->n_brk - 1) * (1 + 4 * (size_t)s->cs.n)] <= eps))
    return HD_OK;
  int nm = s->n_model;
  double *yl = s->ys, *yr = s->ys + nm;
  for (double d = 1e-10 * (1.0 + ts); d <= 1e-6 * (1.0 + ts) && d < 0.5 * (t1 - ts) && d < 0.5 * (ts - t0); d *= 10.0) {
    for (int i = 0; i < nm; i++) {
      yl[i] = y[i] - d * f[i];
      yr[i] = y[i] + d * f[i];
    }
    if (!switch_between(s, ts - d, yl, ts + d, yr, s->gm, s->gsw)) {
      continue;
    }
    sim_func(ts - d, yl, s->fl, s);
    sim_second_derivative(s, ts - d, yl, s->fl, s->al);
    sim_func(ts + d, yr, s->fr, s);
    sim_second_derivative(s, ts + d, yr, s->fr, s->ar);
    if (note_breakpoint(s, ts, ts - d, yl, s->al, 0) != HD_OK || note_breakpoint(s, ts, ts + d, yr, s->ar, 1) != HD_OK)
      return HD_ENOMEM;
    s->have_left = s->have_right = 1;
    return HD_OK;
  }
  return HD_OK;
}

/* ---------------------------------------------------------------- steps */

/* A numerical failure at time t; fmt has one %g-like conversion for t. */
static hd_status fail(hd_result *r, const char *fmt, double t)
{
  r->status = HD_ENUMERIC;
  snprintf(r->message, sizeof r->message, fmt, t);
  return HD_ENUMERIC;
}

/* Where a step from t of length h should end so as not to cross a
   one-sided law's switch (a contact, a stop, a contact damper's pull
   limit: event kinds 1 and 2, where they are kinks: s->predict) that the
   chord of the last accepted step (its switching functions gp at tp, g0
   at t) puts inside it: 95 % of the way to the earliest such crossing,
   t + h if none.  A trial across such a switch meets the law's kink and
   is rejected, often several times, until a short enough step crosses it
   (then the switch is located and the step redone to end there).  Ending
   the step just short of the predicted crossing lets the next one cross
   it by a little, at its first try; on the ride model it halves the
   rejected steps and cuts the median error against rtol 1e-10 by about
   40 % (tests/lua/test_ride.lua).  A crossing predicted within 5 % of the
   step's start is left to the old way (the chord points into a switch
   just located): cutting there would only make tiny steps.  Bilinear laws
   (kind 0) are left out: the thesis-faithful reproduction's steps are
   those it was checked with. */
#define PREDICT_SHORT 0.95 /* of the way to the predicted crossing */
static double predicted_switch(const sim_ctx *s, double t, double h)
{
  double dt = t - s->tp, best = t + h;
  if (!(dt > 0.0))
    return best;
  for (int i = 0; i < s->n_predict; i++) {
    int k = s->predict[i];
    double g0 = s->g0[k], slope = (g0 - s->gp[k]) / dt;
    if (!(slope != 0.0) || (g0 >= 0.0) == (g0 + slope * h >= 0.0))
      continue;
    double tau = -g0 / slope * PREDICT_SHORT;
    if (tau > 0.05 * h && t + tau < best)
      best = t + tau;
  }
  return best;
}

/* Single-step methods: our loop over gsl_odeiv2_step_apply, or over our
   own Cash-Karp step (src/rkck.c: the same bits, a third of the cost)
   when `stages` is not NULL.  y, f hold the state and its derivative at t
   on entry and at tb on return. */
static hd_status run_segment_step(sim_ctx *s, sampler *sp, gsl_odeiv2_step *step, gsl_odeiv2_control *ctrl,
                            gsl_odeiv2_system *sys, double t, double tb, double *h, double *y, double *f,
                            double *a, double *ytry, double *yerr, double *ftry, double *atry, double *stages)
{
  const hd_solver *so = &s->c->solver;
  int n = s->n_state;
  double cap = HUGE_VAL; /* the next event's time, where a step must end */
  const double t0 = t;
  int started_right = 0; /* this step starts at a located switch (note_switch) */
  sim_segment_events(s, sp->r, t, y);
  s->have_gp = 0; /* (the inputs may jump at a breakpoint: no chord across it) */
  while (t < tb) {
    if (sp->r->n_steps + sp->r->n_rejected >= so->max_steps)
      return fail(sp->r, "more than the step limit at t = %.9g s (a stiff or unstable case: try --stepper msbdf)", t);
    double target = tb < cap ? tb : cap;
    if (!so->dense && sp->next < sp->r->n_samples) {
      double ts = sim_sample_time(sp, sp->next);
      if (ts > t && ts < target)
        target = ts;
    }
    double hh = so->hfixed > 0.0 ? so->hfixed : *h;
    if (so->hmax > 0.0 && hh > so->hmax)
      hh = so->hmax;
    int last = 0, cut = 0;
    if (s->have_gp && s->n_predict > 0 && so->predict_switches && so->hfixed <= 0.0) {
      double tc = predicted_switch(s, t, hh);
      if (tc < t + hh)
        hh = tc - t, cut = 1;
    }
    if (t + 1.0001 * hh >= target) {
      hh = target - t;
      last = 1;
    }
    int st = GSL_SUCCESS;
    if (stages != NULL) {
      sim_rkck_step(s, t, hh, y, f, ytry, yerr, stages);
    } else {
      memcpy(ytry, y, (size_t)n * sizeof(double));
      st = gsl_odeiv2_step_apply(step, t, hh, ytry, yerr, f, NULL, sys);
    }
    if (st != GSL_SUCCESS || !sim_all_finite(ytry, n)) {
      if (so->hfixed > 0.0)
        return fail(sp->r, "the stepper failed at t = %.9g s (non-finite state: unstable parameters?)", t);
      *h = 0.5 * hh;
      sp->r->n_rejected++;
      if (*h < 1e-14 * (1.0 + fabs(t)))
        return fail(sp->r, "step size underflow at t = %.9g s (non-finite or stiff dynamics)", t);
      continue;
    }
    if (so->hfixed <= 0.0) {
      double hnew = hh;
      int adj = stages != NULL ? sim_std_hadjust(n, 5, so->atol, so->rtol, ytry, yerr, f, &hnew)
                               : gsl_odeiv2_control_hadjust(ctrl, step, ytry, yerr, f, &hnew);
      if (adj == GSL_ODEIV_HADJ_DEC) {
        *h = hnew;
        sp->r->n_rejected++;
        if (*h < 1e-14 * (1.0 + fabs(t)))
          return fail(sp->r, "step size underflow at t = %.9g s", t);
        continue;
      }
      /* a short final step, or one cut short at a predicted switch, says
         little about the next one: keep the old h then */
      if (!(last || cut) || hnew > *h)
        *h = hnew;
    }
    double tn = last ? target : t + hh;
    sim_func(tn, ytry, ftry, s);
    if (!sim_all_finite(ftry, n))
      return fail(sp->r, "non-finite derivative at t = %.9g s (unstable parameters?)", tn);
    sim_second_derivative(s, tn, ytry, ftry, atry);
    if (s->n_event > 0) {
      s->m->type->events(ytry, s->u, s->ud, s->m->w, s->g1);
      double te = sim_find_event(s, t, tn, y, f, a, ytry, ftry, atry);
      if (te < tn - 1e-12 * (1.0 + fabs(tn)) && te > t + 1e-12 * (1.0 + fabs(t))) {
        /* a law switches inside the step: redo it to end at the switch */
        cap = te;
        sp->r->n_events++;
        continue;
      }
      if (s->weigh) {
        /* a switch located at this step's end, or one inside it too near
           an end to cut it there */
        int at_end = tn >= cap || te >= tn - 1e-12 * (1.0 + fabs(tn));
        if ((tn >= cap || switched(s)) &&
            note_switch(s, at_end ? tn : t, t0, tb, at_end ? ytry : y, at_end ? ftry : f) != HD_OK)
          return failed(sp->r, HD_ENOMEM, "out of memory");
        if (!at_end && s->have_right) {
          started_right = 1; /* the switch at this step's start */
          s->have_left = s->have_right = 0;
        }
      }
      sim_event_stats(s, sp->r, t, tn);
      memcpy(s->gp, s->g0, (size_t)s->n_event * sizeof(double));
      s->tp = t, s->have_gp = 1;
      memcpy(s->g0, s->g1, (size_t)s->n_event * sizeof(double));
      if (tn >= cap)
        cap = HUGE_VAL;
    }
    sp->r->n_steps++;
    /* (one-sided limits at a located switch: note_switch) */
    const double *fs0 = f, *as0 = a, *fs1 = ftry, *as1 = atry;
    if (started_right)
      fs0 = s->fr, as0 = s->ar;
    if (s->have_left)
      fs1 = s->fl, as1 = s->al;
    sim_sample_step(sp, t, tn, y, fs0, as0, ytry, fs1, as1);
    started_right = s->have_right;
    s->have_left = s->have_right = 0;
    memcpy(y, ytry, (size_t)n * sizeof(double));
    /* the next step starts at a located switch on its right side: every
       law that switches there in the state that holds after it (the
       derivatives note_switch took), not in the state ytry gives by
       rounding (a law still on its old side would enter the next step's
       first stage) */
    memcpy(f, started_right ? s->fr : ftry, (size_t)n * sizeof(double));
    memcpy(a, started_right ? s->ar : atry, (size_t)n * sizeof(double));
    t = tn;
  }
  return HD_OK;
}

/* Multistep methods: gsl_odeiv2_evolve_apply, reset at every breakpoint. */
static hd_status run_segment_evolve(sim_ctx *s, sampler *sp, gsl_odeiv2_driver *d, gsl_odeiv2_system *sys,
                              double t, double tb, double *h, double *y, double *f, double *a, double *yold,
                              double *anew)
{
  const hd_solver *so = &s->c->solver;
  int n = s->n_state;
  gsl_odeiv2_driver_reset(d);
  sim_segment_events(s, sp->r, t, y);
  while (t < tb) {
    if (sp->r->n_steps >= so->max_steps)
      return fail(sp->r, "more than the step limit at t = %.9g s (a stiff or unstable case)", t);
    double target = tb;
    if (!so->dense && sp->next < sp->r->n_samples) {
      double ts = sim_sample_time(sp, sp->next);
      if (ts > t && ts < target)
        target = ts;
    }
    double t0 = t;
    memcpy(yold, y, (size_t)n * sizeof(double));
    unsigned long fails = d->e->failed_steps;
    int st = gsl_odeiv2_evolve_apply(d->e, d->c, d->s, sys, &t, target, h, y);
    sp->r->n_rejected += (long)(d->e->failed_steps - fails);
    if (st != GSL_SUCCESS || !sim_all_finite(y, n))
      return fail(sp->r, "the multistep solver failed at t = %.9g s", t0);
    if (so->hmax > 0.0 && *h > so->hmax)
      *h = so->hmax;
    double *fnew = yold + n;
    sim_func(t, y, fnew, s);
    sim_second_derivative(s, t, y, fnew, anew);
    if (s->n_event > 0) {
      s->m->type->events(y, s->u, s->ud, s->m->w, s->g1);
      sim_event_stats(s, sp->r, t0, t);
      memcpy(s->g0, s->g1, (size_t)s->n_event * sizeof(double));
    }
    sp->r->n_steps++;
    sim_sample_step(sp, t0, t, yold, f, a, y, fnew, anew);
    memcpy(f, fnew, (size_t)n * sizeof(double));
    memcpy(a, anew, (size_t)n * sizeof(double));
  }
  return HD_OK;
}

/* ---------------------------------------------------------------- cases */

hd_status sim_event_arrays(hd_result *r, int ne)
{
  size_t need = (size_t)(ne + 1);
  long *down = hd_grow(r->event_down, &r->cap[5], need, sizeof *down);
  if (down == NULL)
    return HD_ENOMEM;
  r->event_down = down;
  double **ev[2] = {&r->event_first, &r->event_below};
  for (int k = 0; k < 2; k++) {
    double *e = hd_grow(*ev[k], &r->cap[6 + k], need, sizeof *e);
    if (e == NULL)
      return HD_ENOMEM;
    *ev[k] = e;
  }
  return HD_OK;
}

/* Room in the result for n samples of this case (kept from the last case
   where it is large enough), the event statistics reset. */
static hd_status result_arrays(hd_result *r, const hd_case *c, int n_model, int ni, int no, int ne)
{
  size_t ns = c->n_samples;
  size_t want[5] = {ns, ns * (size_t)(ni > 0 ? ni : 1), ns * (size_t)(no > 0 ? no : 1),
                    c->keep_state ? ns * (size_t)n_model : 0, ns * (size_t)c->n_channels * HD_CH_COUNT};
  double **arr[5] = {&r->t, &r->u, &r->out, &r->x, &r->chan};
  for (int k = 0; k < 5; k++) {
    if (want[k] == 0) {
      free(*arr[k]);
      *arr[k] = NULL;
      r->cap[k] = 0;
      continue;
    }
    double *a = hd_grow_fresh(*arr[k], &r->cap[k], want[k], sizeof *a); /* every sample rewritten */
    if (a == NULL)
      return HD_ENOMEM;
    *arr[k] = a;
  }
  if (sim_event_arrays(r, ne) != HD_OK)
    return HD_ENOMEM;
  r->n_event = ne;
  for (int k = 0; k < ne; k++) {
    r->event_down[k] = 0;
    r->event_first[k] = -1.0;
    r->event_below[k] = 0.0;
  }
  r->n_samples = ns;
  return HD_OK;
}

/* The workspace's blocks sized for this case, zeroed: doubles for the
   inputs and states (one block: off, u, ud, udd (ni each); y, f, a, ytry,
   yerr, ftry, atry, yi, yold + fnew, fs, as (n each); the switching
   functions g0, g1, gm (ne each) and the bisection state (n); the
   channels' da/dx (n_model); the model's Jacobian and a derivative when
   channels are appended; the Cash-Karp stages (6 n); the channels'
   projections (6 nc), the outputs, and a contact switch's two states and
   derivatives (note_switch); the paths of the bisection and of the
   Illinois iterates (SIM_BISECTIONS (ne + 1) each), the switching
   functions at the last step's start (ne)), ints for the
   channels' offsets, the active laws, the repeated inputs, the slope
   inputs and the laws predicted_switch watches, and the per-input pointers (the segment's piece, the end of its
   soft run, the piece read last; the track; the runs remembered). */
static hd_status workspace_blocks(hd_workspace *ws, int n, int nm, int ni, int ne, int nc, int no)
{
  size_t jsize = nc > 0 ? (size_t)nm * (size_t)(nm + 1) : 0;
  size_t nd = (size_t)(4 * ni + 12 * n + 8) + (size_t)(3 * ne + n + 1) + (size_t)nm + jsize + (size_t)(6 * n) +
              (size_t)(6 * nc) + (size_t)(no > 0 ? no : 1) + (size_t)(2 * nm + 4 * n + ne) +
              (size_t)2 * SIM_BISECTIONS * (size_t)(ne + 1) + (size_t)ne;
  size_t nint = (size_t)(2 * nc + 2 * ne + 4 * ni + 1), np = (size_t)(ni > 0 ? ni : 1);
  double *d = hd_grow(ws->dbl, &ws->dbl_cap, nd, sizeof *d);
  if (d == NULL)
    return HD_ENOMEM;
  ws->dbl = d;
  int *iv = hd_grow(ws->ints, &ws->int_cap, nint, sizeof *iv);
  if (iv == NULL)
    return HD_ENOMEM;
  ws->ints = iv;
  const hd_piece **pp = hd_grow(ws->pieces, &ws->pieces_cap, 3 * np, sizeof *pp);
  if (pp == NULL)
    return HD_ENOMEM;
  ws->pieces = pp;
  const hd_profile **tp = hd_grow(ws->tracks, &ws->tracks_cap, np, sizeof *tp);
  if (tp == NULL)
    return HD_ENOMEM;
  ws->tracks = tp;
  sim_run_cache *rc = hd_grow(ws->runs, &ws->runs_cap, np, sizeof *rc);
  if (rc == NULL)
    return HD_ENOMEM;
  ws->runs = rc;
  memset(rc, 0, np * sizeof *rc); /* a new case: its road's pieces */
  if (nc > 0) {
    hd_filter_step *st = hd_grow(ws->steps, &ws->steps_cap, (size_t)nc, sizeof *st);
    if (st == NULL)
      return HD_ENOMEM;
    ws->steps = st;
  }
  memset(d, 0, nd * sizeof *d);
  memset(iv, 0, nint * sizeof *iv);
  return HD_OK;
}

void hd_result_init(hd_result *r)
{
  memset(r, 0, sizeof *r);
}

/* Integrate c with the memory of ws (see the file's comment). */
hd_status hd_simulate_ws(const hd_case *c, hd_workspace *ws, hd_result *r)
{
  const hd_model *m = c->model;
  const hd_model_type *T = m->type;
  sim_ctx *s = &ws->s;
  sampler sp;

  memset(s, 0, sizeof *s);
  r->status = HD_OK;
  r->message[0] = '\0';
  r->n_samples = 0;
  r->n_rhs = r->n_jac = r->n_accel = r->n_steps = r->n_rejected = r->n_segments = r->n_events = 0;
  r->n_event = 0;
  if (!(c->speed > 0.0) || !(c->t_end > 0.0) || c->n_samples < 2) {
    r->status = HD_EINPUT;
    snprintf(r->message, sizeof r->message, "bad case: speed %g m/s, window %g s, %zu samples",
             c->speed, c->t_end, c->n_samples);
    return HD_EINPUT;
  }
  if (!(c->solver.rtol > 0.0 && c->solver.rtol < 1.0) || !(c->solver.atol > 0.0 && c->solver.atol < 1.0) ||
      !(c->solver.hmax >= 0.0 && c->solver.hmax < HUGE_VAL) || !(c->solver.h0 >= 0.0 && c->solver.h0 < HUGE_VAL)) {
    r->status = HD_EINPUT;
    snprintf(r->message, sizeof r->message, "bad solver: rtol %g and atol %g must lie in (0, 1), h0 %g and hmax %g be finite",
             c->solver.rtol, c->solver.atol, c->solver.h0, c->solver.hmax);
    return HD_EINPUT;
  }
  if (c->road->n_inputs != 0 && c->road->n_inputs != (size_t)T->n_input) {
    r->status = HD_EINPUT;
    snprintf(r->message, sizeof r->message, "the road was built for a model with %zu inputs, not %d",
             c->road->n_inputs, T->n_input);
    return HD_EINPUT;
  }
  if (sim_step_type(c->solver.stepper) == NULL) {
    r->status = HD_EINPUT;
    snprintf(r->message, sizeof r->message, "unknown stepper %d", c->solver.stepper);
    return HD_EINPUT;
  }
  s->c = c;
  s->m = m;
  s->n_dof = T->n_dof;
  s->n_model = 2 * T->n_dof;
  s->n_input = T->n_input;
  s->n_output = T->n_output;
  s->v = c->speed;
  s->global = !c->solver.breakpoints;
  int naug = 0;
  for (int k = 0; k < c->n_channels && c->solver.channel_states; k++)
    naug += sim_channel_states(&c->channels[k]);
  s->n_state = s->n_model + naug;
  int n = s->n_state, ni = s->n_input, ne = T->n_event, nm = s->n_model, nc = c->n_channels;
  size_t ns = c->n_samples;

  if (workspace_blocks(ws, n, nm, ni, ne, nc, s->n_output) != HD_OK || result_arrays(r, c, nm, ni, s->n_output, ne) != HD_OK)
    return failed(r, HD_ENOMEM, "out of memory");
  double *mem = ws->dbl;
  s->off = mem;
  s->u = mem + ni;
  s->ud = mem + 2 * ni;
  s->udd = mem + 3 * ni;
  double *y = mem + 4 * ni, *f = y + n, *a = f + n, *ytry = a + n, *yerr = ytry + n, *ftry = yerr + n;
  double *atry = ftry + n, *yi = atry + n, *yold = yi + n;
  sp.fs = yold + 2 * n;
  sp.as = sp.fs + n;
  double *evmem = mem + (size_t)(4 * ni + 12 * n + 8);
  s->g0 = evmem;
  s->g1 = evmem + ne;
  s->gm = evmem + 2 * ne;
  s->yi = evmem + 3 * ne;
  s->cs.g = evmem + 3 * ne + n + 1;
  s->jbuf = nc > 0 ? s->cs.g + nm : NULL;
  double *stages = s->cs.g + nm + (nc > 0 ? (size_t)nm * (size_t)(nm + 1) : 0);
  sp.proj = stages + 6 * n;
  s->bout = sp.proj + 6 * nc; /* the outputs at a breakpoint */
  s->ys = s->bout + (s->n_output > 0 ? s->n_output : 1);
  s->fl = s->ys + 2 * nm;
  s->al = s->fl + n;
  s->fr = s->al + n;
  s->ar = s->fr + n;
  s->gsw = s->ar + n;
  s->path_t = s->gsw + ne;
  s->path_g = s->path_t + SIM_BISECTIONS;
  s->ill_t = s->path_g + (size_t)SIM_BISECTIONS * (size_t)ne;
  s->ill_g = s->ill_t + SIM_BISECTIONS;
  s->gp = s->ill_g + (size_t)SIM_BISECTIONS * (size_t)ne;
  s->have_gp = 0;
  s->cs.ch = c->channels;
  s->cs.n = nc;
  s->cs.states = c->solver.channel_states && nc > 0;
  s->cs.n_dof = s->n_dof;
  s->cs.n_model = nm;
  s->cs.n_state = n;
  s->cs.at = ws->ints;
  for (int k = 0, at = nm; k < nc; k++) {
    s->cs.at[k] = at;
    at += sim_channel_states(&c->channels[k]);
  }
  s->n_event = ne;
  s->active = ws->ints + nc;
  s->live = ws->ints + nc + ne;
  s->copy = s->live + ni;
  s->cs.same_signal = s->copy + 2 * ni;
  s->deriv = s->cs.same_signal + nc;
  s->predict = s->deriv + ni;
  for (int k = 0; k < nc; k++) {
    const hd_channel *ck = &c->channels[k];
    s->cs.same_signal[k] = k;
    for (int i = 0; i < k; i++) {
      const hd_channel *ci = &c->channels[i];
      if (ci->output == ck->output && ci->exact_jerk == ck->exact_jerk &&
          memcmp(ci->coef, ck->coef, (size_t)s->n_dof * sizeof *ck->coef) == 0) {
        s->cs.same_signal[k] = i;
        break;
      }
    }
  }
  /* the functions the case runs: without the bilinear selects where
     every bilinear law is at ratio 1 (the same numbers, model.h) */
  int bilinear_off = 0;
  s->n_predict = 0;
  if (ne > 0) {
    /* switching functions that are no kink here and count nothing (a
       bilinear law at beta = 1) are not evaluated at all */
    int any = 0;
    T->event_mask(m->w, s->active);
    for (int k = 0; k < ne; k++) {
      any |= s->active[k] || T->event_kinds[k] == 1;
      if (T->event_kinds[k] != 0 && s->active[k]) /* (predicted_switch's laws) */
        s->predict[s->n_predict++] = k;
    }
    if (!any)
      s->n_event = 0;
    bilinear_off = hd_model_bilinear_off_mask(T, s->active);
  }
  s->rhs = bilinear_off ? T->rhs_bilinear_off : T->rhs;
  s->state_accel = bilinear_off ? T->state_accel_bilinear_off : T->state_accel;
  s->outputs = bilinear_off && T->outputs_bilinear_off != NULL ? T->outputs_bilinear_off : T->outputs;
  s->piece = ws->pieces;
  s->run_last = ws->pieces + (ni > 0 ? ni : 1);
  s->hint = s->run_last + (ni > 0 ? ni : 1);
  s->track = ws->tracks;
  s->runs = ws->runs;
  sim_setup_offsets(s);

  size_t nseg = sim_segment_ends(s, ws);
  if (nseg == 0)
    return failed(r, HD_ENOMEM, "out of memory");
  const double *ends = ws->ends;
  r->n_segments = (long)nseg;

  sp.s = s;
  sp.r = r;
  sp.next = 0;
  sp.dt = c->t_end / (double)(ns - 1);
  sp.yi = yi;
  sp.need_jerk = 0;
  for (int k = 0; k < nc; k++)
    sp.need_jerk |= c->channels[k].exact_jerk;

  ws->sys.function = sim_func;
  ws->sys.jacobian = jac;
  ws->sys.dimension = (size_t)n;
  ws->sys.params = s;
  int multistep = c->solver.stepper == HD_MSADAMS || c->solver.stepper == HD_MSBDF;
  /* Cash-Karp in our own loop (its standard control: no scaled channel
     states), every other stepper through GSL */
  int own = c->solver.stepper == HD_RKCK && n == nm && !c->solver.gsl_only;
  double h = c->solver.h0 > 0.0 ? c->solver.h0 : 1e-4;
  gsl_odeiv2_driver *drv = own ? NULL : sim_driver(ws, c, n, nm, h);
  if (drv == NULL && !own)
    return failed(r, HD_ENOMEM, "out of memory");
  hd_status rc = HD_OK;
  double t = 0.0;
  int weigh = nc > 0 && !s->cs.states;
  s->weigh = weigh;
  s->ws = ws;
  s->n_brk = 0;
  for (size_t k = 0; k < nseg && rc == HD_OK; k++) {
    double tb = ends[k];
    if (!s->global)
      sim_select_pieces(s, 0.5 * (t + tb));
    sim_func(t, y, f, s);
    sim_second_derivative(s, t, y, f, a);
    if (k == 0)
      sim_record(&sp, sp.next++, 0.0, y, a);
    else if (weigh)
      note_breakpoint(s, t, t, y, a, 1);
    if (multistep)
      rc = run_segment_evolve(s, &sp, drv, &ws->sys, t, tb, &h, y, f, a, yold, atry);
    else if (own)
      rc = run_segment_step(s, &sp, NULL, NULL, &ws->sys, t, tb, &h, y, f, a, ytry, yerr, ftry, atry, stages);
    else {
      gsl_odeiv2_step_reset(drv->s);
      rc = run_segment_step(s, &sp, drv->s, drv->c, &ws->sys, t, tb, &h, y, f, a, ytry, yerr, ftry, atry, NULL);
    }
    if (rc == HD_OK && weigh && k + 1 < nseg && note_breakpoint(s, tb, tb, y, a, 0) != HD_OK)
      rc = failed(r, HD_ENOMEM, "out of memory");
    t = tb;
  }
  if (rc == HD_OK && sp.next < ns)
    rc = fail(r, "internal error: samples missing at t = %.9g s", sim_sample_time(&sp, sp.next));
  if (rc == HD_OK && weigh && sim_weigh_samples(c, r, ws->steps, ws->brk, s->n_brk) != HD_OK)
    rc = fail(r, "the weighting filters could not be discretised over %.9g s", sp.dt);
  r->n_rhs = s->n_rhs;
  r->n_jac = s->n_jac;
  r->n_accel = s->n_accel;
  return rc;
}

hd_status hd_simulate(const hd_case *c, hd_result *r)
{
  hd_result_init(r);
  hd_workspace *ws = hd_workspace_new();
  if (ws == NULL)
    return failed(r, HD_ENOMEM, "out of memory");
  hd_status st = hd_simulate_ws(c, ws, r);
  hd_workspace_free(ws);
  return st;
}

void hd_result_free(hd_result *r)
{
  free(r->event_down);
  free(r->event_first);
  free(r->event_below);
  free(r->t);
  free(r->u);
  free(r->out);
  free(r->x);
  free(r->chan);
  memset(r, 0, sizeof *r);
}
