/*
** src/engine_matrix.c: the matrix engine (include/humpdyn/engine.h).
**
** The work vector holds, after three sizes n, m, o: A = -M^-1 K,
** B = -M^-1 C, G = M^-1 Bk, H = M^-1 Bc (M^-1 by Cholesky, once), then the
** output maps and the input positions.  The right-hand side is the dense
** products; it is deliberately plain, as the reference for generated code.
*/
#include <stdio.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "humpdyn/engine.h"

/* offsets into w */
typedef struct layout {
  int n, m, o;
  size_t A, B, G, H, Oq, Ov, Oa, Ou, Oud, ix, iy, size;
} layout;

/* Where each block lives in the work vector (after the three sizes n, m,
   o): A = -M^-1 K, B = -M^-1 C, G = M^-1 Bk, H = M^-1 Bc, the output
   rows and the input positions. */
static layout make_layout(int n, int m, int o)
{
  layout L;
  size_t nn = (size_t)n * n, nm = (size_t)n * m, on = (size_t)o * n, om = (size_t)o * m;
  L.n = n;
  L.m = m;
  L.o = o;
  L.A = 3;
  L.B = L.A + nn;
  L.G = L.B + nn;
  L.H = L.G + nm;
  L.Oq = L.H + nm;
  L.Ov = L.Oq + on;
  L.Oa = L.Ov + on;
  L.Ou = L.Oa + on;
  L.Oud = L.Ou + om;
  L.ix = L.Oud + om; /* the "parameters": m, then the input positions x, y */
  L.iy = L.ix + 1 + (size_t)m;
  L.size = L.iy + (size_t)m;
  return L;
}

static layout layout_of(const double *w)
{
  return make_layout((int)w[0], (int)w[1], (int)w[2]);
}

/* qddot from the state and inputs */
static void accel(const layout *L, const double *w, const double *x, const double *u, const double *ud, double *a)
{
  int n = L->n, m = L->m;
  const double *q = x, *v = x + n;
  for (int i = 0; i < n; i++) {
    double s = 0.0;
    for (int j = 0; j < n; j++)
      s += w[L->A + (size_t)i * n + j] * q[j] + w[L->B + (size_t)i * n + j] * v[j];
    for (int j = 0; j < m; j++)
      s += w[L->G + (size_t)i * m + j] * u[j] + w[L->H + (size_t)i * m + j] * ud[j];
    a[i] = s;
  }
}

static void matrix_rhs(const double *x, const double *u, const double *ud, const double *w, double *dxdt)
{
  layout L = layout_of(w);
  memcpy(dxdt, x + L.n, (size_t)L.n * sizeof(double));
  accel(&L, w, x, u, ud, dxdt + L.n);
}

/* The exact Jacobian of the first-order form [qdot; A q + B qdot + G u +
   H ud], and df/dt through the inputs' rates (G ud + H udd). */
static void matrix_jacobian(const double *x, const double *u, const double *ud, const double *udd,
                            const double *w, double *dfdx, double *dfdt)
{
  layout L = layout_of(w);
  int n = L.n, m = L.m, N = 2 * n;
  (void)x;
  (void)u;
  memset(dfdx, 0, (size_t)N * N * sizeof(double));
  for (int i = 0; i < n; i++) {
    dfdx[(size_t)i * N + n + i] = 1.0;
    for (int j = 0; j < n; j++) {
      dfdx[(size_t)(n + i) * N + j] = w[L.A + (size_t)i * n + j];
      dfdx[(size_t)(n + i) * N + n + j] = w[L.B + (size_t)i * n + j];
    }
    double s = 0.0;
    for (int j = 0; j < m; j++)
      s += w[L.G + (size_t)i * m + j] * ud[j] + w[L.H + (size_t)i * m + j] * udd[j];
    dfdt[i] = 0.0;
    dfdt[n + i] = s;
  }
}

/* xdd = [a, A v + B a + G ud + H udd] with a = f's second half */
static void matrix_state_accel(const double *x, const double *u, const double *ud, const double *udd,
                               const double *w, const double *f, double *xdd)
{
  layout L = layout_of(w);
  int n = L.n, m = L.m;
  (void)u;
  memcpy(xdd, f + n, (size_t)n * sizeof(double));
  for (int i = 0; i < n; i++) {
    double s = 0.0;
    for (int j = 0; j < n; j++)
      s += w[L.A + (size_t)i * n + j] * x[n + j] + w[L.B + (size_t)i * n + j] * f[n + j];
    for (int j = 0; j < m; j++)
      s += w[L.G + (size_t)i * m + j] * ud[j] + w[L.H + (size_t)i * m + j] * udd[j];
    xdd[n + i] = s;
  }
}

/* Outputs as rows over q, qdot, qddot and the inputs; the accelerations
   come from accel() into a stack or heap buffer. */
static void matrix_outputs(const double *x, const double *u, const double *ud, const double *w, double *y)
{
  layout L = layout_of(w);
  int n = L.n, m = L.m;
  double a[256];
  double *acc = n <= 256 ? a : malloc((size_t)n * sizeof(double));
  if (acc == NULL) { /* out of memory: outputs the run's finite check will refuse */
    for (int k = 0; k < L.o; k++)
      y[k] = NAN;
    return;
  }
  accel(&L, w, x, u, ud, acc);
  for (int k = 0; k < L.o; k++) {
    double s = 0.0;
    for (int j = 0; j < n; j++)
      s += w[L.Oq + (size_t)k * n + j] * x[j] + w[L.Ov + (size_t)k * n + j] * x[n + j] +
           w[L.Oa + (size_t)k * n + j] * acc[j];
    for (int j = 0; j < m; j++)
      s += w[L.Ou + (size_t)k * m + j] * u[j] + w[L.Oud + (size_t)k * m + j] * ud[j];
    y[k] = s;
  }
  if (acc != a)
    free(acc);
}

/* The matrix engine's parameter vector is [m, x_1..x_m, y_1..y_m]. */
static void matrix_geometry(const double *p, double *x, double *y)
{
  int m = (int)p[0];
  memcpy(x, p + 1, (size_t)m * sizeof(double));
  memcpy(y, p + 1 + m, (size_t)m * sizeof(double));
}

/* Strings and arrays a descriptor owns. */
typedef struct owned {
  hd_model_type t;
  double *work;
  char **strings;
  size_t nstrings;
} owned;

static const char *keep(owned *o, const char *s)
{
  char *c = malloc(strlen(s != NULL ? s : "") + 1);
  if (c == NULL)
    return NULL;
  strcpy(c, s != NULL ? s : "");
  o->strings[o->nstrings++] = c;
  return c;
}

static const char *const *keep_list(owned *o, const char *const *list, int n)
{
  const char **out = calloc((size_t)(n > 0 ? n : 1), sizeof *out);
  if (out == NULL)
    return NULL;
  o->strings[o->nstrings++] = (char *)out;
  for (int i = 0; i < n; i++)
    out[i] = keep(o, list != NULL ? list[i] : "");
  return out;
}

hd_model_type *hd_matrix_model_new(const hd_matrix_spec *sp, char *err, size_t errlen)
{
  int n = sp->n, m = sp->m, o = sp->o;
  layout L = make_layout(n, m, o);
  owned *ow = calloc(1, sizeof *ow);
  gsl_matrix *Mi = NULL;
  if (ow == NULL)
    goto oom;
  ow->strings = calloc((size_t)(8 + 2 * (n + m + 2 * o)), sizeof(char *));
  ow->work = calloc(L.size, sizeof(double));
  Mi = gsl_matrix_alloc((size_t)n, (size_t)n);
  if (ow->strings == NULL || ow->work == NULL || Mi == NULL)
    goto oom;
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++)
      gsl_matrix_set(Mi, (size_t)i, (size_t)j, sp->M[(size_t)i * n + j]);
  if (gsl_linalg_cholesky_decomp1(Mi) != GSL_SUCCESS || gsl_linalg_cholesky_invert(Mi) != GSL_SUCCESS) {
    snprintf(err, errlen, "matrix engine: the mass matrix is not positive definite");
    gsl_matrix_free(Mi);
    hd_matrix_model_free(&ow->t);
    return NULL;
  }
  double *w = ow->work;
  w[0] = n;
  w[1] = m;
  w[2] = o;
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++) {
      double a = 0.0, b = 0.0;
      for (int k = 0; k < n; k++) {
        double mik = gsl_matrix_get(Mi, (size_t)i, (size_t)k);
        a -= mik * sp->K[(size_t)k * n + j];
        b -= mik * sp->C[(size_t)k * n + j];
      }
      w[L.A + (size_t)i * n + j] = a;
      w[L.B + (size_t)i * n + j] = b;
    }
    for (int j = 0; j < m; j++) {
      double g = 0.0, h = 0.0;
      for (int k = 0; k < n; k++) {
        double mik = gsl_matrix_get(Mi, (size_t)i, (size_t)k);
        g += mik * sp->Bk[(size_t)k * m + j];
        h += mik * sp->Bc[(size_t)k * m + j];
      }
      w[L.G + (size_t)i * m + j] = g;
      w[L.H + (size_t)i * m + j] = h;
    }
  }
  gsl_matrix_free(Mi);
  memcpy(w + L.Oq, sp->Oq, (size_t)o * n * sizeof(double));
  memcpy(w + L.Ov, sp->Ov, (size_t)o * n * sizeof(double));
  memcpy(w + L.Oa, sp->Oa, (size_t)o * n * sizeof(double));
  memcpy(w + L.Ou, sp->Ou, (size_t)o * m * sizeof(double));
  memcpy(w + L.Oud, sp->Oud, (size_t)o * m * sizeof(double));
  w[L.ix] = m;
  memcpy(w + L.ix + 1, sp->input_x, (size_t)m * sizeof(double));
  memcpy(w + L.iy, sp->input_y, (size_t)m * sizeof(double));

  hd_model_type *t = &ow->t;
  t->abi = HD_MODEL_ABI;
  t->name = keep(ow, sp->name);
  t->title = t->name;
  t->source = "matrix engine";
  t->hash = "";
  t->n_dof = n;
  t->n_input = m;
  t->n_param = 1 + 2 * m;
  t->param_defaults = w + L.ix;
  t->n_output = o;
  t->n_work = (int)L.size;
  t->dof_names = keep_list(ow, sp->dof_names, n);
  t->input_names = keep_list(ow, sp->input_names, m);
  t->output_names = keep_list(ow, sp->output_names, o);
  t->output_units = keep_list(ow, sp->output_units, o);
  t->work_init = ow->work;
  t->input_geometry = matrix_geometry;
  t->rhs = matrix_rhs;
  t->jacobian = matrix_jacobian;
  t->state_accel = matrix_state_accel;
  t->outputs = matrix_outputs;
  return t;
oom:
  snprintf(err, errlen, "matrix engine: out of memory");
  if (Mi != NULL)
    gsl_matrix_free(Mi);
  if (ow != NULL)
    hd_matrix_model_free(&ow->t);
  return NULL;
}

void hd_matrix_model_free(hd_model_type *t)
{
  owned *ow = (owned *)t; /* t is the first member */
  if (ow == NULL)
    return;
  for (size_t i = 0; ow->strings != NULL && i < ow->nstrings; i++)
    free(ow->strings[i]);
  free(ow->strings);
  free(ow->work);
  free(ow);
}

