/*
** tests/unit/rhs.c: the generated right-hand side of full_car_8dof against
** the hand transcription of the thesis's Appendix B, at 1000 random
** states and inputs; and its Jacobian against central differences.
*/
#include <stdlib.h>
#include <string.h>

#include "humpdyn/handwritten.h"
#include "humpdyn/sim.h"
#include "tap.h"

extern const hd_model_type hd_model_full_car_8dof;
extern const hd_model_type hd_model_full_car_8dof_liftoff;

static double uniform(double lo, double hi) { return lo + (hi - lo) * rand() / (double)RAND_MAX; }

int main(void)
{
  hd_model m;
  hd_appendix_b_params pb;
  hd_appendix_b_defaults(&pb);
  tap_ok(hd_model_init(&m, &hd_model_full_car_8dof, NULL, NULL) == HD_OK, "full_car_8dof prepares at its defaults");
  srand(42);
  double worst = 0;
  for (int trial = 0; trial < 1000; trial++) {
    double x[16], u[4], ud[4] = {0}, f1[16], f2[16];
    for (int i = 0; i < 8; i++) x[i] = uniform(-0.1, 0.1);
    for (int i = 8; i < 16; i++) x[i] = uniform(-2, 2);
    for (int j = 0; j < 4; j++) u[j] = uniform(0, 0.1);
    m.type->rhs(x, u, ud, m.w, f1);
    hd_appendix_b_rhs(x, u, &pb, f2);
    for (int i = 0; i < 16; i++) {
      double e = fabs(f1[i] - f2[i]) / fmax(1.0, fabs(f2[i]));
      if (e > worst) worst = e;
    }
  }
  tap_ok(worst < 1e-12, "generated RHS = Appendix B by hand at 1000 random states (max rel. diff %.2g)", worst);

  /* the bench's best hand-written RHS, and its model's exact second
     derivative, against Appendix B as printed */
  double w[HD_HANDWRITTEN_NWORK], wb = 0, wa = 0;
  hd_handwritten_work(&pb, w);
  hd_model hm;
  tap_ok(hd_model_init(&hm, &hd_handwritten_model, NULL, NULL) == HD_OK, "the hand-written model prepares at its defaults");
  for (int trial = 0; trial < 1000; trial++) {
    double x[16], u[4], ud[4], udd[4] = {0}, f1[16], f2[16], xdd[16], fp[16], fm[16], up[4], um[4], y[2];
    for (int i = 0; i < 8; i++) x[i] = uniform(-0.1, 0.1);
    for (int i = 8; i < 16; i++) x[i] = uniform(-2, 2);
    for (int j = 0; j < 4; j++) u[j] = uniform(0, 0.1), ud[j] = uniform(-1, 1);
    hd_handwritten_rhs(x, u, w, f1);
    hd_appendix_b_rhs(x, u, &pb, f2);
    hm.type->outputs(x, u, ud, hm.w, y);
    for (int i = 0; i < 16; i++)
      wb = fmax(wb, fabs(f1[i] - f2[i]) / fmax(1.0, fabs(f2[i])));
    wb = fmax(wb, fmax(fabs(y[0] - f2[12]), fabs(y[1] - f2[13])) / fmax(1.0, fabs(f2[12])));
    /* xdd = d/dt f along the motion: x + h f, inputs u + h ud */
    hm.type->rhs(x, u, ud, hm.w, f1);
    hm.type->state_accel(x, u, ud, udd, hm.w, f1, xdd);
    double h = 1e-6, xp[16], xm[16];
    for (int i = 0; i < 16; i++) xp[i] = x[i] + h * f1[i], xm[i] = x[i] - h * f1[i];
    for (int j = 0; j < 4; j++) up[j] = u[j] + h * ud[j], um[j] = u[j] - h * ud[j];
    hm.type->rhs(xp, up, ud, hm.w, fp);
    hm.type->rhs(xm, um, ud, hm.w, fm);
    for (int i = 0; i < 16; i++)
      wa = fmax(wa, fabs((fp[i] - fm[i]) / (2 * h) - xdd[i]) / fmax(1.0, fabs(xdd[i])));
  }
  tap_ok(wb < 1e-12, "the best hand-written RHS and its outputs = Appendix B as printed (max rel. diff %.2g)", wb);
  tap_ok(wa < 1e-6, "the hand-written model's second derivative = central differences along the motion (%.2g)", wa);
  hd_model_free(&hm);

  /* Jacobian against central differences: linear, bilinear, contact tyres */
  for (int variant = 0; variant < 3; variant++) {
    double p[64];
    const hd_model_type *type = variant == 2 ? &hd_model_full_car_8dof_liftoff : m.type;
    for (int i = 0; i < type->n_param; i++) p[i] = type->param_defaults[i];
    if (variant == 1)
      for (int i = 0; i < m.type->n_param; i++)
        if (strcmp(m.type->param_names[i], "beta_k") == 0 || strcmp(m.type->param_names[i], "beta_c") == 0) p[i] = 3.0;
    hd_model mv;
    hd_model_init(&mv, type, p, NULL);
    double werr = 0;
    for (int trial = 0; trial < 50; trial++) {
      double x[16], u[4], ud[4], udd[4], J[256], ft[16], fp[16], fm[16];
      for (int i = 0; i < 8; i++) x[i] = uniform(-0.1, 0.1);
      for (int i = 8; i < 16; i++) x[i] = uniform(-2, 2);
      for (int j = 0; j < 4; j++) { u[j] = uniform(0, 0.1); ud[j] = uniform(-1, 1); udd[j] = uniform(-10, 10); }
      memset(J, 0, sizeof J); /* the model writes its pattern only */
      mv.type->jacobian(x, u, ud, udd, mv.w, J, ft);
      for (int j = 0; j < 16; j++) {
        double h = 1e-7, xs = x[j];
        x[j] = xs + h;
        mv.type->rhs(x, u, ud, mv.w, fp);
        x[j] = xs - h;
        mv.type->rhs(x, u, ud, mv.w, fm);
        x[j] = xs;
        for (int i = 0; i < 16; i++) {
          double fd = (fp[i] - fm[i]) / (2 * h);
          double e = fabs(fd - J[i * 16 + j]) / fmax(1.0, fabs(J[i * 16 + j]));
          if (e > werr) werr = e;
        }
      }
      /* df/dt: move the inputs along their rates */
      double h = 1e-7, up[4], um[4], udp[4], udm[4];
      for (int k = 0; k < 4; k++) {
        up[k] = u[k] + h * ud[k]; um[k] = u[k] - h * ud[k];
        udp[k] = ud[k] + h * udd[k]; udm[k] = ud[k] - h * udd[k];
      }
      mv.type->rhs(x, up, udp, mv.w, fp);
      mv.type->rhs(x, um, udm, mv.w, fm);
      for (int i = 0; i < 16; i++) {
        double e = fabs((fp[i] - fm[i]) / (2 * h) - ft[i]) / fmax(1.0, fabs(ft[i]));
        if (e > werr) werr = e;
      }
    }
    tap_ok(werr < 1e-5, "%s Jacobian (df/dx and df/dt) = central differences (max rel. diff %.2g)",
           variant == 2 ? "contact tyres" : variant ? "bilinear (beta = 3)" : "linear", werr);
    hd_model_free(&mv);
  }
  hd_model_free(&m);
  return tap_done();
}
