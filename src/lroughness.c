/*
** src/lroughness.c: the hd.roughness Lua module, a thin binding of
** src/roughness.c.
**
**   roughness.generate{gd0 =, n0 =, waviness =, length =, n_lo =, n_hi =, dx =,
**                      track =, coherence = "isotropic"|"independent"|"identical", seed =}
**       -> { n =, length =, lines =, right = {z = {...}, dz = {...}}, left = {...} }
**          (n + 1 nodes per track, x_j = j * length / n)
**   roughness.class_gd0("C")           -> G_d(n0) of the class (m^3), or nil
**   roughness.coherency(n, track, w)   -> the isotropic coherency
*/
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/roughness.h"

static double num(lua_State *L, const char *k, double dflt)
{
  lua_getfield(L, 1, k);
  double v = lua_isnil(L, -1) ? dflt : luaL_checknumber(L, -1);
  lua_pop(L, 1);
  return v;
}

static void push_array(lua_State *L, const double *a, size_t n)
{
  lua_createtable(L, (int)n, 0);
  for (size_t i = 0; i < n; i++) {
    lua_pushnumber(L, a[i]);
    lua_rawseti(L, -2, (lua_Integer)i + 1);
  }
}

/* roughness.generate{gd0 =, n0 =, waviness =, length =, ...}: two tracks
   of an ISO 8608 random road (hd_roughness_generate), with defaults for
   the fields not given. */
static int l_generate(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  hd_roughness_spec s;
  memset(&s, 0, sizeof s);
  s.gd0 = num(L, "gd0", 0.0);
  s.n0 = num(L, "n0", 0.1);
  s.waviness = num(L, "waviness", 2.0);
  s.length = num(L, "length", 0.0);
  s.n_lo = num(L, "n_lo", 0.0);
  s.n_hi = num(L, "n_hi", 0.0);
  s.dx = num(L, "dx", 0.05);
  s.track = num(L, "track", 1.5);
  s.seed = (unsigned long)num(L, "seed", 1.0);
  lua_getfield(L, 1, "coherence");
  const char *c = luaL_optstring(L, -1, "isotropic");
  if (strcmp(c, "isotropic") == 0)
    s.coherence = HD_COHERENCE_ISOTROPIC;
  else if (strcmp(c, "independent") == 0)
    s.coherence = HD_COHERENCE_INDEPENDENT;
  else if (strcmp(c, "identical") == 0)
    s.coherence = HD_COHERENCE_IDENTICAL;
  else
    return luaL_error(L, "coherence must be isotropic, independent or identical, got '%s'", c);
  lua_pop(L, 1);
  hd_roughness r;
  char err[256];
  if (hd_roughness_generate(&s, &r, err, sizeof err) != HD_OK) {
    lua_pushstring(L, err); /* a message for the user, without this module's location */
    return lua_error(L);
  }
  lua_createtable(L, 0, 5);
  lua_pushinteger(L, (lua_Integer)r.n);
  lua_setfield(L, -2, "n");
  lua_pushnumber(L, r.length);
  lua_setfield(L, -2, "length");
  lua_pushinteger(L, (lua_Integer)r.lines);
  lua_setfield(L, -2, "lines");
  static const char *const names[2] = {"right", "left"};
  for (int t = 0; t < 2; t++) {
    lua_createtable(L, 0, 2);
    push_array(L, r.z[t], r.n + 1);
    lua_setfield(L, -2, "z");
    push_array(L, r.dz[t], r.n + 1);
    lua_setfield(L, -2, "dz");
    lua_setfield(L, -2, names[t]);
  }
  hd_roughness_free(&r);
  return 1;
}

static int l_class_gd0(lua_State *L)
{
  size_t len;
  const char *c = luaL_checklstring(L, 1, &len);
  double g = len == 1 ? hd_iso8608_class_gd0(c[0]) : -1.0;
  if (g < 0)
    return 0;
  lua_pushnumber(L, g);
  return 1;
}

static int l_coherency(lua_State *L)
{
  lua_pushnumber(L, hd_isotropic_coherency(luaL_checknumber(L, 1), luaL_checknumber(L, 2), luaL_optnumber(L, 3, 2.0)));
  return 1;
}

static const luaL_Reg roughness_funcs[] = {
  {"generate", l_generate},
  {"class_gd0", l_class_gd0},
  {"coherency", l_coherency},
  {NULL, NULL},
};

int luaopen_hd_roughness(lua_State *L);
int luaopen_hd_roughness(lua_State *L)
{
  luaL_newlib(L, roughness_funcs);
  return 1;
}
