/*
** src/roadbuild.c: a road's tracks built from their jobs, here or on a
** thread of their own (include/humpdyn/roadbuild.h).
*/
#include <string.h>

#include "humpdyn/envelope.h"
#include "humpdyn/interrupt.h"
#include "humpdyn/pool.h"
#include "humpdyn/roadbuild.h"

void hd_track_job_init(hd_track_job *job, hd_profile *height, hd_profile *slope)
{
  memset(job, 0, sizeof *job);
  job->kind = HD_TRACK_GIVEN;
  hd_profile_init(&job->surface);
  job->height = height;
  job->slope = slope;
  job->status = HD_OK;
}

void hd_track_job_free(hd_track_job *job)
{
  hd_profile_free(&job->surface);
}

/* dst (empty) gets src's pieces and softness. */
static hd_status copy_profile(const hd_profile *src, hd_profile *dst)
{
  dst->soft = src->soft;
  for (size_t k = 0; k < src->n; k++)
    if (hd_profile_push(dst, &src->pieces[k]) != HD_OK)
      return HD_ENOMEM;
  return HD_OK;
}

hd_status hd_track_job_run(hd_track_job *job)
{
  hd_status st = HD_OK;
  switch (job->kind) {
  case HD_TRACK_COPY: /* a copy of a track built (and moved) already */
    st = copy_profile(job->copy_of->height, job->height);
    if (st == HD_OK)
      st = copy_profile(job->copy_of->slope, job->slope);
    job->err = job->copy_of->err;
    return job->status = st;
  case HD_TRACK_ENVELOPE:
    st = hd_envelope_build(&job->surface, job->size, job->tol, job->height, &job->err);
    break;
  case HD_TRACK_TANDEM:
    st = hd_tandem_build(&job->surface, &job->cam, job->tol, job->height, job->slope, &job->err);
    break;
  case HD_TRACK_FOOTPRINT:
    st = hd_footprint_build(&job->surface, job->size, job->tol, job->height, &job->err);
    break;
  default:
    break;
  }
  if (st == HD_OK && job->shift != 0.0) {
    hd_profile_shift(job->height, job->shift);
    hd_profile_shift(job->slope, job->shift);
  }
  return job->status = st;
}

hd_status hd_road_build_run(hd_road_build *b)
{
  b->status = HD_OK;
  b->failed = b->n_jobs;
  for (size_t j = 0; j < b->n_jobs; j++) {
    hd_track_job *job = &b->jobs[j];
    if (hd_track_job_run(job) != HD_OK) {
      b->status = job->status;
      b->failed = j;
      return b->status;
    }
  }
  b->origin = hd_road_align(b->road);
  return HD_OK;
}

/* The turns of the builds in the background: at most hd_pool_cpus() at
   once (a study may start hundreds; each holds its memory while it runs). */
static pthread_mutex_t turns_lock = PTHREAD_MUTEX_INITIALIZER;
static pthread_cond_t turns_free = PTHREAD_COND_INITIALIZER;
static int turns_taken;

/* A build's thread: its turn, the build (none once a stop is asked for:
   a study interrupted leaves the builds it queued), the turn given back. */
static void *background(void *arg)
{
  hd_road_build *b = arg;
  int limit = hd_pool_cpus();
  pthread_mutex_lock(&turns_lock);
  while (turns_taken >= limit)
    pthread_cond_wait(&turns_free, &turns_lock);
  turns_taken++;
  pthread_mutex_unlock(&turns_lock);
  if (atomic_load(hd_interrupt_flag()) != 0 && b->n_jobs > 0) { /* a stop was asked for: not built */
    b->jobs[0].status = b->status = HD_EINTR;
    b->failed = 0;
  } else {
    hd_road_build_run(b);
  }
  pthread_mutex_lock(&turns_lock);
  turns_taken--;
  pthread_cond_signal(&turns_free);
  pthread_mutex_unlock(&turns_lock);
  atomic_store(&b->done, 1);
  return NULL;
}

int hd_road_build_start(hd_road_build *b)
{
  atomic_init(&b->done, 0);
  b->in_flight = 0;
  if (pthread_create(&b->thread, NULL, background, b) != 0) {
    hd_road_build_run(b);
    return -1;
  }
  b->in_flight = 1;
  return 0;
}

int hd_road_build_done(hd_road_build *b)
{
  return !b->in_flight || atomic_load(&b->done);
}

hd_status hd_road_build_wait(hd_road_build *b)
{
  if (b->in_flight) {
    pthread_join(b->thread, NULL);
    b->in_flight = 0;
  }
  return b->status;
}
