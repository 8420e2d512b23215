/*
** tests/unit/optimize.c: the ask-and-tell optimiser against known minima:
** a bounded quadratic (inside the box, and beyond a bound so the optimum
** is on it), Rosenbrock's function on [-2, 2] x [-1, 3] to 1e-3, a
** function that is NaN over part of the box; reproducibility for a seed
** and independence from the batching; the budget; bad bounds.
*/
#include <float.h>
#include <stdlib.h>
#include <string.h>

#include "humpdyn/optimize.h"
#include "tap.h"

typedef double (*objective)(const double *x, int n);

static double quad_inside(const double *x, int n)
{
  double s = 0.0;
  for (int i = 0; i < n; i++) {
    double d = x[i] - (0.3 + 0.1 * i);
    s += (1.0 + i) * d * d;
  }
  return 1.5 + s;
}

/* minimum at (2.5, -1) beyond the box [0, 2] x [-0.5, 1]: on the corner (2, -0.5) */
static double quad_beyond(const double *x, int n)
{
  (void)n;
  return (x[0] - 2.5) * (x[0] - 2.5) + 3.0 * (x[1] + 1.0) * (x[1] + 1.0);
}

static double rosenbrock(const double *x, int n)
{
  (void)n;
  double a = 1.0 - x[0], b = x[1] - x[0] * x[0];
  return a * a + 100.0 * b * b;
}

/* NaN on x0 > 0.6 (an objective that fails there); minimum at (0.25, 0.5) */
static double partly_nan(const double *x, int n)
{
  (void)n;
  if (x[0] > 0.6)
    return NAN;
  return (x[0] - 0.25) * (x[0] - 0.25) + (x[1] - 0.5) * (x[1] - 0.5);
}

typedef struct run_out {
  long evals;
  long best;
  double f;
  double x[4];
  int state;
  size_t largest_batch; /* of simplex points (after the design) */
  double *trace; /* every point asked, in order (evals x n) */
} run_out;

/* Drive an optimiser to the end; each ask's points are told back in the
   order given, or (shuffle) in reverse, at most `batch` per round. */
static int drive(hd_opt_spec *spec, objective f, size_t batch, int reverse, run_out *out)
{
  char err[256];
  hd_opt *o;
  hd_opt_new(spec, &o, err, sizeof err);
  if (o == NULL)
    return -1;
  memset(out, 0, sizeof *out);
  size_t cap = 4096;
  out->trace = malloc(cap * 4 * sizeof(double));
  long ids[4096];
  int n = spec->n;
  for (int round = 0; round < 100000 && !hd_opt_done(o); round++) {
    size_t k = hd_opt_ask(o, ids, batch);
    if (k == 0)
      break;
    size_t simplex = 0;
    for (size_t j = 0; j < k; j++) {
      int phase, st, run;
      hd_opt_eval_info(o, ids[j], &phase, &st, &run);
      simplex += phase == 1;
    }
    if (simplex > out->largest_batch)
      out->largest_batch = simplex;
    for (size_t j = 0; j < k; j++) {
      size_t jj = reverse ? k - 1 - j : j;
      const double *x = hd_opt_point(o, ids[jj]);
      if ((size_t)ids[jj] < cap)
        memcpy(out->trace + ids[jj] * n, x, (size_t)n * sizeof(double));
      hd_opt_tell(o, ids[jj], f(x, n));
    }
  }
  out->evals = hd_opt_evaluations(o);
  out->best = hd_opt_best(o, &out->f);
  memcpy(out->x, hd_opt_point(o, out->best), (size_t)n * sizeof(double));
  out->state = hd_opt_state_of(o);
  hd_opt_free(o);
  return 0;
}

static void test_quadratic(void)
{
  double lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  hd_opt_spec s;
  hd_opt_spec_default(&s, 3);
  s.lo = lo;
  s.hi = hi;
  s.max_evals = 5000;
  run_out r;
  tap_ok(drive(&s, quad_inside, 4096, 0, &r) == 0, "quadratic in 3 parameters: the optimiser runs");
  tap_ok(r.state == HD_OPT_CONVERGED, "quadratic: converged (state %d, %ld evaluations)", r.state, r.evals);
  for (int i = 0; i < 3; i++)
    tap_near(r.x[i], 0.3 + 0.1 * i, 1e-5, "quadratic: the minimiser, to 1e-5");
  tap_near(r.f, 1.5, 1e-9, "quadratic: the minimum value");
  free(r.trace);

  double lo2[2] = {0, -0.5}, hi2[2] = {2, 1};
  hd_opt_spec_default(&s, 2);
  s.lo = lo2;
  s.hi = hi2;
  s.max_evals = 5000;
  drive(&s, quad_beyond, 4096, 0, &r);
  tap_near(r.x[0], 2.0, 1e-6, "a minimum beyond the box: x0 on its upper bound");
  tap_near(r.x[1], -0.5, 1e-6, "a minimum beyond the box: x1 on its lower bound");
  tap_ok(r.x[0] <= 2.0 && r.x[1] >= -0.5, "every point stays in the box (the best: %.17g, %.17g)", r.x[0], r.x[1]);
  int inside = 1;
  for (long i = 0; i < r.evals && i < 4096; i++)
    if (r.trace[2 * i] < 0 || r.trace[2 * i] > 2 || r.trace[2 * i + 1] < -0.5 || r.trace[2 * i + 1] > 1)
      inside = 0;
  tap_ok(inside, "all %ld points asked lie within the bounds", r.evals);
  free(r.trace);
}

static void test_rosenbrock(void)
{
  double lo[2] = {-2, -1}, hi[2] = {2, 3};
  hd_opt_spec s;
  hd_opt_spec_default(&s, 2);
  s.lo = lo;
  s.hi = hi;
  s.max_evals = 20000;
  run_out r;
  drive(&s, rosenbrock, 4096, 0, &r);
  tap_ok(fabs(r.x[0] - 1) < 1e-3 && fabs(r.x[1] - 1) < 1e-3,
         "Rosenbrock on [-2, 2] x [-1, 3]: the minimiser (1, 1) to 1e-3 (got %.9f, %.9f, f = %.3g, %ld evaluations)",
         r.x[0], r.x[1], r.f, r.evals);
  tap_ok(r.f < 1e-8, "Rosenbrock: f at the best point below 1e-8 (%.3g)", r.f);
  /* the three starts' first simplices (3 x 2 new corners) come as one batch */
  tap_ok(r.largest_batch == 6, "the simplex starts run in lockstep: their first simplices are one batch of %zu points",
         r.largest_batch);
  free(r.trace);

  /* a Latin hypercube design instead of the grid, two seeds */
  s.design = HD_OPT_LHS;
  s.samples = 20;
  s.seed = 7;
  run_out a, b, c, d;
  drive(&s, rosenbrock, 4096, 0, &a);
  drive(&s, rosenbrock, 1, 1, &b);
  s.seed = 8;
  drive(&s, rosenbrock, 4096, 0, &c);
  tap_ok(fabs(a.x[0] - 1) < 1e-3 && fabs(a.x[1] - 1) < 1e-3, "Rosenbrock from a Latin hypercube: (1, 1) to 1e-3");
  tap_ok(a.evals == b.evals && memcmp(a.trace, b.trace, (size_t)(a.evals < 4096 ? a.evals : 4096) * 2 * sizeof(double)) == 0,
         "the same seed gives the same points, bit for bit, told one at a time in reverse or all at once (%ld, %ld)",
         a.evals, b.evals);
  tap_ok(memcmp(a.trace, c.trace, 20 * 2 * sizeof(double)) != 0, "another seed gives another design");
  s.seed = 7;
  drive(&s, rosenbrock, 4096, 0, &d);
  tap_ok(a.evals == d.evals && a.f == d.f, "a second run with the same seed: the same result");
  free(a.trace);
  free(b.trace);
  free(c.trace);
  free(d.trace);
}

static void test_nan_and_budget(void)
{
  double lo[2] = {0, 0}, hi[2] = {1, 1};
  hd_opt_spec s;
  hd_opt_spec_default(&s, 2);
  s.lo = lo;
  s.hi = hi;
  s.max_evals = 5000;
  run_out r;
  drive(&s, partly_nan, 4096, 0, &r);
  tap_ok(fabs(r.x[0] - 0.25) < 1e-5 && fabs(r.x[1] - 0.5) < 1e-5,
         "NaN over part of the box: the minimum elsewhere is found (%.6f, %.6f)", r.x[0], r.x[1]);
  free(r.trace);

  s.max_evals = 40;
  drive(&s, rosenbrock, 4096, 0, &r);
  tap_ok(r.state == HD_OPT_BUDGET && r.evals <= 40, "the budget stops it (state %d, %ld evaluations)", r.state, r.evals);
  free(r.trace);

  /* no starts: the grid alone (a brute-force search) */
  s.max_evals = 0;
  s.starts = 0;
  s.grid = 11;
  drive(&s, quad_beyond, 4096, 0, &r);
  tap_ok(r.evals == 121 && r.state == HD_OPT_CONVERGED, "starts = 0: the grid alone, 121 points");
  free(r.trace);
}

static void test_bad_input(void)
{
  char err[256];
  double lo[2] = {0, 1}, hi[2] = {1, 1};
  hd_opt_spec s;
  hd_opt_spec_default(&s, 2);
  s.lo = lo;
  s.hi = hi;
  hd_opt *o;
  hd_status st = hd_opt_new(&s, &o, err, sizeof err);
  tap_ok(st == HD_EINPUT && o == NULL && strstr(err, "parameter 2") != NULL && strstr(err, "lo < hi") != NULL,
         "lo >= hi is refused, naming the parameter: %s", err);
  hi[1] = 2;
  lo[0] = NAN;
  st = hd_opt_new(&s, &o, err, sizeof err);
  tap_ok(st == HD_EINPUT && o == NULL && strstr(err, "parameter 1") != NULL, "a NaN bound is refused: %s", err);
  lo[0] = 0;
  s.grid = 0;
  st = hd_opt_new(&s, &o, err, sizeof err);
  tap_ok(st == HD_EINPUT && o == NULL, "a grid of 0 points is refused: %s", err);
  s.grid = 3;
  tap_ok(hd_opt_new(&s, &o, err, sizeof err) == HD_OK && o != NULL, "a 3 x 3 grid is made");
  long ids[16];
  size_t k = hd_opt_ask(o, ids, 16);
  tap_ok(k == 9, "a 3 x 3 grid is asked in one batch");
  tap_ok(hd_opt_tell(o, 99, 1.0) == HD_EINPUT, "telling an unknown evaluation is refused");
  hd_opt_tell(o, ids[0], 1.0);
  tap_ok(hd_opt_tell(o, ids[0], 1.0) == HD_EINPUT, "telling an evaluation twice is refused");
  tap_ok(hd_opt_ask(o, ids, 16) == 0 && !hd_opt_done(o), "nothing more is asked while the design is incomplete");
  hd_opt_free(o);
}

int main(void)
{
  test_quadratic();
  test_rosenbrock();
  test_nan_and_budget();
  test_bad_input();
  return tap_done();
}
