/*
** include/humpdyn/roadbuild.h: a road's tracks built from what they are
** built from, in the calling thread or on a thread of their own.
**
** An enveloping wheel input (the rigid tyre's envelope of a general
** profile, the tandem cams, the footprint filter: envelope.h, tandem.h)
** takes tens of milliseconds a road.  A study starts such builds on
** threads of their own and goes on setting its cases up while they run
** (and while the workers integrate the cases set up before).  A job is
** what one track is built from; a road build is a road's jobs, each built
** in order (a track given twice copied from the first), then the road
** aligned (hd_road_align): the same arithmetic, so the same bits, in
** either thread.  At most hd_pool_cpus() builds run at once; the others
** wait for a free turn.
*/
#ifndef HUMPDYN_ROADBUILD_H
#define HUMPDYN_ROADBUILD_H

#include <pthread.h>
#include <stdatomic.h>
#include <stddef.h>

#include "humpdyn/road.h"
#include "humpdyn/status.h"
#include "humpdyn/tandem.h"

typedef enum hd_track_kind {
  HD_TRACK_GIVEN,     /* built already (pieces given, the thesis's input): only moved by shift */
  HD_TRACK_COPY,      /* the track and slope of job copy_of, copied */
  HD_TRACK_ENVELOPE,  /* the rigid tyre's envelope of surface (hd_envelope_build), radius size */
  HD_TRACK_TANDEM,    /* the tandem cams over surface (hd_tandem_build): height and effective slope */
  HD_TRACK_FOOTPRINT  /* the surface averaged over the contact length size (hd_footprint_build) */
} hd_track_kind;

typedef struct hd_track_job {
  int kind;                             /* hd_track_kind */
  hd_profile surface;                   /* the surface an enveloping input works on (owned) */
  hd_cam cam;                           /* HD_TRACK_TANDEM: the cams */
  double size;                          /* the tyre radius (envelope), the contact length (footprint) */
  double tol;                           /* the enveloping fit's tolerance */
  double shift;                         /* the built track (and slope) move by shift along s */
  const struct hd_track_job *copy_of;   /* HD_TRACK_COPY: the job copied (run before this one) */
  hd_profile *height, *slope;           /* where the track and its effective slope go */
  double err;                           /* the enveloping fit's error bound */
  hd_status status;                     /* HD_OK once built, else why it failed */
} hd_track_job;

/* A job of kind HD_TRACK_GIVEN with an empty surface, building into
   height and slope. */
void hd_track_job_init(hd_track_job *job, hd_profile *height, hd_profile *slope);
void hd_track_job_free(hd_track_job *job);

/* Build the job's track (and slope), then move them by its shift;
   returns and records the status (HD_ENOMEM, or the builder's refusal). */
hd_status hd_track_job_run(hd_track_job *job);

typedef struct hd_road_build {
  hd_road *road;        /* the road the jobs build into, aligned at the end */
  hd_track_job *jobs;   /* built in order */
  size_t n_jobs;
  double origin;        /* hd_road_align's result, once built */
  hd_status status;     /* the first failure (that job's), or HD_OK */
  size_t failed;        /* that job's index (n_jobs: none) */
  pthread_t thread;
  int in_flight;        /* 1: a thread of its own runs it (to be waited for) */
  atomic_int done;      /* the thread has finished */
} hd_road_build;

/* Run every job not run yet, in order, stopping at the first failure,
   then align the road (not after a failure); returns the status. */
hd_status hd_road_build_run(hd_road_build *b);

/* The same on a thread of its own; returns 0, or -1 if no thread could be
   made (then it has run in the calling thread).  A build whose turn comes
   after a stop was asked for (hd_interrupt_flag) is not run: HD_EINTR. */
int hd_road_build_start(hd_road_build *b);

/* Has it finished (a build never started in the background has)? */
int hd_road_build_done(hd_road_build *b);

/* Wait for it (no-op unless in the background); returns its status. */
hd_status hd_road_build_wait(hd_road_build *b);

#endif
