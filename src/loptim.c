/*
** src/loptim.c: the hd.optim Lua module, a thin binding of src/optimize.c.
**
**   optim.new{lo = {...}, hi = {...}, design = "grid"|"lhs", grid =, samples =,
**             starts =, seed =, step =, xtol =, ftol =, restarts =, max_evals =}
**       -> opt  (an error names what is wrong)
**   opt:ask()        -> { {id = k, x = {...}}, ... }   (ids from 1, in the order asked)
**   opt:tell(id, f)
**   opt:done()       -> boolean
**   opt:state()      -> "running"|"converged"|"budget"|"failed", message
**   opt:evaluations()-> evaluations created
**   opt:best()       -> id, f   (nil when nothing is told)
**   opt:info(id)     -> "design"|"simplex", start (0 for the design), run (0 the first)
**   opt:starts()     -> { {ended = "running"|"converged"|"budget"|"stalled",
**                          best = id, runs =, evaluations =}, ... }
*/
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/optimize.h"

#define OPT_MT "hd.optim"

typedef struct lopt {
  hd_opt *o;
} lopt;

static lopt *check_opt(lua_State *L)
{
  lopt *p = luaL_checkudata(L, 1, OPT_MT);
  if (p->o == NULL)
    luaL_error(L, "optimiser: already freed");
  return p;
}

static int opt_gc(lua_State *L)
{
  lopt *p = luaL_checkudata(L, 1, OPT_MT);
  hd_opt_free(p->o);
  p->o = NULL;
  return 0;
}

static double num_field(lua_State *L, int t, const char *k, double dflt)
{
  lua_getfield(L, t, k);
  double v = lua_isnil(L, -1) ? dflt : luaL_checknumber(L, -1);
  lua_pop(L, 1);
  return v;
}

/* The list of numbers at field k of table t, as an array owned by a new
   userdata on the stack (freed by Lua whatever happens next); *n its
   length. */
static double *bounds(lua_State *L, int t, const char *k, int *n)
{
  lua_getfield(L, t, k);
  luaL_checktype(L, -1, LUA_TTABLE);
  int len = (int)lua_rawlen(L, -1);
  double *a = lua_newuserdatauv(L, (size_t)(len > 0 ? len : 1) * sizeof *a, 0);
  for (int i = 0; i < len; i++) {
    lua_rawgeti(L, -2, i + 1);
    a[i] = luaL_checknumber(L, -1);
    lua_pop(L, 1);
  }
  lua_remove(L, -2); /* the list; the array stays */
  *n = len;
  return a;
}

/* optim.new{lo =, hi =, design =, ...}: an optimiser in ask-and-tell
   form over the box [lo, hi] (hd_opt_new with the options read from the
   table; defaults from hd_opt_spec_default). */
static int l_new(lua_State *L)
{
  int n, n_hi;
  luaL_checktype(L, 1, LUA_TTABLE);
  double *lo = bounds(L, 1, "lo", &n);
  double *hi = bounds(L, 1, "hi", &n_hi);
  if (n_hi != n)
    return luaL_error(L, "optimiser: lo and hi need the same number of values");
  hd_opt_spec s;
  hd_opt_spec_default(&s, n);
  s.lo = lo;
  s.hi = hi;
  lua_getfield(L, 1, "design");
  const char *d = lua_tostring(L, -1);
  if (d != NULL)
    s.design = strcmp(d, "lhs") == 0 ? HD_OPT_LHS : HD_OPT_GRID;
  lua_pop(L, 1);
  s.grid = (int)num_field(L, 1, "grid", s.grid);
  s.samples = (int)num_field(L, 1, "samples", s.samples);
  s.starts = (int)num_field(L, 1, "starts", s.starts);
  s.seed = (unsigned long)num_field(L, 1, "seed", (double)s.seed);
  s.step = num_field(L, 1, "step", s.step);
  s.xtol = num_field(L, 1, "xtol", s.xtol);
  s.ftol = num_field(L, 1, "ftol", s.ftol);
  s.restarts = (int)num_field(L, 1, "restarts", s.restarts);
  s.max_evals = (long)num_field(L, 1, "max_evals", (double)s.max_evals);
  lopt *p = lua_newuserdatauv(L, sizeof *p, 0);
  p->o = NULL;
  luaL_setmetatable(L, OPT_MT);
  char err[256];
  if (hd_opt_new(&s, &p->o, err, sizeof err) != HD_OK) {
    lua_pushstring(L, err); /* a message for the user, without this module's location */
    return lua_error(L);
  }
  return 1;
}

/* opt:ask(): the points to evaluate next, as {id =, x = {...}} (all of
   them at once, so a pool can run them together). */
static int opt_ask(lua_State *L)
{
  lopt *p = check_opt(L);
  int n = hd_opt_dimension(p->o);
  /* every evaluation not asked yet fits: at most those created so far plus
     what this ask creates (a design, or one simplex per start) */
  size_t cap = (size_t)hd_opt_evaluations(p->o) + (size_t)hd_opt_ask_bound(p->o);
  long *ids = malloc((cap > 0 ? cap : 1) * sizeof *ids);
  if (ids == NULL)
    return luaL_error(L, "out of memory");
  size_t k = hd_opt_ask(p->o, ids, cap);
  lua_createtable(L, (int)k, 0);
  for (size_t j = 0; j < k; j++) {
    const double *x = hd_opt_point(p->o, ids[j]);
    lua_createtable(L, 0, 2);
    lua_pushinteger(L, ids[j] + 1);
    lua_setfield(L, -2, "id");
    lua_createtable(L, n, 0);
    for (int i = 0; i < n; i++) {
      lua_pushnumber(L, x[i]);
      lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "x");
    lua_rawseti(L, -2, (int)j + 1);
  }
  free(ids);
  return 1;
}

static int opt_tell(lua_State *L)
{
  lopt *p = check_opt(L);
  lua_Integer id = luaL_checkinteger(L, 2);
  double f = luaL_checknumber(L, 3);
  if (hd_opt_tell(p->o, (long)id - 1, f) != HD_OK)
    return luaL_error(L, "optimiser: evaluation %d was not asked, or was told already", (int)id);
  return 0;
}

static int opt_done(lua_State *L)
{
  lua_pushboolean(L, hd_opt_done(check_opt(L)->o));
  return 1;
}

static const char *const state_names[] = {"running", "converged", "budget", "failed"};
static const char *const end_names[] = {"running", "converged", "budget", "stalled"};

static int opt_state(lua_State *L)
{
  lopt *p = check_opt(L);
  lua_pushstring(L, state_names[hd_opt_state_of(p->o)]);
  lua_pushstring(L, hd_opt_message(p->o));
  return 2;
}

static int opt_evaluations(lua_State *L)
{
  lua_pushinteger(L, hd_opt_evaluations(check_opt(L)->o));
  return 1;
}

static int opt_best(lua_State *L)
{
  double f;
  long id = hd_opt_best(check_opt(L)->o, &f);
  if (id < 0)
    return 0;
  lua_pushinteger(L, id + 1);
  lua_pushnumber(L, f);
  return 2;
}

/* opt:info(id): the phase (design or simplex), start and run of an
   evaluation. */
static int opt_info(lua_State *L)
{
  lopt *p = check_opt(L);
  int phase, st, run;
  if (hd_opt_eval_info(p->o, (long)luaL_checkinteger(L, 2) - 1, &phase, &st, &run) != HD_OK)
    return luaL_error(L, "optimiser: no evaluation %d", (int)lua_tointeger(L, 2));
  lua_pushstring(L, phase == 0 ? "design" : "simplex");
  lua_pushinteger(L, st + 1);
  lua_pushinteger(L, run);
  return 3;
}

/* opt:starts(): per start how it ended, its best evaluation, its runs and
   its evaluations. */
static int opt_starts(lua_State *L)
{
  lopt *p = check_opt(L);
  int ns = hd_opt_starts(p->o);
  lua_createtable(L, ns, 0);
  for (int k = 0; k < ns; k++) {
    int end, runs;
    long best, evals;
    hd_opt_start_info(p->o, k, &end, &best, &runs, &evals);
    lua_createtable(L, 0, 4);
    lua_pushstring(L, end_names[end]);
    lua_setfield(L, -2, "ended");
    lua_pushinteger(L, best + 1);
    lua_setfield(L, -2, "best");
    lua_pushinteger(L, runs);
    lua_setfield(L, -2, "runs");
    lua_pushinteger(L, evals);
    lua_setfield(L, -2, "evaluations");
    lua_rawseti(L, -2, k + 1);
  }
  return 1;
}

static const luaL_Reg opt_methods[] = {
  {"ask", opt_ask},
  {"tell", opt_tell},
  {"done", opt_done},
  {"state", opt_state},
  {"evaluations", opt_evaluations},
  {"best", opt_best},
  {"info", opt_info},
  {"starts", opt_starts},
  {NULL, NULL},
};

static const luaL_Reg optim_funcs[] = {
  {"new", l_new},
  {NULL, NULL},
};

int luaopen_hd_optim(lua_State *L);
int luaopen_hd_optim(lua_State *L)
{
  luaL_newmetatable(L, OPT_MT);
  luaL_newlib(L, opt_methods);
  lua_setfield(L, -2, "__index");
  lua_pushcfunction(L, opt_gc);
  lua_setfield(L, -2, "__gc");
  lua_pop(L, 1);
  luaL_newlib(L, optim_funcs);
  return 1;
}
