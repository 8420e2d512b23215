/*
** include/humpdyn/sim.h: one case, integrated with GSL odeiv2.
**
** A case is a model with its parameters, a road (one wheel-input profile
** per track), a speed, a time window and a solver.  hd_simulate integrates
** from the zero state, stopping and restarting at every breakpoint of every
** wheel input (piece boundaries), with the inputs evaluated by each
** piece's own formula inside a segment; between breakpoints the steps are
** free (adaptive), and the outputs are sampled at fixed times from the
** quintic Hermite interpolant of the state over each accepted step (value,
** derivative and exact second derivative at both ends), with the inputs
** exact at the sample time.
**
** The non-linear laws (bilinear, tyre contact) switch where a switching
** function of the model changes sign: a step across a switch is redone to
** end exactly there (the crossing located by bisection on the
** interpolant), so the integrator restarts at it; lift-offs of contact
** laws are counted.
*/
#ifndef HUMPDYN_SIM_H
#define HUMPDYN_SIM_H

#include <stddef.h>

#include "humpdyn/model.h"
#include "humpdyn/road.h"
#include "humpdyn/status.h"
#include "humpdyn/weighting.h"

/* A model ready for a case: its descriptor, parameters and work vector. */
typedef struct hd_model {
  const hd_model_type *type;
  double *p;        /* n_param */
  double *w;        /* n_work */
  double *input_x;  /* n_input: longitudinal positions of the inputs */
  double *input_y;  /* n_input: lateral positions */
} hd_model;

/* Prepare a model at parameters p (NULL: the defaults).  Returns HD_OK,
   HD_EINPUT when a parameter check fails (*failed_check, if not NULL, gets
   its 1-based index: hd_model_check_message says what it requires) or
   HD_ENOMEM; on failure nothing is left to free. */
hd_status hd_model_init(hd_model *m, const hd_model_type *type, const double *p, int *failed_check);
void hd_model_free(hd_model *m);

/* What parameter check `check` (1-based) of a model requires, naming its
   parameters, or NULL when the model has no such message. */
const char *hd_model_check_message(const hd_model_type *type, int check);

/* The model's contact laws (switching functions of kind 1, in their order:
   a case result's contact rows): their count, and their names into names
   (room for type->n_event) unless it is NULL. */
int hd_model_contact_laws(const hd_model_type *type, const char **names);

/* Whether m runs its type's *_bilinear_off functions: the type has them
   and every bilinear law is at ratio 1 at m's parameters (event_mask 0
   for every kind-0 switching function), so they give the same numbers as
   rhs, state_accel and outputs, without the bilinear selects. */
int hd_model_bilinear_off(const hd_model *m);
/* The same rule for a mask event_mask gave (type->n_event entries). */
int hd_model_bilinear_off_mask(const hd_model_type *type, const int *active);

typedef enum hd_stepper {
  HD_RK2, HD_RK4, HD_RKF45, HD_RKCK, HD_RK8PD, HD_RK1IMP, HD_RK2IMP, HD_RK4IMP,
  HD_BSIMP, HD_MSADAMS, HD_MSBDF, HD_STEPPER_COUNT
} hd_stepper;

/* Name of a stepper ("rkf45"), and its number by name or -1. */
const char *hd_stepper_name(int s);
int hd_stepper_find(const char *name);

typedef struct hd_solver {
  int stepper;      /* hd_stepper */
  double rtol, atol;
  double h0;        /* first step (0: automatic) */
  double hmax;      /* largest step (0: none) */
  double hfixed;    /* > 0: fixed steps of this size, no error control (order tests) */
  int breakpoints;  /* 1: stop and restart at every breakpoint (default); 0: one plain
                       integration over the window with globally evaluated inputs */
  int dense;        /* 1: free steps, Hermite samples (default); 0: a step ends at every sample */
  long max_steps;   /* give up after this many steps, accepted or not (a stiff or unstable case) */
  double channel_atol; /* absolute tolerance of the channel states (m/s^2; default 1e-6) */
  int channel_states;  /* 1: integrate the channels' filters and quadratures as states with the
                          model (a reference); 0 (default): weigh the samples after the
                          integration, exactly for the cubic through their accelerations and
                          jerks (the model's own steps) */
  int gsl_only;        /* 1: every stepper through GSL, the default Cash-Karp too (it runs in our
                          own loop, src/rkck.c, with GSL's arithmetic: the tests compare the two) */
  int predict_switches; /* 1 (default): a single-step method's step ends a little short of a
                           one-sided law's switch that the last step's chord predicts inside it
                           (sim.c's predicted_switch); 0: it tries the step across it */
} hd_solver;

void hd_solver_default(hd_solver *s);

/* A channel: a signal of the case evaluated with the metrics of the
   standards.  Its input is an acceleration output of the model, a linear
   combination of the coordinates' accelerations, sum coef[i] qddot_i (the
   output's own index gives the sampled value).  The weighting filter and
   the quadratures of the weighted signal (the integrals of a_w^2 and
   a_w^4, and the exponential running mean of a_w^2 with tau = 1 s) are
   computed on the samples after the integration, in closed form for the
   cubic through the samples' accelerations and jerks (the jerk from the
   step's interpolant, or exact with exact_jerk); with the solver's
   channel_states they are states integrated with the model instead. */
typedef struct hd_channel {
  int output;              /* index of the model output that is this signal */
  const double *coef;      /* n_dof */
  const hd_filter *filter; /* NULL: unweighted */
  int quadratures;         /* integrate a_w^2, a_w^4, running mean of a_w^2 */
  int exact_jerk;          /* also sample the exact jerk (sum coef[i] d(qddot_i)/dt) */
} hd_channel;

/* Values sampled per channel and sample (hd_result.chan). */
enum { HD_CH_A, HD_CH_AW, HD_CH_JERK, HD_CH_Q2, HD_CH_Q4, HD_CH_M, HD_CH_COUNT };

typedef struct hd_case {
  const hd_model *model;
  const hd_road *road;
  double speed;       /* m/s, > 0 */
  double t_end;       /* s */
  size_t n_samples;   /* samples at t_k = k t_end / (n_samples - 1) */
  hd_solver solver;
  int keep_state;     /* also record the state at the samples */
  const hd_channel *channels;
  int n_channels;
} hd_case;

typedef struct hd_result {
  size_t n_samples;
  double *t;        /* n_samples */
  double *u;        /* n_samples x n_input (row-major by sample) */
  double *out;      /* n_samples x n_output */
  double *x;        /* n_samples x 2 n_dof, when keep_state */
  double *chan;     /* n_samples x n_channels x HD_CH_COUNT (see the enum) */
  long n_rhs, n_jac, n_accel, n_steps, n_rejected, n_segments; /* n_accel: state_accel calls (dense output) */
  long n_events;    /* steps cut short at a switch of a non-linear law */
  int n_event;      /* switching functions of the model */
  long *event_down;     /* per switching function of a contact law: lift-offs */
  double *event_first;  /* time of the first lift-off (-1: none) */
  double *event_below;  /* time spent off the road */
  hd_status status;     /* HD_OK, or why the case failed, described in message */
  char message[256];
  size_t cap[8];        /* (private) allocated sizes of the eight arrays, for reuse */
} hd_result;

/* Integrate one case into a fresh result.  Returns HD_OK, HD_EINPUT (a
   case the simulator cannot take: speed, window, samples, stepper),
   HD_ENUMERIC (non-finite state, step-size underflow, the step limit, a
   stepper error) or HD_ENOMEM; the result always holds a message when it
   fails.  Free with hd_result_free. */
hd_status hd_simulate(const hd_case *c, hd_result *r);

/* The memory a case needs besides its result (states, breakpoints, the
   GSL driver), kept from one case to the next: one per thread, sized by
   the cases it sees (no fixed limits). */
typedef struct hd_workspace hd_workspace;
hd_workspace *hd_workspace_new(void); /* NULL when out of memory */
void hd_workspace_free(hd_workspace *ws);

/* hd_simulate with the memory of ws, into r, whose arrays are reused when
   large enough: r must have been set up by hd_result_init or hold an
   earlier result.  Gives the same numbers as hd_simulate. */
hd_status hd_simulate_ws(const hd_case *c, hd_workspace *ws, hd_result *r);
void hd_result_init(hd_result *r);
void hd_result_free(hd_result *r);

/* Wheel inputs at time t for speed v: u, ud, udd (each n_input). */
void hd_inputs_at(const hd_model *m, const hd_road *road, double v, double t, double *u, double *ud, double *udd);

#endif
