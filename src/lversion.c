/*
** src/lversion.c: the hd.version Lua module: what this humpdyn is built
** from and with (`humpdyn --version`, the FMU's generationTool).
**
**   version.info() -> { humpdyn =, git =, date =, lua =, gsl =, matio = }
** The library versions are those the program runs with (GSL's and
** libmatio's run-time versions) and Lua's of the build.
*/
#include <stdio.h>

#include <gsl/gsl_version.h>
#include <lauxlib.h>
#include <lua.h>
#include <matio.h>

#include "humpdyn/version.h"

/* version.info(): humpdyn's version, its git description and date, Lua's
   version of the build, and the GSL and libmatio it runs with. */
static int l_info(lua_State *L)
{
  int major = 0, minor = 0, release = 0;
  char matio[32];
  Mat_GetLibraryVersion(&major, &minor, &release);
  snprintf(matio, sizeof matio, "%d.%d.%d", major, minor, release);
  lua_createtable(L, 0, 6);
  lua_pushstring(L, hd_version());
  lua_setfield(L, -2, "humpdyn");
  lua_pushstring(L, hd_git_describe());
  lua_setfield(L, -2, "git");
  lua_pushstring(L, hd_build_date());
  lua_setfield(L, -2, "date");
  lua_pushstring(L, LUA_RELEASE);
  lua_setfield(L, -2, "lua");
  lua_pushstring(L, gsl_version);
  lua_setfield(L, -2, "gsl");
  lua_pushstring(L, matio);
  lua_setfield(L, -2, "matio");
  return 1;
}

static const luaL_Reg version_funcs[] = {
  { "info", l_info },
  { NULL, NULL },
};

int luaopen_hd_version(lua_State *L);
int luaopen_hd_version(lua_State *L)
{
  luaL_newlib(L, version_funcs);
  return 1;
}
