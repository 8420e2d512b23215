/*
** src/optimize.c: bounded minimisation by ask and tell
** (include/humpdyn/optimize.h): a coarse design, then GSL's nmsimplex2
** from the best design points, each run replayed from its first simplex
** whenever it advances.
*/
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "humpdyn/optimize.h"
#include "grow.h"

typedef struct eval {
  int phase, start, run;
  int asked, told;
  double f;      /* as told */
  double f_eff;  /* finite: f, else DBL_MAX */
} eval;

enum { START_RUNNING, START_DONE };

typedef struct start {
  int state;
  int converged;     /* the last run ended by its size test */
  int reason;        /* how it ended: hd_opt_end */
  int runs;          /* runs begun */
  long *tape;        /* this run's evaluations in the order GSL asks for them */
  size_t tape_n, tape_cap;
  double *u0;        /* this run's first corner (u) */
  double *step;      /* first step (u), the same for every run */
  long origin;       /* the evaluation at u0 (design point or the last run's best) */
  double last_best;  /* best value at the end of the previous run */
  long best_id;
  long evals;
  gsl_multimin_fminimizer *m;
} start;

struct hd_opt {
  hd_opt_spec spec;
  double *lo, *hi;
  int n;
  eval *evals;
  double *u;      /* per evaluation, n values: its mapped coordinates */
  double *x;      /* per evaluation, n values: its point */
  long n_eval;
  size_t cap_evals, cap_u, cap_x; /* capacities of evals, u and x (hd_grow) */
  long n_design;
  double cell;    /* design cell width in the unit cube */
  int phase;      /* 0 design, 1 simplex, 2 done */
  int state;
  start *starts;
  int n_start;
  gsl_vector *work_u, *work_step;
  char message[256];
};

/* ----------------------------------------------------------- helpers */

void hd_opt_spec_default(hd_opt_spec *s, int n)
{
  memset(s, 0, sizeof *s);
  s->n = n;
  s->design = n <= 2 ? HD_OPT_GRID : HD_OPT_LHS;
  s->grid = 5;
  s->samples = 10 * (n > 0 ? n : 1);
  s->starts = 3;
  s->seed = 1;
  s->step = 0.5;
  s->xtol = 1e-7;
  s->ftol = 1e-9;
  s->restarts = 1;
  s->max_evals = 0;
}

static void fail(hd_opt *o, const char *msg)
{
  o->state = HD_OPT_FAILED;
  o->phase = 2;
  snprintf(o->message, sizeof o->message, "%s", msg);
}

/* x from u by the sine map, clamped against rounding. */
static void map_point(const hd_opt *o, const double *u, double *x)
{
  for (int i = 0; i < o->n; i++) {
    double t = 0.5 * (1.0 + sin(u[i]));
    double v = o->lo[i] + (o->hi[i] - o->lo[i]) * t;
    x[i] = v < o->lo[i] ? o->lo[i] : v > o->hi[i] ? o->hi[i] : v;
  }
}

/* A new evaluation record; its coordinates are filled by the caller.
   Returns the id or -1 when out of memory. */
static long new_eval(hd_opt *o, int phase, int start_k, int run)
{
  size_t need = (size_t)o->n_eval + 1;
  eval *ev = hd_grow(o->evals, &o->cap_evals, need, sizeof *ev);
  if (ev == NULL)
    return -1;
  o->evals = ev;
  double *u = hd_grow(o->u, &o->cap_u, need * (size_t)o->n, sizeof *u);
  if (u == NULL)
    return -1;
  o->u = u;
  double *x = hd_grow(o->x, &o->cap_x, need * (size_t)o->n, sizeof *x);
  if (x == NULL)
    return -1;
  o->x = x;
  long id = o->n_eval++;
  eval *e = &o->evals[id];
  memset(e, 0, sizeof *e);
  e->phase = phase;
  e->start = start_k;
  e->run = run;
  e->f = e->f_eff = NAN;
  return id;
}

static int budget_left(const hd_opt *o)
{
  return o->spec.max_evals <= 0 || o->n_eval < o->spec.max_evals;
}

static int tape_push(start *s, long id)
{
  long *t = hd_grow(s->tape, &s->tape_cap, s->tape_n + 1, sizeof *t);
  if (t == NULL)
    return -1;
  s->tape = t;
  s->tape[s->tape_n++] = id;
  return 0;
}

/* ------------------------------------------------------------ design */

/* The design points: a grid at the cells' centres (first parameter
   slowest) or a Latin hypercube (one point per stratum of every axis,
   uniform within it). */
static int make_design(hd_opt *o)
{
  int n = o->n;
  long count;
  double *t;
  if (o->spec.design == HD_OPT_GRID) {
    count = 1;
    for (int i = 0; i < n; i++)
      count *= o->spec.grid;
    t = malloc((size_t)count * n * sizeof *t);
    if (t == NULL)
      return -1;
    for (long k = 0; k < count; k++) {
      long r = k;
      for (int i = n - 1; i >= 0; i--) {
        t[k * n + i] = ((double)(r % o->spec.grid) + 0.5) / o->spec.grid;
        r /= o->spec.grid;
      }
    }
    o->cell = 1.0 / o->spec.grid;
  } else {
    count = o->spec.samples;
    t = malloc((size_t)count * n * sizeof *t);
    size_t *perm = malloc((size_t)count * sizeof *perm);
    gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
    if (t == NULL || perm == NULL || rng == NULL) {
      free(t);
      free(perm);
      if (rng != NULL)
        gsl_rng_free(rng);
      return -1;
    }
    gsl_rng_set(rng, o->spec.seed);
    for (int i = 0; i < n; i++) {
      for (long k = 0; k < count; k++)
        perm[k] = (size_t)k;
      gsl_ran_shuffle(rng, perm, (size_t)count, sizeof *perm);
      for (long k = 0; k < count; k++)
        t[k * n + i] = ((double)perm[k] + gsl_rng_uniform(rng)) / (double)count;
    }
    free(perm);
    gsl_rng_free(rng);
    o->cell = 1.0 / ceil(pow((double)count, 1.0 / n) - 1e-9);
  }
  for (long k = 0; k < count; k++) {
    long id = new_eval(o, 0, -1, 0);
    if (id < 0) {
      free(t);
      return -1;
    }
    for (int i = 0; i < n; i++) {
      double ti = t[k * n + i];
      o->u[id * n + i] = asin(2.0 * ti - 1.0);
      double v = o->lo[i] + (o->hi[i] - o->lo[i]) * ti;
      o->x[id * n + i] = v > o->hi[i] ? o->hi[i] : v;
    }
  }
  free(t);
  o->n_design = count;
  return 0;
}

/* ------------------------------------------------------------ simplex */

typedef struct replay {
  hd_opt *o;
  int k;          /* the start */
  size_t cursor;  /* next tape entry */
  int stop;       /* 1 after a point GSL asks for has no value yet */
  int mismatch;   /* the replay asked for another point than recorded */
  int no_memory;
  int no_budget;
} replay;

/* The objective GSL calls during a replay: the next recorded value, or
   (past the end of the tape) a new evaluation; from the first point with
   no value on, NaN (the rest of that iteration is discarded). */
static double replay_f(const gsl_vector *u, void *params)
{
  replay *r = params;
  hd_opt *o = r->o;
  start *s = &o->starts[r->k];
  int n = o->n;
  if (r->stop)
    return NAN;
  if (r->cursor < s->tape_n) {
    long id = s->tape[r->cursor++];
    const double *ue = o->u + id * n;
    for (int i = 0; i < n; i++) {
      if (gsl_vector_get(u, (size_t)i) != ue[i]) {
        r->mismatch = 1;
        r->stop = 1;
        return NAN;
      }
    }
    if (!o->evals[id].told) {
      r->stop = 1;
      return NAN;
    }
    return o->evals[id].f_eff;
  }
  r->stop = 1;
  if (!budget_left(o)) {
    r->no_budget = 1;
    return NAN;
  }
  long id = new_eval(o, 1, r->k, s->runs - 1);
  if (id < 0 || tape_push(s, id) != 0) {
    r->no_memory = 1;
    return NAN;
  }
  for (int i = 0; i < n; i++)
    o->u[id * n + i] = gsl_vector_get(u, (size_t)i);
  map_point(o, o->u + id * n, o->x + id * n);
  s->evals++;
  return NAN;
}

/* Begin a run of start k at evaluation `origin`: its first simplex is the
   origin and origin + step_i e_i, computed as nmsimplex2's set does, so
   the n + 1 points are asked at once.  Returns 0, -1 (memory), 1 (no budget). */
static int begin_run(hd_opt *o, int k, long origin)
{
  start *s = &o->starts[k];
  int n = o->n;
  s->tape_n = 0;
  s->origin = origin;
  memcpy(s->u0, o->u + origin * n, (size_t)n * sizeof(double));
  s->runs++;
  if (tape_push(s, origin) != 0)
    return -1;
  for (int i = 0; i < n; i++) {
    if (!budget_left(o))
      return 1;
    long id = new_eval(o, 1, k, s->runs - 1);
    if (id < 0 || tape_push(s, id) != 0)
      return -1;
    memcpy(o->u + id * n, s->u0, (size_t)n * sizeof(double));
    o->u[id * n + i] = s->u0[i] + s->step[i];
    map_point(o, o->u + id * n, o->x + id * n);
    s->evals++;
  }
  return 0;
}

static void end_start(hd_opt *o, int k, int reason)
{
  start *s = &o->starts[k];
  s->state = START_DONE;
  s->reason = reason;
  s->converged = reason == HD_OPT_END_CONVERGED;
}

/* The best told evaluation on start k's tape. */
static long tape_best(const hd_opt *o, const start *s)
{
  long best = -1;
  for (size_t j = 0; j < s->tape_n; j++) {
    long id = s->tape[j];
    if (o->evals[id].told && (best < 0 || o->evals[id].f_eff < o->evals[best].f_eff))
      best = id;
  }
  return best;
}

/* Replay start k's run with every value told so far: it either asks for
   a new point (appended to the tape), or its run converges (then a restart
   or the end), or it stops for want of budget or memory. */
static void advance(hd_opt *o, int k)
{
  start *s = &o->starts[k];
  int n = o->n;
  replay r;
  memset(&r, 0, sizeof r);
  r.o = o;
  r.k = k;
  gsl_multimin_function fn = {replay_f, (size_t)n, &r};
  for (int i = 0; i < n; i++) {
    gsl_vector_set(o->work_u, (size_t)i, s->u0[i]);
    gsl_vector_set(o->work_step, (size_t)i, s->step[i]);
  }
  int converged = 0;
  gsl_multimin_fminimizer_set(s->m, &fn, o->work_u, o->work_step);
  if (!r.stop) {
    for (;;) {
      if (gsl_multimin_test_size(gsl_multimin_fminimizer_size(s->m), o->spec.xtol) == GSL_SUCCESS) {
        converged = 1;
        break;
      }
      int status = gsl_multimin_fminimizer_iterate(s->m);
      if (r.stop)
        break;
      if (status != GSL_SUCCESS) /* cannot happen with finite values; end the run */
        break;
    }
  }
  if (r.mismatch) {
    fail(o, "optimiser: a simplex replay did not reproduce its points (internal error)");
    return;
  }
  if (r.no_memory) {
    fail(o, "optimiser: out of memory");
    return;
  }
  long best = tape_best(o, s);
  if (best >= 0 && (s->best_id < 0 || o->evals[best].f_eff < o->evals[s->best_id].f_eff))
    s->best_id = best;
  if (r.no_budget) {
    end_start(o, k, HD_OPT_END_BUDGET);
    return;
  }
  if (r.stop)
    return; /* waiting for the value of the point just asked */
  /* the run ended (converged, or GSL could not go on): restart or stop */
  double f = o->evals[s->best_id].f_eff;
  int gained = s->runs == 1 || s->last_best - f > o->spec.ftol * (1.0 + fabs(f));
  if (!converged) {
    end_start(o, k, HD_OPT_END_STALLED);
    return;
  }
  if (!gained || s->runs > o->spec.restarts) {
    end_start(o, k, HD_OPT_END_CONVERGED);
    return;
  }
  s->last_best = f;
  int rc = begin_run(o, k, s->best_id);
  if (rc < 0)
    fail(o, "optimiser: out of memory");
  else if (rc > 0)
    end_start(o, k, HD_OPT_END_BUDGET);
}

/* The starts: the best design points, each at least half a cell (in the
   unit cube, per axis) from those already chosen. */
static int choose_starts(hd_opt *o)
{
  int n = o->n;
  long nd = o->n_design;
  long *order = malloc((size_t)(nd > 0 ? nd : 1) * sizeof *order);
  if (order == NULL)
    return -1;
  for (long k = 0; k < nd; k++)
    order[k] = k;
  /* insertion sort by value, ties by id: small designs, stable */
  for (long a = 1; a < nd; a++) {
    long v = order[a], b = a;
    while (b > 0 && o->evals[order[b - 1]].f_eff > o->evals[v].f_eff) {
      order[b] = order[b - 1];
      b--;
    }
    order[b] = v;
  }
  int want = o->spec.starts;
  o->starts = calloc((size_t)(want > 0 ? want : 1), sizeof *o->starts);
  if (o->starts == NULL) {
    free(order);
    return -1;
  }
  for (long a = 0; a < nd && o->n_start < want; a++) {
    long id = order[a];
    int far = 1;
    for (int j = 0; j < o->n_start && far; j++) {
      long c = o->starts[j].origin;
      double d = 0.0;
      for (int i = 0; i < n; i++) {
        double ti = (o->x[id * n + i] - o->lo[i]) / (o->hi[i] - o->lo[i]);
        double tc = (o->x[c * n + i] - o->lo[i]) / (o->hi[i] - o->lo[i]);
        d = fmax(d, fabs(ti - tc));
      }
      far = d >= 0.5 * o->cell - 1e-12;
    }
    if (!far)
      continue;
    start *s = &o->starts[o->n_start];
    s->state = START_RUNNING;
    s->best_id = id;
    s->origin = id;
    s->u0 = malloc((size_t)n * sizeof(double));
    s->step = malloc((size_t)n * sizeof(double));
    s->m = gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, (size_t)n);
    o->n_start++;
    if (s->u0 == NULL || s->step == NULL || s->m == NULL) {
      free(order);
      return -1;
    }
    /* the first step: `step` design cells towards the middle of each axis */
    for (int i = 0; i < n; i++) {
      double t = 0.5 * (1.0 + sin(o->u[id * n + i]));
      double dt = o->spec.step * o->cell;
      double t1 = t < 0.5 ? fmin(1.0, t + dt) : fmax(0.0, t - dt);
      s->step[i] = asin(2.0 * t1 - 1.0) - o->u[id * n + i];
      if (s->step[i] == 0.0)
        s->step[i] = 0.1;
    }
  }
  free(order);
  for (int k = 0; k < o->n_start; k++) {
    int rc = begin_run(o, k, o->starts[k].origin);
    if (rc < 0)
      return -1;
    if (rc > 0)
      end_start(o, k, HD_OPT_END_BUDGET);
  }
  return 0;
}

/* --------------------------------------------------------------- API */

hd_status hd_opt_new(const hd_opt_spec *spec, hd_opt **out, char *err, size_t errlen)
{
  hd_opt *o;
  *out = NULL;
  if (spec->n < 1) {
    snprintf(err, errlen, "an optimisation needs at least one parameter");
    return HD_EINPUT;
  }
  for (int i = 0; i < spec->n; i++) {
    if (!isfinite(spec->lo[i]) || !isfinite(spec->hi[i]) || !(spec->lo[i] < spec->hi[i])) {
      snprintf(err, errlen, "parameter %d: the bounds must be finite with lo < hi, got [%g, %g]", i + 1,
               spec->lo[i], spec->hi[i]);
      return HD_EINPUT;
    }
  }
  if (spec->design == HD_OPT_GRID) {
    double count = pow((double)spec->grid, (double)spec->n);
    if (spec->grid < 1 || count > 1e6) {
      snprintf(err, errlen, "the grid needs 1 or more points per axis and at most 1e6 points in all (%d^%d)",
               spec->grid, spec->n);
      return HD_EINPUT;
    }
  } else if (spec->design == HD_OPT_LHS) {
    if (spec->samples < 1 || spec->samples > 1000000) {
      snprintf(err, errlen, "the Latin hypercube needs 1 to 1e6 samples, got %d", spec->samples);
      return HD_EINPUT;
    }
  } else {
    snprintf(err, errlen, "unknown design %d", spec->design);
    return HD_EINPUT;
  }
  if (spec->starts < 0 || spec->restarts < 0 || !(spec->step > 0.0) || !(spec->xtol > 0.0) ||
      !(spec->ftol >= 0.0) || spec->max_evals < 0) {
    snprintf(err, errlen, "starts, restarts and max_evals must not be negative, step and xtol must be positive");
    return HD_EINPUT;
  }
  o = calloc(1, sizeof *o);
  if (o == NULL) {
    snprintf(err, errlen, "out of memory");
    return HD_ENOMEM;
  }
  o->spec = *spec;
  o->n = spec->n;
  o->lo = malloc((size_t)o->n * sizeof(double));
  o->hi = malloc((size_t)o->n * sizeof(double));
  o->work_u = gsl_vector_alloc((size_t)o->n);
  o->work_step = gsl_vector_alloc((size_t)o->n);
  if (o->lo == NULL || o->hi == NULL || o->work_u == NULL || o->work_step == NULL) {
    hd_opt_free(o);
    snprintf(err, errlen, "out of memory");
    return HD_ENOMEM;
  }
  memcpy(o->lo, spec->lo, (size_t)o->n * sizeof(double));
  memcpy(o->hi, spec->hi, (size_t)o->n * sizeof(double));
  o->spec.lo = o->lo;
  o->spec.hi = o->hi;
  o->state = HD_OPT_RUNNING;
  if (make_design(o) != 0) {
    hd_opt_free(o);
    snprintf(err, errlen, "out of memory");
    return HD_ENOMEM;
  }
  *out = o;
  return HD_OK;
}

void hd_opt_free(hd_opt *o)
{
  if (o == NULL)
    return;
  for (int k = 0; k < o->n_start; k++) {
    free(o->starts[k].tape);
    free(o->starts[k].u0);
    free(o->starts[k].step);
    if (o->starts[k].m != NULL)
      gsl_multimin_fminimizer_free(o->starts[k].m);
  }
  free(o->starts);
  free(o->evals);
  free(o->u);
  free(o->x);
  free(o->lo);
  free(o->hi);
  if (o->work_u != NULL)
    gsl_vector_free(o->work_u);
  if (o->work_step != NULL)
    gsl_vector_free(o->work_step);
  free(o);
}

/* Every evaluation on start k's tape has its value. */
static int tape_told(const hd_opt *o, const start *s)
{
  for (size_t j = 0; j < s->tape_n; j++)
    if (!o->evals[s->tape[j]].told)
      return 0;
  return 1;
}

/* Move the optimisation on as far as the values told allow. */
static void progress(hd_opt *o)
{
  if (o->phase == 0) {
    for (long id = 0; id < o->n_design; id++)
      if (!o->evals[id].told)
        return;
    o->phase = 1;
    if (o->spec.max_evals > 0 && o->n_eval >= o->spec.max_evals) {
      o->phase = 2;
      o->state = HD_OPT_BUDGET;
      return;
    }
    if (choose_starts(o) != 0) {
      fail(o, "optimiser: out of memory");
      return;
    }
  }
  if (o->phase != 1)
    return;
  int running = 0, budget = 0;
  for (int k = 0; k < o->n_start && o->phase == 1; k++) {
    start *s = &o->starts[k];
    if (s->state == START_RUNNING && tape_told(o, s))
      advance(o, k);
  }
  if (o->phase != 1)
    return;
  for (int k = 0; k < o->n_start; k++) {
    if (o->starts[k].state == START_RUNNING)
      running = 1;
    else if (o->starts[k].reason == HD_OPT_END_BUDGET)
      budget = 1;
  }
  if (!running) {
    o->phase = 2;
    o->state = budget ? HD_OPT_BUDGET : HD_OPT_CONVERGED;
  }
}

size_t hd_opt_ask(hd_opt *o, long *ids, size_t cap)
{
  /* the replays feed GSL NaN to stop it: its error handler must not abort */
  gsl_error_handler_t *old = gsl_set_error_handler_off();
  progress(o);
  gsl_set_error_handler(old);
  size_t got = 0;
  for (long id = 0; id < o->n_eval && got < cap; id++) {
    if (!o->evals[id].asked) {
      o->evals[id].asked = 1;
      ids[got++] = id;
    }
  }
  return got;
}

int hd_opt_dimension(const hd_opt *o) { return o->n; }

/* An ask creates the design's points at most once (made by hd_opt_new)
   and then, per start, at most one new run's simplex (n + 1 points). */
long hd_opt_ask_bound(const hd_opt *o)
{
  long per = (long)(o->spec.starts > 0 ? o->spec.starts : 1) * (o->n + 1);
  return per + 1;
}

const double *hd_opt_point(const hd_opt *o, long id)
{
  if (id < 0 || id >= o->n_eval)
    return NULL;
  return o->x + id * o->n;
}

hd_status hd_opt_tell(hd_opt *o, long id, double f)
{
  if (id < 0 || id >= o->n_eval || o->evals[id].told || !o->evals[id].asked)
    return HD_EINPUT;
  eval *e = &o->evals[id];
  e->told = 1;
  e->f = f;
  e->f_eff = isfinite(f) ? f : DBL_MAX;
  return HD_OK;
}

int hd_opt_done(const hd_opt *o) { return o->phase == 2; }
int hd_opt_state_of(const hd_opt *o) { return o->state; }
const char *hd_opt_message(const hd_opt *o) { return o->message; }
long hd_opt_evaluations(const hd_opt *o) { return o->n_eval; }

long hd_opt_best(const hd_opt *o, double *f)
{
  long best = -1;
  for (long id = 0; id < o->n_eval; id++)
    if (o->evals[id].told && (best < 0 || o->evals[id].f_eff < o->evals[best].f_eff))
      best = id;
  if (f != NULL)
    *f = best >= 0 ? o->evals[best].f : NAN;
  return best;
}

hd_status hd_opt_eval_info(const hd_opt *o, long id, int *phase, int *start_k, int *run)
{
  if (id < 0 || id >= o->n_eval)
    return HD_EINPUT;
  *phase = o->evals[id].phase;
  *start_k = o->evals[id].start;
  *run = o->evals[id].run;
  return HD_OK;
}

int hd_opt_starts(const hd_opt *o) { return o->n_start; }

hd_status hd_opt_start_info(const hd_opt *o, int k, int *end, long *best_id, int *runs, long *evals)
{
  if (k < 0 || k >= o->n_start)
    return HD_EINPUT;
  *end = o->starts[k].state == START_RUNNING ? HD_OPT_END_RUNNING : o->starts[k].reason;
  *best_id = o->starts[k].best_id;
  *runs = o->starts[k].runs;
  *evals = o->starts[k].evals;
  return HD_OK;
}
