/*
** include/humpdyn/weighting.h: frequency weightings of whole-body
** vibration as analogue filters in state-space form.
**
** Each weighting of ISO 2631-1 / ISO 8041 / BS 6841 is the product of
** four analogue stages (ISO 8041 Table 3 parameters; docs/weightings-
** reference.md): a band-limiting high-pass (f1, Q1), a band-limiting
** low-pass (f2, Q2), an acceleration-velocity transition (f3, f4, Q4, K)
** and an upward step (f5, Q5, f6, Q6; gain 1 at high frequency).  An
** infinite corner removes that part.  "ISO2631-5" is the lumbar transfer
** function of ISO 2631-5:2018 (one quadratic zero, six quadratic poles,
** gain 1 at 0 Hz).
**
** The metrics weight the samples of a case exactly (src/channels.c): the
** filter is solved in closed form over each sample interval for an input
** that is the cubic through the samples' accelerations and jerks
** (hd_filter_discretise), so the weighted signal's only error is that of
** the cubic, O(dt^4) (about 1e-7 of the signal at 1000 samples/s; the
** solver's channel_states = 1 integrates the filter's states with the
** model instead, to the integrator's tolerance, as a reference).
** hd_weighting_response evaluates the same state-space realisation at a
** frequency, so `humpdyn weighting` prints the gain of the filter the
** metrics use.
*/
#ifndef HUMPDYN_WEIGHTING_H
#define HUMPDYN_WEIGHTING_H

#include "humpdyn/status.h"

#define HD_WEIGHTING_MAX_ORDER 12

/* x' = A x + B a, y = C x + D a (single input, single output); the same
   transfer function as gain times the product of its second-order
   sections (b2 s^2 + b1 s + b0) / (s^2 + a1 s + a0) (sec[k] = {b2, b1,
   b0, a1, a0}), from which its poles and residues come. */
typedef struct hd_filter {
  const char *name;
  int order;
  double A[HD_WEIGHTING_MAX_ORDER * HD_WEIGHTING_MAX_ORDER]; /* row-major */
  double B[HD_WEIGHTING_MAX_ORDER];
  double C[HD_WEIGHTING_MAX_ORDER];
  double D;
  int n_sections;
  double sec[HD_WEIGHTING_MAX_ORDER / 2][5];
  double gain;
} hd_filter;

/* Build the named filter (Wb, Wc, Wd, We, Wf, Wj, Wk, Wm, ISO2631-5);
   returns HD_OK, or HD_EINPUT for an unknown name. */
hd_status hd_weighting_filter(const char *name, hd_filter *f);

/* A filter over one sample interval dt, exactly, for an input that is the
   cubic through the values a and derivatives j at both ends.

   Modal form (n_modes > 0: every pole simple): one complex state per pole
   of the upper half-plane and per real pole, z' = p z + a, so
     z_{k+1} = E z_k + W[0] a_k + W[1] j_k + W[2] a_{k+1} + W[3] j_{k+1},
     y = D a + sum Re(g z),  y' = D j + CB a + sum Re(h z)
   (g = residue, doubled for a conjugate pair; h = g p); O(order) per
   sample.  Re and Im parts are stored apart (re[], im[]).

   Otherwise (a repeated pole) the state-space form of the filter:
     x_{k+1} = Phi x_k + K[0] a_k + K[1] j_k + K[2] a_{k+1} + K[3] j_{k+1},
     y = C x + D a,  y' = CA x + CB a + D j,
   Phi stored by columns (Phi[c * HD_WEIGHTING_MAX_ORDER + i] is row i,
   column c), column c non-zero only in rows lo[c] .. hi[c] - 1 (a cascade
   of sections is block lower triangular). */
typedef struct hd_filter_step {
  int order;
  double dt;
  double CB, D;
  int n_modes;
  double pr[HD_WEIGHTING_MAX_ORDER], pi[HD_WEIGHTING_MAX_ORDER]; /* the poles */
  double Er[HD_WEIGHTING_MAX_ORDER], Ei[HD_WEIGHTING_MAX_ORDER];
  double Wr[4][HD_WEIGHTING_MAX_ORDER], Wi[4][HD_WEIGHTING_MAX_ORDER];
  double gr[HD_WEIGHTING_MAX_ORDER], gi[HD_WEIGHTING_MAX_ORDER], hr[HD_WEIGHTING_MAX_ORDER],
         hi_[HD_WEIGHTING_MAX_ORDER];
  double Phi[HD_WEIGHTING_MAX_ORDER * HD_WEIGHTING_MAX_ORDER];
  int lo[HD_WEIGHTING_MAX_ORDER], hi[HD_WEIGHTING_MAX_ORDER];
  double K[4][HD_WEIGHTING_MAX_ORDER];
  double C[HD_WEIGHTING_MAX_ORDER], CA[HD_WEIGHTING_MAX_ORDER];
} hd_filter_step;

/* Discretise f over dt (src/discretise.c), in modal form where its poles
   are simple (modal = 1; 0 forces the state-space form); returns HD_OK,
   HD_EINPUT (dt not positive) or HD_ENUMERIC. */
hd_status hd_filter_discretise(const hd_filter *f, double dt, int modal, hd_filter_step *st);

/* One mode z' = p z + a (p = pr + i pi) over an interval h, for the cubic
   input through (a, j) at both ends: z(h) = E z(0) + W[0] a_0 + W[1] j_0 +
   W[2] a_h + W[3] j_h (complex: [0] real, [1] imaginary part).  p = 0 is
   the integral (the trapezoid with its end corrections). */
void hd_mode_weights(double pr, double pi, double h, double E[2], double W[4][2]);

/* Names of the filters, NULL-terminated. */
extern const char *const hd_weighting_names[];

/* |H| and arg H (radians) of the filter at frequency f (Hz), evaluated
   from the state-space realisation: C (j w I - A)^-1 B + D. */
void hd_weighting_response(const hd_filter *f, double hz, double *gain, double *phase);

#endif
