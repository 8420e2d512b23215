/*
** include/humpdyn/optimize.h: bounded minimisation driven by ask and tell.
**
** The caller owns the objective: it asks for points, evaluates them however
** it likes (a study runs each point's cases on the pool, all the points of
** a batch in one run) and tells the values back.  The method:
**
**  1. a coarse design of the box: a full grid of k points per axis at the
**     centres of its cells, or a Latin hypercube of m points drawn with
**     GSL's MT19937 generator from the seed; all of it is one batch;
**  2. from the `starts` best design points (each at least half a design
**     cell from the others), Nelder-Mead simplex runs (GSL multimin
**     nmsimplex2) in lockstep: each asks for its next point, so a batch
**     holds one point per running start (the first simplex of a run, n + 1
**     points, is one batch);
**  3. each run ends when the simplex's size (GSL's: the r.m.s. distance of
**     its corners from their centre) falls below xtol; a start then
**     restarts from its best point with its first step, until a restart
**     gains less than ftol (1 + |f|) or `restarts` restarts were made.
**
** Bounds: each parameter runs over an unbounded coordinate u through the
** sine map x = lo + (hi - lo) (1 + sin u) / 2, so every point asked lies in
** [lo, hi] (a bound itself is reached at u = +-pi/2, where the map is
** stationary; Box's transformation, as in D'Errico's fminsearchbnd).
** Sizes and xtol are in u (radians).
**
** The simplex loop is GSL's, unchanged: the caller cannot be called back
** from inside gsl_multimin_fminimizer_iterate, so every advance of a run
** replays it from its first simplex with the values told so far (the same
** arithmetic gives the same points, bit for bit, which is checked) until
** GSL asks for a point not evaluated yet; that point is the one asked.  A
** replay costs microseconds per evaluation told; the objective's cost is
** what counts.  Results depend on the seed and the values only, never on
** how the caller batches its work.
**
** A value that is not finite (NaN, an objective that failed) is taken as
** the worst possible value (DBL_MAX): the simplex moves away from it.
*/
#ifndef HUMPDYN_OPTIMIZE_H
#define HUMPDYN_OPTIMIZE_H

#include <stddef.h>

#include "humpdyn/status.h"

typedef enum hd_opt_design { HD_OPT_GRID, HD_OPT_LHS } hd_opt_design;

typedef struct hd_opt_spec {
  int n;               /* parameters, >= 1 */
  const double *lo;    /* n lower bounds */
  const double *hi;    /* n upper bounds, hi > lo */
  int design;          /* hd_opt_design */
  int grid;            /* HD_OPT_GRID: points per axis (>= 1) */
  int samples;         /* HD_OPT_LHS: points (>= 1) */
  int starts;          /* simplex starts (>= 0; at most the design points) */
  unsigned long seed;  /* of the Latin hypercube */
  double step;         /* first step of a start, in design cells (> 0, default 0.5) */
  double xtol;         /* simplex size that ends a run (radians of u, default 1e-7) */
  double ftol;         /* relative gain that ends a start's restarts (default 1e-9) */
  int restarts;        /* restarts per start (default 1) */
  long max_evals;      /* evaluations in all (design included); 0: no limit */
} hd_opt_spec;

/* Defaults for n parameters (bounds unset): a grid of 5 per axis for n <= 2,
   else a Latin hypercube of 10 n points; 3 starts. */
void hd_opt_spec_default(hd_opt_spec *s, int n);

typedef struct hd_opt hd_opt;

/* A new optimiser into *out: HD_OK, or HD_EINPUT (bad bounds, sizes) or
   HD_ENOMEM with a message in err and *out NULL.  The spec's arrays are
   copied. */
hd_status hd_opt_new(const hd_opt_spec *spec, hd_opt **out, char *err, size_t errlen);
void hd_opt_free(hd_opt *o);

/* The evaluations wanted now: writes up to cap ids (0, 1, ... in the order
   asked) and returns how many; each is asked once.  0 with hd_opt_done()
   false means every point asked is still to be told. */
size_t hd_opt_ask(hd_opt *o, long *ids, size_t cap);

/* The parameters, and how many evaluations one ask may create at most
   (the caller's ids array needs hd_opt_evaluations() + this). */
int hd_opt_dimension(const hd_opt *o);
long hd_opt_ask_bound(const hd_opt *o);

/* The point of evaluation id (n values, in [lo, hi]), or NULL. */
const double *hd_opt_point(const hd_opt *o, long id);

/* The value of evaluation id; HD_OK, or HD_EINPUT (an id not asked, or
   told twice). */
hd_status hd_opt_tell(hd_opt *o, long id, double f);

/* Overall state. */
typedef enum hd_opt_state {
  HD_OPT_RUNNING,
  HD_OPT_CONVERGED,    /* every start ended (by its size test, or stalled) */
  HD_OPT_BUDGET,       /* max_evals reached first */
  HD_OPT_FAILED        /* a replay did not reproduce its points (a bug) or no memory */
} hd_opt_state;

int hd_opt_done(const hd_opt *o);
int hd_opt_state_of(const hd_opt *o);
const char *hd_opt_message(const hd_opt *o);

/* Evaluations created so far (asked or about to be). */
long hd_opt_evaluations(const hd_opt *o);

/* The best value told and its evaluation (-1 when none is told). */
long hd_opt_best(const hd_opt *o, double *f);

/* What evaluation id was: phase 0 design, 1 simplex; the start (0-based,
   -1 for the design) and the run within it (0 the first, then restarts).
   Returns HD_OK, or HD_EINPUT for an unknown id. */
hd_status hd_opt_eval_info(const hd_opt *o, long id, int *phase, int *start, int *run);

/* How a start ended. */
typedef enum hd_opt_end {
  HD_OPT_END_RUNNING,
  HD_OPT_END_CONVERGED, /* its last run met xtol (and a restart gained less than ftol, or none was left) */
  HD_OPT_END_BUDGET,    /* max_evals reached */
  HD_OPT_END_STALLED    /* GSL's iteration could not go on (not seen with finite values) */
} hd_opt_end;

/* Starts: how many, and per start how it ended (hd_opt_end), its best
   evaluation, its runs and the evaluations it asked for. */
int hd_opt_starts(const hd_opt *o);
hd_status hd_opt_start_info(const hd_opt *o, int k, int *end, long *best_id, int *runs, long *evals);

#endif
