/*
** src/dense.c: the samples of a case (include/humpdyn/sim.h): at fixed
** times t_k = k t_end / (n - 1), from the quintic Hermite interpolant of
** the state over each accepted step, with the inputs exact at t_k; the
** outputs, the channels' values and, where asked, the exact jerk.
*/
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "sim_impl.h"

double sim_sample_time(const sampler *sp, size_t k)
{
  if (k + 1 == sp->r->n_samples)
    return sp->s->c->t_end;
  return (double)k * sp->dt;
}

/* The second-derivative basis of the quintic (and of the cubic, where a
   second derivative of the step is not finite) at time t of the step
   being sampled, scaled for the projections of interpolated_jerk. */
static void jerk_basis(const sampler *sp, double t, double b[6])
{
  double u = (t - sp->ta) * sp->ih, u2 = u * u, u3 = u2 * u, ih = sp->ih, ih2 = ih * ih;
  if (!sp->finite) {
    b[0] = (12 * u - 6) * ih2, b[1] = (6 * u - 4) * ih, b[2] = 0.0;
    b[3] = (-12 * u + 6) * ih2, b[4] = (6 * u - 2) * ih, b[5] = 0.0;
    return;
  }
  double d0 = -60 * u + 180 * u2 - 120 * u3;
  b[0] = d0 * ih2, b[1] = (-36 * u + 96 * u2 - 60 * u3) * ih, b[2] = 1 - 9 * u + 18 * u2 - 10 * u3;
  b[3] = -d0 * ih2, b[4] = (-24 * u + 84 * u2 - 60 * u3) * ih, b[5] = 3 * u - 12 * u2 + 10 * u3;
}

/* The jerk of channel c from the interpolant of the step being sampled:
   the second derivative of the quintic through the projections of the
   velocities (value, derivative, second derivative) at both ends. */
static double interpolated_jerk(const sampler *sp, int c, const double b[6])
{
  const double *P = sp->proj + 6 * c;
  return b[0] * P[0] + b[1] * P[1] + b[2] * P[2] + b[3] * P[3] + b[4] * P[4] + b[5] * P[5];
}

/* Record sample k at state y (time t); xdd is the exact second derivative
   of the state there when the caller has it (a step's end), else NULL. */
void sim_record(sampler *sp, size_t k, double t, const double *y, const double *xdd)
{
  sim_ctx *s = sp->s;
  hd_result *r = sp->r;
  const sim_channels *cs = &s->cs;
  sim_eval_inputs(s, t);
  r->t[k] = t;
  memcpy(r->u + k * (size_t)s->n_input, s->u, (size_t)s->n_input * sizeof *s->u);
  double *out = r->out + k * (size_t)s->n_output;
  s->outputs(y, s->u, s->ud, s->m->w, out);
  if (r->x != NULL)
    memcpy(r->x + k * (size_t)s->n_model, y, (size_t)s->n_model * sizeof(double));
  if (sp->need_jerk) {
    /* the exact jerk: the second derivative of the state at the sample */
    sim_func(t, y, sp->fs, s);
    sim_second_derivative(s, t, y, sp->fs, sp->as);
  }
  double basis[6];
  int have_basis = 0;
  double *row = r->chan + k * (size_t)cs->n * HD_CH_COUNT;
  for (int c = 0; c < cs->n; c++) {
    const hd_channel *ch = &cs->ch[c];
    double *v = row + (size_t)c * HD_CH_COUNT;
    double a = out[ch->output];
    v[HD_CH_A] = a;
    if (!cs->states) {
      /* the rest is weighed on the samples (sim_weigh_samples), from the
         jerk of the step's interpolant (exact at a step's end), which it
         finds in the HD_CH_Q4 slot (it writes the quadrature there): the
         same whether the exact jerk is sampled too or not, so a case's
         numbers do not depend on it.  A channel of the same signal as an
         earlier one has its jerk. */
      int from = cs->same_signal[c];
      v[HD_CH_JERK] = ch->exact_jerk ? sim_channel_input(cs, ch, sp->as) : 0.0;
      if (from != c) {
        v[HD_CH_Q4] = row[(size_t)from * HD_CH_COUNT + HD_CH_Q4];
      } else if (xdd != NULL) {
        v[HD_CH_Q4] = sim_channel_input(cs, ch, xdd);
      } else {
        if (!have_basis)
          jerk_basis(sp, t, basis), have_basis = 1;
        v[HD_CH_Q4] = interpolated_jerk(sp, c, basis);
      }
      continue;
    }
    int at = cs->at[c], m = ch->filter != NULL ? ch->filter->order : 0;
    v[HD_CH_AW] = sim_channel_weighted(ch, y + at, a);
    v[HD_CH_JERK] = ch->exact_jerk ? sim_channel_input(cs, ch, sp->as) : 0.0;
    v[HD_CH_Q2] = ch->quadratures ? y[at + m] : 0.0;
    v[HD_CH_Q4] = ch->quadratures ? y[at + m + 1] : 0.0;
    v[HD_CH_M] = ch->quadratures ? y[at + m + 2] : 0.0;
  }
}

/* The quintic Hermite interpolant through (y, y', y'') at both ends of a
   step [ta, tb], at t: exact to O(h^6), so samples keep the integrator's
   accuracy even across long steps.  Where a second derivative is not
   finite (a point input's vertical face) the cubic through (y, y') is used.
   The common case, every second derivative finite (`finite`, as
   sim_finite_pair says once per step), is one loop the compiler can
   vectorise (the arithmetic per element is the same).  The body of
   sim_interpolate's two callers (sim_impl.h, HD_KERNEL). */
static HD_KERNEL void interpolate(int n, double ta, double tb, double t, const double *y0, const double *f0,
                                  const double *a0, const double *y1, const double *f1, const double *a1,
                                  int finite, double *out)
{
  double h = tb - ta;
  double u = (t - ta) / h, u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  double h0 = 1 - 10 * u3 + 15 * u4 - 6 * u5, h1 = u - 6 * u3 + 8 * u4 - 3 * u5;
  double h2 = 0.5 * (u2 - 3 * u3 + 3 * u4 - u5), h3 = 10 * u3 - 15 * u4 + 6 * u5;
  double h4 = -4 * u3 + 7 * u4 - 3 * u5, h5 = 0.5 * (u3 - 2 * u4 + u5);
  double hh = h * h;
  if (finite) {
    for (int i = 0; i < n; i++)
      out[i] = h0 * y0[i] + h * h1 * f0[i] + hh * h2 * a0[i] + h3 * y1[i] + h * h4 * f1[i] + hh * h5 * a1[i];
    return;
  }
  for (int i = 0; i < n; i++) {
    if (isfinite(a0[i]) && isfinite(a1[i]))
      out[i] = h0 * y0[i] + h * h1 * f0[i] + hh * h2 * a0[i] + h3 * y1[i] + h * h4 * f1[i] + hh * h5 * a1[i];
    else
      out[i] = (2 * u3 - 3 * u2 + 1) * y0[i] + (u3 - 2 * u2 + u) * h * f0[i] + (-2 * u3 + 3 * u2) * y1[i] +
               (u3 - u2) * h * f1[i];
  }
}

#if HD_HAVE_AVX2
HD_TARGET_AVX2 static void interpolate_avx2(int n, double ta, double tb, double t, const double *y0,
                                            const double *f0, const double *a0, const double *y1,
                                            const double *f1, const double *a1, int finite, double *out)
{
  interpolate(n, ta, tb, t, y0, f0, a0, y1, f1, a1, finite, out);
}
#endif

void sim_interpolate(int n, double ta, double tb, double t, const double *y0, const double *f0, const double *a0,
                     const double *y1, const double *f1, const double *a1, int finite, double *out)
{
#if HD_HAVE_AVX2
  if (sim_vector_avx2()) {
    interpolate_avx2(n, ta, tb, t, y0, f0, a0, y1, f1, a1, finite, out);
    return;
  }
#endif
  interpolate(n, ta, tb, t, y0, f0, a0, y1, f1, a1, finite, out);
}

/* Whether every y[i] is finite, by its exponent bits: (e << 52) + (1 << 52)
   reaches the sign bit only for e = 0x7ff (an infinity or a NaN).  Integer
   operations, two elements at a time (SSE2's width: the baseline's), and
   no branch per element: the driver asks twice per step, the samples once. */
typedef uint64_t v2u __attribute__((vector_size(16)));
int sim_all_finite(const double *y, int n)
{
  const uint64_t exp_bits = UINT64_C(0x7ff) << 52, one = UINT64_C(1) << 52;
  const v2u ve = {exp_bits, exp_bits}, vo = {one, one};
  v2u acc = {0, 0};
  int i = 0;
  for (; i + 2 <= n; i += 2) {
    v2u b;
    memcpy(&b, y + i, sizeof b);
    acc |= (b & ve) + vo;
  }
  uint64_t bad = acc[0] | acc[1];
  for (; i < n; i++) {
    uint64_t b;
    memcpy(&b, y + i, sizeof b);
    bad |= (b & exp_bits) + one;
  }
  return (bad >> 63) == 0;
}

/* Whether every second derivative at both ends of a step is finite. */
int sim_finite_pair(int n, const double *a0, const double *a1)
{
  return sim_all_finite(a0, n) && sim_all_finite(a1, n);
}

/* The projections of a step's ends on each channel's coefficients, for
   interpolated_jerk. */
static void project_step(sampler *sp, const double *y0, const double *f0, const double *a0, const double *y1,
                         const double *f1, const double *a1)
{
  const sim_channels *cs = &sp->s->cs;
  int nd = cs->n_dof;
  for (int c = 0; c < cs->n; c++) {
    if (cs->same_signal[c] != c)
      continue;
    const double *coef = cs->ch[c].coef;
    double *P = sp->proj + 6 * c;
    for (int k = 0; k < 6; k++)
      P[k] = 0.0;
    for (int i = 0; i < nd; i++) {
      double w = coef[i];
      P[0] += w * y0[nd + i];
      P[1] += w * f0[nd + i];
      P[2] += w * a0[nd + i];
      P[3] += w * y1[nd + i];
      P[4] += w * f1[nd + i];
      P[5] += w * a1[nd + i];
    }
  }
}

/* Samples in (ta, tb] of one accepted step. */
void sim_sample_step(sampler *sp, double ta, double tb, const double *y0, const double *f0, const double *a0,
                     const double *y1, const double *f1, const double *a1)
{
  int n = sp->s->n_state, finite = -1;
  while (sp->next < sp->r->n_samples) {
    double t = sim_sample_time(sp, sp->next);
    if (t > tb)
      break;
    if (t == tb) {
      sim_record(sp, sp->next, t, y1, a1);
    } else {
      if (finite < 0) {
        finite = sim_finite_pair(n, a0, a1);
        if (!sp->s->cs.states && sp->s->cs.n > 0) {
          sp->ta = ta;
          sp->ih = 1.0 / (tb - ta);
          sp->finite = finite;
          project_step(sp, y0, f0, a0, y1, f1, a1);
        }
      }
      sim_interpolate(n, ta, tb, t, y0, f0, a0, y1, f1, a1, finite, sp->yi);
      sim_record(sp, sp->next, t, sp->yi, NULL);
    }
    sp->next++;
  }
}
