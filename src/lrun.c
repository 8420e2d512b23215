/*
** src/lrun.c: running cases, the hd.sim Lua module's sim.run
** (src/lsim.h).
**
**   sim.run{model=, cases={...}, solver={...}, threads=, progress=,
**           progress_base=, progress_total=, progress_t0=}
**       case = {road=, params={...}|nil, speed= (m/s), t_end= (s), n_samples=,
**               metrics={output index...}, scale=, channels={...},
**               series=bool, keep_state=bool,
**               seats={{x=, y=, z=, floor=}, ...}}   (channel numbers, 1-based;
**                                         x, y, floor may be absent)
**       channel = {output=, coef={...}, filter=NAME|nil, quadratures=bool,
**                  exact_jerk=bool, spine2004=bool}
**       solver = {stepper=, rtol=, atol=, h0=, hmax=, hfixed=, breakpoints=, dense=,
**                 max_steps=, channel_atol=, channel_states=0|1, gsl_only=0|1,
**                 predict_switches=0|1}
**       -> list of results {status=, message=, n_rhs=, ..., cpu_s=,
**            metrics = {[k] = {vdv=, peak=, jerk=, rms=}},   (catalogue keys
**            channels = {[k] = {vdv_w=, ...}},                 of each source,
**            contact = {{name=, liftoffs=, airborne_s=}, ...},  NaN left out)
**            seats = {[k] = {av=, vdv_total=, ...}},
**            series = {t=, u=, out=, x=, chan=}}
**   A batch run in chunks keeps one progress bar over the whole batch
**   (progress_base: cases before this call, progress_total: in all,
**   progress_t0: hd.os.clock() at the start).  A SIGINT or SIGTERM during
**   the run stops it between cases: the results are those of the cases
**   run (the first k, in order) and the signal number is returned as a
**   second value.  A case that fails is a result with its status and
**   message, never a missing one.
**   counters = false leaves the solver's counters (n_rhs, ...) out of the
**   results (a study's records keep status, message, cpu_s and metrics);
**   records = true gives each result as the text of its journal record
**   instead (what hd.record.encode writes for the result without
**   counters; src/caserecord.c: written by the worker that ran the case).
**   sim.start{...same...} -> run: the same cases in the background (the
**   caller goes on in Lua); run:wait() -> what sim.run returns;
**   run:done() -> whether the run has finished (wait will not block).
**   sim.row_plan(cols, rows, keys [, classes]) -> plan: how a study's row
**       is filled from a case's result: column cols[i] gets metric keys[i]
**       of result row rows[i] (0-based: the outputs, then the channels,
**       the contacts, the seats); with classes[i] (a class metric's key)
**       the class of that value instead (hd_metric_class)
**   run:fill(rows, plans) (after wait) -> each case j that succeeded: its
**       row rows[j] (false: none) gets status = "ok", cpu_s and every
**       column of plans[j] (a NaN left out, a count as an integer): the
**       values of the results wait returned, written without reading
**       them back from Lua; returns the list of the cases j that failed
**   sim.catch_interrupts(on), sim.interrupted() -> signal | nil: hold
**   SIGINT/SIGTERM as a stop request for a whole study.
**
** Every case is one hd_case_run (src/case.c) on a worker thread with that
** thread's workspace.  Everything a run allocates hangs off one userdata
** whose __gc frees it, so an error while reading the cases leaks nothing.
*/
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/case.h"
#include "humpdyn/interrupt.h"
#include "humpdyn/pool.h"
#include "caserecord.h"
#include "lsim.h"
#include "progress.h"

#define RUN_MT "hd.run"
#define PLAN_MT "hd.row_plan"
#define WS_MT "hd.workspaces"       /* the pool's metatable */
#define WS_POOL "hd.workspace_pool" /* the pool itself, in the registry */

/* The worker threads' workspaces, kept from one sim.run to the next (a
   study runs in many chunks: fresh memory for every chunk would be paged
   in again each time); one userdata in the registry frees them. */
typedef struct ws_pool {
  hd_workspace **ws;
  int n, cap; /* available, room */
} ws_pool;

static int ws_pool_gc(lua_State *L)
{
  ws_pool *p = luaL_checkudata(L, 1, WS_MT);
  for (int k = 0; k < p->n; k++)
    hd_workspace_free(p->ws[k]);
  free(p->ws);
  p->ws = NULL;
  p->n = p->cap = 0;
  return 0;
}

/* Take n workspaces out of the pool into ws (new ones where it has too
   few): a run owns them until it gives them back, so two runs in flight
   never share one.  Raises an error when out of memory (ws holds what was
   taken, NULL past it: give_back returns those). */
static void take_workspaces(lua_State *L, hd_workspace **ws, int n)
{
  lua_getfield(L, LUA_REGISTRYINDEX, WS_POOL);
  ws_pool *p = lua_touserdata(L, -1);
  lua_pop(L, 1);
  for (int k = 0; k < n; k++)
    ws[k] = NULL;
  for (int k = 0; k < n; k++) {
    if (p->n > 0) {
      ws[k] = p->ws[--p->n];
    } else if ((ws[k] = hd_workspace_new()) == NULL) {
      luaL_error(L, "out of memory");
    }
  }
}

/* Return a run's workspaces to the pool (freed if the pool cannot grow). */
static void give_back(lua_State *L, hd_workspace **ws, int n)
{
  lua_getfield(L, LUA_REGISTRYINDEX, WS_POOL);
  ws_pool *p = lua_touserdata(L, -1);
  lua_pop(L, 1);
  for (int k = 0; k < n; k++) {
    if (ws[k] == NULL)
      continue;
    hd_workspace **w = p != NULL && p->n >= p->cap ? realloc(p->ws, (size_t)(p->cap + 4) * sizeof *w) : NULL;
    if (w != NULL) {
      p->ws = w;
      p->cap += 4;
    }
    if (p != NULL && p->n < p->cap)
      p->ws[p->n++] = ws[k];
    else
      hd_workspace_free(ws[k]);
    ws[k] = NULL;
  }
}

typedef struct run_case {
  hd_case_spec spec;
  double *params;
  int *outputs;
  hd_channel *chan;
  hd_filter *filters;
  double *coefs;
  int *spine2004;
  hd_seat *seats;
  int series;
  hd_case_result res;
  hd_rtext record; /* records = true: the result as its record's text */
} run_case;

typedef struct run_ctx {
  const hd_model_type *type;
  hd_solver solver;
  run_case *cases;
  size_t n;
  hd_workspace **ws; /* one per worker, taken from the pool */
  int n_ws;
  int threads;
  hd_progress progress;
  /* a run in the background (sim.start): its thread, whether it is still
     to be joined, and what the pool returned */
  pthread_t thread;
  int in_flight, caught, taken;
  atomic_int finished; /* the background pool has returned */
  int counters;        /* results carry the solver's counters */
  int records;         /* results as their records' texts (written by the workers) */
  const char **contact_laws; /* the model's contact laws, in order (a result's contact rows) */
  size_t n_run;
} run_ctx;

static void run_one(size_t i, int worker, void *vctx)
{
  run_ctx *ctx = vctx;
  run_case *rc = &ctx->cases[i];
  hd_case_run(&rc->spec, ctx->ws[worker], &rc->res);
  if (ctx->records)
    hd_case_record(&rc->res, rc->spec.n_outputs, rc->spec.n_channels, rc->spec.n_seats, ctx->contact_laws,
                   &rc->record);
}

/* The run's pool (in the calling thread, or the background thread of
   sim.start). */
static void pool(run_ctx *ctx)
{
  /* the pool starts cases in order, so the ones run are the first n_run */
  ctx->n_run = hd_pool_run(ctx->n, ctx->threads, run_one, ctx, hd_progress_draw, &ctx->progress, hd_interrupt_flag());
}

static void *background(void *arg)
{
  run_ctx *ctx = arg;
  pool(ctx);
  atomic_store(&ctx->finished, 1);
  return NULL;
}

/* Wait for a run in the background (no-op otherwise), release the
   interrupt handlers it held. */
static void join(run_ctx *ctx)
{
  if (ctx->in_flight) {
    pthread_join(ctx->thread, NULL);
    ctx->in_flight = 0;
  }
  if (ctx->caught) {
    hd_interrupt_release();
    ctx->caught = 0;
  }
}

/* A run collected: wait for it if it is in flight, give its workspaces
   back and free every case's arrays. */
static int run_gc(lua_State *L)
{
  run_ctx *ctx = luaL_checkudata(L, 1, RUN_MT);
  join(ctx); /* a run collected while in flight finishes first */
  if (ctx->ws != NULL)
    give_back(L, ctx->ws, ctx->n_ws);
  for (size_t i = 0; ctx->cases != NULL && i < ctx->n; i++) {
    run_case *rc = &ctx->cases[i];
    free(rc->params);
    free(rc->outputs);
    free(rc->chan);
    free(rc->filters);
    free(rc->coefs);
    free(rc->spine2004);
    free(rc->seats);
    hd_case_result_free(&rc->res);
    hd_rtext_free(&rc->record);
  }
  free(ctx->cases);
  free(ctx->contact_laws);
  free(ctx->ws);
  memset(ctx, 0, sizeof *ctx);
  return 0;
}

/* calloc that raises a Lua error when out of memory (the run's __gc
   frees what was allocated before). */
static void *alloc(lua_State *L, size_t n, size_t size)
{
  void *p = calloc(n > 0 ? n : 1, size);
  if (p == NULL)
    luaL_error(L, "out of memory");
  return p;
}

static int opt_int(lua_State *L, int idx, const char *k, int dflt)
{
  lua_getfield(L, idx, k);
  int v = lua_isnil(L, -1) ? dflt : (int)luaL_checkinteger(L, -1);
  lua_pop(L, 1);
  return v;
}

static double opt_num(lua_State *L, int idx, const char *k, double dflt)
{
  lua_getfield(L, idx, k);
  double v = lua_isnil(L, -1) ? dflt : luaL_checknumber(L, -1);
  lua_pop(L, 1);
  return v;
}

static double req_num(lua_State *L, int idx, const char *k, size_t i)
{
  lua_getfield(L, idx, k);
  int ok;
  double v = lua_tonumberx(L, -1, &ok);
  if (!ok)
    luaL_error(L, "case %d: %s must be a number", (int)i + 1, k);
  lua_pop(L, 1);
  return v;
}

static int opt_bool(lua_State *L, int idx, const char *k)
{
  lua_getfield(L, idx, k);
  int v = lua_toboolean(L, -1);
  lua_pop(L, 1);
  return v;
}

/* The solver table at idx over the defaults (hd_solver_default). */
static void read_solver(lua_State *L, int idx, hd_solver *so)
{
  hd_solver_default(so);
  if (!lua_istable(L, idx))
    return;
  lua_getfield(L, idx, "stepper");
  if (!lua_isnil(L, -1)) {
    int s = hd_stepper_find(luaL_checkstring(L, -1));
    if (s < 0)
      luaL_error(L, "unknown stepper '%s'", lua_tostring(L, -1));
    so->stepper = s;
  }
  lua_pop(L, 1);
  so->rtol = opt_num(L, idx, "rtol", so->rtol);
  so->atol = opt_num(L, idx, "atol", so->atol);
  so->h0 = opt_num(L, idx, "h0", so->h0);
  so->hmax = opt_num(L, idx, "hmax", so->hmax);
  so->hfixed = opt_num(L, idx, "hfixed", so->hfixed);
  so->breakpoints = opt_int(L, idx, "breakpoints", so->breakpoints);
  so->dense = opt_int(L, idx, "dense", so->dense);
  so->max_steps = (long)opt_num(L, idx, "max_steps", (double)so->max_steps);
  so->channel_atol = opt_num(L, idx, "channel_atol", so->channel_atol);
  so->channel_states = opt_int(L, idx, "channel_states", so->channel_states);
  so->gsl_only = opt_int(L, idx, "gsl_only", so->gsl_only);
  so->predict_switches = opt_int(L, idx, "predict_switches", so->predict_switches);
}

/* The case's output indices for the thesis's metrics (field metrics). */
static void read_outputs(lua_State *L, int t, run_ctx *ctx, run_case *rc, size_t i)
{
  if (lua_getfield(L, t, "metrics") == LUA_TTABLE) {
    int n = (int)lua_rawlen(L, -1);
    rc->outputs = alloc(L, (size_t)n, sizeof *rc->outputs);
    rc->spec.outputs = rc->outputs;
    rc->spec.n_outputs = n;
    for (int k = 0; k < n; k++) {
      lua_rawgeti(L, -1, k + 1);
      int j = (int)lua_tointeger(L, -1) - 1;
      lua_pop(L, 1);
      if (j < 0 || j >= ctx->type->n_output)
        luaL_error(L, "case %d: metric output %d out of range", (int)i + 1, j + 1);
      rc->outputs[k] = j;
    }
  }
  lua_pop(L, 1);
}

/* Channel k of a case from the table at e. */
static void read_channel(lua_State *L, int e, run_ctx *ctx, run_case *rc, int k, size_t i)
{
  int nd = ctx->type->n_dof;
  hd_channel *ch = &rc->chan[k];
  ch->output = opt_int(L, e, "output", 0) - 1;
  if (ch->output < 0 || ch->output >= ctx->type->n_output)
    luaL_error(L, "case %d: channel %d: output out of range", (int)i + 1, k + 1);
  double *coef = hd_lsim_numbers(L, e, "coef", nd);
  memcpy(rc->coefs + (size_t)k * nd, coef, (size_t)nd * sizeof *coef);
  lua_pop(L, 1);
  ch->coef = rc->coefs + (size_t)k * nd;
  lua_getfield(L, e, "filter");
  if (!lua_isnil(L, -1)) {
    const char *fname = lua_tostring(L, -1);
    if (fname == NULL || hd_weighting_filter(fname, &rc->filters[k]) != HD_OK)
      luaL_error(L, "unknown weighting '%s'", fname ? fname : "?");
    ch->filter = &rc->filters[k];
  }
  lua_pop(L, 1);
  ch->quadratures = opt_bool(L, e, "quadratures");
  ch->exact_jerk = opt_bool(L, e, "exact_jerk");
  rc->spine2004[k] = opt_bool(L, e, "spine2004");
}

/* Case i's weighted channels (output, filter, coefficients of the state
   accelerations, the 2004 lumbar flag) from its channels = list. */
static void read_channels(lua_State *L, int t, run_ctx *ctx, run_case *rc, size_t i)
{
  if (lua_getfield(L, t, "channels") == LUA_TTABLE) {
    int ct = lua_gettop(L), nc = (int)lua_rawlen(L, ct);
    rc->chan = alloc(L, (size_t)nc, sizeof *rc->chan);
    rc->filters = alloc(L, (size_t)nc, sizeof *rc->filters);
    rc->coefs = alloc(L, (size_t)nc * (size_t)ctx->type->n_dof, sizeof *rc->coefs);
    rc->spine2004 = alloc(L, (size_t)nc, sizeof *rc->spine2004);
    rc->spec.channels = rc->chan;
    rc->spec.spine2004 = rc->spine2004;
    rc->spec.n_channels = nc;
    for (int k = 0; k < nc; k++) {
      lua_rawgeti(L, ct, k + 1);
      luaL_checktype(L, -1, LUA_TTABLE);
      read_channel(L, lua_gettop(L), ctx, rc, k, i);
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
}

/* A seat's channel number (1-based in Lua, absent: -1), in range. */
static int seat_channel(lua_State *L, int e, const char *k, const run_case *rc, size_t i)
{
  int c = opt_int(L, e, k, 0) - 1;
  if (c < -1 || c >= rc->spec.n_channels)
    luaL_error(L, "case %d: seat channel %s out of range", (int)i + 1, k);
  return c;
}

/* Case i's seats: the x, y and z channels (and the floor's) of each, by
   the channel numbers of its seats = list. */
static void read_seats(lua_State *L, int t, run_case *rc, size_t i)
{
  if (lua_getfield(L, t, "seats") == LUA_TTABLE) {
    int st = lua_gettop(L), ns = (int)lua_rawlen(L, st);
    rc->seats = alloc(L, (size_t)ns, sizeof *rc->seats);
    rc->spec.seats = rc->seats;
    rc->spec.n_seats = ns;
    for (int k = 0; k < ns; k++) {
      lua_rawgeti(L, st, k + 1);
      luaL_checktype(L, -1, LUA_TTABLE);
      int e = lua_gettop(L);
      hd_seat *s = &rc->seats[k];
      s->x = seat_channel(L, e, "x", rc, i);
      s->y = seat_channel(L, e, "y", rc, i);
      s->z = seat_channel(L, e, "z", rc, i);
      s->floor = seat_channel(L, e, "floor", rc, i);
      if (s->z < 0)
        luaL_error(L, "case %d: seat %d needs its z channel", (int)i + 1, k + 1);
      lua_pop(L, 1);
    }
  }
  lua_pop(L, 1);
}

/* Case i from the table at t (its road stays referenced by the cases
   table, argument 1 of sim.run, for the whole run). */
static void read_case(lua_State *L, int t, run_ctx *ctx, size_t i)
{
  run_case *rc = &ctx->cases[i];
  hd_case_result_init(&rc->res);
  rc->spec.type = ctx->type;
  rc->spec.solver = ctx->solver;
  lua_getfield(L, t, "road");
  rc->spec.road = hd_lsim_road_test(L, -1);
  if (rc->spec.road == NULL)
    luaL_error(L, "case %d: road must be a road (hd.sim.road)", (int)i + 1);
  if (rc->spec.road->n_inputs != 0 && rc->spec.road->n_inputs != (size_t)ctx->type->n_input)
    luaL_error(L, "case %d: its road was built for a model with %d inputs, not %d", (int)i + 1,
               (int)rc->spec.road->n_inputs, ctx->type->n_input);
  lua_pop(L, 1);
  if (lua_getfield(L, t, "params") != LUA_TNIL) {
    double *p = hd_lsim_numbers(L, t, "params", ctx->type->n_param);
    rc->params = alloc(L, (size_t)ctx->type->n_param, sizeof *rc->params);
    memcpy(rc->params, p, (size_t)ctx->type->n_param * sizeof *p);
    rc->spec.params = rc->params;
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  rc->spec.speed = opt_num(L, t, "speed", 0.0);
  rc->spec.t_end = req_num(L, t, "t_end", i);
  double ns = req_num(L, t, "n_samples", i);
  rc->spec.n_samples = ns >= 0 && ns < 1e15 ? (size_t)ns : 0;
  rc->spec.scale = opt_num(L, t, "scale", 1.0);
  rc->series = opt_bool(L, t, "series");
  rc->spec.keep_series = rc->series || opt_bool(L, t, "keep_state");
  read_outputs(L, t, ctx, rc, i);
  read_channels(L, t, ctx, rc, i);
  read_seats(L, t, rc, i);
}


static void set_int(lua_State *L, const char *k, lua_Integer v)
{
  lua_pushinteger(L, v);
  lua_setfield(L, -2, k);
}

/* The metrics of one row of a result from `source` (NaN left out). */
static void push_metrics(lua_State *L, const double *v, int source)
{
  lua_newtable(L);
  for (int q = 0; q < HD_METRIC_COUNT; q++) {
    const hd_metric_info *e = &hd_metric_catalogue[q];
    int wanted = source == HD_SRC_WEIGHTED ? e->source == HD_SRC_WEIGHTED || e->source == HD_SRC_LUMBAR
                                           : (int)e->source == source;
    if (!wanted || v[q] != v[q])
      continue;
    if (e->kind == HD_KIND_COUNT)
      lua_pushinteger(L, (lua_Integer)v[q]);
    else
      lua_pushnumber(L, v[q]);
    lua_setfield(L, -2, e->key);
  }
}

/* A list of `n` metric rows from row `first` on. */
static void push_rows(lua_State *L, const hd_case_result *res, int first, int n, int source, const char *field)
{
  lua_createtable(L, n, 0);
  for (int k = 0; k < n; k++) {
    push_metrics(L, hd_case_values(res, first + k), source);
    lua_rawseti(L, -2, k + 1);
  }
  lua_setfield(L, -2, field);
}

/* Per contact law: {name=, liftoffs=, airborne_s=}. */
static void push_contacts(lua_State *L, const run_ctx *ctx, const run_case *rc)
{
  const hd_case_result *res = &rc->res;
  int row = rc->spec.n_outputs + rc->spec.n_channels;
  lua_newtable(L);
  for (int q = 0; q < res->n_contacts; q++) {
    push_metrics(L, hd_case_values(res, row + q), HD_SRC_CONTACT);
    lua_pushstring(L, ctx->contact_laws[q]);
    lua_setfield(L, -2, "name");
    lua_rawseti(L, -2, q + 1);
  }
  lua_setfield(L, -2, "contact");
}

/* A case's time series (t, inputs, outputs, and states, channels where
   kept) as tables of columns. */
static void push_series(lua_State *L, const run_ctx *ctx, const run_case *rc)
{
  const hd_result *r = &rc->res.sim;
  size_t n = r->n_samples;
  lua_createtable(L, 0, 5);
  hd_lsim_push_matrix(L, r->t, 1, n);
  lua_rawgeti(L, -1, 1);
  lua_remove(L, -2);
  lua_setfield(L, -2, "t");
  hd_lsim_push_matrix(L, r->u, n, (size_t)ctx->type->n_input);
  lua_setfield(L, -2, "u");
  hd_lsim_push_matrix(L, r->out, n, (size_t)ctx->type->n_output);
  lua_setfield(L, -2, "out");
  if (r->x != NULL) {
    hd_lsim_push_matrix(L, r->x, n, 2 * (size_t)ctx->type->n_dof);
    lua_setfield(L, -2, "x");
  }
  if (r->chan != NULL) {
    hd_lsim_push_matrix(L, r->chan, n, (size_t)rc->spec.n_channels * HD_CH_COUNT);
    lua_setfield(L, -2, "chan");
  }
  lua_setfield(L, -2, "series");
}

/* One case's result as sim.run returns it: status, message, counters,
   metrics per output, contacts, seats and series. */
static void push_result(lua_State *L, const run_ctx *ctx, const run_case *rc)
{
  const hd_case_result *res = &rc->res;
  lua_createtable(L, 0, ctx->counters ? 14 : 7);
  set_int(L, "status", res->status);
  lua_pushstring(L, res->message);
  lua_setfield(L, -2, "message");
  if (ctx->counters) {
    set_int(L, "n_rhs", res->sim.n_rhs);
    set_int(L, "n_jac", res->sim.n_jac);
    set_int(L, "n_accel", res->sim.n_accel);
    set_int(L, "n_steps", res->sim.n_steps);
    set_int(L, "n_rejected", res->sim.n_rejected);
    set_int(L, "n_segments", res->sim.n_segments);
    set_int(L, "n_events", res->sim.n_events);
  }
  lua_pushnumber(L, res->cpu_s);
  lua_setfield(L, -2, "cpu_s");
  if (res->status != HD_OK)
    return;
  if (res->n_contacts > 0)
    push_contacts(L, ctx, rc);
  if (rc->spec.n_outputs > 0)
    push_rows(L, res, 0, rc->spec.n_outputs, HD_SRC_OUTPUT, "metrics");
  if (rc->spec.n_channels > 0)
    push_rows(L, res, rc->spec.n_outputs, rc->spec.n_channels, HD_SRC_WEIGHTED, "channels");
  if (rc->spec.n_seats > 0)
    push_rows(L, res, rc->spec.n_outputs + rc->spec.n_channels + res->n_contacts, rc->spec.n_seats, HD_SRC_SEAT,
              "seats");
  if (rc->series)
    push_series(L, ctx, rc);
}

/* The run's context, its cases read, its workspaces made. */
static run_ctx *prepare(lua_State *L, int *threads)
{
  run_ctx *ctx = lua_newuserdatauv(L, sizeof *ctx, 1);
  memset(ctx, 0, sizeof *ctx);
  atomic_init(&ctx->finished, 0);
  luaL_setmetatable(L, RUN_MT);
  lua_getfield(L, 1, "model");
  ctx->type = hd_lsim_model(L, -1);
  lua_pop(L, 1);
  lua_getfield(L, 1, "solver");
  read_solver(L, lua_gettop(L), &ctx->solver);
  lua_pop(L, 1);
  lua_getfield(L, 1, "counters");
  ctx->counters = lua_isnil(L, -1) || lua_toboolean(L, -1);
  lua_pop(L, 1);
  ctx->records = opt_bool(L, 1, "records");
  ctx->contact_laws = alloc(L, (size_t)ctx->type->n_event + 1, sizeof *ctx->contact_laws);
  hd_model_contact_laws(ctx->type, ctx->contact_laws);
  *threads = opt_int(L, 1, "threads", 1);
  if (*threads <= 0)
    *threads = hd_pool_cpus();
  ctx->progress.tty = opt_bool(L, 1, "progress");
  ctx->progress.t_start = opt_num(L, 1, "progress_t0", hd_progress_clock());
  ctx->progress.base = (size_t)opt_int(L, 1, "progress_base", 0);
  ctx->progress.grand = (size_t)opt_int(L, 1, "progress_total", 0);
  lua_getfield(L, 1, "cases");
  luaL_checktype(L, -1, LUA_TTABLE);
  int ci = lua_gettop(L);
  size_t n = lua_rawlen(L, ci);
  ctx->cases = alloc(L, n, sizeof *ctx->cases);
  for (size_t i = 0; i < n; i++) {
    ctx->n = i + 1; /* the cases __gc frees: this one too, should reading it fail halfway */
    lua_rawgeti(L, ci, (lua_Integer)i + 1);
    luaL_checktype(L, -1, LUA_TTABLE);
    read_case(L, lua_gettop(L), ctx, i);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  int nws = *threads < (int)(n > 0 ? n : 1) ? *threads : (int)(n > 0 ? n : 1);
  ctx->ws = alloc(L, (size_t)nws, sizeof *ctx->ws);
  ctx->n_ws = nws;
  take_workspaces(L, ctx->ws, nws);
  ctx->threads = *threads;
  return ctx;
}

/* The results of a finished run: the list (and the signal that stopped
   it, if one did). */
static int results(lua_State *L, run_ctx *ctx)
{
  int stop_signal = atomic_load(hd_interrupt_flag());
  if (stop_signal != 0)
    hd_progress_break(&ctx->progress);
  lua_createtable(L, (int)ctx->n_run, 0);
  for (size_t i = 0; i < ctx->n_run; i++) {
    const run_case *rc = &ctx->cases[i];
    if (!ctx->records)
      push_result(L, ctx, rc);
    else if (rc->record.failed)
      return luaL_error(L, "out of memory");
    else
      lua_pushlstring(L, rc->record.p, rc->record.n);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
  give_back(L, ctx->ws, ctx->n_ws);
  if (stop_signal == 0)
    return 1;
  lua_pushinteger(L, stop_signal);
  return 2;
}

static int l_run(lua_State *L)
{
  int threads;
  luaL_checktype(L, 1, LUA_TTABLE);
  run_ctx *ctx = prepare(L, &threads);
  hd_interrupt_catch();
  pool(ctx);
  hd_interrupt_release();
  return results(L, ctx);
}

/* sim.start{...}: the cases run in the background; run:wait() returns
   what sim.run returns.  The argument table stays referenced by the run
   (its roads and model are read by the workers). */
static int l_start(lua_State *L)
{
  int threads;
  luaL_checktype(L, 1, LUA_TTABLE);
  run_ctx *ctx = prepare(L, &threads);
  int ud = lua_gettop(L);
  lua_pushvalue(L, 1);
  lua_setiuservalue(L, ud, 1);
  hd_interrupt_catch();
  ctx->caught = 1;
  if (pthread_create(&ctx->thread, NULL, background, ctx) != 0)
    pool(ctx); /* no thread: run it here */
  else
    ctx->in_flight = 1;
  lua_settop(L, ud);
  return 1;
}

/* run:done(): has the run finished (a run not in the background has)? */
static int l_done(lua_State *L)
{
  run_ctx *ctx = luaL_checkudata(L, 1, RUN_MT);
  lua_pushboolean(L, !ctx->in_flight || atomic_load(&ctx->finished));
  return 1;
}

static int l_wait(lua_State *L)
{
  run_ctx *ctx = luaL_checkudata(L, 1, RUN_MT);
  if (ctx->taken)
    return luaL_error(L, "run:wait(): this run's results were taken already");
  join(ctx);
  ctx->taken = 1;
  return results(L, ctx);
}

/* A row plan (sim.row_plan): per column its result row, the metric read
   and the class it names (-1: the value itself); the columns' names are
   the userdata's user value, a list. */
typedef struct row_plan {
  int n;
  struct {
    int row, metric, classify;
  } col[];
} row_plan;

/* The catalogue entry of the key at idx of the list at t (a refusal for
   a key the catalogue does not have: a programming error). */
static int plan_metric(lua_State *L, int t, lua_Integer i)
{
  lua_rawgeti(L, t, i);
  const char *key = lua_tostring(L, -1);
  int id = key != NULL ? hd_metric_find(key) : -1;
  if (id < 0)
    luaL_error(L, "row_plan: no metric '%s' in the catalogue", key != NULL ? key : "?");
  lua_pop(L, 1);
  return id;
}

/* sim.row_plan(cols, rows, keys [, classes]) -> plan */
static int l_row_plan(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_checktype(L, 2, LUA_TTABLE);
  luaL_checktype(L, 3, LUA_TTABLE);
  int classes = lua_istable(L, 4);
  lua_Integer n = (lua_Integer)lua_rawlen(L, 1);
  if (n > 100000)
    return luaL_error(L, "row_plan: too many columns");
  row_plan *p = lua_newuserdatauv(L, sizeof *p + (size_t)n * sizeof p->col[0], 1);
  p->n = (int)n;
  luaL_setmetatable(L, PLAN_MT);
  for (lua_Integer i = 1; i <= n; i++) {
    lua_rawgeti(L, 1, i);
    luaL_argcheck(L, lua_type(L, -1) == LUA_TSTRING, 1, "column names");
    lua_pop(L, 1);
    lua_rawgeti(L, 2, i);
    p->col[i - 1].row = (int)luaL_checkinteger(L, -1);
    lua_pop(L, 1);
    p->col[i - 1].metric = plan_metric(L, 3, i);
    p->col[i - 1].classify = -1;
    if (classes) {
      lua_rawgeti(L, 4, i);
      int is_class = lua_type(L, -1) == LUA_TSTRING;
      lua_pop(L, 1);
      if (is_class)
        p->col[i - 1].classify = plan_metric(L, 4, i);
    }
  }
  lua_pushvalue(L, 1);
  lua_setiuservalue(L, -2, 1);
  return 1;
}

/* run:fill(rows, plans) (see the file's comment) */
static int l_fill(lua_State *L)
{
  run_ctx *ctx = luaL_checkudata(L, 1, RUN_MT);
  luaL_checktype(L, 2, LUA_TTABLE);
  luaL_checktype(L, 3, LUA_TTABLE);
  if (!ctx->taken)
    return luaL_error(L, "run:fill(): wait for the run first");
  lua_settop(L, 3);
  lua_newtable(L); /* 4: the cases that failed */
  lua_Integer n_failed = 0;
  size_t n = lua_rawlen(L, 2);
  for (size_t j = 0; j < n && j < ctx->n_run; j++) {
    const hd_case_result *res = &ctx->cases[j].res;
    if (res->status != HD_OK) {
      lua_pushinteger(L, (lua_Integer)j + 1);
      lua_rawseti(L, 4, ++n_failed);
      continue;
    }
    if (lua_rawgeti(L, 2, (lua_Integer)j + 1) != LUA_TTABLE) {
      lua_settop(L, 4);
      continue;
    }
    int row = lua_gettop(L);
    lua_rawgeti(L, 3, (lua_Integer)j + 1);
    row_plan *p = luaL_checkudata(L, -1, PLAN_MT);
    lua_getiuservalue(L, -1, 1);
    int names = lua_gettop(L);
    lua_pushliteral(L, "ok");
    lua_setfield(L, row, "status");
    lua_pushnumber(L, res->cpu_s);
    lua_setfield(L, row, "cpu_s");
    for (int c = 0; c < p->n; c++) {
      int r = p->col[c].row, m = p->col[c].metric, k = p->col[c].classify;
      if (r < 0 || r >= res->n_rows)
        return luaL_error(L, "run:fill(): case %d has no result row %d", (int)j + 1, r);
      double v = hd_case_values(res, r)[m];
      if (v != v)
        continue; /* NaN: the metric does not apply, left out */
      lua_rawgeti(L, names, c + 1);
      if (k >= 0) {
        const char *cls = hd_metric_class(k, v);
        if (cls == NULL) {
          lua_pop(L, 1);
          continue;
        }
        lua_pushstring(L, cls);
      } else if (hd_metric_catalogue[m].kind == HD_KIND_COUNT)
        lua_pushinteger(L, (lua_Integer)v);
      else
        lua_pushnumber(L, v);
      lua_settable(L, row);
    }
    lua_settop(L, 4);
  }
  return 1;
}

/* catch_interrupts(on [, grace seconds]) */
static int l_catch_interrupts(lua_State *L)
{
  if (lua_isinteger(L, 2))
    hd_interrupt_set_grace((unsigned)luaL_checkinteger(L, 2));
  if (lua_toboolean(L, 1))
    hd_interrupt_catch();
  else
    hd_interrupt_release();
  return 0;
}

static int l_interrupted(lua_State *L)
{
  int sig = atomic_load(hd_interrupt_flag());
  if (sig == 0)
    return 0;
  lua_pushinteger(L, sig);
  return 1;
}

static const luaL_Reg run_methods[] = {
  {"wait", l_wait},
  {"done", l_done},
  {"fill", l_fill},
  {NULL, NULL},
};

static const luaL_Reg run_funcs[] = {
  {"run", l_run},
  {"start", l_start},
  {"row_plan", l_row_plan},
  {"catch_interrupts", l_catch_interrupts},
  {"interrupted", l_interrupted},
  {NULL, NULL},
};

void hd_lsim_open_runs(lua_State *L)
{
  ws_pool *p = lua_newuserdatauv(L, sizeof *p, 0);
  p->ws = NULL;
  p->n = p->cap = 0;
  hd_lsim_metatable(L, WS_MT, NULL, ws_pool_gc);
  luaL_setmetatable(L, WS_MT);
  /* under its own key: registry[WS_MT] stays the metatable, which the
     collector's luaL_checkudata compares against (storing the pool there
     made __gc fail and leak the pool's workspaces) */
  lua_setfield(L, LUA_REGISTRYINDEX, WS_POOL);
  hd_lsim_metatable(L, RUN_MT, run_methods, run_gc);
  hd_lsim_metatable(L, PLAN_MT, NULL, NULL);
  luaL_setfuncs(L, run_funcs, 0);
}
