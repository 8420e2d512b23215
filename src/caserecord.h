/*
** src/caserecord.h: a case's result as the text of its journal record
** (internal): the bytes hd.record's encoder writes for the result table
** sim.run returns without counters (src/lrun.c's push_result: status,
** message, cpu_s, metrics per output, channels, contacts, seats; the
** keys of every table in strcmp order, a NaN left out, a count as an
** integer), written in plain C by the worker thread that ran the case.
*/
#ifndef HD_CASERECORD_H
#define HD_CASERECORD_H

#include "humpdyn/case.h"
#include "recordtext.h"

/* The record of res, a case of n_outputs outputs, n_channels channels and
   n_seats seats; contact_laws[k] names its k-th contact row (the model's
   switching functions of contact laws, in order), appended to t. */
void hd_case_record(const hd_case_result *res, int n_outputs, int n_channels, int n_seats,
                    const char *const *contact_laws, hd_rtext *t);

#endif
