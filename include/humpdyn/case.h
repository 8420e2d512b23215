/*
** include/humpdyn/case.h: one case, whole: prepare the model at the
** case's parameters, integrate it, evaluate its metrics.  What the
** command line, sweeps and studies run for every case, usable from C
** without Lua (tests/unit/case.c drives it).
**
** A case that fails (a parameter check, a numerical failure, out of
** memory) has a status saying why and NaN metrics; it is never dropped.
*/
#ifndef HUMPDYN_CASE_H
#define HUMPDYN_CASE_H

#include "humpdyn/catalogue.h"
#include "humpdyn/evaluate.h"
#include "humpdyn/sim.h"

typedef struct hd_case_spec {
  const hd_model_type *type;
  const double *params;       /* n_param values; NULL: the model's defaults */
  const hd_road *road;
  double speed;               /* m/s */
  double t_end;               /* s */
  size_t n_samples;
  hd_solver solver;
  const int *outputs;         /* outputs (0-based) with the thesis's metrics (HD_SRC_OUTPUT) */
  int n_outputs;
  double scale;               /* factor on those outputs' samples (1/g for units of g) */
  const hd_channel *channels; /* channels with the standards' metrics */
  const int *spine2004;       /* per channel: also the ISO 2631-5:2004 dose (NULL: none) */
  int n_channels;
  const hd_seat *seats;       /* seats whose channels are evaluated together (HD_SRC_SEAT) */
  int n_seats;
  int keep_series;            /* keep the samples (and the state) in the result */
} hd_case_spec;

typedef struct hd_case_result {
  hd_status status;   /* HD_OK, or why the case failed */
  char message[256];  /* "" or what went wrong, naming the parameter check */
  /* metric values, HD_METRIC_COUNT per row, NAN where one does not apply
     (and everywhere when the case failed): rows 0 .. n_outputs - 1 the
     outputs, then the channels, then the model's contact laws
     (n_contacts rows, in the order of its switching functions), then the
     seats (n_seats rows) */
  double *values;
  int n_rows, n_contacts, n_seats;
  size_t values_cap;
  hd_result sim;      /* counters and contact statistics; the samples only with keep_series */
  double cpu_s;       /* the case's CPU time: prepare, integrate, evaluate */
} hd_case_result;

void hd_case_result_init(hd_case_result *out);
void hd_case_result_free(hd_case_result *out);

/* The values of row `row` of a result (HD_METRIC_COUNT of them). */
#define hd_case_values(out, row) ((out)->values + (size_t)(row) * HD_METRIC_COUNT)

/* Run one case with the memory of ws (one per thread); out is reused from
   case to case (hd_case_result_init it once).  Returns out->status. */
hd_status hd_case_run(const hd_case_spec *spec, hd_workspace *ws, hd_case_result *out);

#endif
