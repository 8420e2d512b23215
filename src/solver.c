/*
** src/solver.c: the steppers, the solver's defaults and the workspace of
** hd_simulate_ws (include/humpdyn/sim.h).
*/
#include <stdlib.h>
#include <string.h>

#include "grow.h"
#include "sim_impl.h"

static const char *const stepper_names[HD_STEPPER_COUNT] = {
  "rk2", "rk4", "rkf45", "rkck", "rk8pd", "rk1imp", "rk2imp", "rk4imp", "bsimp", "msadams", "msbdf",
};

const char *hd_stepper_name(int s)
{
  return s >= 0 && s < HD_STEPPER_COUNT ? stepper_names[s] : "?";
}

int hd_stepper_find(const char *name)
{
  for (int i = 0; i < HD_STEPPER_COUNT; i++)
    if (strcmp(name, stepper_names[i]) == 0)
      return i;
  return -1;
}

const gsl_odeiv2_step_type *sim_step_type(int s)
{
  switch (s) {
  case HD_RK2: return gsl_odeiv2_step_rk2;
  case HD_RK4: return gsl_odeiv2_step_rk4;
  case HD_RKF45: return gsl_odeiv2_step_rkf45;
  case HD_RKCK: return gsl_odeiv2_step_rkck;
  case HD_RK8PD: return gsl_odeiv2_step_rk8pd;
  case HD_RK1IMP: return gsl_odeiv2_step_rk1imp;
  case HD_RK2IMP: return gsl_odeiv2_step_rk2imp;
  case HD_RK4IMP: return gsl_odeiv2_step_rk4imp;
  case HD_BSIMP: return gsl_odeiv2_step_bsimp;
  case HD_MSADAMS: return gsl_odeiv2_step_msadams;
  case HD_MSBDF: return gsl_odeiv2_step_msbdf;
  default: return NULL;
  }
}

void hd_solver_default(hd_solver *s)
{
  s->stepper = HD_RKCK;
  s->rtol = 1e-6;
  s->atol = 1e-9;
  s->h0 = 0.0;
  s->hmax = 0.0;
  s->hfixed = 0.0;
  s->breakpoints = 1;
  s->dense = 1;
  s->max_steps = 1000000;
  s->channel_atol = 1e-6;
  s->channel_states = 0;
  s->gsl_only = 0;
  s->predict_switches = 1;
}

hd_workspace *hd_workspace_new(void)
{
  return calloc(1, sizeof(hd_workspace));
}

void hd_workspace_free(hd_workspace *ws)
{
  if (ws == NULL)
    return;
  if (ws->drv != NULL)
    gsl_odeiv2_driver_free(ws->drv);
  free(ws->dbl);
  free(ws->ints);
  free(ws->pieces);
  free(ws->tracks);
  free(ws->runs);
  free(ws->ends);
  free(ws->scale);
  free(ws->scratch);
  free(ws->steps);
  free(ws->brk);
  hd_result_free(&ws->res);
  free(ws);
}

/* The GSL driver of a case: the one the workspace holds when it was made
   for the same stepper, size and tolerances (it is reset at every segment
   anyway), else a new one.  A driver for every stepper: the implicit ones
   need one attached to their step object; the single-step methods use its
   step and control in our own loop, the multistep ones its evolve.  The
   channel states (weighted accelerations, m/s^2, and their integrals) get
   their own absolute tolerance, channel_atol.  NULL when out of memory. */
gsl_odeiv2_driver *sim_driver(hd_workspace *ws, const hd_case *c, int n, int n_model, double h)
{
  const gsl_odeiv2_step_type *type = sim_step_type(c->solver.stepper);
  const hd_solver *so = &c->solver;
  int scaled = n > n_model;
  if (ws->drv != NULL && ws->drv_type == type && ws->drv_n == (size_t)n && ws->drv_model == (scaled ? n_model : n) &&
      ws->drv_atol == so->atol && ws->drv_rtol == so->rtol && (!scaled || ws->drv_catol == so->channel_atol))
    return ws->drv;
  if (ws->drv != NULL)
    gsl_odeiv2_driver_free(ws->drv);
  ws->drv = NULL;
  if (scaled) {
    double *scale = hd_grow(ws->scale, &ws->scale_cap, (size_t)n, sizeof *scale);
    if (scale == NULL)
      return NULL;
    ws->scale = scale;
    for (int i = 0; i < n; i++)
      scale[i] = i < n_model ? 1.0 : so->channel_atol / so->atol;
    ws->drv = gsl_odeiv2_driver_alloc_scaled_new(&ws->sys, type, h, so->atol, so->rtol, 1.0, 0.0, scale);
  } else {
    ws->drv = gsl_odeiv2_driver_alloc_standard_new(&ws->sys, type, h, so->atol, so->rtol, 1.0, 0.0);
  }
  ws->drv_type = type;
  ws->drv_n = (size_t)n;
  ws->drv_model = scaled ? n_model : n;
  ws->drv_atol = so->atol;
  ws->drv_rtol = so->rtol;
  ws->drv_catol = so->channel_atol;
  return ws->drv;
}
