/*
** src/lroad.c: roads and profiles of the hd.sim Lua module (src/lsim.h).
**
**   sim.road{right = TRACK, left = TRACK}  -> road, {origin=, length=, envelope_error=}
**       TRACK = {pieces = {{s0, s1, kind, c1, c2, c3, c4}, ...}}       a profile
**             | {thesis = {n=, r=, R=, S=}}                             Appendix C's input
**             | {envelope = {pieces = SURFACE, R=, tol=}}               a rigid tyre's path
**             | {tandem = {pieces = SURFACE, a=, b=, c=, ls=, n=, tol=}} the tandem cams'
**                   effective height, with its effective slope (tandem.h)
**             | {footprint = {pieces = SURFACE, L=, tol=}}             the surface averaged
**                   over the contact length L
**             each with shift = d (moved by d along s; default 0)
**             | {pieces = ..., slope_pieces = ..., soft = true}        a profile with its
**                   effective slope (soft: its smooth cubic joins are no breakpoints)
**       and inputs = {TRACK, ...} (optional): a road built for one model's
**       inputs, one profile per input (a road varying across the lane).
**       The road is then aligned (hd_road_align): s = 0 where the first
**       wheel input leaves zero.
**   sim.road_start{...}          -> road: the same, its tracks built on a thread
**                                   of their own (include/humpdyn/roadbuild.h),
**                                   waited for when the road is first used (a
**                                   refusal is raised then)
**   road:ready()                 -> whether using the road would wait for its build
**   sim.profile(TRACK)           -> pieces, envelope_error, slope pieces ({}: none)
**                                   (one track's profile, not aligned), soft
**   road:pieces(track)           -> list of pieces (track 1 right, 2 left)
**   road:slope_pieces(track)     -> the effective slope's pieces ({}: d/ds of the track)
**   road:inputs()                -> the number of per-input profiles (0: tracks)
**   road:input_pieces(j)         -> the pieces of input j's own profile
**   road:eval(track, s)          -> z, dz/ds, d2z/ds2
**   road:slope(track, s)         -> the effective slope and its derivative d/ds
**   road:samples(v, T, n, L, origin) -> n rows {t_s, x_m, front_m, rear_m,
**                                   front_slope, rear_slope} over [0, T] s
**                                   (a study's profile{}: the left track)
**   road:length()                -> the distance the inputs cover (m)
**   road:count()                 -> pieces on both tracks and every input's
**   sim.dilation_at(pieces, R, s) -> e, de/ds, contact point (the exact
**                                   envelope at one point: a test oracle)
**   sim.tandem_at(pieces, cam, s) -> height, d/ds, slope, d/ds (the exact tandem,
**                                   cam = {a=, b=, c=, ls=, n=}: a test oracle)
**   sim.cam_height(pieces, cam, X) -> one cam's height, slope, contact point
**   sim.footprint_at(pieces, L, s) -> the footprint filter's height, d/ds
**   sim.cam_check(cam, L)        -> nil, or the name of the parameter out of range
**   sim.surface_height(pieces)   -> the largest |z| (pieces sampled at 65 points each)
**   sim.tir(text, name)          -> {name=, values = {KEY = SI value}, lines = {KEY = line}}:
**                                   a TNO / MF-Tyre property file's keys (include/humpdyn/tir.h);
**                                   a bad file raises "name:line: message" (status INPUT)
**   sim.critical_spacing(r, R)   -> S_cr (thesis Eq 4.1)
**   sim.inputs(model, params|nil, road, v, t) -> u, ud, udd (the wheel
**                                   inputs of a model at time t)
**
** Profiles are built in C from their descriptions, so pieces cross from
** Lua to C once; a road userdata owns its profiles (its __gc frees them),
** and a profile being built hangs off a scratch userdata until the road
** takes it, so a Lua error never leaks one.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/envelope.h"
#include "humpdyn/roadbuild.h"
#include "humpdyn/sim.h"
#include "humpdyn/tandem.h"
#include "humpdyn/tir.h"
#include "lsim.h"

#define PROFILE_MT "hd.profile" /* a profile being built */
#define JOB_MT "hd.track_job"    /* a track's job being built (sim.profile) */

/* A road userdata: the road, and its build until it has finished and been
   checked (sim.road_start's, in the background). */
typedef struct lroad {
  hd_road road; /* first: the userdata is the road to the binding's other files */
  hd_road_build *build;
} lroad;

static int profile_gc(lua_State *L)
{
  hd_profile_free(luaL_checkudata(L, 1, PROFILE_MT));
  return 0;
}

/* An empty profile owned by a new userdata on the stack. */
static hd_profile *push_profile_box(lua_State *L)
{
  hd_profile *pr = lua_newuserdatauv(L, sizeof *pr, 0);
  hd_profile_init(pr);
  luaL_setmetatable(L, PROFILE_MT);
  return pr;
}

static double field_number(lua_State *L, int idx, const char *what, const char *k)
{
  lua_getfield(L, idx, k);
  int ok;
  double x = lua_tonumberx(L, -1, &ok);
  if (!ok)
    luaL_error(L, "%s: field '%s' must be a number", what, k);
  lua_pop(L, 1);
  return x;
}

/* Read a list of pieces {s0, s1, kind, c1, c2, c3, c4} at idx into pr
   (contiguous: each piece starts where the previous one ends). */
static void profile_from_list(lua_State *L, int idx, hd_profile *pr)
{
  int np = (int)lua_rawlen(L, idx);
  for (int k = 1; k <= np; k++) {
    hd_piece p;
    lua_rawgeti(L, idx, k);
    int t = lua_gettop(L);
    double v[7];
    for (int i = 0; i < 7; i++) {
      lua_rawgeti(L, t, i + 1);
      v[i] = lua_tonumber(L, -1);
      lua_pop(L, 1);
    }
    lua_pop(L, 1);
    p.s0 = v[0];
    p.s1 = v[1];
    p.kind = (int)v[2];
    for (int i = 0; i < 4; i++)
      p.c[i] = v[3 + i];
    if (!(p.s1 >= p.s0) || (pr->n > 0 && fabs(p.s0 - pr->pieces[pr->n - 1].s1) > 1e-12 * (1 + fabs(p.s0))))
      luaL_error(L, "road: piece %d [%f, %f] does not follow the previous one", k, p.s0, p.s1);
    if (pr->n > 0)
      p.s0 = pr->pieces[pr->n - 1].s1;
    if (hd_profile_push(pr, &p) != HD_OK)
      luaL_error(L, "out of memory");
  }
}

/* A profile's pieces as the list {s0, s1, kind, c1, c2, c3, c4} that
   sim.road's pieces = takes back. */
static void push_pieces(lua_State *L, const hd_profile *pr)
{
  lua_createtable(L, (int)pr->n, 0);
  for (size_t k = 0; k < pr->n; k++) {
    const hd_piece *p = &pr->pieces[k];
    lua_createtable(L, 7, 0);
    double v[7] = {p->s0, p->s1, (double)p->kind, p->c[0], p->c[1], p->c[2], p->c[3]};
    for (int i = 0; i < 7; i++) {
      lua_pushnumber(L, v[i]);
      lua_rawseti(L, -2, i + 1);
    }
    lua_rawseti(L, -2, (int)k + 1);
  }
}

/* The thesis's input over a train of circular humps. */
static void thesis_track(lua_State *L, int idx, hd_profile *pr)
{
  lua_getfield(L, idx, "n");
  int n = (int)luaL_checkinteger(L, -1);
  lua_pop(L, 1);
  double r = field_number(L, idx, "road", "r"), R = field_number(L, idx, "road", "R");
  double S = field_number(L, idx, "road", "S");
  hd_status st = hd_profile_thesis_circular(pr, n, r, R, S);
  if (st == HD_ENOMEM)
    luaL_error(L, "out of memory");
  if (st != HD_OK)
    luaL_error(L, "bad circular hump train (n = %d, height %f, tyre radius %f, gap %f)", n, r, R, S);
}

/* The cam {a=, b=, c=, ls=, n=} at idx. */
static hd_cam read_cam(lua_State *L, int idx)
{
  hd_cam cam;
  cam.a = field_number(L, idx, "cam", "a");
  cam.b = field_number(L, idx, "cam", "b");
  cam.c = field_number(L, idx, "cam", "c");
  cam.ls = field_number(L, idx, "cam", "ls");
  lua_getfield(L, idx, "n");
  cam.n = (int)luaL_optinteger(L, -1, 2);
  lua_pop(L, 1);
  return cam;
}

/* The surface of an enveloping input (field pieces of idx) into the job. */
static void read_surface(lua_State *L, int idx, hd_track_job *job)
{
  lua_getfield(L, idx, "pieces");
  luaL_checktype(L, -1, LUA_TTABLE);
  profile_from_list(L, lua_gettop(L), &job->surface);
  lua_pop(L, 1);
}

/* The field tol of idx (default 1e-9). */
static double read_tol(lua_State *L, int idx)
{
  lua_getfield(L, idx, "tol");
  double tol = luaL_optnumber(L, -1, 1e-9);
  lua_pop(L, 1);
  return tol;
}

/* The refusals of the enveloping builders, naming the tyre parameter. */
static void enveloping_error(lua_State *L, const char *what, hd_status st, double tol, double size)
{
  if (st == HD_EDISCONT)
    luaL_error(L, "%s: the road has a wall higher than the cam's height b_e = %f m, so a cam's side meets it and the "
                  "effective height jumps (use --input point, or a larger b_e)", what, size);
  if (st == HD_EMAXITER)
    luaL_error(L, "%s: the effective road of this profile does not converge to %f m (kinks closer together than that?)",
               what, tol);
  if (st == HD_EINPUT)
    luaL_error(L, "%s: the road is too long for this input (more cells than the build's budget: shorten its gaps or "
                  "lengths)", what);
  luaL_error(L, "%s: %s", what, hd_strerror(st));
}

/* The refusal of a job that failed (hd_track_job_run), as an error. */
static void job_error(lua_State *L, const hd_track_job *job)
{
  hd_status st = job->status;
  switch (job->kind) {
  case HD_TRACK_ENVELOPE:
    if (st == HD_EDISCONT)
      luaL_error(L, "envelope: the road drops by more than the tyre radius %f m somewhere, so the tyre leaves it and its envelope is not continuous (use --input point, or a larger tyre)", job->size);
    if (st == HD_EMAXITER)
      luaL_error(L, "envelope: the tyre envelope of this profile does not converge to %f m (kinks closer together than that, at tyre radius %f m?)", job->tol, job->size);
    if (st == HD_EINPUT && job->size > 0.0)
      luaL_error(L, "envelope: the road is too long for a tyre envelope at tyre radius %f m (more steps of R/8 than its "
                    "budget: shorten its gaps or lengths)", job->size);
    luaL_error(L, "envelope: out of memory or tyre radius %f not positive", job->size);
    break;
  case HD_TRACK_TANDEM:
    enveloping_error(L, "tandem", st, job->tol, job->cam.b);
    break;
  case HD_TRACK_FOOTPRINT:
    enveloping_error(L, "footprint", st, job->tol, job->size);
    break;
  default:
    luaL_error(L, "out of memory");
  }
}

/* Build the job now; a refusal is raised. */
static void run_job(lua_State *L, hd_track_job *job)
{
  if (hd_track_job_run(job) != HD_OK)
    job_error(L, job);
}

/* What one track is built from, its description at idx (nil: no pieces)
   read into the job: a profile given (pieces, with any slope pieces; the
   thesis's input) is built into its profiles here, an enveloping input
   (envelope, tandem, footprint) keeps its surface and parameters for
   hd_track_job_run; shift = d moves either. */
static void read_track(lua_State *L, int idx, hd_track_job *job)
{
  if (lua_isnil(L, idx))
    return;
  luaL_checktype(L, idx, LUA_TTABLE);
  if (lua_getfield(L, idx, "thesis") == LUA_TTABLE)
    thesis_track(L, lua_gettop(L), job->height);
  else if (lua_getfield(L, idx, "envelope") == LUA_TTABLE) {
    int e = lua_gettop(L);
    job->kind = HD_TRACK_ENVELOPE;
    job->size = field_number(L, e, "envelope", "R");
    job->tol = read_tol(L, e);
    read_surface(L, e, job);
  } else if (lua_getfield(L, idx, "tandem") == LUA_TTABLE) {
    int e = lua_gettop(L);
    hd_cam cam = read_cam(L, e);
    const char *bad = hd_cam_check(&cam, HUGE_VAL);
    if (bad != NULL)
      luaL_error(L, "tandem: tyre parameter %s out of range (a_e %f, b_e %f, c_e %f, l_s %f m, %d cams)", bad, cam.a,
                 cam.b, cam.c, cam.ls, cam.n);
    job->kind = HD_TRACK_TANDEM;
    job->cam = cam;
    job->tol = read_tol(L, e);
    read_surface(L, e, job);
  } else if (lua_getfield(L, idx, "footprint") == LUA_TTABLE) {
    int e = lua_gettop(L);
    double len = field_number(L, e, "footprint", "L");
    double tol = read_tol(L, e);
    if (!(len > 0.0) || !isfinite(len))
      luaL_error(L, "footprint: tyre parameter contact_length %f m must be positive", len);
    job->kind = HD_TRACK_FOOTPRINT;
    job->size = len;
    job->tol = tol;
    read_surface(L, e, job);
  } else if (lua_getfield(L, idx, "pieces") == LUA_TTABLE) {
    profile_from_list(L, lua_gettop(L), job->height);
    if (lua_getfield(L, idx, "slope_pieces") == LUA_TTABLE)
      profile_from_list(L, lua_gettop(L), job->slope);
    lua_getfield(L, idx, "soft");
    if (lua_toboolean(L, -1))
      job->height->soft = job->slope->soft = 1;
  } else
    luaL_error(L, "road: a track needs pieces, thesis, envelope, tandem or footprint");
  lua_settop(L, idx);
  lua_getfield(L, idx, "shift");
  job->shift = luaL_optnumber(L, -1, 0.0);
  lua_pop(L, 1);
}

/* A road being built: the jobs (and their surfaces) freed. */
static void build_free(hd_road_build *b)
{
  for (size_t j = 0; b->jobs != NULL && j < b->n_jobs; j++)
    hd_track_job_free(&b->jobs[j]);
  free(b->jobs);
  free(b);
}

/* A failed background build raises its refusal (each time the road is
   used); a finished one is freed. */
static void finish(lua_State *L, lroad *lr)
{
  hd_road_build *b = lr->build;
  if (b == NULL)
    return;
  if (hd_road_build_wait(b) != HD_OK)
    job_error(L, &b->jobs[b->failed]);
  build_free(b);
  lr->build = NULL;
}

hd_road *hd_lsim_road(lua_State *L, int idx)
{
  lroad *lr = luaL_checkudata(L, idx, HD_ROAD_MT);
  finish(L, lr);
  return &lr->road;
}

hd_road *hd_lsim_road_test(lua_State *L, int idx)
{
  lroad *lr = luaL_testudata(L, idx, HD_ROAD_MT);
  if (lr == NULL)
    return NULL;
  finish(L, lr);
  return &lr->road;
}

static int road_gc(lua_State *L)
{
  lroad *lr = luaL_checkudata(L, 1, HD_ROAD_MT);
  if (lr->build != NULL) { /* a build in the background ends first */
    hd_road_build_wait(lr->build);
    build_free(lr->build);
    lr->build = NULL;
  }
  hd_road_free(&lr->road);
  return 0;
}

/* A new road (on the stack) with its build's jobs read from the table at
   1: the left track (the road's track 1), the right (track 0: a copy of
   the left when both are one description) and the per-input profiles;
   now: each built as soon as it is read (sim.road), else left to
   hd_road_build_run.  Every job and profile is owned by the road before
   anything can fail, so its __gc frees what an error leaves. */
static lroad *read_road(lua_State *L, int now)
{
  lroad *lr = lua_newuserdatauv(L, sizeof *lr, 0);
  hd_road_init(&lr->road);
  lr->build = NULL;
  luaL_setmetatable(L, HD_ROAD_MT);
  hd_road *r = &lr->road;
  size_t n_in = 0;
  if (lua_getfield(L, 1, "inputs") == LUA_TTABLE)
    n_in = lua_rawlen(L, -1);
  lua_pop(L, 1);
  hd_road_build *b = calloc(1, sizeof *b);
  if (b == NULL)
    luaL_error(L, "out of memory");
  lr->build = b;
  b->road = r;
  b->jobs = calloc(2 + n_in, sizeof *b->jobs);
  if (n_in > 0) {
    r->inputs = calloc(n_in, sizeof *r->inputs);
    r->input_slopes = calloc(n_in, sizeof *r->input_slopes);
  }
  if (b->jobs == NULL || (n_in > 0 && (r->inputs == NULL || r->input_slopes == NULL)))
    luaL_error(L, "out of memory");
  for (size_t j = 0; j < n_in; j++) {
    hd_profile_init(&r->inputs[j]);
    hd_profile_init(&r->input_slopes[j]);
  }
  r->n_inputs = n_in;
  hd_track_job_init(&b->jobs[0], &r->track[1], &r->slope[1]);
  hd_track_job_init(&b->jobs[1], &r->track[0], &r->slope[0]);
  for (size_t j = 0; j < n_in; j++)
    hd_track_job_init(&b->jobs[2 + j], &r->inputs[j], &r->input_slopes[j]);
  b->n_jobs = 2 + n_in;
  int top = lua_gettop(L);
  lua_getfield(L, 1, "left");
  lua_getfield(L, 1, "right");
  int same = !lua_isnil(L, -1) && lua_rawequal(L, -1, -2); /* one description for both: built once */
  lua_pop(L, 1);
  read_track(L, lua_gettop(L), &b->jobs[0]);
  if (now)
    run_job(L, &b->jobs[0]);
  lua_settop(L, top);
  if (same) {
    b->jobs[1].kind = HD_TRACK_COPY;
    b->jobs[1].copy_of = &b->jobs[0];
  } else {
    lua_getfield(L, 1, "right");
    read_track(L, lua_gettop(L), &b->jobs[1]);
    lua_settop(L, top);
  }
  if (now)
    run_job(L, &b->jobs[1]);
  if (n_in > 0) {
    lua_getfield(L, 1, "inputs");
    int in = lua_gettop(L);
    for (size_t j = 0; j < n_in; j++) {
      lua_rawgeti(L, in, (lua_Integer)j + 1);
      if (lua_isnil(L, -1))
        luaL_error(L, "road: inputs[%d] is missing (give {pieces = {}} for a flat one)", (int)j + 1);
      read_track(L, lua_gettop(L), &b->jobs[2 + j]);
      if (now)
        run_job(L, &b->jobs[2 + j]);
      lua_settop(L, in);
    }
    lua_settop(L, top);
  }
  return lr;
}

/* sim.road{right =, left = [, inputs =]}: the two tracks (and any
   per-input profiles) built in C from their descriptions, with their
   slope profiles, aligned; a track given twice is built once. */
static int l_road(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  lroad *lr = read_road(L, 1);
  hd_road_build *b = lr->build;
  double err = 0.0;
  for (size_t j = 0; j < b->n_jobs; j++)
    err = fmax(err, b->jobs[j].err);
  double origin = hd_road_align(&lr->road);
  build_free(b);
  lr->build = NULL;
  lua_createtable(L, 0, 3);
  lua_pushnumber(L, origin);
  lua_setfield(L, -2, "origin");
  lua_pushnumber(L, hd_road_length(&lr->road));
  lua_setfield(L, -2, "length");
  lua_pushnumber(L, err);
  lua_setfield(L, -2, "envelope_error");
  return 2;
}

/* sim.road_start{...}: the same road, its tracks built on a thread of
   their own (roadbuild.h); the road is waited for when it is first used
   (road:ready() says whether it would wait), and a refusal is raised
   then. */
static int l_road_start(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  lroad *lr = read_road(L, 0);
  hd_road_build_start(lr->build);
  return 1;
}

static int road_ready(lua_State *L)
{
  lroad *lr = luaL_checkudata(L, 1, HD_ROAD_MT);
  lua_pushboolean(L, lr->build == NULL || hd_road_build_done(lr->build));
  return 1;
}

/* A job on the stack, owned by a userdata (sim.profile's). */
static hd_track_job *push_job_box(lua_State *L, hd_profile *height, hd_profile *slope)
{
  hd_track_job *job = lua_newuserdatauv(L, sizeof *job, 0);
  hd_track_job_init(job, height, slope);
  luaL_setmetatable(L, JOB_MT);
  return job;
}

static int job_gc(lua_State *L)
{
  hd_track_job_free(luaL_checkudata(L, 1, JOB_MT));
  return 0;
}

/* sim.profile(TRACK): one track's profile as pieces (where its
   description puts them: not aligned) and its envelope error bound. */
static int l_profile(lua_State *L)
{
  hd_profile *pr = push_profile_box(L);
  hd_profile *sl = push_profile_box(L);
  hd_track_job *job = push_job_box(L, pr, sl);
  /* the track again above the boxes: read_track sets the top to its
     index, which would drop them (and let the collector free them) */
  lua_pushvalue(L, 1);
  read_track(L, lua_gettop(L), job);
  run_job(L, job);
  push_pieces(L, pr);
  lua_pushnumber(L, job->err);
  push_pieces(L, sl);
  lua_pushboolean(L, pr->soft);
  return 4;
}

static int check_track(lua_State *L, int idx)
{
  int tr = (int)luaL_checkinteger(L, idx);
  luaL_argcheck(L, tr == 1 || tr == 2, idx, "track 1 (right) or 2 (left)");
  return tr - 1;
}

static int road_pieces(lua_State *L)
{
  hd_road *r = hd_lsim_road(L, 1);
  push_pieces(L, &r->track[check_track(L, 2)]);
  return 1;
}

/* road:eval(track, s): the track's height and its first two derivatives. */
static int road_eval(lua_State *L)
{
  hd_road *r = hd_lsim_road(L, 1);
  int tr = check_track(L, 2);
  double z, dz, ddz;
  hd_profile_eval(&r->track[tr], luaL_checknumber(L, 3), &z, &dz, &ddz);
  lua_pushnumber(L, z);
  lua_pushnumber(L, dz);
  lua_pushnumber(L, ddz);
  return 3;
}

static int road_slope_pieces(lua_State *L)
{
  hd_road *r = hd_lsim_road(L, 1);
  push_pieces(L, &r->slope[check_track(L, 2)]);
  return 1;
}

static int road_slope(lua_State *L)
{
  hd_road *r = hd_lsim_road(L, 1);
  int tr = check_track(L, 2);
  double b, db;
  hd_road_slope(r, tr, luaL_checknumber(L, 3), &b, &db);
  lua_pushnumber(L, b);
  lua_pushnumber(L, db);
  return 2;
}

/* road:samples(v, T, n, L, origin) -> rows: the left track's wheel inputs
   against time (a study's profile{}), n rows over [0, T] s at v m/s:
   {t_s, x_m (origin + v t), front_m, rear_m (L behind), front_slope,
   rear_slope}, as road:eval and road:slope give them. */
static int road_samples(lua_State *L)
{
  hd_road *r = hd_lsim_road(L, 1);
  double v = luaL_checknumber(L, 2), T = luaL_checknumber(L, 3);
  lua_Integer n = luaL_checkinteger(L, 4);
  double wb = luaL_checknumber(L, 5), origin = luaL_checknumber(L, 6);
  luaL_argcheck(L, n >= 0 && n <= 100000000, 4, "a number of samples");
  lua_createtable(L, (int)n, 0);
  for (lua_Integer k = 0; k < n; k++) {
    double t = (double)k * T / (double)(n - 1), dz, ddz, front, rear, fs, rs, db;
    hd_profile_eval(&r->track[1], v * t, &front, &dz, &ddz);
    hd_profile_eval(&r->track[1], v * t - wb, &rear, &dz, &ddz);
    hd_road_slope(r, 1, v * t, &fs, &db);
    hd_road_slope(r, 1, v * t - wb, &rs, &db);
    lua_createtable(L, 0, 6);
    lua_pushnumber(L, t);
    lua_setfield(L, -2, "t_s");
    lua_pushnumber(L, origin + v * t);
    lua_setfield(L, -2, "x_m");
    lua_pushnumber(L, front);
    lua_setfield(L, -2, "front_m");
    lua_pushnumber(L, rear);
    lua_setfield(L, -2, "rear_m");
    lua_pushnumber(L, fs);
    lua_setfield(L, -2, "front_slope");
    lua_pushnumber(L, rs);
    lua_setfield(L, -2, "rear_slope");
    lua_rawseti(L, -2, k + 1);
  }
  return 1;
}

static int road_length(lua_State *L)
{
  lua_pushnumber(L, hd_road_length(hd_lsim_road(L, 1)));
  return 1;
}

static int road_count(lua_State *L)
{
  hd_road *r = hd_lsim_road(L, 1);
  size_t n = r->track[0].n + r->track[1].n;
  for (size_t j = 0; j < r->n_inputs; j++)
    n += r->inputs[j].n;
  lua_pushinteger(L, (lua_Integer)n);
  return 1;
}

static int road_inputs(lua_State *L)
{
  lua_pushinteger(L, (lua_Integer)hd_lsim_road(L, 1)->n_inputs);
  return 1;
}

static int road_input_pieces(lua_State *L)
{
  hd_road *r = hd_lsim_road(L, 1);
  lua_Integer j = luaL_checkinteger(L, 2);
  luaL_argcheck(L, j >= 1 && (size_t)j <= r->n_inputs, 2, "no such input profile");
  push_pieces(L, &r->inputs[j - 1]);
  return 1;
}

/* sim.dilation_at(pieces, R, s): the exact rigid-tyre envelope at one
   point (a test oracle). */
static int l_dilation_at(lua_State *L)
{
  double slope, contact;
  luaL_checktype(L, 1, LUA_TTABLE);
  double R = luaL_checknumber(L, 2), s = luaL_checknumber(L, 3);
  hd_profile *surf = push_profile_box(L);
  profile_from_list(L, 1, surf);
  double e = hd_dilation_at(surf, R, s, &slope, &contact);
  lua_pushnumber(L, e);
  lua_pushnumber(L, slope);
  lua_pushnumber(L, contact);
  return 3;
}

/* sim.tandem_at(pieces, cam, s): the exact tandem at one point: height,
   its derivative, slope and its derivative (a test oracle). */
static int l_tandem_at(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_checktype(L, 2, LUA_TTABLE);
  hd_cam cam = read_cam(L, 2);
  if (hd_cam_check(&cam, HUGE_VAL) != NULL)
    return luaL_error(L, "tandem_at: cam parameter %s out of range", hd_cam_check(&cam, HUGE_VAL));
  double s = luaL_checknumber(L, 3), out[4];
  hd_profile *surf = push_profile_box(L);
  profile_from_list(L, 1, surf);
  hd_tandem_at(surf, &cam, s, out);
  for (int i = 0; i < 4; i++)
    lua_pushnumber(L, out[i]);
  return 4;
}

/* sim.cam_height(pieces, cam, X): one cam's height at X, its slope and
   its contact point. */
static int l_cam_height(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_checktype(L, 2, LUA_TTABLE);
  hd_cam cam = read_cam(L, 2);
  if (hd_cam_check(&cam, HUGE_VAL) != NULL)
    return luaL_error(L, "cam_height: cam parameter %s out of range", hd_cam_check(&cam, HUGE_VAL));
  double X = luaL_checknumber(L, 3), slope, contact;
  hd_profile *surf = push_profile_box(L);
  profile_from_list(L, 1, surf);
  double w = hd_cam_height(surf, &cam, X, &slope, &contact);
  lua_pushnumber(L, w);
  lua_pushnumber(L, slope);
  lua_pushnumber(L, contact);
  return 3;
}

/* sim.footprint_at(pieces, L, s): the footprint filter's height at s and
   its derivative. */
static int l_footprint_at(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  double len = luaL_checknumber(L, 2), s = luaL_checknumber(L, 3), dw;
  luaL_argcheck(L, len > 0.0, 2, "the contact length must be positive");
  hd_profile *surf = push_profile_box(L);
  profile_from_list(L, 1, surf);
  lua_pushnumber(L, hd_footprint_at(surf, len, s, &dw));
  lua_pushnumber(L, dw);
  return 2;
}

static int l_cam_check(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  hd_cam cam = read_cam(L, 1);
  const char *bad = hd_cam_check(&cam, luaL_optnumber(L, 2, HUGE_VAL));
  if (bad == NULL)
    return 0;
  lua_pushstring(L, bad);
  return 1;
}

/* sim.surface_height(pieces): the largest |z|, each piece sampled at 65
   points (how high a surface a tyre meets). */
static int l_surface_height(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  hd_profile *surf = push_profile_box(L);
  profile_from_list(L, 1, surf);
  double worst = 0.0;
  for (size_t k = 0; k < surf->n; k++)
    for (int q = 0; q <= 64; q++) {
      const hd_piece *p = &surf->pieces[k];
      double z, dz, ddz;
      hd_piece_eval(p, p->s0 + (p->s1 - p->s0) * q / 64.0, &z, &dz, &ddz);
      if (fabs(z) > worst)
        worst = fabs(z);
    }
  lua_pushnumber(L, worst);
  return 1;
}

/* sim.tir(text, name): a TNO / MF-Tyre property file's keys in SI with
   their lines; a bad file raises "name:line: message". */
static int l_tir(lua_State *L)
{
  size_t len;
  const char *text = luaL_checklstring(L, 1, &len);
  const char *name = luaL_checkstring(L, 2);
  hd_tir t;
  int line;
  char msg[256];
  if (hd_tir_parse(text, len, &t, &line, msg, sizeof msg) != HD_OK) {
    if (line > 0)
      return luaL_error(L, "%s:%d: %s", name, line, msg);
    return luaL_error(L, "%s: %s", name, msg);
  }
  lua_createtable(L, 0, 3);
  lua_pushstring(L, name);
  lua_setfield(L, -2, "name");
  lua_createtable(L, 0, HD_TIR_KEY_COUNT);
  for (int k = 0; k < HD_TIR_KEY_COUNT; k++)
    if (t.line[k] != 0) {
      lua_pushnumber(L, t.value[k]);
      lua_setfield(L, -2, hd_tir_keys[k].name);
    }
  lua_setfield(L, -2, "values");
  lua_createtable(L, 0, HD_TIR_KEY_COUNT);
  for (int k = 0; k < HD_TIR_KEY_COUNT; k++)
    if (t.line[k] != 0) {
      lua_pushinteger(L, t.line[k]);
      lua_setfield(L, -2, hd_tir_keys[k].name);
    }
  lua_setfield(L, -2, "lines");
  return 1;
}

static int l_critical_spacing(lua_State *L)
{
  lua_pushnumber(L, hd_critical_spacing(luaL_checknumber(L, 1), luaL_checknumber(L, 2)));
  return 1;
}

/* The model is prepared and freed before anything is pushed. */
static int l_inputs(lua_State *L)
{
  const hd_model_type *t = hd_lsim_model(L, 1);
  hd_model m;
  int ni = t->n_input, check = 0;
  double *p = lua_isnil(L, 2) ? NULL : hd_lsim_numbers(L, 2, NULL, t->n_param);
  hd_road *road = hd_lsim_road(L, 3);
  double v = luaL_checknumber(L, 4), time = luaL_checknumber(L, 5);
  double *u = hd_lsim_scratch(L, (size_t)(3 * ni) * sizeof *u);
  if (road->n_inputs != 0 && road->n_inputs != (size_t)ni)
    return luaL_error(L, "the road was built for a model with %d inputs, not %d", (int)road->n_inputs, ni);
  if (hd_model_init(&m, t, p, &check) != HD_OK)
    return check > 0 ? luaL_error(L, "parameter check %d failed", check) : luaL_error(L, "out of memory");
  hd_inputs_at(&m, road, v, time, u, u + ni, u + 2 * ni);
  hd_model_free(&m);
  for (int k = 0; k < 3; k++) {
    hd_lsim_push_matrix(L, u + k * ni, 1, (size_t)ni);
    lua_rawgeti(L, -1, 1);
    lua_remove(L, -2);
  }
  return 3;
}

static const luaL_Reg road_methods[] = {
  {"pieces", road_pieces},
  {"slope_pieces", road_slope_pieces},
  {"eval", road_eval},
  {"slope", road_slope},
  {"length", road_length},
  {"count", road_count},
  {"inputs", road_inputs},
  {"input_pieces", road_input_pieces},
  {"ready", road_ready},
  {"samples", road_samples},
  {NULL, NULL},
};

static const luaL_Reg road_funcs[] = {
  {"road", l_road},
  {"road_start", l_road_start},
  {"profile", l_profile},
  {"dilation_at", l_dilation_at},
  {"tandem_at", l_tandem_at},
  {"cam_height", l_cam_height},
  {"footprint_at", l_footprint_at},
  {"cam_check", l_cam_check},
  {"surface_height", l_surface_height},
  {"tir", l_tir},
  {"critical_spacing", l_critical_spacing},
  {"inputs", l_inputs},
  {NULL, NULL},
};

void hd_lsim_open_roads(lua_State *L)
{
  hd_lsim_metatable(L, HD_ROAD_MT, road_methods, road_gc);
  hd_lsim_metatable(L, PROFILE_MT, NULL, profile_gc);
  hd_lsim_metatable(L, JOB_MT, NULL, job_gc);
  luaL_setfuncs(L, road_funcs, 0);
}
