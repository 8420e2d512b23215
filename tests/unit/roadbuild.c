/*
** tests/unit/roadbuild.c: a road's tracks built from their jobs
** (include/humpdyn/roadbuild.h): in the background the same bits as the
** builders called directly, then aligned as hd_road_align aligns; a track
** given twice is a copy; many builds at once (more than the turns) all
** finish, each as built alone; a build that fails stops at its job, names
** it and leaves the road unaligned; a given track is only moved; a build
** queued after a stop request is not run.
*/
#include <stdlib.h>
#include <string.h>

#include "humpdyn/envelope.h"
#include "humpdyn/interrupt.h"
#include "humpdyn/roadbuild.h"
#include "humpdyn/tandem.h"
#include "tap.h"

static void push(hd_profile *pr, double s0, double s1, int kind, double c0, double c1, double c2, double c3)
{
  hd_piece p = {s0, s1, kind, {c0, c1, c2, c3}, {0, 0, 0, 0}};
  if (hd_profile_push(pr, &p) != HD_OK)
    abort();
}

/* n circular humps of radius r (centre at road level), gap S */
static void humps(hd_profile *pr, int n, double r, double S)
{
  double x = 0.0;
  for (int k = 0; k < n; k++) {
    if (k > 0) {
      push(pr, x, x + S, HD_PIECE_LINE, 0, 0, 0, 0);
      x += S;
    }
    push(pr, x, x + 2 * r, HD_PIECE_ARC, x + r, 0, r, 1);
    x += 2 * r;
  }
}

/* The same pieces, bit for bit (field by field: a piece has padding). */
static int same_profile(const hd_profile *a, const hd_profile *b)
{
  if (a->n != b->n || a->soft != b->soft)
    return 0;
  for (size_t k = 0; k < a->n; k++) {
    const hd_piece *p = &a->pieces[k], *q = &b->pieces[k];
    if (p->kind != q->kind || memcmp(&p->s0, &q->s0, sizeof p->s0) != 0 || memcmp(&p->s1, &q->s1, sizeof p->s1) != 0 ||
        memcmp(p->c, q->c, sizeof p->c) != 0 || memcmp(p->m, q->m, sizeof p->m) != 0)
      return 0;
  }
  return 1;
}

/* A road's build: a tandem left track over n humps, the right one a copy
   (same) or the footprint filter of the same surface. */
typedef struct built {
  hd_road road;
  hd_road_build b;
  hd_track_job jobs[2];
} built;

static const hd_cam CAM = {0.56, 0.37, 1.52, 0.13, 2};

static void set_up(built *x, int n, int same)
{
  hd_road_init(&x->road);
  memset(&x->b, 0, sizeof x->b);
  hd_track_job_init(&x->jobs[0], &x->road.track[1], &x->road.slope[1]);
  hd_track_job_init(&x->jobs[1], &x->road.track[0], &x->road.slope[0]);
  x->jobs[0].kind = HD_TRACK_TANDEM;
  x->jobs[0].cam = CAM;
  x->jobs[0].tol = 1e-6;
  x->jobs[0].shift = 0.25;
  humps(&x->jobs[0].surface, n, 0.1, 0.35);
  if (same) {
    x->jobs[1].kind = HD_TRACK_COPY;
    x->jobs[1].copy_of = &x->jobs[0];
  } else {
    x->jobs[1].kind = HD_TRACK_FOOTPRINT;
    x->jobs[1].size = 0.16;
    x->jobs[1].tol = 1e-6;
    humps(&x->jobs[1].surface, n, 0.1, 0.35);
  }
  x->b.road = &x->road;
  x->b.jobs = x->jobs;
  x->b.n_jobs = 2;
}

static void tear_down(built *x)
{
  for (int k = 0; k < 2; k++)
    hd_track_job_free(&x->jobs[k]);
  hd_road_free(&x->road);
}

/* The same road by the builders themselves. */
static void direct(hd_road *r, int n, int same)
{
  hd_profile surf;
  double err;
  hd_road_init(r);
  hd_profile_init(&surf);
  humps(&surf, n, 0.1, 0.35);
  if (hd_tandem_build(&surf, &CAM, 1e-6, &r->track[1], &r->slope[1], &err) != HD_OK)
    abort();
  hd_profile_shift(&r->track[1], 0.25);
  hd_profile_shift(&r->slope[1], 0.25);
  if (same) {
    for (size_t k = 0; k < r->track[1].n; k++)
      hd_profile_push(&r->track[0], &r->track[1].pieces[k]);
    for (size_t k = 0; k < r->slope[1].n; k++)
      hd_profile_push(&r->slope[0], &r->slope[1].pieces[k]);
    r->track[0].soft = r->track[1].soft;
    r->slope[0].soft = r->slope[1].soft;
  } else if (hd_footprint_build(&surf, 0.16, 1e-6, &r->track[0], &err) != HD_OK)
    abort();
  hd_road_align(r);
  hd_profile_free(&surf);
}

static int same_road(const hd_road *a, const hd_road *b)
{
  return same_profile(&a->track[0], &b->track[0]) && same_profile(&a->track[1], &b->track[1]) &&
         same_profile(&a->slope[0], &b->slope[0]) && same_profile(&a->slope[1], &b->slope[1]) &&
         a->x_origin == b->x_origin;
}

static void background_is_direct(void)
{
  for (int same = 0; same < 2; same++) {
    built x;
    hd_road want;
    set_up(&x, 3, same);
    direct(&want, 3, same);
    tap_ok(hd_road_build_start(&x.b) == 0, "a build starts on a thread of its own (%s)", same ? "copied" : "footprint");
    hd_status st = hd_road_build_wait(&x.b);
    tap_ok(st == HD_OK && hd_road_build_done(&x.b), "it finishes");
    tap_ok(same_road(&x.road, &want), "the same bits as the builders called directly, aligned alike (%s right track)",
           same ? "copied" : "footprint");
    tap_ok(x.b.origin == want.x_origin && x.road.track[1].n > 0, "the alignment's origin is returned");
    tap_ok(x.jobs[1].err == (same ? x.jobs[0].err : x.jobs[1].err) && x.jobs[0].err > 0,
           "each job has its error bound (a copy its source's)");
    tear_down(&x);
    hd_road_free(&want);
  }
}

static void many_at_once(void)
{
  enum { N = 9 };
  built *x = malloc(N * sizeof *x);
  if (x == NULL)
    abort();
  for (int k = 0; k < N; k++) {
    set_up(&x[k], 1 + k % 4, k % 2);
    hd_road_build_start(&x[k].b);
  }
  int ok = 1;
  for (int k = N - 1; k >= 0; k--) {
    hd_road want;
    ok &= hd_road_build_wait(&x[k].b) == HD_OK;
    direct(&want, 1 + k % 4, k % 2);
    ok &= same_road(&x[k].road, &want);
    hd_road_free(&want);
    tear_down(&x[k]);
  }
  tap_ok(ok, "%d builds started at once (more than the turns) all finish, each the same as built alone", N);
  free(x);
}

static void failure_is_named(void)
{
  built x;
  set_up(&x, 2, 0);
  x.jobs[1].size = -1.0; /* a footprint of no length */
  hd_status st = hd_road_build_run(&x.b);
  tap_ok(st == HD_EINPUT && x.b.failed == 1 && x.jobs[1].status == HD_EINPUT && x.jobs[0].status == HD_OK,
         "a failed build stops at its job and names it (status %d, job %d)", (int)st, (int)x.b.failed);
  tap_ok(x.road.x_origin == 0.0, "a failed build leaves the road unaligned");
  tear_down(&x);
  set_up(&x, 2, 0);
  x.jobs[0].kind = HD_TRACK_GIVEN; /* pieces given: only moved */
  push(x.jobs[0].height, 0.0, 0.5, HD_PIECE_LINE, 0.01, 0, 0, 0);
  tap_ok(hd_road_build_start(&x.b) == 0 && hd_road_build_wait(&x.b) == HD_OK && x.road.track[1].n == 1 &&
           fabs(x.road.track[1].pieces[0].s1 - x.road.track[1].pieces[0].s0 - 0.5) < 1e-12,
         "a given track is only moved (and aligned)");
  tear_down(&x);
}

/* A build whose turn comes after a stop was asked for is left unbuilt. */
static void stopped(void)
{
  built x;
  set_up(&x, 2, 1);
  atomic_store(hd_interrupt_flag(), 2);
  hd_road_build_start(&x.b);
  hd_status st = hd_road_build_wait(&x.b);
  atomic_store(hd_interrupt_flag(), 0);
  tap_ok(st == HD_EINTR && x.b.failed == 0 && x.road.track[1].n == 0, "after a stop request a queued build is not run");
  tear_down(&x);
}

int main(void)
{
  background_is_direct();
  many_at_once();
  failure_is_named();
  stopped();
  return tap_done();
}
