/*
** tests/unit/variants.c: the *_bilinear_off functions of every built-in
** model that has them (gen/cgen.lua's variants where each bilinear law is
** at ratio 1) give the bits of rhs, state_accel and outputs there, at
** random states, inputs and input rates; a case picks them only then
** (hd_model_bilinear_off), and at another ratio they are not the same
** functions (so the comparison can fail).
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "humpdyn/sim.h"
#include "registry.h"
#include "tap.h"

static double uniform(double lo, double hi) { return lo + (hi - lo) * rand() / (double)RAND_MAX; }

/* Random positions, rates, inputs and their first two rates. */
static void random_point(const hd_model_type *T, double *x, double *u, double *ud, double *udd)
{
  int n = T->n_dof;
  for (int i = 0; i < n; i++)
    x[i] = uniform(-0.1, 0.1), x[n + i] = uniform(-2, 2);
  for (int j = 0; j < T->n_input; j++)
    u[j] = uniform(-0.05, 0.1), ud[j] = uniform(-1, 1), udd[j] = uniform(-20, 20);
}

/* Whether the variants give the general functions' bits at `trials`
   random points (counts the points where some value differs). */
static int differing_points(const hd_model *m, int trials)
{
  const hd_model_type *T = m->type;
  int n = 2 * T->n_dof, bad = 0;
  double *buf = calloc((size_t)(8 * n + 3 * T->n_input + 2 * T->n_output + 3), sizeof *buf);
  double *x = buf, *f1 = x + n, *f2 = f1 + n, *a1 = f2 + n, *a2 = a1 + n;
  double *u = a2 + n, *ud = u + T->n_input + 1, *udd = ud + T->n_input + 1, *y1 = udd + T->n_input + 1;
  double *y2 = y1 + T->n_output;
  for (int k = 0; k < trials; k++) {
    random_point(T, x, u, ud, udd);
    T->rhs(x, u, ud, m->w, f1);
    T->rhs_bilinear_off(x, u, ud, m->w, f2);
    T->state_accel(x, u, ud, udd, m->w, f1, a1);
    T->state_accel_bilinear_off(x, u, ud, udd, m->w, f1, a2);
    int same = memcmp(f1, f2, (size_t)n * sizeof *f1) == 0 && memcmp(a1, a2, (size_t)n * sizeof *a1) == 0;
    if (T->outputs_bilinear_off != NULL) {
      T->outputs(x, u, ud, m->w, y1);
      T->outputs_bilinear_off(x, u, ud, m->w, y2);
      same &= memcmp(y1, y2, (size_t)T->n_output * sizeof *y1) == 0;
    }
    bad += !same;
  }
  free(buf);
  return bad;
}

static int param_index(const hd_model_type *T, const char *name)
{
  for (int i = 0; i < T->n_param; i++)
    if (strcmp(T->param_names[i], name) == 0)
      return i;
  return -1;
}

int main(void)
{
  int with = 0;
  srand(7);
  for (const hd_model_type *const *tp = hd_builtin_models; *tp != NULL; tp++) {
    const hd_model_type *T = *tp;
    if (T->rhs_bilinear_off == NULL)
      continue;
    hd_model m;
    if (hd_model_init(&m, T, NULL, NULL) != HD_OK) {
      tap_ok(0, "%s prepares at its defaults", T->name);
      continue;
    }
    if (hd_model_bilinear_off(&m)) {
      with++;
      int bad = differing_points(&m, 2000);
      tap_ok(bad == 0, "%s: the bilinear-off variants give rhs's, state_accel's and outputs' bits at 2000 random points (%d differ)",
             T->name, bad);
    } else {
      /* (a diagnostic, not a check: the beta = 0.6 checks below cover this path) */
      printf("# %s: a bilinear law is not at ratio 1 at the defaults, its cases run the general functions\n", T->name);
    }
    hd_model_free(&m);
  }
  tap_ok(with >= 3, "%d built-in models run the bilinear-off variants at their defaults", with);

  /* at beta_k = 0.6 the variant is another function, and a case does not pick it */
  extern const hd_model_type hd_model_full_car_8dof;
  const hd_model_type *T = &hd_model_full_car_8dof;
  double p[256];
  int ib = param_index(T, "beta_k");
  tap_ok(ib >= 0 && T->n_param <= 256, "full_car_8dof has beta_k");
  if (ib >= 0 && T->n_param <= 256) {
    memcpy(p, T->param_defaults, (size_t)T->n_param * sizeof *p);
    p[ib] = 0.6;
    hd_model m;
    tap_ok(hd_model_init(&m, T, p, NULL) == HD_OK, "full_car_8dof prepares at beta_k = 0.6");
    tap_ok(!hd_model_bilinear_off(&m), "at beta_k = 0.6 its cases run the general functions");
    int bad = differing_points(&m, 2000);
    tap_ok(bad > 200, "and there the variants differ from them (at %d of 2000 random points)", bad);
    hd_model_free(&m);
  }
  return tap_done();
}
