/*
** tests/unit/case.c: hd_case_run from C, without Lua: a case's metrics
** against hd_simulate and the formulas themselves; the same numbers, to
** the bit, from a fresh workspace and from one reused across models of
** other sizes; failed cases (a parameter check, a numerical failure, a bad
** window) with their status, message and NaN metrics; contact rows; the
** samples kept only when asked; the catalogue's columns.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "humpdyn/case.h"
#include "humpdyn/evaluate.h"
#include "humpdyn/metrics.h"
#include "humpdyn/weighting.h"
#include "tap.h"

extern const hd_model_type hd_model_quarter_car, hd_model_full_car_8dof, hd_model_full_car_8dof_liftoff;

/* The thesis input over two 10 cm humps (R = 0.381 m, gap S_cr), both tracks. */
static void thesis_road(hd_road *road)
{
  hd_road_init(road);
  double S = hd_critical_spacing(0.10, 0.381);
  hd_profile_thesis_circular(&road->track[0], 2, 0.10, 0.381, S);
  hd_profile_thesis_circular(&road->track[1], 2, 0.10, 0.381, S);
}

static int output_index(const hd_model_type *t, const char *name)
{
  for (int i = 0; i < t->n_output; i++)
    if (strcmp(t->output_names[i], name) == 0)
      return i;
  return -1;
}

static hd_case_spec spec_of(const hd_model_type *t, const hd_road *road, const int *outputs, int n_outputs)
{
  hd_case_spec s;
  memset(&s, 0, sizeof s);
  s.type = t;
  s.road = road;
  s.speed = 20 / 3.6;
  s.t_end = 2.0;
  s.n_samples = 1002;
  hd_solver_default(&s.solver);
  s.outputs = outputs;
  s.n_outputs = n_outputs;
  s.scale = 1.0;
  return s;
}

/* Every value of two results equal to the bit (NaN equal to NaN). */
static int same_values(const hd_case_result *a, const hd_case_result *b)
{
  if (a->n_rows != b->n_rows)
    return 0;
  for (int k = 0; k < a->n_rows * HD_METRIC_COUNT; k++) {
    double x = a->values[k], y = b->values[k];
    if (!(x == y || (x != x && y != y)))
      return 0;
  }
  return 1;
}

static int all_nan(const hd_case_result *r)
{
  for (int k = 0; k < r->n_rows * HD_METRIC_COUNT; k++)
    if (r->values[k] == r->values[k])
      return 0;
  return 1;
}

int main(void)
{
  hd_road road;
  thesis_road(&road);
  const hd_model_type *q = &hd_model_quarter_car, *f = &hd_model_full_car_8dof;
  int qa = output_index(q, "a_body");
  hd_workspace *ws = hd_workspace_new();
  hd_case_result res;
  hd_case_result_init(&res);

  /* a case against hd_simulate and Appendix A's formulas */
  hd_case_spec s = spec_of(q, &road, &qa, 1);
  hd_status st = hd_case_run(&s, ws, &res);
  tap_ok(st == HD_OK && res.message[0] == '\0', "quarter car over two humps runs (%s)", res.message);
  hd_model m;
  hd_model_init(&m, q, NULL, NULL);
  hd_case c = {&m, &road, s.speed, s.t_end, s.n_samples, s.solver, 0, NULL, 0};
  hd_result r;
  hd_simulate(&c, &r);
  double *a = malloc(r.n_samples * sizeof *a), direct[HD_METRIC_COUNT];
  for (size_t k = 0; k < r.n_samples; k++)
    a[k] = r.out[k * (size_t)q->n_output + (size_t)qa];
  hd_output_evaluate(r.t, a, r.n_samples, direct);
  const double *v = hd_case_values(&res, 0);
  tap_ok(v[HD_M_VDV] == direct[HD_M_VDV] && v[HD_M_PEAK] == direct[HD_M_PEAK] && v[HD_M_JERK] == direct[HD_M_JERK] &&
           v[HD_M_RMS] == direct[HD_M_RMS],
         "hd_case_run's metrics = hd_simulate + hd_output_evaluate, to the bit (VDV %.6g m/s^1.75)", v[HD_M_VDV]);
  tap_ok(v[HD_M_VDV] == hd_vdv_trapz(r.t, a, r.n_samples, 1), "the VDV is the trapezoidal VDV of the samples");
  tap_ok(res.sim.n_rhs == r.n_rhs && res.sim.n_steps == r.n_steps && res.sim.n_segments == r.n_segments,
         "the solver's counters are the simulation's (%ld steps)", res.sim.n_steps);
  tap_ok(res.sim.t == NULL && res.sim.out == NULL, "the samples are not kept unless asked");
  tap_ok(v[HD_M_VDV_W] != v[HD_M_VDV_W] && v[HD_M_LIFTOFFS] != v[HD_M_LIFTOFFS],
         "the metrics of other signals are NaN on an output's row");
  free(a);
  hd_result_free(&r);
  hd_model_free(&m);

  /* units of g: the samples are scaled */
  hd_case_result g;
  hd_case_result_init(&g);
  hd_case_spec sg = s;
  sg.scale = 1 / 9.81;
  hd_case_run(&sg, ws, &g);
  tap_near(hd_case_values(&g, 0)[HD_M_VDV], v[HD_M_VDV] / 9.81, 1e-14, "scale 1/g divides the VDV by g");

  /* the standards' channels: Wk and the lumbar filter, integrated */
  hd_filter wk, lumbar;
  hd_weighting_filter("Wk", &wk);
  hd_weighting_filter("ISO2631-5", &lumbar);
  int fd = output_index(f, "a_driver"), dz = 4; /* a_driver = qddot of z_D, the fifth coordinate */
  double coef[8] = {0};
  coef[dz] = 1.0;
  hd_channel ch[2] = {{fd, coef, &wk, 1, 1}, {fd, coef, &lumbar, 0, 0}};
  int spine[2] = {0, 1};
  hd_case_spec sf = spec_of(f, &road, &fd, 1);
  sf.channels = ch;
  sf.spine2004 = spine;
  sf.n_channels = 2;
  hd_case_result full;
  hd_case_result_init(&full);
  tap_ok(hd_case_run(&sf, ws, &full) == HD_OK && full.n_rows == 3, "8-DOF car with a weighted and a lumbar channel");
  const double *w = hd_case_values(&full, 1), *l = hd_case_values(&full, 2);
  tap_ok(w[HD_M_VDV_W] > 0 && w[HD_M_RMS_W] > 0 && w[HD_M_MTVV_LIN] > 0 && w[HD_M_JERK_EXACT] == w[HD_M_JERK_EXACT],
         "weighted channel: vdv_w %.4g, rms_w %.4g, mtvv %.4g, exact jerk %.4g", w[HD_M_VDV_W], w[HD_M_RMS_W],
         w[HD_M_MTVV_LIN], w[HD_M_JERK_EXACT]);
  tap_near(w[HD_M_EVDV], 1.4 * w[HD_M_RMS_W] * pow(2.0, 0.25), 1e-14, "eVDV = 1.4 rms_w T^(1/4)");
  tap_ok(l[HD_M_DZ2018] > 0 && l[HD_M_DZ2004] > 0 && w[HD_M_DZ2018] != w[HD_M_DZ2018],
         "lumbar channel: dz2018 %.4g, dz2004 %.4g (NaN on the weighted one)", l[HD_M_DZ2018], l[HD_M_DZ2004]);

  /* one workspace for models of other sizes, in turn: the same bits as fresh ones */
  hd_case_result again, fresh_full;
  hd_case_result_init(&again);
  hd_case_result_init(&fresh_full);
  hd_case_run(&s, ws, &again);
  tap_ok(same_values(&again, &res), "a reused workspace (after the 8-DOF car) gives the quarter car's numbers to the bit");
  hd_workspace *ws2 = hd_workspace_new();
  hd_case_run(&sf, ws2, &fresh_full);
  tap_ok(same_values(&fresh_full, &full), "a fresh workspace gives the 8-DOF car's numbers to the bit");
  hd_workspace_free(ws2);

  /* failures are results: a parameter check, a numerical failure, a bad window */
  double p[5];
  memcpy(p, q->param_defaults, sizeof p);
  p[1] = -1.0; /* m_u */
  hd_case_spec bad = s;
  bad.params = p;
  hd_case_result fail;
  hd_case_result_init(&fail);
  st = hd_case_run(&bad, ws, &fail);
  tap_ok(st == HD_EINPUT && strstr(fail.message, "m_u") != NULL && all_nan(&fail),
         "a failed parameter check: HD_EINPUT, the check's message (%s), NaN metrics", fail.message);
  memcpy(p, q->param_defaults, sizeof p);
  p[1] = 1e-9; /* a wheel of a microgram: the step limit */
  bad.solver.max_steps = 2000;
  hd_case_run(&bad, ws, &fail);
  tap_ok(fail.status == HD_ENUMERIC && strstr(fail.message, "step") != NULL && all_nan(&fail),
         "a numerical failure: HD_ENUMERIC (%s), NaN metrics", fail.message);
  hd_case_spec win = s;
  win.n_samples = 1;
  hd_case_run(&win, ws, &fail);
  tap_ok(fail.status == HD_EINPUT && strstr(fail.message, "bad case") != NULL && all_nan(&fail),
         "one sample is not a window: HD_EINPUT (%s)", fail.message);
  /* a road built for another model's inputs (a cushion for the car, 4
     inputs, given to the quarter car's 1) */
  hd_road other;
  hd_road_init(&other);
  other.inputs = calloc(4, sizeof *other.inputs);
  other.n_inputs = 4;
  for (int j = 0; j < 4; j++)
    hd_profile_init(&other.inputs[j]);
  hd_case_spec misfit = s;
  misfit.road = &other;
  hd_case_run(&misfit, ws, &fail);
  tap_ok(fail.status == HD_EINPUT && strstr(fail.message, "built for a model with 4 inputs, not 1") != NULL && all_nan(&fail),
         "a road built for another model's inputs: HD_EINPUT (%s)", fail.message);
  hd_road_free(&other);
  hd_case_run(&s, ws, &fail);
  tap_ok(fail.status == HD_OK && same_values(&fail, &res), "a result reused after failures is whole again");

  /* a contact law's rows; the samples when asked */
  const hd_model_type *lt = &hd_model_full_car_8dof_liftoff;
  int la = output_index(lt, "a_body");
  hd_road env;
  hd_road_init(&env);
  hd_profile_thesis_circular(&env.track[0], 1, 0.12, 0.381, 0);
  hd_profile_thesis_circular(&env.track[1], 1, 0.12, 0.381, 0);
  hd_case_spec sl = spec_of(lt, &env, &la, 1);
  sl.speed = 60 / 3.6;
  sl.keep_series = 1;
  hd_case_result lift;
  hd_case_result_init(&lift);
  st = hd_case_run(&sl, ws, &lift);
  tap_ok(st == HD_OK && lift.n_contacts == 4 && lift.n_rows == 5,
         "the lift-off car: a row per contact law (%d)", lift.n_contacts);
  double most = 0;
  for (int k = 0; k < lift.n_contacts; k++)
    most = fmax(most, hd_case_values(&lift, 1 + k)[HD_M_LIFTOFFS]);
  tap_ok(most >= 1, "a 12 cm step of the thesis input at 60 km/h lifts a wheel (%g lift-offs)", most);
  tap_ok(lift.sim.n_samples == 1002 && lift.sim.t != NULL && lift.sim.t[1001] == 2.0 && lift.sim.x != NULL,
         "keep_series keeps the samples and the state");

  /* the catalogue's columns */
  char col[64];
  hd_metric_column(HD_M_VDV_W, "a_driver", "Wk", col, sizeof col);
  tap_ok(strcmp(col, "vdv_wk_driver") == 0, "column of vdv_w for a_driver, Wk: %s", col);
  hd_metric_column(HD_M_AIRBORNE, "tyre_FL", "", col, sizeof col);
  tap_ok(strcmp(col, "airborne_s_tyre_FL") == 0, "column of airborne_s for tyre_FL: %s", col);
  int need = hd_metric_column(HD_M_MTVV_EXP, "a_driver", "Wk", col, 8);
  tap_ok(need == 18 && strlen(col) == 7, "a short buffer: the length it needs (%d), the text cut and terminated", need);
  int keys_ok = 1;
  for (int k = 0; k < HD_METRIC_COUNT; k++)
    keys_ok &= hd_metric_find(hd_metric_catalogue[k].key) == k;
  tap_ok(keys_ok, "every key of the catalogue finds its own entry (%d metrics)", HD_METRIC_COUNT);

  hd_case_result_free(&res);
  hd_case_result_free(&g);
  hd_case_result_free(&full);
  hd_case_result_free(&again);
  hd_case_result_free(&fresh_full);
  hd_case_result_free(&fail);
  hd_case_result_free(&lift);
  hd_workspace_free(ws);
  hd_road_free(&road);
  hd_road_free(&env);
  return tap_done();
}
