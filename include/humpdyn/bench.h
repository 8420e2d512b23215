/*
** include/humpdyn/bench.h: the measurements behind `humpdyn bench`: the
** cost of one right-hand-side call of a model and of the hand-written
** Appendix B code over the same states, and the hand-written baseline of a
** whole thesis case (a plain gsl_odeiv2_driver_apply loop over the output
** times, the road evaluated wherever the driver asks, as the thesis's
** MATLAB does).
*/
#ifndef HUMPDYN_BENCH_H
#define HUMPDYN_BENCH_H

#include "humpdyn/sim.h"

/* Nanoseconds of the thread's CPU time per call of m's right-hand side
   over `calls` calls cycling through 1024 fixed pseudo-random states and
   inputs (NAN when out of memory). */
double hd_bench_rhs_ns(const hd_model *m, long calls);

/* The same for Appendix B's right-hand side transcribed as printed, and
   for the best one written by hand (hd_handwritten_rhs). */
double hd_bench_handwritten_rhs_ns(long calls);
double hd_bench_handwritten_best_rhs_ns(long calls);

/* One case with the hand-written right-hand side: gsl_odeiv2_driver_apply
   (stepper rkf45 unless another is given) from 0 to each of n output times
   in [0, t_end]; the thesis road of `road` (front input on track 1, the rear
   delayed by the wheelbase HD_THESIS_WHEELBASE) evaluated by position at
   every call.  Writes the driver's and body's accelerations (m/s^2) at the
   output times; returns HD_OK, HD_ENUMERIC on a solver failure or
   HD_ENOMEM.  *nrhs gets the RHS calls. */
hd_status hd_bench_handwritten_case(const hd_road *road, double v, double t_end, size_t n, int stepper, double rtol,
                              double atol, double *t, double *a_driver, double *a_body, long *nrhs);

#endif
