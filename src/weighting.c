/*
** src/weighting.c: frequency weightings as state-space filters
** (include/humpdyn/weighting.h).
**
** Each stage is a second-order section H(s) = (b2 s^2 + b1 s + b0) /
** (s^2 + a1 s + a0) realised with scaled states (z1 = a0 x1, z2 = w0 x2,
** w0 = sqrt(a0)), so every state has the magnitude of the signal and the
** integrator's absolute tolerance means the same thing for all of them;
** the sections are connected in series.
*/
#include <complex.h>
#include <math.h>
#include <string.h>

#include "humpdyn/weighting.h"

#define TWO_PI 6.283185307179586
#define SQRT1_2 0.70710678118654752440

typedef struct params {
  const char *name;
  double f1, Q1, f2, Q2, f3, f4, Q4, f5, Q5, f6, Q6, K;
} params;

/* ISO 8041 Table 3 (and ISO 2631-1 Annex A); INFINITY removes a stage part */
static const params table[] = {
  {"Wk", 0.4, SQRT1_2, 100, SQRT1_2, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1},
  {"Wd", 0.4, SQRT1_2, 100, SQRT1_2, 2.0, 2.0, 0.63, INFINITY, 1, INFINITY, 1, 1},
  {"Wc", 0.4, SQRT1_2, 100, SQRT1_2, 8.0, 8.0, 0.63, INFINITY, 1, INFINITY, 1, 1},
  {"We", 0.4, SQRT1_2, 100, SQRT1_2, 1.0, 1.0, 0.63, INFINITY, 1, INFINITY, 1, 1},
  {"Wj", 0.4, SQRT1_2, 100, SQRT1_2, INFINITY, INFINITY, 1, 3.75, 0.91, 5.32, 0.91, 1},
  {"Wf", 0.08, SQRT1_2, 0.63, SQRT1_2, INFINITY, 0.25, 0.86, 0.0625, 0.80, 0.10, 0.80, 1},
  {"Wb", 0.4, SQRT1_2, 100, SQRT1_2, 16, 16, 0.55, 2.5, 0.9, 4.0, 0.95, 1.024},
  {"Wm", 0.79432823472428149, SQRT1_2, 100, SQRT1_2, 5.6841051104248979, 5.6841051104248979, 0.5, INFINITY, 1,
   INFINITY, 1, 1},
};

const char *const hd_weighting_names[] = {"Wb", "Wc", "Wd", "We", "Wf", "Wj", "Wk", "Wm", "ISO2631-5", NULL};

/* Append a section (b2 s^2 + b1 s + b0)/(s^2 + a1 s + a0) in series. */
static void add_section(hd_filter *f, double b2, double b1, double b0, double a1, double a0)
{
  int n = f->order, N = HD_WEIGHTING_MAX_ORDER;
  double w0 = sqrt(a0);
  /* the section's input is the filter's output so far: C x + D a */
  double cin[HD_WEIGHTING_MAX_ORDER];
  memcpy(cin, f->C, sizeof cin);
  double din = f->D;
  int i1 = n, i2 = n + 1;
  /* z1' = w0 z2 ; z2' = -w0 z1 - a1 z2 + w0 (C x + D a) */
  f->A[i1 * N + i2] = w0;
  f->A[i2 * N + i1] = -w0;
  f->A[i2 * N + i2] = -a1;
  for (int j = 0; j < n; j++)
    f->A[i2 * N + j] = w0 * cin[j];
  f->B[i1] = 0.0;
  f->B[i2] = w0 * din;
  /* y = (b0/a0 - b2) z1 + (b1 - b2 a1)/w0 z2 + b2 (C x + D a) */
  for (int j = 0; j < n; j++)
    f->C[j] = b2 * cin[j];
  f->C[i1] = b0 / a0 - b2;
  f->C[i2] = (b1 - b2 * a1) / w0;
  f->D = b2 * din;
  f->order = n + 2;
  double *sec = f->sec[f->n_sections++];
  sec[0] = b2, sec[1] = b1, sec[2] = b0, sec[3] = a1, sec[4] = a0;
}

static void scale(hd_filter *f, double k)
{
  for (int j = 0; j < f->order; j++)
    f->C[j] *= k;
  f->D *= k;
  f->gain *= k;
}

/* A weighting from its row of parameters (ISO 2631-1 Annex A, ISO 8041):
   the band-limiting high- and low-pass, the a-v transition where f4 is
   finite, the upward step where f5 is, and the gain K. */
static void iso_filter(const params *p, hd_filter *f)
{
  double w1 = TWO_PI * p->f1, w2 = TWO_PI * p->f2;
  add_section(f, 1, 0, 0, w1 / p->Q1, w1 * w1);  /* high-pass */
  add_section(f, 0, 0, w2 * w2, w2 / p->Q2, w2 * w2); /* low-pass */
  if (isfinite(p->f4)) {                       /* a-v transition */
    double w4 = TWO_PI * p->f4;
    double b1 = isfinite(p->f3) ? w4 * w4 / (TWO_PI * p->f3) : 0.0;
    add_section(f, 0, b1, w4 * w4, w4 / p->Q4, w4 * w4);
  }
  if (isfinite(p->f5)) {                       /* upward step, gain 1 at high frequency */
    double w5 = TWO_PI * p->f5, w6 = TWO_PI * p->f6;
    add_section(f, 1, w5 / p->Q5, w5 * w5, w6 / p->Q6, w6 * w6);
  }
  scale(f, p->K);
}

/* ISO 2631-5:2018 clause 5.2: H = (1 + 2 z1 s/w1 + (s/w1)^2) / prod_k (1 + 2 zk s/wk + (s/wk)^2) */
static void spine_filter(hd_filter *f)
{
  static const double zero[2] = {34, 0.35};
  static const double poles[6][2] = {{31, 0.21}, {230, 0.88}, {260, 0.80}, {320, 0.40}, {380, 0.75}, {420, 0.65}};
  for (int k = 0; k < 6; k++) {
    double w = poles[k][0], z = poles[k][1];
    if (k == 0) {
      double g = (w * w) / (zero[0] * zero[0]);
      add_section(f, g, g * 2 * zero[1] * zero[0], w * w, 2 * z * w, w * w);
    } else {
      add_section(f, 0, 0, w * w, 2 * z * w, w * w);
    }
  }
}

hd_status hd_weighting_filter(const char *name, hd_filter *f)
{
  memset(f, 0, sizeof *f);
  f->D = 1.0; /* the identity, before any section */
  f->gain = 1.0;
  if (strcmp(name, "ISO2631-5") == 0) {
    f->name = "ISO2631-5";
    spine_filter(f);
    return HD_OK;
  }
  for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
    if (strcmp(name, table[i].name) == 0) {
      f->name = table[i].name;
      iso_filter(&table[i], f);
      return HD_OK;
    }
  return HD_EINPUT;
}

void hd_weighting_response(const hd_filter *f, double hz, double *gain, double *phase)
{
  int n = f->order, N = HD_WEIGHTING_MAX_ORDER;
  double complex M[HD_WEIGHTING_MAX_ORDER][HD_WEIGHTING_MAX_ORDER + 1];
  double complex s = I * TWO_PI * hz;
  /* (s I - A) x = B, Gaussian elimination with partial pivoting */
  for (int i = 0; i < n; i++) {
    for (int j = 0; j < n; j++)
      M[i][j] = (i == j ? s : 0.0) - f->A[i * N + j];
    M[i][n] = f->B[i];
  }
  for (int c = 0; c < n; c++) {
    int p = c;
    for (int r = c + 1; r < n; r++)
      if (cabs(M[r][c]) > cabs(M[p][c]))
        p = r;
    if (p != c)
      for (int j = 0; j <= n; j++) {
        double complex t = M[c][j];
        M[c][j] = M[p][j];
        M[p][j] = t;
      }
    for (int r = c + 1; r < n; r++) {
      double complex q = M[r][c] / M[c][c];
      for (int j = c; j <= n; j++)
        M[r][j] -= q * M[c][j];
    }
  }
  double complex x[HD_WEIGHTING_MAX_ORDER];
  for (int i = n - 1; i >= 0; i--) {
    double complex t = M[i][n];
    for (int j = i + 1; j < n; j++)
      t -= M[i][j] * x[j];
    x[i] = t / M[i][i];
  }
  double complex h = f->D;
  for (int i = 0; i < n; i++)
    h += f->C[i] * x[i];
  *gain = cabs(h);
  *phase = carg(h);
}
