/*
** src/lzip.c: the hd.zip Lua module, the thin binding of src/zip.c.
**
**   zip.write(path, { {name, data [, mode]}, ... })   a ZIP of stored entries
*/
#include <stdlib.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/zip.h"

/* zip.write(path, entries): the entries (name, data, mode) as a ZIP of
   stored members, written through the safe file layer. */
static int l_write(lua_State *L)
{
  const char *path = luaL_checkstring(L, 1);
  char err[512];
  luaL_checktype(L, 2, LUA_TTABLE);
  size_t n = (size_t)lua_rawlen(L, 2);
  hd_zip_entry *e = lua_newuserdatauv(L, (n > 0 ? n : 1) * sizeof *e, 0);
  for (size_t i = 0; i < n; i++) {
    lua_rawgeti(L, 2, (lua_Integer)i + 1);
    luaL_checktype(L, -1, LUA_TTABLE);
    lua_rawgeti(L, -1, 1);
    lua_rawgeti(L, -2, 2);
    lua_rawgeti(L, -3, 3);
    e[i].name = luaL_checkstring(L, -3);
    e[i].data = luaL_checklstring(L, -2, &e[i].len);
    e[i].mode = (unsigned)luaL_optinteger(L, -1, 0644);
    lua_pop(L, 4); /* the strings stay alive in the table */
  }
  if (hd_zip_write(path, e, n, err, sizeof err) != HD_OK) {
    lua_pushstring(L, err); /* no position: the message names the file */
    return lua_error(L);
  }
  return 0;
}

static const luaL_Reg zip_funcs[] = {
  { "write", l_write },
  { NULL, NULL },
};

int luaopen_hd_zip(lua_State *L);
int luaopen_hd_zip(lua_State *L)
{
  luaL_newlib(L, zip_funcs);
  return 1;
}
