/*
** src/lsim.c: the hd.sim Lua module, a thin binding of the C core.  Its
** functions live in src/lmodel.c (model handles), src/lroad.c (roads),
** src/lrun.c (runs); this file assembles them and exports what Lua must
** not declare again:
**
**   sim.status        {OK = 0, INPUT = 2, NUMERIC = 3, ...} (include/humpdyn/status.h)
**   sim.strerror(st)  -> a short description of a status
**   sim.CH            {A = 1, AW = 2, JERK = 3, Q2 = 4, Q4 = 5, M = 6, COUNT = 6}:
**                     the values per channel and sample of a series' chan
**                     rows (1-based offsets within a channel's block)
**   sim.PIECE         {LINE = 0, ARC = 1, SINE = 2, CUBIC = 3} (road pieces)
**   sim.thesis        {t_end=, n_samples=, wheelbase=} (include/humpdyn/thesis.h)
**   sim.CAM_MAX       the most cams of an enveloping tyre (include/humpdyn/tandem.h)
**   sim.steppers      {"rk2", ..., "msbdf"}: the GSL steppers by name
**   sim.solver_defaults() -> {stepper=, rtol=, atol=, ...}
**   sim.catalogue     the metrics catalogue: a list, in order, of
**                     {id=, key=, column=, unit=, unit_g=, source=, kind=,
**                      from=, standard=, description=} (include/humpdyn/catalogue.h)
**   sim.metric_column(key, subject, weighting) -> the column's name
**   sim.metric_class(key, value)   -> the class (hgcz) or nil
**   sim.weighting(name, f_hz)      -> gain, phase (rad) of the filter the metrics use
**   sim.weighting_names()          -> {"Wb", ...}
**   sim.cpus()                     -> online processors
*/
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/catalogue.h"
#include "humpdyn/pool.h"
#include "humpdyn/sim.h"
#include "humpdyn/status.h"
#include "humpdyn/tandem.h"
#include "humpdyn/thesis.h"
#include "humpdyn/weighting.h"
#include "lsim.h"

void *hd_lsim_scratch(lua_State *L, size_t bytes)
{
  return lua_newuserdatauv(L, bytes > 0 ? bytes : 1, 0);
}

double *hd_lsim_numbers(lua_State *L, int idx, const char *field, int n)
{
  idx = lua_absindex(L, idx);
  double *a = hd_lsim_scratch(L, (size_t)(n > 0 ? n : 1) * sizeof *a);
  if (field != NULL)
    lua_getfield(L, idx, field);
  else
    lua_pushvalue(L, idx);
  if (n > 0 && !lua_istable(L, -1))
    luaL_error(L, "%s: expected a list of %d numbers", field ? field : "value", n);
  for (int i = 0; i < n; i++) {
    lua_rawgeti(L, -1, i + 1);
    int ok;
    a[i] = lua_tonumberx(L, -1, &ok);
    lua_pop(L, 1);
    if (!ok)
      luaL_error(L, "%s: entry %d is not a number", field ? field : "value", i + 1);
  }
  lua_pop(L, 1);
  return a;
}

void hd_lsim_push_matrix(lua_State *L, const double *a, size_t rows, size_t cols)
{
  lua_createtable(L, (int)rows, 0);
  for (size_t i = 0; i < rows; i++) {
    lua_createtable(L, (int)cols, 0);
    for (size_t j = 0; j < cols; j++) {
      lua_pushnumber(L, a[i * cols + j]);
      lua_rawseti(L, -2, (int)j + 1);
    }
    lua_rawseti(L, -2, (int)i + 1);
  }
}

void hd_lsim_metatable(lua_State *L, const char *name, const luaL_Reg *methods, lua_CFunction gc)
{
  luaL_newmetatable(L, name);
  if (methods != NULL) {
    lua_newtable(L);
    luaL_setfuncs(L, methods, 0);
    lua_setfield(L, -2, "__index");
  }
  if (gc != NULL) {
    lua_pushcfunction(L, gc);
    lua_setfield(L, -2, "__gc");
  }
  lua_pop(L, 1);
}

static int l_strerror(lua_State *L)
{
  lua_pushstring(L, hd_strerror((int)luaL_checkinteger(L, 1)));
  return 1;
}

static int metric_arg(lua_State *L, int idx)
{
  const char *key = luaL_checkstring(L, idx);
  int id = hd_metric_find(key);
  if (id < 0)
    luaL_error(L, "no metric '%s' in the catalogue", key);
  return id;
}

/* sim.metric_column(key, subject [, weighting]): a catalogue entry's
   column name for an output (or law), however long it is. */
static int l_metric_column(lua_State *L)
{
  int id = metric_arg(L, 1);
  const char *subject = luaL_checkstring(L, 2), *w = luaL_optstring(L, 3, "");
  char small[128];
  int n = hd_metric_column(id, subject, w, small, sizeof small);
  if (n < (int)sizeof small) {
    lua_pushstring(L, small);
    return 1;
  }
  char *big = hd_lsim_scratch(L, (size_t)n + 1);
  hd_metric_column(id, subject, w, big, (size_t)n + 1);
  lua_pushstring(L, big);
  return 1;
}

static int l_metric_class(lua_State *L)
{
  int id = metric_arg(L, 1);
  const char *c = hd_metric_class(id, luaL_checknumber(L, 2));
  if (c == NULL)
    return 0;
  lua_pushstring(L, c);
  return 1;
}

static void set_number(lua_State *L, const char *k, double v)
{
  lua_pushnumber(L, v);
  lua_setfield(L, -2, k);
}

static void set_int(lua_State *L, const char *k, lua_Integer v)
{
  lua_pushinteger(L, v);
  lua_setfield(L, -2, k);
}

/* sim.solver_defaults(): the C core's default solver settings, so that
   Lua never restates them. */
static int l_solver_defaults(lua_State *L)
{
  hd_solver so;
  hd_solver_default(&so);
  lua_createtable(L, 0, 10);
  lua_pushstring(L, hd_stepper_name(so.stepper));
  lua_setfield(L, -2, "stepper");
  set_number(L, "rtol", so.rtol);
  set_number(L, "atol", so.atol);
  set_number(L, "h0", so.h0);
  set_number(L, "hmax", so.hmax);
  set_number(L, "hfixed", so.hfixed);
  set_int(L, "breakpoints", so.breakpoints);
  set_int(L, "dense", so.dense);
  set_int(L, "max_steps", so.max_steps);
  set_number(L, "channel_atol", so.channel_atol);
  return 1;
}

/* sim.weighting(name, f): the gain and phase of a frequency weighting at
   f Hz. */
static int l_weighting(lua_State *L)
{
  hd_filter f;
  const char *name = luaL_checkstring(L, 1);
  if (hd_weighting_filter(name, &f) != HD_OK)
    return luaL_error(L, "unknown weighting '%s'", name);
  double g, ph;
  hd_weighting_response(&f, luaL_checknumber(L, 2), &g, &ph);
  lua_pushnumber(L, g);
  lua_pushnumber(L, ph);
  return 2;
}

static int l_weighting_names(lua_State *L)
{
  lua_newtable(L);
  for (int i = 0; hd_weighting_names[i] != NULL; i++) {
    lua_pushstring(L, hd_weighting_names[i]);
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

static int l_cpus(lua_State *L)
{
  lua_pushinteger(L, hd_pool_cpus());
  return 1;
}

static void set_string(lua_State *L, const char *k, const char *s)
{
  if (s == NULL)
    return;
  lua_pushstring(L, s);
  lua_setfield(L, -2, k);
}

/* sim.catalogue: the entries in order; kind as a word, from as a key. */
static void push_catalogue(lua_State *L)
{
  static const char *const kinds[] = {"real", "count", "class"};
  lua_createtable(L, HD_METRIC_COUNT, 0);
  for (int i = 0; i < HD_METRIC_COUNT; i++) {
    const hd_metric_info *e = &hd_metric_catalogue[i];
    lua_createtable(L, 0, 10);
    set_int(L, "id", i);
    set_string(L, "key", e->key);
    set_string(L, "column", e->column);
    set_string(L, "unit", e->unit);
    set_string(L, "unit_g", e->unit_g);
    set_string(L, "source", hd_metric_source_name(e->source));
    set_string(L, "kind", kinds[e->kind]);
    set_string(L, "from", e->from >= 0 ? hd_metric_catalogue[e->from].key : NULL);
    set_string(L, "standard", e->standard);
    set_string(L, "description", e->description);
    lua_rawseti(L, -2, i + 1);
  }
}

/* The C core's constants in the module table: status codes, the channel
   layout (CH), the piece kinds (PIECE) and the thesis's window and
   wheelbase, so that Lua never restates them. */
static void push_constants(lua_State *L)
{
  lua_createtable(L, 0, HD_STATUS_COUNT);
  for (int s = 0; s < HD_STATUS_COUNT; s++)
    set_int(L, hd_status_name(s), s);
  lua_setfield(L, -2, "status");
  lua_createtable(L, 0, 7);
  static const char *const ch[HD_CH_COUNT] = {"A", "AW", "JERK", "Q2", "Q4", "M"};
  for (int k = 0; k < HD_CH_COUNT; k++)
    set_int(L, ch[k], k + 1);
  set_int(L, "COUNT", HD_CH_COUNT);
  lua_setfield(L, -2, "CH");
  lua_createtable(L, 0, 4);
  set_int(L, "LINE", HD_PIECE_LINE);
  set_int(L, "ARC", HD_PIECE_ARC);
  set_int(L, "SINE", HD_PIECE_SINE);
  set_int(L, "CUBIC", HD_PIECE_CUBIC);
  lua_setfield(L, -2, "PIECE");
  lua_createtable(L, 0, 3);
  set_number(L, "t_end", HD_THESIS_T_END);
  set_int(L, "n_samples", HD_THESIS_SAMPLES);
  set_number(L, "wheelbase", HD_THESIS_WHEELBASE);
  lua_setfield(L, -2, "thesis");
  set_int(L, "CAM_MAX", HD_CAM_MAX);
  push_catalogue(L);
  lua_setfield(L, -2, "catalogue");
  lua_createtable(L, HD_STEPPER_COUNT, 0);
  for (int k = 0; k < HD_STEPPER_COUNT; k++) {
    lua_pushstring(L, hd_stepper_name(k));
    lua_rawseti(L, -2, k + 1);
  }
  lua_setfield(L, -2, "steppers");
}

static const luaL_Reg sim_funcs[] = {
  {"strerror", l_strerror},
  {"metric_column", l_metric_column},
  {"metric_class", l_metric_class},
  {"solver_defaults", l_solver_defaults},
  {"weighting", l_weighting},
  {"weighting_names", l_weighting_names},
  {"cpus", l_cpus},
  {NULL, NULL},
};

int luaopen_hd_sim(lua_State *L);
int luaopen_hd_sim(lua_State *L)
{
  luaL_newlib(L, sim_funcs);
  hd_lsim_open_models(L);
  hd_lsim_open_roads(L);
  hd_lsim_open_runs(L);
  push_constants(L);
  return 1;
}
