/*
** include/humpdyn/handwritten.h: the thesis's Appendix B right-hand side
** (LE_8DOF_f.m) transcribed by hand into plain C, the baseline that
** `humpdyn bench` measures generated code against and a reference of the
** differential tests.  Same state layout as the thesis (Eq 3.13):
** y[0..7] = z_FR z_FL z_RR z_RL z_D z_G theta_x theta_y, y[8..15] rates.
*/
#ifndef HUMPDYN_HANDWRITTEN_H
#define HUMPDYN_HANDWRITTEN_H

typedef struct hd_appendix_b_params {
  double K_FR, K_FL, K_RR, K_RL, K_F1, K_F2, K_R1, K_R2, K_D;
  double C_FR, C_FL, C_RR, C_RL, C_D;
  double m_FR, m_FL, m_RR, m_RL, m_G, m_D;
  double r_x, r_y, a, b, e, d, I_xx, I_yy;
} hd_appendix_b_params;

/* Appendix B's values. */
void hd_appendix_b_defaults(hd_appendix_b_params *p);

/* dydt for state y and road inputs yin = {yFR, yFL, yRR, yRL}. */
void hd_appendix_b_rhs(const double *y, const double *yin, const hd_appendix_b_params *p, double *dydt);

/* The best right-hand side we can write by hand for the same model, for a
   fair comparison with generated code (the bench's rhs_speedup): the
   constants it needs precomputed once per case (reciprocals of the masses
   and inertias, the lever arms over the inertias), each force computed
   once, no division.  w: HD_HANDWRITTEN_NWORK doubles from
   hd_handwritten_work. */
#define HD_HANDWRITTEN_NWORK 32
void hd_handwritten_work(const hd_appendix_b_params *p, double *w);
void hd_handwritten_rhs(const double *y, const double *yin, const double *w, double *dydt);

/* That right-hand side as a model the simulator runs like a generated
   one (the bench's sim_speedup_fair: the same driver, breakpoints, inputs
   and dense output): parameters in the order of hd_appendix_b_params,
   outputs a_driver and a_body, the exact second derivative by hand.  It
   has no Jacobian: explicit steppers only. */
#include "humpdyn/model.h"
extern const hd_model_type hd_handwritten_model;

#endif
