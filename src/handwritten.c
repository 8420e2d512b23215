/*
** src/handwritten.c: Appendix B's LE_8DOF_f.m by hand, in plain C
** (include/humpdyn/handwritten.h).
**
** A faithful transcription, as a careful engineer would write it: the
** state and parameters in local variables (so the compiler may keep them
** in registers and merge the repeated deflections), each equation as
** printed, dividing by the mass as Appendix B does.  Compiled with the
** same flags as generated code.
*/
#include <stddef.h>

#include "humpdyn/handwritten.h"

/* Appendix B's values, in the order of hd_appendix_b_params (the
   hand-written model's parameter vector). */
static const double appendix_b[28] = {19.96e3, 19.96e3, 17.5e3, 17.5e3, 175.5e3, 175.5e3, 175.5e3, 175.5e3, 100e3,
                                      1290, 1290, 1620, 1620, 2e3, 40, 40, 35.5, 35.5, 730, 75,
                                      0.5, 0.5, 0.761, 0.761, 1.011, 1.803, 1230, 1230};

static void params_of(const double *p, hd_appendix_b_params *q);

void hd_appendix_b_defaults(hd_appendix_b_params *p)
{
  params_of(appendix_b, p);
}

void hd_appendix_b_rhs(const double *yv, const double *yin, const hd_appendix_b_params *p, double *dydt)
{
  const double y1 = yv[0], y2 = yv[1], y3 = yv[2], y4 = yv[3], y5 = yv[4], y6 = yv[5], y7 = yv[6], y8 = yv[7];
  const double y9 = yv[8], y10 = yv[9], y11 = yv[10], y12 = yv[11], y13 = yv[12], y14 = yv[13], y15 = yv[14],
               y16 = yv[15];
  const double yFR = yin[0], yFL = yin[1], yRR = yin[2], yRL = yin[3];
  const double K_FR = p->K_FR, K_FL = p->K_FL, K_RR = p->K_RR, K_RL = p->K_RL, K_D = p->K_D;
  const double K_F1 = p->K_F1, K_F2 = p->K_F2, K_R1 = p->K_R1, K_R2 = p->K_R2;
  const double C_FR = p->C_FR, C_FL = p->C_FL, C_RR = p->C_RR, C_RL = p->C_RL, C_D = p->C_D;
  const double m_FR = p->m_FR, m_FL = p->m_FL, m_RR = p->m_RR, m_RL = p->m_RL, m_G = p->m_G, m_D = p->m_D;
  const double r_x = p->r_x, r_y = p->r_y, a = p->a, b = p->b, e = p->e, d = p->d;
  const double I_xx = p->I_xx, I_yy = p->I_yy;

  dydt[0] = y9;
  dydt[1] = y10;
  dydt[2] = y11;
  dydt[3] = y12;
  dydt[4] = y13;
  dydt[5] = y14;
  dydt[6] = y15;
  dydt[7] = y16;
  dydt[8] = (1 / m_FR) * (-C_FR * (y9 - (y14 - e * y16 - a * y15)) - K_FR * (y1 - (y6 - e * y8 - a * y7)) -
                          K_F1 * (y1 - yFR));
  dydt[9] = (1 / m_FL) * (-C_FL * (y10 - (y14 - e * y16 + b * y15)) - K_FL * (y2 - (y6 - e * y8 + b * y7)) -
                          K_F2 * (y2 - yFL));
  dydt[10] = (1 / m_RR) * (-C_RR * (y11 - (y14 + d * y16 - a * y15)) - K_RR * (y3 - (y6 + d * y8 - a * y7)) -
                           K_R1 * (y3 - yRR));
  dydt[11] = (1 / m_RL) * (-C_RL * (y12 - (y14 + d * y16 + b * y15)) - K_RL * (y4 - (y6 + d * y8 + b * y7)) -
                           K_R2 * (y4 - yRL));
  dydt[12] = (1 / m_D) * (-C_D * (y13 - (y14 - r_x * y16 + r_y * y15)) - K_D * (y5 - (y6 - r_x * y8 + r_y * y7)));
  dydt[13] = (1 / m_G) * (-C_FR * (y14 - e * y16 - a * y15 - y9) - C_FL * (y14 - e * y16 + b * y15 - y10) -
                          C_RR * (y14 + d * y16 - a * y15 - y11) - C_RL * (y14 + d * y16 + b * y15 - y12) -
                          C_D * (y14 - r_x * y16 + r_y * y15 - y13) - K_FR * (y6 - e * y8 - a * y7 - y1) -
                          K_FL * (y6 - e * y8 + b * y7 - y2) - K_RR * (y6 + d * y8 - a * y7 - y3) -
                          K_RL * (y6 + d * y8 + b * y7 - y4) - K_D * (y6 - r_x * y8 + r_y * y7 - y5));
  dydt[14] = (1 / I_xx) * (+C_FR * (y14 - e * y16 - a * y15 - y9) * (a) - C_FL * (y14 - e * y16 + b * y15 - y10) * (b) +
                           C_RR * (y14 + d * y16 - a * y15 - y11) * (a) - C_RL * (y14 + d * y16 + b * y15 - y12) * (b) -
                           C_D * (y14 - r_x * y16 + r_y * y15 - y13) * (r_y) + K_FR * (y6 - e * y8 - a * y7 - y1) * (a) -
                           K_FL * (y6 - e * y8 + b * y7 - y2) * (b) + K_RR * (y6 + d * y8 - a * y7 - y3) * (a) -
                           K_RL * (y6 + d * y8 + b * y7 - y4) * (b) - K_D * (y6 - r_x * y8 + r_y * y7 - y5) * (r_y));
  dydt[15] = (1 / I_yy) * (+C_FR * (y14 - e * y16 - a * y15 - y9) * (e) + C_FL * (y14 - e * y16 + b * y15 - y10) * (e) -
                           C_RR * (y14 + d * y16 - a * y15 - y11) * (d) - C_RL * (y14 + d * y16 + b * y15 - y12) * (d) +
                           C_D * (y14 - r_x * y16 + r_y * y15 - y13) * (r_x) + K_FR * (y6 - e * y8 - a * y7 - y1) * (e) +
                           K_FL * (y6 - e * y8 + b * y7 - y2) * (e) - K_RR * (y6 + d * y8 - a * y7 - y3) * (d) -
                           K_RL * (y6 + d * y8 + b * y7 - y4) * (d) + K_D * (y6 - r_x * y8 + r_y * y7 - y5) * (r_x));
}

/* ------------------------------------------------ the best hand-written */

/* The work vector: what the equations use, with the divisions done once. */
enum {
  W_KFR, W_KFL, W_KRR, W_KRL, W_KD, W_KF1, W_KF2, W_KR1, W_KR2, W_CFR, W_CFL, W_CRR, W_CRL, W_CD,
  W_IMFR, W_IMFL, W_IMRR, W_IMRL, W_IMD, W_IMG, /* 1 / mass */
  W_A, W_B, W_E, W_DD, W_RX, W_RY,              /* lever arms */
  W_AX, W_BX, W_RYX, W_EY, W_DY, W_RXY,         /* arm / inertia: roll (x), pitch (y) */
  W_COUNT
};
_Static_assert(W_COUNT == HD_HANDWRITTEN_NWORK, "the work vector's size");

void hd_handwritten_work(const hd_appendix_b_params *p, double *w)
{
  w[W_KFR] = p->K_FR, w[W_KFL] = p->K_FL, w[W_KRR] = p->K_RR, w[W_KRL] = p->K_RL, w[W_KD] = p->K_D;
  w[W_KF1] = p->K_F1, w[W_KF2] = p->K_F2, w[W_KR1] = p->K_R1, w[W_KR2] = p->K_R2;
  w[W_CFR] = p->C_FR, w[W_CFL] = p->C_FL, w[W_CRR] = p->C_RR, w[W_CRL] = p->C_RL, w[W_CD] = p->C_D;
  w[W_IMFR] = 1 / p->m_FR, w[W_IMFL] = 1 / p->m_FL, w[W_IMRR] = 1 / p->m_RR, w[W_IMRL] = 1 / p->m_RL;
  w[W_IMD] = 1 / p->m_D, w[W_IMG] = 1 / p->m_G;
  w[W_A] = p->a, w[W_B] = p->b, w[W_E] = p->e, w[W_DD] = p->d, w[W_RX] = p->r_x, w[W_RY] = p->r_y;
  w[W_AX] = p->a / p->I_xx, w[W_BX] = p->b / p->I_xx, w[W_RYX] = p->r_y / p->I_xx;
  w[W_EY] = p->e / p->I_yy, w[W_DY] = p->d / p->I_yy, w[W_RXY] = p->r_x / p->I_yy;
}

/* The accelerations of the eight coordinates from positions q, rates v
   and inputs u: each suspension force (spring and damper, positive when
   it pushes the wheel down) once, then Newton's law per coordinate.  The
   jerks are the same function of (v, a, du/dt): the model is linear. */
static inline void accelerations(const double *q, const double *v, const double *u, const double *w, double *acc)
{
  const double zG = q[5], tx = q[6], ty = q[7], vG = v[5], wx = v[6], wy = v[7];
  const double ax = w[W_A] * tx, bx = w[W_B] * tx, ey = w[W_E] * ty, dy = w[W_DD] * ty;
  const double avx = w[W_A] * wx, bvx = w[W_B] * wx, evy = w[W_E] * wy, dvy = w[W_DD] * wy;
  const double fFR = w[W_KFR] * (q[0] - (zG - ey - ax)) + w[W_CFR] * (v[0] - (vG - evy - avx));
  const double fFL = w[W_KFL] * (q[1] - (zG - ey + bx)) + w[W_CFL] * (v[1] - (vG - evy + bvx));
  const double fRR = w[W_KRR] * (q[2] - (zG + dy - ax)) + w[W_CRR] * (v[2] - (vG + dvy - avx));
  const double fRL = w[W_KRL] * (q[3] - (zG + dy + bx)) + w[W_CRL] * (v[3] - (vG + dvy + bvx));
  const double fD = w[W_KD] * (q[4] - (zG - w[W_RX] * ty + w[W_RY] * tx)) +
                    w[W_CD] * (v[4] - (vG - w[W_RX] * wy + w[W_RY] * wx));
  acc[0] = -(fFR + w[W_KF1] * (q[0] - u[0])) * w[W_IMFR];
  acc[1] = -(fFL + w[W_KF2] * (q[1] - u[1])) * w[W_IMFL];
  acc[2] = -(fRR + w[W_KR1] * (q[2] - u[2])) * w[W_IMRR];
  acc[3] = -(fRL + w[W_KR2] * (q[3] - u[3])) * w[W_IMRL];
  acc[4] = -fD * w[W_IMD];
  acc[5] = (fFR + fFL + fRR + fRL + fD) * w[W_IMG];
  acc[6] = (fFL + fRL) * w[W_BX] - (fFR + fRR) * w[W_AX] + fD * w[W_RYX];
  acc[7] = (fRR + fRL) * w[W_DY] - (fFR + fFL) * w[W_EY] - fD * w[W_RXY];
}

void hd_handwritten_rhs(const double *y, const double *yin, const double *w, double *dydt)
{
  for (int i = 0; i < 8; i++)
    dydt[i] = y[8 + i];
  accelerations(y, y + 8, yin, w, dydt + 8);
}

/* ---- as a model type */

static const char *const hw_dof[] = {"z_FR", "z_FL", "z_RR", "z_RL", "z_D", "z_G", "theta_x", "theta_y"};
static const char *const hw_dof_units[] = {"m", "m", "m", "m", "m", "m", "rad", "rad"};
static const char *const hw_inputs[] = {"y_FR", "y_FL", "y_RR", "y_RL"};
static const char *const hw_params[] = {"K_FR", "K_FL", "K_RR", "K_RL", "K_F1", "K_F2", "K_R1", "K_R2", "K_D", "C_FR",
                                        "C_FL", "C_RR", "C_RL", "C_D", "m_FR", "m_FL", "m_RR", "m_RL", "m_G", "m_D",
                                        "r_x", "r_y", "a", "b", "e", "d", "I_xx", "I_yy"};
static const char *const hw_output_names[] = {"a_driver", "a_body"};
static const char *const hw_output_units[] = {"m/s^2", "m/s^2"};
static void params_of(const double *p, hd_appendix_b_params *q)
{
  double *f[28] = {&q->K_FR, &q->K_FL, &q->K_RR, &q->K_RL, &q->K_F1, &q->K_F2, &q->K_R1, &q->K_R2, &q->K_D, &q->C_FR,
                   &q->C_FL, &q->C_RR, &q->C_RL, &q->C_D, &q->m_FR, &q->m_FL, &q->m_RR, &q->m_RL, &q->m_G, &q->m_D,
                   &q->r_x, &q->r_y, &q->a, &q->b, &q->e, &q->d, &q->I_xx, &q->I_yy};
  for (int i = 0; i < 28; i++)
    *f[i] = p[i];
}

static int hw_precompute(const double *p, double *w)
{
  hd_appendix_b_params q;
  params_of(p, &q);
  if (!(q.m_FR > 0 && q.m_FL > 0 && q.m_RR > 0 && q.m_RL > 0 && q.m_G > 0 && q.m_D > 0 && q.I_xx > 0 && q.I_yy > 0))
    return 1;
  hd_handwritten_work(&q, w);
  return 0;
}

static void hw_geometry(const double *p, double *x, double *y)
{
  hd_appendix_b_params q;
  params_of(p, &q);
  x[0] = x[1] = q.e, x[2] = x[3] = -q.d;
  y[0] = y[2] = -q.a, y[1] = y[3] = q.b;
}

static void hw_rhs(const double *x, const double *u, const double *ud, const double *w, double *f)
{
  (void)ud;
  hd_handwritten_rhs(x, u, w, f);
}

static void hw_state_accel(const double *x, const double *u, const double *ud, const double *udd, const double *w,
                           const double *f, double *xdd)
{
  (void)u, (void)udd;
  for (int i = 0; i < 8; i++)
    xdd[i] = f[8 + i];
  accelerations(x + 8, f + 8, ud, w, xdd + 8);
}

static void hw_outputs(const double *x, const double *u, const double *ud, const double *w, double *out)
{
  double acc[8];
  (void)ud;
  accelerations(x, x + 8, u, w, acc);
  out[0] = acc[4];
  out[1] = acc[5];
}

const hd_model_type hd_handwritten_model = {
  .abi = HD_MODEL_ABI,
  .name = "handwritten_8dof",
  .title = "the 8-DOF car of Appendix B, written by hand (bench baseline)",
  .source = "src/handwritten.c",
  .hash = "handwritten",
  .n_dof = 8,
  .n_input = 4,
  .n_param = 28,
  .n_output = 2,
  .n_work = HD_HANDWRITTEN_NWORK,
  .n_check = 1,
  .dof_names = hw_dof,
  .dof_units = hw_dof_units,
  .input_names = hw_inputs,
  .param_names = hw_params,
  .param_defaults = appendix_b,
  .output_names = hw_output_names,
  .output_units = hw_output_units,
  .precompute = hw_precompute,
  .input_geometry = hw_geometry,
  .rhs = hw_rhs,
  .state_accel = hw_state_accel,
  .outputs = hw_outputs,
};
