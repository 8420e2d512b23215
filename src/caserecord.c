/*
** src/caserecord.c: a case's result as its journal record (src/caserecord.h).
*/
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "caserecord.h"
#include "humpdyn/catalogue.h"

/* The metrics of a result row of each kind in the order of their keys (a
   table's keys as hd.record sorts them: strcmp), -1 for a contact row's
   "name"; made once, before any worker writes a record. */
enum { ROW_OUTPUT, ROW_CHANNEL, ROW_CONTACT, ROW_SEAT, ROW_KINDS };
static int order[ROW_KINDS][HD_METRIC_COUNT + 1], n_order[ROW_KINDS];
static pthread_once_t order_once = PTHREAD_ONCE_INIT;

static const char *key_of(int q)
{
  return q < 0 ? "name" : hd_metric_catalogue[q].key;
}

static int cmp_keys(const void *a, const void *b)
{
  return strcmp(key_of(*(const int *)a), key_of(*(const int *)b));
}

/* The metrics a row of each kind holds (push_metrics's rule: a channel's
   row the weighted and lumbar ones), sorted by key. */
static void make_orders(void)
{
  for (int q = 0; q < HD_METRIC_COUNT; q++) {
    hd_metric_source s = hd_metric_catalogue[q].source;
    int kind = s == HD_SRC_OUTPUT ? ROW_OUTPUT
             : s == HD_SRC_WEIGHTED || s == HD_SRC_LUMBAR ? ROW_CHANNEL
             : s == HD_SRC_CONTACT ? ROW_CONTACT
             : s == HD_SRC_SEAT ? ROW_SEAT : -1;
    if (kind >= 0)
      order[kind][n_order[kind]++] = q;
  }
  order[ROW_CONTACT][n_order[ROW_CONTACT]++] = -1;
  for (int k = 0; k < ROW_KINDS; k++)
    qsort(order[k], (size_t)n_order[k], sizeof order[k][0], cmp_keys);
}

/* One row of metric values as a table: {key=value, ...} (a contact row
   with its law's name). */
static void row(hd_rtext *t, const double *v, int kind, const char *name)
{
  hd_rtext_char(t, '{');
  int first = 1;
  for (int i = 0; i < n_order[kind]; i++) {
    int q = order[kind][i];
    if (q >= 0 && v[q] != v[q])
      continue; /* NaN: the metric does not apply */
    if (!first)
      hd_rtext_char(t, ',');
    first = 0;
    const char *k = key_of(q);
    hd_rtext_key(t, k, strlen(k));
    if (q < 0)
      hd_rtext_string(t, name, strlen(name));
    else if (hd_metric_catalogue[q].kind == HD_KIND_COUNT)
      hd_rtext_integer(t, (long long)v[q]);
    else
      hd_rtext_float(t, v[q]);
  }
  hd_rtext_char(t, '}');
}

/* A list of n rows from result row `first` on, after its key. */
static void rows(hd_rtext *t, const char *key, const hd_case_result *res, int first, int n, int kind,
                 const char *const *names)
{
  hd_rtext_key(t, key, strlen(key));
  hd_rtext_char(t, '{');
  for (int k = 0; k < n; k++) {
    if (k > 0)
      hd_rtext_char(t, ',');
    row(t, hd_case_values(res, first + k), kind, names != NULL ? names[k] : NULL);
  }
  hd_rtext_char(t, '}');
  hd_rtext_char(t, ',');
}

void hd_case_record(const hd_case_result *res, int n_outputs, int n_channels, int n_seats,
                    const char *const *contact_laws, hd_rtext *t)
{
  pthread_once(&order_once, make_orders);
  int ok = res->status == HD_OK;
  hd_rtext_char(t, '{'); /* the keys in strcmp order: channels contact cpu_s message metrics seats status */
  if (ok && n_channels > 0)
    rows(t, "channels", res, n_outputs, n_channels, ROW_CHANNEL, NULL);
  if (ok && res->n_contacts > 0)
    rows(t, "contact", res, n_outputs + n_channels, res->n_contacts, ROW_CONTACT, contact_laws);
  hd_rtext_key(t, "cpu_s", 5);
  hd_rtext_float(t, res->cpu_s);
  hd_rtext_char(t, ',');
  hd_rtext_key(t, "message", 7);
  hd_rtext_string(t, res->message, strlen(res->message));
  hd_rtext_char(t, ',');
  if (ok && n_outputs > 0)
    rows(t, "metrics", res, 0, n_outputs, ROW_OUTPUT, NULL);
  if (ok && n_seats > 0)
    rows(t, "seats", res, n_outputs + n_channels + res->n_contacts, n_seats, ROW_SEAT, NULL);
  hd_rtext_key(t, "status", 6);
  hd_rtext_integer(t, (long long)res->status);
  hd_rtext_char(t, '}');
}
