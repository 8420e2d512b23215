/*
** include/humpdyn/model.h: the interface between a generated model and the
** humpdyn runtime, in the manner of GSL's gsl_odeiv2_step_type: a constant
** descriptor of sizes and names with function pointers.  Generated code is
** reentrant: everything a call needs comes in through its arguments; the
** per-case work vector w (n_work doubles) is filled once by precompute()
** from the parameter vector p and then only read.
**
** State layout: x = [q (n_dof), qdot (n_dof)].  Inputs: u (n_input road
** heights, and the effective slopes of some of them: input_kinds), ud
** (their time derivatives), udd (second derivatives, for the Jacobian's
** df/dt only).  The equations are M qddot + C qdot + K q =
** Bk u + Bc udot for linear laws, with element forces in general.
**
** This header is also embedded into the humpdyn binary and pasted at the
** top of user models compiled into the cache, so the two cannot drift.
*/
#ifndef HUMPDYN_MODEL_H
#define HUMPDYN_MODEL_H

#define HD_MODEL_ABI 3

/* The optimisation level of a function of a large model's generated code
   that runs seldom (precompute: once per case; the Jacobian: implicit
   steppers, whose LU costs far more): GCC's optimisers grow faster than
   the size of the function, and these are most of the compile time. */
#if defined(__GNUC__) && !defined(__clang__)
#define HD_OPTIMIZE(level) __attribute__((optimize(level)))
#else
#define HD_OPTIMIZE(level)
#endif

/* A piece of a large model's function (gen/cgen.lua prints one in pieces
   of a few hundred statements): kept out of line, or the compiler would
   inline the pieces back into one function as large as before. */
#if defined(__GNUC__)
#define HD_NOINLINE __attribute__((noinline))
#else
#define HD_NOINLINE
#endif

typedef struct hd_model_type {
  int abi;                  /* HD_MODEL_ABI of the generator that wrote it */
  const char *name;         /* model name */
  const char *title;        /* one line */
  const char *source;       /* the model file it was generated from */
  const char *hash;         /* hash of the model source and the generator */
  int n_dof;                /* generalised coordinates */
  int n_input;              /* road inputs */
  int n_param;              /* parameters */
  int n_output;             /* named outputs */
  int n_work;               /* doubles of per-case work space */
  int n_check;              /* parameter checks made by precompute */
  int needs_udot;           /* the equations use input rates */
  int nonlinear;            /* some element law is not linear */
  const char *const *dof_names;
  const char *const *dof_units;
  const char *const *input_names;
  /* Per input: 0 a road height, 1 the effective slope of the road under
     input input_of[j] (the same track and position; a longitudinal
     force's tilt, dsl.lua's longitudinal{}).  NULL: every input is a
     height. */
  const int *input_kinds;
  const int *input_of;
  const char *const *param_names;
  const char *const *param_units;
  const char *const *param_descr;
  const double *param_defaults;
  const char *const *output_names;
  const char *const *output_units;
  const char *const *check_messages; /* what check i requires, naming parameters */
  /* Check the parameters and fill w.  Returns 0, or 1 + the index of the
     first failed check. */
  int (*precompute)(const double *p, double *w);
  /* Engines built at run time (the matrix engine) have no precompute: their
     work vector is this array, copied per case.  NULL for generated code. */
  const double *work_init;
  /* Longitudinal (forward) and lateral (left) position of each road input
     relative to the body reference, from the parameters. */
  void (*input_geometry)(const double *p, double *x, double *y);
  /* dx/dt at state x. */
  void (*rhs)(const double *x, const double *u, const double *ud, const double *w, double *dxdt);
  /* Exact Jacobian df/dx (row-major, 2 n_dof square) and df/dt = df/du ud + df/dud udd.
     Only the entries of df/dx that can be non-zero (its sparsity pattern) are written:
     the caller clears dfdx once before the first call (a 200-DOF model's 160 000
     entries are mostly zero, and rewriting them at every call cost more than the rest). */
  void (*jacobian)(const double *x, const double *u, const double *ud, const double *udd,
                   const double *w, double *dfdx, double *dfdt);
  /* The second time derivative of the state, exactly, given f = dx/dt:
     xdd = [qddot, d(qddot)/dt]; for dense output and exact jerk. */
  void (*state_accel)(const double *x, const double *u, const double *ud, const double *udd,
                      const double *w, const double *f, double *xdd);
  /* Switching functions of the non-linear laws, g = variable - threshold:
     the right-hand side is not smooth where one changes sign.  event_kinds:
     0 a bilinear law, 1 a contact (unilateral) law, where g < 0 means the
     element has lost contact (a wheel off the road), 2 a one-sided law's
     kink (a stop's clearance, a contact damper's pull limit). */
  int n_event;
  const char *const *event_names;
  const int *event_kinds;
  void (*events)(const double *x, const double *u, const double *ud, const double *w, double *g);
  /* active[k] = 1 where switching function k is a real kink at this case's
     parameters (a bilinear law with beta = 1 is smooth). */
  void (*event_mask)(const double *w, int *active);
  /* The named outputs at state x. */
  void (*outputs)(const double *x, const double *u, const double *ud, const double *w, double *y);
  /* rhs, state_accel and outputs where every bilinear law is at ratio 1
     (event_mask 0 for every kind-0 switching function): each bilinear
     law's select is its first branch, the same number as its second
     there, so the numbers are the same without the selects.  NULL where
     the model has no bilinear law (or is large), or for outputs without
     outputs; the simulator picks them per case (hd_model_bilinear_off). */
  void (*rhs_bilinear_off)(const double *x, const double *u, const double *ud, const double *w, double *dxdt);
  void (*state_accel_bilinear_off)(const double *x, const double *u, const double *ud, const double *udd,
                                   const double *w, const double *f, double *xdd);
  void (*outputs_bilinear_off)(const double *x, const double *u, const double *ud, const double *w, double *y);
} hd_model_type;

#endif
