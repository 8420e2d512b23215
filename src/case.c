/*
** src/case.c: one case, whole (include/humpdyn/case.h).
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "grow.h"
#include "humpdyn/case.h"
#include "humpdyn/evaluate.h"
#include "sim_impl.h"

static double thread_cpu(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void hd_case_result_init(hd_case_result *out)
{
  memset(out, 0, sizeof *out);
  hd_result_init(&out->sim);
}

void hd_case_result_free(hd_case_result *out)
{
  free(out->values);
  hd_result_free(&out->sim);
  memset(out, 0, sizeof *out);
}

/* The value rows of a case, every value NAN. */
static hd_status reset_values(hd_case_result *out, const hd_case_spec *spec)
{
  out->n_contacts = hd_model_contact_laws(spec->type, NULL);
  out->n_seats = spec->n_seats;
  out->n_rows = spec->n_outputs + spec->n_channels + out->n_contacts + spec->n_seats;
  size_t n = (size_t)(out->n_rows > 0 ? out->n_rows : 1) * HD_METRIC_COUNT;
  double *v = hd_grow(out->values, &out->values_cap, n, sizeof *v);
  if (v == NULL)
    return HD_ENOMEM;
  out->values = v;
  for (size_t k = 0; k < n; k++)
    v[k] = NAN;
  return HD_OK;
}

static hd_status fail(hd_case_result *out, hd_status st, const char *msg)
{
  out->status = st;
  snprintf(out->message, sizeof out->message, "%s", msg);
  for (size_t k = 0; out->values != NULL && k < (size_t)out->n_rows * HD_METRIC_COUNT; k++)
    out->values[k] = NAN;
  return st;
}

/* The counters and contact statistics of a result kept in the workspace,
   into the case's own (small) result, without the samples. */
static hd_status keep_summary(hd_result *dst, const hd_result *src)
{
  if (sim_event_arrays(dst, src->n_event) != HD_OK)
    return HD_ENOMEM;
  memcpy(dst->event_down, src->event_down, (size_t)src->n_event * sizeof *dst->event_down);
  memcpy(dst->event_first, src->event_first, (size_t)src->n_event * sizeof(double));
  memcpy(dst->event_below, src->event_below, (size_t)src->n_event * sizeof(double));
  dst->n_event = src->n_event;
  dst->n_rhs = src->n_rhs;
  dst->n_jac = src->n_jac;
  dst->n_accel = src->n_accel;
  dst->n_steps = src->n_steps;
  dst->n_rejected = src->n_rejected;
  dst->n_segments = src->n_segments;
  dst->n_events = src->n_events;
  dst->status = src->status;
  memcpy(dst->message, src->message, sizeof dst->message);
  return HD_OK;
}

/* The thesis's metrics of each output: its samples scaled, then
   Appendix A's formulas (src/evaluate.c). */
static hd_status output_metrics(const hd_case_spec *spec, hd_workspace *ws, const hd_result *r,
                                hd_case_result *out)
{
  size_t n = r->n_samples, no = (size_t)spec->type->n_output;
  double *a = hd_grow(ws->scratch, &ws->scratch_cap, n, sizeof *a);
  if (a == NULL)
    return HD_ENOMEM;
  ws->scratch = a;
  for (int k = 0; k < spec->n_outputs; k++) {
    size_t j = (size_t)spec->outputs[k];
    for (size_t s = 0; s < n; s++)
      a[s] = r->out[s * no + j] * spec->scale;
    hd_output_evaluate(r->t, a, n, hd_case_values(out, k));
  }
  return HD_OK;
}

/* The contact laws' lift-offs and time off the road. */
static void contact_metrics(const hd_case_spec *spec, const hd_result *r, hd_case_result *out)
{
  int row = spec->n_outputs + spec->n_channels;
  for (int k = 0; k < r->n_event; k++) {
    if (spec->type->event_kinds[k] != 1)
      continue;
    double *v = hd_case_values(out, row++);
    v[HD_M_LIFTOFFS] = (double)r->event_down[k];
    v[HD_M_AIRBORNE] = r->event_below[k];
  }
}

/* The seats' axes together (src/seat.c), from their channels' rows. */
static void seat_metrics(const hd_case_spec *spec, const hd_result *r, hd_case_result *out)
{
  int row = spec->n_outputs + spec->n_channels + out->n_contacts;
  double T = r->t[r->n_samples - 1] - r->t[0];
  for (int k = 0; k < spec->n_seats; k++) {
    const hd_seat *st = &spec->seats[k];
    const int ch[4] = {st->x, st->y, st->z, st->floor};
    const double *rows[4];
    for (int i = 0; i < 4; i++)
      rows[i] = ch[i] >= 0 && ch[i] < spec->n_channels ? hd_case_values(out, spec->n_outputs + ch[i]) : NULL;
    hd_seat_evaluate(rows[0], rows[1], rows[2], rows[3], T, hd_case_values(out, row + k));
  }
}

/* Prepare, integrate, evaluate; every failure lands in out->status with
   a message, the metrics NaN. */
static hd_status run(const hd_case_spec *spec, hd_workspace *ws, hd_case_result *out)
{
  hd_model m;
  int check = 0;
  if (reset_values(out, spec) != HD_OK)
    return fail(out, HD_ENOMEM, "out of memory");
  hd_status st = hd_model_init(&m, spec->type, spec->params, &check);
  if (st != HD_OK) {
    const char *why = hd_model_check_message(spec->type, check);
    char msg[sizeof out->message];
    if (st == HD_EINPUT && why != NULL)
      snprintf(msg, sizeof msg, "parameter check failed: %s", why);
    else if (st == HD_EINPUT)
      snprintf(msg, sizeof msg, "parameter check %d failed", check);
    else
      snprintf(msg, sizeof msg, "%s", hd_strerror(st));
    return fail(out, st, msg);
  }
  hd_case c;
  c.model = &m;
  c.road = spec->road;
  c.speed = spec->speed;
  c.t_end = spec->t_end;
  c.n_samples = spec->n_samples;
  c.solver = spec->solver;
  c.keep_state = spec->keep_series;
  c.channels = spec->channels;
  c.n_channels = spec->n_channels;
  hd_result *r = spec->keep_series ? &out->sim : &ws->res;
  st = hd_simulate_ws(&c, ws, r);
  hd_model_free(&m);
  if (!spec->keep_series && keep_summary(&out->sim, r) != HD_OK)
    return fail(out, HD_ENOMEM, "out of memory");
  if (st != HD_OK)
    return fail(out, st, r->message);
  if (output_metrics(spec, ws, r, out) != HD_OK)
    return fail(out, HD_ENOMEM, "out of memory for the metrics");
  for (int k = 0; k < spec->n_channels; k++) {
    int dose = spec->spine2004 != NULL && spec->spine2004[k];
    double *v = hd_case_values(out, spec->n_outputs + k);
    if (hd_channel_evaluate(r, &spec->channels[k], k, spec->n_channels, dose, v) != HD_OK)
      return fail(out, HD_ENOMEM, "out of memory for the metrics");
  }
  contact_metrics(spec, r, out);
  seat_metrics(spec, r, out);
  out->status = HD_OK;
  out->message[0] = '\0';
  return HD_OK;
}

hd_status hd_case_run(const hd_case_spec *spec, hd_workspace *ws, hd_case_result *out)
{
  double t0 = thread_cpu();
  out->status = HD_OK;
  out->message[0] = '\0';
  run(spec, ws, out);
  out->cpu_s = thread_cpu() - t0;
  return out->status;
}
