/*
** src/sim_impl.h: the simulator's internals, shared by its files (not
** API).  Split the way GSL splits ode-initval2:
**   src/model.c     a model's lifecycle (parameters, work vector)
**   src/wheels.c    the wheel inputs: offsets, pieces, breakpoints
**   src/channels.c  the channels' states appended to the model's
**   src/dense.c     samples from the quintic Hermite interpolant
**   src/events.c    switching functions of the non-linear laws
**   src/solver.c    steppers, solver defaults and the workspace
**   src/rkck.c      the default stepper (Cash-Karp) in our own loop
**   src/sim.c       the driver: segments, steps, hd_simulate
*/
#ifndef HD_SIM_IMPL_H
#define HD_SIM_IMPL_H

#include <gsl/gsl_odeiv2.h>

#include "humpdyn/sim.h"
#include "inline.h"

/* The channels of a case and where their states sit in the state vector. */
typedef struct sim_channels {
  const hd_channel *ch;
  int n;          /* channels */
  int states;     /* their filters and quadratures are states integrated with the model
                     (solver.channel_states), else weighed on the samples afterwards */
  int n_dof;
  int n_model;    /* the model's own states, 2 n_dof; channel states follow */
  int n_state;    /* all states */
  int *at;        /* per channel: index of its first state */
  int *same_signal; /* per channel: the first channel with the same signal (exact_jerk too) */
  double *g;      /* n_model scratch: da/dx of a channel's input */
} sim_channels;

/* The most bisections locating one switch (events.c). */
#define SIM_BISECTIONS 100

/* Per input, what wheels.c remembers from segment to segment of a case:
   the soft run of pieces found last (first .. last, NULL: none yet), and
   the two runs compared last and whether they are alike. */
typedef struct sim_run_cache {
  const hd_piece *first, *last;
  const hd_piece *cmp_a, *cmp_b;
  int cmp_alike;
} sim_run_cache;

/* One case being integrated. */
typedef struct sim_ctx {
  const hd_case *c;
  const hd_model *m;
  /* the model's functions this case runs (its type's, or their
     *_bilinear_off variants: hd_model_bilinear_off) */
  void (*rhs)(const double *x, const double *u, const double *ud, const double *w, double *dxdt);
  void (*state_accel)(const double *x, const double *u, const double *ud, const double *udd, const double *w,
                      const double *f, double *xdd);
  void (*outputs)(const double *x, const double *u, const double *ud, const double *w, double *y);
  int n_dof, n_state, n_input, n_output;
  int n_model;              /* 2 n_dof */
  sim_channels cs;
  double *jbuf;             /* the model's Jacobian (n_model^2) and a derivative, when channels are appended */
  const double *jac_cleared; /* the Jacobian matrix cleared in this case (the model writes its pattern only) */
  double v;
  double *off;              /* per input: s = v t - off */
  const hd_profile **track; /* per input */
  const hd_piece **piece;   /* per input, the current segment's piece (NULL: z = 0) */
  int *live, n_live;        /* the segment's inputs evaluated at every call */
  int *copy, n_copy;        /* pairs (j, i): input j repeats input i (same piece, same place) */
  int *deriv;               /* per input: it reads its height profile's derivative (an effective slope) */
  const hd_piece **run_last; /* per input: the last piece of the soft run its piece starts, or NULL */
  const hd_piece **hint;    /* per input: the piece of that run it read last (wheels.c's run_piece) */
  sim_run_cache *runs;      /* per input: the soft run found last, the runs compared last (wheels.c) */
  int global;               /* evaluate inputs by position (no segments) */
  double *u, *ud, *udd;
  long n_rhs, n_jac, n_accel;
  /* switching functions of non-linear laws (events) */
  int n_event;
  int *active;              /* which are real kinks at this case's parameters */
  double *g0, *g1, *gm;     /* at the step start, end, and a bisection point */
  double *gp, tp;           /* at the last accepted step's start tp (gp, have_gp: sim.c's predicted_switch) */
  int have_gp;
  int *predict, n_predict;  /* the one-sided laws that are kinks here (kinds 1 and 2, active): predicted_switch's */
  double *yi;               /* scratch state for the bisection */
  double *path_t, *path_g;  /* the bisection's last path: its midpoints, the switching functions there
                               (SIM_BISECTIONS and SIM_BISECTIONS n_event) */
  double *ill_t, *ill_g;    /* the same for the Illinois iterates of one-sided laws (events.c) */
  int events_started;
  /* the channels weighed on the samples afterwards (sim_weigh_samples):
     the breakpoints noted so far (in ws->brk), the outputs' scratch, and
     at a located switch (sim.c's note_switch) the states on either side
     (ys: 2 n_model), the derivatives there (fl, al before; fr, ar after)
     and the switching functions' scratch (gsw) */
  int weigh;
  hd_workspace *ws;
  size_t n_brk;
  double *bout, *ys, *fl, *al, *fr, *ar, *gsw;
  int have_left, have_right;
} sim_ctx;

/* Dense output: the samples of a case as the steps go by. */
typedef struct sampler {
  sim_ctx *s;
  hd_result *r;
  size_t next;     /* next sample index */
  double dt;
  double *yi;      /* interpolated state */
  double *fs, *as; /* derivative and second derivative at a sample (exact jerk) */
  int need_jerk;   /* some channel samples the exact jerk */
  /* the step being sampled, for the channels' jerk from its interpolant:
     per channel the projections on its coefficients of the velocities,
     accelerations and jerks at both ends (6 each) */
  double ta, ih;   /* its start and 1 / its length */
  int finite;      /* every second derivative of the step finite */
  double *proj;    /* 6 per channel */
} sampler;

/* The per-thread memory of hd_simulate_ws, kept from case to case: one
   block of doubles, one of ints, the input pointers, the breakpoints, and
   the GSL driver with the settings it was made for. */
struct hd_workspace {
  double *dbl;
  size_t dbl_cap;
  int *ints;
  size_t int_cap;
  const hd_piece **pieces;
  size_t pieces_cap;
  const hd_profile **tracks;
  size_t tracks_cap;
  sim_run_cache *runs;
  size_t runs_cap;
  double *ends;
  size_t ends_cap;
  double *scale;
  size_t scale_cap;
  gsl_odeiv2_driver *drv;
  const gsl_odeiv2_step_type *drv_type;
  size_t drv_n;
  int drv_model;  /* states at scale 1 (the rest at channel_atol / atol) */
  double drv_atol, drv_rtol, drv_catol;
  gsl_odeiv2_system sys;
  sim_ctx s;
  hd_filter_step *steps; /* the channels' filters discretised over the sample interval */
  size_t steps_cap;
  double *brk;           /* the channels' inputs at the breakpoints (sim_weigh_samples) */
  size_t brk_cap;
  hd_result res;    /* hd_case_run's samples of a case whose series is not kept */
  double *scratch;  /* hd_case_run's scaled output samples */
  size_t scratch_cap;
};

/* The element-wise kernels (the stepper's stages, dense output, the
   weighting filters on the samples) are compiled twice on x86-64: each is
   an inline body with two thin callers, one compiled for AVX2
   (HD_TARGET_AVX2), one for the baseline, and sim_vector_avx2() says which
   runs (AVX2 where the CPU has it).  The two are the same operations in the
   same order: the build has no floating-point contraction
   (-ffp-contract=off, and AVX2 does not include FMA) and no sum is
   reassociated; the wider vectors only do more elements at once, so both
   give the same bits (tests/unit/fastpath.c runs cases both ways and
   compares them).  sim_vector_force makes a test choose. */
#define HD_KERNEL HD_ALWAYS_INLINE
#if defined(__GNUC__) && defined(__x86_64__)
#define HD_TARGET_AVX2 __attribute__((target("avx2")))
#define HD_HAVE_AVX2 1
#else
#define HD_HAVE_AVX2 0
#endif
/* whether the AVX2 callers run (the CPU's answer, or the forced one) */
int sim_vector_avx2(void);
/* force the AVX2 callers on (1) or off (0), or back to the CPU's answer
   (-1); for tests */
void sim_vector_force(int avx2);

/* wheels.c: inputs at t, u and ud (what the right-hand side, the outputs
   and the switching functions read), or all three with udd */
void sim_eval_inputs(sim_ctx *s, double t);
void sim_eval_inputs_all(sim_ctx *s, double t);
void sim_setup_offsets(sim_ctx *s);
void sim_select_pieces(sim_ctx *s, double tm);
size_t sim_segment_ends(const sim_ctx *s, hd_workspace *ws);

/* channels.c */
int sim_channel_states(const hd_channel *ch);
double sim_channel_input(const sim_channels *cs, const hd_channel *ch, const double *f);
double sim_channel_weighted(const hd_channel *ch, const double *xf, double a);
void sim_channel_rhs(const sim_channels *cs, const double *y, double *f);
void sim_channel_accel(const sim_channels *cs, const double *y, const double *f, double *xdd);
void sim_channel_jacobian(const sim_channels *cs, const double *y, const double *f, double *J, double *dfdt);
/* The channels' weighted signals and quadratures from their samples'
   accelerations (HD_CH_A) and jerks (in the HD_CH_Q4 slot until the
   quadrature replaces them) and those on both sides of
   the n_brk breakpoints inside the window (brk: per breakpoint its time,
   then per channel a and j before, a and j after it); steps has room for
   a discretised filter per channel. */
hd_status sim_weigh_samples(const hd_case *c, hd_result *r, hd_filter_step *steps, const double *brk, size_t n_brk);

/* dense.c */
double sim_sample_time(const sampler *sp, size_t k);
void sim_record(sampler *sp, size_t k, double t, const double *y, const double *xdd);
void sim_interpolate(int n, double ta, double tb, double t, const double *y0, const double *f0, const double *a0,
                     const double *y1, const double *f1, const double *a1, int finite, double *out);
/* whether every y[i] is finite (the driver's states and derivatives) */
int sim_all_finite(const double *y, int n);
int sim_finite_pair(int n, const double *a0, const double *a1);
void sim_sample_step(sampler *sp, double ta, double tb, const double *y0, const double *f0, const double *a0,
                     const double *y1, const double *f1, const double *a1);

/* events.c */
double sim_find_event(sim_ctx *s, double ta, double tb, const double *y0, const double *f0, const double *a0,
                      const double *y1, const double *f1, const double *a1);
void sim_segment_events(sim_ctx *s, hd_result *r, double t, const double *y);
void sim_event_stats(sim_ctx *s, hd_result *r, double ta, double tb);

/* The right-hand side of the whole state at (t, y), inline for the
   steppers' stages. */
static inline void sim_deriv(sim_ctx *s, double t, const double *y, double *f)
{
  sim_eval_inputs(s, t);
  s->rhs(y, s->u, s->ud, s->m->w, f);
  if (s->cs.states)
    sim_channel_rhs(&s->cs, y, f);
  s->n_rhs++;
}

/* sim.c: the right-hand side (GSL's form) and the exact second derivative
   of the whole state at t, given f = dy/dt there */
int sim_func(double t, const double y[], double f[], void *params);
void sim_second_derivative(sim_ctx *s, double t, const double *y, const double *f, double *xdd);

/* rkck.c: one Cash-Karp step (k: 6 n doubles of stages) and GSL's
   standard step-size rule */
void sim_rkck_step(sim_ctx *s, double t, double h, const double *restrict y, const double *restrict k1,
                   double *restrict yout, double *restrict yerr, double *restrict k);
int sim_std_hadjust(int n, unsigned ord, double atol, double rtol, const double *y, const double *yerr,
                    const double *yp, double *h);

/* sim.c: room for the statistics of ne switching functions in r (kept
   where large enough) */
hd_status sim_event_arrays(hd_result *r, int ne);

/* solver.c */
const gsl_odeiv2_step_type *sim_step_type(int stepper);
gsl_odeiv2_driver *sim_driver(hd_workspace *ws, const hd_case *c, int n, int n_model, double h);

#endif
