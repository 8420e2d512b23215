/*
** src/pool.c: independent jobs on N threads (include/humpdyn/pool.h).
*/
#include <pthread.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#include "humpdyn/pool.h"

typedef struct pool {
  size_t n;
  hd_job_fn fn;
  void *ctx;
  atomic_size_t next;
  atomic_size_t done;
  atomic_int *stop;
  pthread_mutex_t lock;
  pthread_cond_t finished; /* signalled when a worker leaves */
  int active;              /* workers still running (under lock) */
} pool;

static int stopped(const pool *p)
{
  return p->stop != NULL && atomic_load(p->stop) != 0;
}

/* A worker thread: the pool and its number (0 .. nthreads - 1). */
typedef struct worker_arg {
  pool *p;
  int id;
} worker_arg;

/* Take the next case until none is left or the stop flag is set, then
   tell the caller, who waits until no worker is active. */
static void *worker(void *arg)
{
  pool *p = ((worker_arg *)arg)->p;
  int id = ((worker_arg *)arg)->id;
  for (;;) {
    if (stopped(p))
      break;
    size_t i = atomic_fetch_add(&p->next, 1);
    if (i >= p->n)
      break;
    p->fn(i, id, p->ctx);
    atomic_fetch_add(&p->done, 1);
  }
  pthread_mutex_lock(&p->lock);
  p->active--;
  pthread_cond_signal(&p->finished);
  pthread_mutex_unlock(&p->lock);
  return NULL;
}

static double now(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Report progress only when the count changed since the last report. */
static void report(hd_progress_fn progress, void *pctx, size_t done, size_t n, size_t *last)
{
  if (progress != NULL && done != *last) {
    progress(done, n, pctx);
    *last = done;
  }
}

/* Wait for the started workers to leave, reporting progress every 0.1 s:
   the wait ends as soon as the last one leaves, not at the next tick. */
static void wait_workers(pool *p, hd_progress_fn progress, void *pctx, size_t *last)
{
  pthread_mutex_lock(&p->lock);
  while (p->active > 0) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    ts.tv_nsec += 100 * 1000 * 1000;
    if (ts.tv_nsec >= 1000 * 1000 * 1000) {
      ts.tv_sec++;
      ts.tv_nsec -= 1000 * 1000 * 1000;
    }
    if (pthread_cond_timedwait(&p->finished, &p->lock, &ts) != 0 && p->active > 0) {
      pthread_mutex_unlock(&p->lock);
      report(progress, pctx, atomic_load(&p->done), p->n, last);
      pthread_mutex_lock(&p->lock);
    }
  }
  pthread_mutex_unlock(&p->lock);
}

size_t hd_pool_run(size_t n, int nthreads, hd_job_fn fn, void *ctx, hd_progress_fn progress, void *pctx,
                   atomic_int *stop)
{
  pool p;
  size_t last = (size_t)-1;
  p.n = n;
  p.fn = fn;
  p.ctx = ctx;
  p.stop = stop;
  p.active = 0;
  atomic_init(&p.next, 0);
  atomic_init(&p.done, 0);
  if ((size_t)nthreads > n)
    nthreads = (int)n;
  if (nthreads <= 1) {
    double t_last = now();
    for (size_t i = 0; i < n && !stopped(&p); i++) {
      fn(i, 0, ctx);
      atomic_fetch_add(&p.done, 1);
      if (now() - t_last > 0.1) {
        report(progress, pctx, i + 1, n, &last);
        t_last = now();
      }
    }
  } else {
    pthread_condattr_t ca;
    pthread_condattr_init(&ca);
    pthread_condattr_setclock(&ca, CLOCK_MONOTONIC);
    pthread_cond_init(&p.finished, &ca);
    pthread_condattr_destroy(&ca);
    pthread_mutex_init(&p.lock, NULL);
    pthread_t *th = malloc((size_t)nthreads * sizeof *th);
    worker_arg *args = malloc((size_t)nthreads * sizeof *args);
    int started = 0;
    if (th != NULL && args != NULL)
      for (; started < nthreads; started++) {
        pthread_mutex_lock(&p.lock);
        p.active++;
        pthread_mutex_unlock(&p.lock);
        args[started].p = &p;
        args[started].id = started;
        if (pthread_create(&th[started], NULL, worker, &args[started]) != 0) {
          pthread_mutex_lock(&p.lock);
          p.active--;
          pthread_mutex_unlock(&p.lock);
          break;
        }
      }
    if (started == 0) {
      worker_arg here = {&p, 0};
      p.active = 1;
      worker(&here); /* no threads: do the work here */
    } else {
      wait_workers(&p, progress, pctx, &last);
      for (int i = 0; i < started; i++)
        pthread_join(th[i], NULL);
    }
    free(th);
    free(args);
    pthread_mutex_destroy(&p.lock);
    pthread_cond_destroy(&p.finished);
  }
  report(progress, pctx, atomic_load(&p.done), n, &last);
  return atomic_load(&p.done);
}

int hd_pool_cpus(void)
{
  long n = sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? (int)n : 1;
}
