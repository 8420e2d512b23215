/*
** src/channels.c: the channels' states appended to the model's
** (include/humpdyn/sim.h, hd_channel): a weighting filter's states driven
** by the channel's acceleration, and the quadratures of the weighted
** signal (the integrals of a_w^2 and a_w^4, and the exponential running
** mean of a_w^2), with their rows of the Jacobian and their second
** derivatives, so the integrator treats them exactly like the model
** (solver.channel_states = 1, the reference); and, by default, the same
** signals computed on the samples after the integration, exactly for the
** cubic through the samples' accelerations and jerks (sim_weigh_samples:
** the model alone is integrated, with its own step sizes).
*/
#include <string.h>

#include "sim_impl.h"

#define RUNNING_TAU 1.0 /* s: ISO 2631-1 MTVV, exponential running r.m.s. */

int sim_channel_states(const hd_channel *ch)
{
  return (ch->filter != NULL ? ch->filter->order : 0) + (ch->quadratures ? 3 : 0);
}

/* The channel's input from the derivative of the model state. */
double sim_channel_input(const sim_channels *cs, const hd_channel *ch, const double *f)
{
  double a = 0.0;
  for (int i = 0; i < cs->n_dof; i++)
    a += ch->coef[i] * f[cs->n_dof + i];
  return a;
}

/* Weighted value: C x_f + D a (a itself without a filter). */
double sim_channel_weighted(const hd_channel *ch, const double *xf, double a)
{
  const hd_filter *F = ch->filter;
  if (F == NULL)
    return a;
  double y = F->D * a;
  for (int i = 0; i < F->order; i++)
    y += F->C[i] * xf[i];
  return y;
}

/* d/dt of the channel states (y: the whole state, f: its derivative with
   the model's part filled in). */
void sim_channel_rhs(const sim_channels *cs, const double *y, double *f)
{
  for (int c = 0; c < cs->n; c++) {
    const hd_channel *ch = &cs->ch[c];
    const hd_filter *F = ch->filter;
    int at = cs->at[c], m = F != NULL ? F->order : 0;
    double a = sim_channel_input(cs, ch, f);
    for (int i = 0; i < m; i++) {
      double v = F->B[i] * a;
      for (int j = 0; j < m; j++)
        v += F->A[i * HD_WEIGHTING_MAX_ORDER + j] * y[at + j];
      f[at + i] = v;
    }
    if (ch->quadratures) {
      double aw = sim_channel_weighted(ch, y + at, a), a2 = aw * aw;
      f[at + m] = a2;
      f[at + m + 1] = a2 * a2;
      f[at + m + 2] = (a2 - y[at + m + 2]) / RUNNING_TAU;
    }
  }
}

/* Second derivative of the channel states, from the model's part of xdd. */
void sim_channel_accel(const sim_channels *cs, const double *y, const double *f, double *xdd)
{
  for (int c = 0; c < cs->n; c++) {
    const hd_channel *ch = &cs->ch[c];
    const hd_filter *F = ch->filter;
    int at = cs->at[c], m = F != NULL ? F->order : 0;
    double a = sim_channel_input(cs, ch, f), ad = sim_channel_input(cs, ch, xdd);
    for (int i = 0; i < m; i++) {
      double v = F->B[i] * ad;
      for (int j = 0; j < m; j++)
        v += F->A[i * HD_WEIGHTING_MAX_ORDER + j] * f[at + j];
      xdd[at + i] = v;
    }
    if (ch->quadratures) {
      double aw = sim_channel_weighted(ch, y + at, a), awd = sim_channel_weighted(ch, f + at, ad);
      xdd[at + m] = 2 * aw * awd;
      xdd[at + m + 1] = 4 * aw * aw * aw * awd;
      xdd[at + m + 2] = (2 * aw * awd - f[at + m + 2]) / RUNNING_TAU;
    }
  }
}

/* The rows of the channel states in the Jacobian (N x N, N = n_state),
   given the model's rows already in place; da/dx over the model's states
   goes through cs->g, sized for the model (no limit on its size). */
void sim_channel_jacobian(const sim_channels *cs, const double *y, const double *f, double *J, double *dfdt)
{
  int N = cs->n_state, nm = cs->n_model, n = cs->n_dof;
  double *g = cs->g;
  for (int c = 0; c < cs->n; c++) {
    const hd_channel *ch = &cs->ch[c];
    const hd_filter *F = ch->filter;
    int at = cs->at[c], m = F != NULL ? F->order : 0;
    /* da/dx over the model's states, and da/dt */
    double at_dt = 0.0;
    for (int j = 0; j < nm; j++) {
      double v = 0.0;
      for (int i = 0; i < n; i++)
        v += ch->coef[i] * J[(size_t)(n + i) * N + j];
      g[j] = v;
    }
    for (int i = 0; i < n; i++)
      at_dt += ch->coef[i] * dfdt[n + i];
    for (int i = 0; i < m; i++) {
      for (int j = 0; j < nm; j++)
        J[(size_t)(at + i) * N + j] = F->B[i] * g[j];
      for (int j = 0; j < m; j++)
        J[(size_t)(at + i) * N + at + j] = F->A[i * HD_WEIGHTING_MAX_ORDER + j];
      dfdt[at + i] = F->B[i] * at_dt;
    }
    if (ch->quadratures) {
      double a = sim_channel_input(cs, ch, f), aw = sim_channel_weighted(ch, y + at, a);
      double d = F != NULL ? F->D : 1.0;
      double k2 = 2 * aw, k4 = 4 * aw * aw * aw;
      int q = at + m;
      for (int j = 0; j < nm; j++) {
        double daw = d * g[j];
        J[(size_t)q * N + j] = k2 * daw;
        J[(size_t)(q + 1) * N + j] = k4 * daw;
        J[(size_t)(q + 2) * N + j] = k2 * daw / RUNNING_TAU;
      }
      for (int j = 0; j < m; j++) {
        double daw = F->C[j];
        J[(size_t)q * N + at + j] = k2 * daw;
        J[(size_t)(q + 1) * N + at + j] = k4 * daw;
        J[(size_t)(q + 2) * N + at + j] = k2 * daw / RUNNING_TAU;
      }
      J[(size_t)(q + 2) * N + q + 2] = -1.0 / RUNNING_TAU;
      dfdt[q] = k2 * d * at_dt;
      dfdt[q + 1] = k4 * d * at_dt;
      dfdt[q + 2] = k2 * d * at_dt / RUNNING_TAU;
    }
  }
}

/* ------------------------------------------- weighting on the samples */

/* The input of a channel's filter is its acceleration a, with its jerk j,
   known at every sample and on both sides of every breakpoint of the
   road; between them it is smooth, and taken to be the cubic through (a,
   j) at the two ends.  A sample interval that holds breakpoints is split
   there (the input's derivatives jump at a piece boundary, and a cubic
   across it would smooth the kink out).  Over each piece the filter is
   solved exactly (src/discretise.c), in modal form: z' = p z + a per mode,
   four modes at a time in one 4-double vector (GCC's vector extension: one
   AVX2 operation, or two SSE2 ones in the baseline kernels; the modes are
   independent, and the sums over them run in a fixed order, so the
   numbers do not depend on the machine).  The quadratures of y^2 and
   y^4 are exact for the cubics through their values and derivatives (the
   trapezoid with its end corrections), the running mean of y^2 the
   one-pole filter solved the same way. */
typedef double v2d __attribute__((vector_size(16)));
typedef double v4d __attribute__((vector_size(32)));

enum { MAXQ = HD_WEIGHTING_MAX_ORDER / 4 };
/* four modes per vector, read straight from hd_filter_step's arrays */
_Static_assert(HD_WEIGHTING_MAX_ORDER % 4 == 0, "the modes come in fours");

/* Four modes from p (a macro, not a function: a 32-byte vector passed by
   value would change the baseline ABI). */
#define LOAD4(dst, p) memcpy(&(dst), (p), sizeof(v4d))

/* A filter's modes over one interval: z <- E z + W0 a0 + W1 j0 + W2 a1 +
   W3 j1, four modes per vector (nq of them; modes past n_modes are null:
   hd_filter_step holds zeros there). */
typedef struct mode_weights {
  int nq;
  v4d Er[MAXQ], Ei[MAXQ], Wr[4][MAXQ], Wi[4][MAXQ];
} mode_weights;

/* A channel's filter in modal form, its state and output weights; np =
   the pairs of modes its output sums over (an odd count ends on a null
   mode). */
typedef struct modal_filter {
  const hd_filter_step *fs;
  int nq, np;
  v4d gr[MAXQ], gi[MAXQ], hr[MAXQ], hi[MAXQ];
  v4d zr[MAXQ], zi[MAXQ];
  mode_weights dt; /* over the sample interval */
} modal_filter;

static void weights_of_step(const hd_filter_step *fs, mode_weights *w)
{
  w->nq = (fs->n_modes + 3) / 4;
  for (int q = 0; q < w->nq; q++) {
    LOAD4(w->Er[q], fs->Er + 4 * q), LOAD4(w->Ei[q], fs->Ei + 4 * q);
    for (int k = 0; k < 4; k++)
      LOAD4(w->Wr[k][q], fs->Wr[k] + 4 * q), LOAD4(w->Wi[k][q], fs->Wi[k] + 4 * q);
  }
}

/* The weights over an interval h other than the sample interval. */
static void weights_over(const hd_filter_step *fs, double h, mode_weights *w)
{
  double E[4 * MAXQ][2] = {{0}}, W[4 * MAXQ][4][2] = {{{0}}};
  for (int i = 0; i < fs->n_modes; i++)
    hd_mode_weights(fs->pr[i], fs->pi[i], h, E[i], W[i]);
  w->nq = (fs->n_modes + 3) / 4;
  for (int q = 0; q < w->nq; q++) {
    const int m = 4 * q;
    w->Er[q] = (v4d){E[m][0], E[m + 1][0], E[m + 2][0], E[m + 3][0]};
    w->Ei[q] = (v4d){E[m][1], E[m + 1][1], E[m + 2][1], E[m + 3][1]};
    for (int k = 0; k < 4; k++) {
      w->Wr[k][q] = (v4d){W[m][k][0], W[m + 1][k][0], W[m + 2][k][0], W[m + 3][k][0]};
      w->Wi[k][q] = (v4d){W[m][k][1], W[m + 1][k][1], W[m + 2][k][1], W[m + 3][k][1]};
    }
  }
}

/* A modal filter at rest: its pole pairs and residues loaded four modes
   per vector, its states zero, and the weights of one sample interval. */
static HD_KERNEL void modal_init(modal_filter *mf, const hd_filter_step *fs)
{
  mf->fs = fs;
  mf->nq = (fs->n_modes + 3) / 4, mf->np = (fs->n_modes + 1) / 2;
  for (int q = 0; q < mf->nq; q++) {
    LOAD4(mf->gr[q], fs->gr + 4 * q), LOAD4(mf->gi[q], fs->gi + 4 * q);
    LOAD4(mf->hr[q], fs->hr + 4 * q), LOAD4(mf->hi[q], fs->hi_ + 4 * q);
    mf->zr[q] = mf->zi[q] = (v4d){0.0, 0.0, 0.0, 0.0};
  }
  weights_of_step(fs, &mf->dt);
}

/* The lower and the upper pair of modes of a vector (macros, as LOAD4). */
#define LOWER2(x) ((v2d){(x)[0], (x)[1]})
#define UPPER2(x) ((v2d){(x)[2], (x)[3]})

/* y and y' now, for input a and jerk j.  The terms per mode are computed
   four at a time; they are summed as pairs of modes in the order 0-1,
   2-3, 4-5, ... (then the two lanes), the order the numbers were checked
   in, and only over the np pairs (not a quad's null padding). */
static HD_KERNEL void modal_output(const modal_filter *mf, double a, double j, double *y, double *yd)
{
  v2d ys = {0.0, 0.0}, yds = {0.0, 0.0};
  for (int q = 0; q < mf->nq; q++) {
    v4d t = mf->gr[q] * mf->zr[q] - mf->gi[q] * mf->zi[q];
    v4d td = mf->hr[q] * mf->zr[q] - mf->hi[q] * mf->zi[q];
    ys += LOWER2(t), yds += LOWER2(td);
    if (2 * q + 1 < mf->np)
      ys += UPPER2(t), yds += UPPER2(td);
  }
  *y = mf->fs->D * a + (ys[0] + ys[1]);
  *yd = mf->fs->CB * a + mf->fs->D * j + (yds[0] + yds[1]);
}

/* One sample interval of every mode: z <- E z + W (a0, j0, a1, j1), the
   exact response of each first-order mode to the cubic Hermite input
   (value and jerk at both ends), four modes per vector. */
static HD_KERNEL void modal_advance(modal_filter *mf, const mode_weights *w, double a0, double j0, double a1, double j1)
{
  v4d va = {a0, a0, a0, a0}, vj = {j0, j0, j0, j0}, va1 = {a1, a1, a1, a1}, vj1 = {j1, j1, j1, j1};
  for (int q = 0; q < w->nq; q++) {
    v4d fr = w->Wr[0][q] * va + w->Wr[1][q] * vj + w->Wr[2][q] * va1 + w->Wr[3][q] * vj1;
    v4d fi = w->Wi[0][q] * va + w->Wi[1][q] * vj + w->Wi[2][q] * va1 + w->Wi[3][q] * vj1;
    v4d r = w->Er[q] * mf->zr[q] - w->Ei[q] * mf->zi[q] + fr;
    mf->zi[q] = w->Er[q] * mf->zi[q] + w->Ei[q] * mf->zr[q] + fi;
    mf->zr[q] = r;
  }
}

/* A filter with a repeated pole (Wm) in state-space form, x <- Phi x + K
   (a0, j0, a1, j1) over the sample interval (each column over its
   structurally non-zero rows); its intervals are not split at
   breakpoints (the cubic through the samples spans them). */
static void state_advance(const hd_filter_step *fs, double *x, double a0, double j0, double a1, double j1)
{
  int m = fs->order;
  double xn[HD_WEIGHTING_MAX_ORDER];
  for (int i = 0; i < m; i++)
    xn[i] = fs->K[0][i] * a0 + fs->K[1][i] * j0 + fs->K[2][i] * a1 + fs->K[3][i] * j1;
  for (int c = 0; c < m; c++) {
    const double *col = fs->Phi + c * HD_WEIGHTING_MAX_ORDER;
    for (int i = fs->lo[c]; i < fs->hi[c]; i++)
      xn[i] += col[i] * x[c];
  }
  memcpy(x, xn, (size_t)m * sizeof *x);
}

static void state_output(const hd_filter_step *fs, const double *x, double a, double j, double *y, double *yd)
{
  double D = fs != NULL ? fs->D : 1.0, CB = fs != NULL ? fs->CB : 0.0;
  *y = D * a;
  *yd = CB * a + D * j;
  for (int i = 0; fs != NULL && i < fs->order; i++) {
    *y += fs->C[i] * x[i];
    *yd += fs->CA[i] * x[i];
  }
}

/* The quadratures: int y^2, int y^4, and the running mean m' = (y^2 - m) /
   tau, with the one-pole weights over the sample interval (mean_dt). */
typedef struct quadratures {
  double q2, q4, run;
  double g2, g2d, g4, g4d; /* at the interval's start */
  double mE, mW[4];        /* the running mean over the sample interval */
} quadratures;

static HD_KERNEL void quad_start(quadratures *Q, double y, double yd)
{
  Q->g2 = y * y, Q->g2d = 2.0 * y * yd;
  Q->g4 = Q->g2 * Q->g2, Q->g4d = 2.0 * Q->g2 * Q->g2d;
}

/* Over an interval h from the start values to (y, yd) at its end; mean
   weights for h (NULL: the sample interval's). */
static HD_KERNEL void quad_advance(quadratures *Q, double h, double y, double yd, const double *mE, const double *mW)
{
  double g2 = y * y, g2d = 2.0 * y * yd, g4 = g2 * g2, g4d = 2.0 * g2 * g2d;
  double c0 = 0.5 * h, c1 = h * h / 12.0;
  Q->q2 += c0 * (Q->g2 + g2) + c1 * (Q->g2d - g2d);
  Q->q4 += c0 * (Q->g4 + g4) + c1 * (Q->g4d - g4d);
  if (mE == NULL)
    mE = &Q->mE, mW = Q->mW;
  Q->run = *mE * Q->run + (mW[0] * Q->g2 + mW[1] * Q->g2d + mW[2] * g2 + mW[3] * g2d) / RUNNING_TAU;
  Q->g2 = g2, Q->g2d = g2d, Q->g4 = g4, Q->g4d = g4d;
}

static void mean_weights(double h, double *E, double W[4])
{
  double e[2], w[4][2];
  hd_mode_weights(-1.0 / RUNNING_TAU, 0.0, h, e, w);
  *E = e[0];
  for (int k = 0; k < 4; k++)
    W[k] = w[k][0];
}

/* A channel's filter, whichever form it takes: none (y = a), modal, or
   state-space (which spans breakpoints). */
typedef struct chan_filter {
  int kind; /* 0 none, 1 modal, 2 state space */
  const hd_filter_step *fs;
  modal_filter mf;
  double x[HD_WEIGHTING_MAX_ORDER];
} chan_filter;

static HD_KERNEL void chan_output(const chan_filter *cf, double a, double j, double *y, double *yd)
{
  if (cf->kind == 1)
    modal_output(&cf->mf, a, j, y, yd);
  else
    state_output(cf->kind == 2 ? cf->fs : NULL, cf->x, a, j, y, yd);
}

/* Over the sample interval (w NULL) or a part of it (w its weights:
   modal only). */
static HD_KERNEL void chan_advance(chan_filter *cf, const mode_weights *w, double a0, double j0, double a1, double j1)
{
  if (cf->kind == 1)
    modal_advance(&cf->mf, w != NULL ? w : &cf->mf.dt, a0, j0, a1, j1);
  else if (cf->kind == 2)
    state_advance(cf->fs, cf->x, a0, j0, a1, j1);
}

/* A part of a sample interval: its length and the weights over it (the
   modes' for the group's filter, the running mean's where the
   quadratures are kept). */
typedef struct part {
  double h;
  mode_weights w;
  double mE, mW[4];
} part;

static void part_of(part *pt, int kind, int quad, const hd_filter_step *fs, double h)
{
  pt->h = h;
  if (kind == 1)
    weights_over(fs, h, &pt->w);
  if (quad) /* (only the quadratures' running mean reads them) */
    mean_weights(h, &pt->mE, pt->mW);
}

/* From (a0, j0) at the start of a part (NULL: the whole sample interval
   dt) to (a1, j1) at its end: the filter, y and y' at the end, then the
   quadratures. */
static HD_KERNEL void piece(chan_filter *cf, quadratures *Q, int quad, const part *pt, double dt, double a0,
                            double j0, double a1, double j1, double *y, double *yd)
{
  chan_advance(cf, pt != NULL ? &pt->w : NULL, a0, j0, a1, j1);
  chan_output(cf, a1, j1, y, yd);
  if (!quad)
    return;
  if (pt != NULL)
    quad_advance(Q, pt->h, *y, *yd, &pt->mE, pt->mW);
  else
    quad_advance(Q, dt, *y, *yd, NULL, NULL);
}

enum { MAXG = 4 }; /* channels weighed together */

/* Channels idx[0 .. ng-1] (of nc) with the same filter fs over the
   samples; brk: n_brk breakpoints, each [t, then per channel a_left,
   j_left, a_right, j_right].  The weights over the parts of an interval
   split at breakpoints are computed once for the group.  Inlined into one
   instance per kind of filter and quadratures (the modal one is the hot
   loop). */
static HD_KERNEL void weigh_kind(int kind, int quad, int ng, const int *idx, int nc, const hd_filter_step *fs,
                                 double *chan, size_t n, double dt, const double *brk, size_t n_brk)
{
  size_t stride = (size_t)nc * HD_CH_COUNT, rec = 1 + 4 * (size_t)nc, b = 0;
  chan_filter cf[MAXG];
  quadratures Q[MAXG];
  double *v0[MAXG], a0[MAXG], j0[MAXG], y[MAXG], yd[MAXG];
  part pt = {0}; /* (set by part_of before any use) */
  for (int g = 0; g < ng; g++) {
    memset(cf[g].x, 0, sizeof cf[g].x);
    cf[g].fs = fs;
    cf[g].kind = kind;
    if (kind == 1)
      modal_init(&cf[g].mf, fs);
    memset(&Q[g], 0, sizeof Q[g]);
    mean_weights(dt, &Q[g].mE, Q[g].mW);
    v0[g] = chan + (size_t)idx[g] * HD_CH_COUNT;
    a0[g] = v0[g][HD_CH_A], j0[g] = v0[g][HD_CH_Q4];
    chan_output(&cf[g], a0[g], j0[g], &y[g], &yd[g]);
    quad_start(&Q[g], y[g], yd[g]);
  }
  for (size_t k = 0;; k++) {
    /* y and the quadratures' start values (in Q) are those of sample k */
    double t0 = (double)k * dt, t1 = (double)(k + 1) * dt, ts = t0;
    for (int g = 0; g < ng; g++) {
      double *v = v0[g] + k * stride;
      v[HD_CH_AW] = y[g];
      v[HD_CH_Q2] = Q[g].q2, v[HD_CH_Q4] = Q[g].q4, v[HD_CH_M] = Q[g].run; /* zero without quadratures */
    }
    if (k + 1 == n)
      break;
    /* a breakpoint at the sample itself (the sample has its left side):
       the interval starts on its right side */
    for (; b < n_brk && brk[b * rec] <= t0; b++)
      if (brk[b * rec] == t0)
        for (int g = 0; g < ng; g++) {
          const double *p = brk + b * rec + 1 + 4 * idx[g];
          a0[g] = p[2], j0[g] = p[3];
          chan_output(&cf[g], a0[g], j0[g], &y[g], &yd[g]);
          quad_start(&Q[g], y[g], yd[g]);
        }
    /* breakpoints inside the interval (the state-space form spans them) */
    for (; kind != 2 && b < n_brk && brk[b * rec] < t1; b++) {
      double tb = brk[b * rec];
      part_of(&pt, kind, quad, fs, tb - ts);
      for (int g = 0; g < ng; g++) {
        const double *p = brk + b * rec + 1 + 4 * idx[g];
        piece(&cf[g], &Q[g], quad, &pt, dt, a0[g], j0[g], p[0], p[1], &y[g], &yd[g]);
        a0[g] = p[2], j0[g] = p[3];
        chan_output(&cf[g], a0[g], j0[g], &y[g], &yd[g]);
        quad_start(&Q[g], y[g], yd[g]);
      }
      ts = tb;
    }
    if (ts != t0)
      part_of(&pt, kind, quad, fs, t1 - ts);
    for (int g = 0; g < ng; g++) {
      const double *v = v0[g] + (k + 1) * stride;
      double a1 = v[HD_CH_A], j1 = v[HD_CH_Q4];
      piece(&cf[g], &Q[g], quad, ts != t0 ? &pt : NULL, dt, a0[g], j0[g], a1, j1, &y[g], &yd[g]);
      a0[g] = a1, j0[g] = j1;
    }
  }
}

/* Weigh a group of channels that share a filter, by the filter's kind:
   none (the quadratures only), modal (with or without quadratures) or the
   state-space form of a repeated pole. */
static HD_KERNEL void weigh_group(int quad, int ng, const int *idx, int nc, const hd_filter_step *fs, double *chan,
                                  size_t n, double dt, const double *brk, size_t n_brk)
{
  if (fs == NULL || fs->order == 0)
    weigh_kind(0, quad, ng, idx, nc, fs, chan, n, dt, brk, n_brk);
  else if (fs->n_modes > 0 && quad)
    weigh_kind(1, 1, ng, idx, nc, fs, chan, n, dt, brk, n_brk);
  else if (fs->n_modes > 0)
    weigh_kind(1, 0, ng, idx, nc, fs, chan, n, dt, brk, n_brk);
  else
    weigh_kind(2, quad, ng, idx, nc, fs, chan, n, dt, brk, n_brk);
}

#if HD_HAVE_AVX2
HD_TARGET_AVX2 static void weigh_group_avx2(int quad, int ng, const int *idx, int nc, const hd_filter_step *fs,
                                            double *chan, size_t n, double dt, const double *brk, size_t n_brk)
{
  weigh_group(quad, ng, idx, nc, fs, chan, n, dt, brk, n_brk);
}
#endif

/* weigh_group by the vector kernels that run (sim_impl.h) */
static void weigh(int quad, int ng, const int *idx, int nc, const hd_filter_step *fs, double *chan, size_t n,
                  double dt, const double *brk, size_t n_brk)
{
#if HD_HAVE_AVX2
  if (sim_vector_avx2()) {
    weigh_group_avx2(quad, ng, idx, nc, fs, chan, n, dt, brk, n_brk);
    return;
  }
#endif
  weigh_group(quad, ng, idx, nc, fs, chan, n, dt, brk, n_brk);
}

hd_status sim_weigh_samples(const hd_case *c, hd_result *r, hd_filter_step *steps, const double *brk, size_t n_brk)
{
  size_t n = r->n_samples;
  double dt = c->t_end / (double)(n - 1);
  int nc = c->n_channels;
  const hd_filter_step *fs_of[64];
  /* each filter discretised once (the driver's and the body's Wk are one) */
  for (int k = 0; k < nc; k++) {
    const hd_filter *f = c->channels[k].filter;
    const hd_filter_step *fs = NULL;
    for (int i = 0; f != NULL && i < k && fs == NULL; i++) {
      const hd_filter *fi = c->channels[i].filter;
      if (fi != NULL && strcmp(fi->name, f->name) == 0 && fi->order == f->order)
        fs = &steps[i];
    }
    if (f != NULL && fs == NULL) {
      if (hd_filter_discretise(f, dt, 1, &steps[k]) != HD_OK)
        return HD_ENUMERIC;
      fs = &steps[k];
    }
    if (k < 64)
      fs_of[k] = fs;
  }
  /* groups of channels with the same filter and quadratures */
  unsigned char done[64] = {0};
  for (int k = 0; k < nc; k++) {
    const hd_filter_step *fs = k < 64 ? fs_of[k] : NULL;
    if (k >= 64) { /* (a case with more channels than that: one at a time) */
      const hd_filter *f = c->channels[k].filter;
      if (f != NULL && hd_filter_discretise(f, dt, 1, &steps[k]) != HD_OK)
        return HD_ENUMERIC;
      weigh(c->channels[k].quadratures, 1, &k, nc, f != NULL ? &steps[k] : NULL, r->chan, n, dt, brk, n_brk);
      continue;
    }
    if (done[k])
      continue;
    int idx[MAXG], ng = 0;
    for (int i = k; i < nc && i < 64 && ng < MAXG; i++)
      if (!done[i] && fs_of[i] == fs && c->channels[i].quadratures == c->channels[k].quadratures)
        idx[ng++] = i, done[i] = 1;
    weigh(c->channels[k].quadratures, ng, idx, nc, fs, r->chan, n, dt, brk, n_brk);
  }
  return HD_OK;
}
