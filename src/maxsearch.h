/*
** src/maxsearch.h: the maximum of a function over an interval where no
** closed form is known (internal): the rigid tyre's envelope
** (src/envelope.c) and the tandem's cams (src/tandem.c) both need it.
*/
#ifndef HD_MAXSEARCH_H
#define HD_MAXSEARCH_H

/* g(t, ctx): the function to maximise. */
typedef double (*hd_max_fn)(double t, const void *ctx);

/* The maximum of g over [a, b] (b > a) by 64 equal samples, the best of
   them refined by golden section within its neighbours to 1e-14
   relative: writes three candidates (the best sample and the two golden
   points) to g_out[k] at t_out[k], for the caller to keep the largest.
   The samples find the right hump where g has several; the refinement
   needs g unimodal between the neighbours only. */
void hd_max_sampled(hd_max_fn g, const void *ctx, double a, double b, double g_out[3], double t_out[3]);

#endif
