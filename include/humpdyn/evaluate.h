/*
** include/humpdyn/evaluate.h: the metrics of a simulated case, indexed by
** the catalogue (include/humpdyn/catalogue.h): the thesis's evaluation of
** an output's samples, and the standards' metrics of a channel (src/sim.c
** appends its weighting filter and quadratures to the model and samples
** them; see hd_channel).
*/
#ifndef HUMPDYN_EVALUATE_H
#define HUMPDYN_EVALUATE_H

#include "humpdyn/catalogue.h"
#include "humpdyn/sim.h"

/* The HD_SRC_OUTPUT metrics of the n samples a (at times t) into
   values[HD_M_VDV .. HD_M_RMS]; other entries are not touched. */
void hd_output_evaluate(const double *t, const double *a, size_t n, double *values);

/* The channel metrics (HD_SRC_WEIGHTED and HD_SRC_LUMBAR) of channel c of
   a result into values (HD_METRIC_COUNT entries; NAN where a metric does
   not apply to the channel: no quadratures, no exact jerk, not the lumbar
   filter, the HD_KIND_CLASS entries; other sources are not touched).
   spine2004: also the 2004 dose from the raw signal.  Returns HD_OK or
   HD_ENOMEM (a buffer for the spinal doses). */
hd_status hd_channel_evaluate(const hd_result *r, const hd_channel *ch, int c, int n_channels, int spine2004,
                              double *values);

/* A seat's axes: the channels (indices into a case's channels, -1 where
   the model declares none) of its fore-aft x and lateral y accelerations
   (weighted Wd), its vertical z (Wk) and the floor under it (Wk). */
typedef struct hd_seat {
  int x, y, z, floor;
} hd_seat;

/* The HD_SRC_SEAT metrics of a seat (src/seat.c) from its channels'
   metric rows (NULL where the axis is absent: it counts as no vibration;
   z must be given) over a window of T seconds, into values (the other
   sources are not touched; SEAT is NaN without the floor). */
void hd_seat_evaluate(const double *x, const double *y, const double *z, const double *floor, double T, double *values);

#endif
