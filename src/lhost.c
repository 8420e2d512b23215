/*
** src/lhost.c: the embedded Lua host.
**
** Lua code finds its modules through package.searchers; we put one searcher
** first that serves "gen.*", "hd.*" from the sources embedded at build time
** (or "gen.*" from --gen-dir), and remove the file-system searchers so that
** an installed humpdyn never picks up stray .lua files from the current
** directory.
**
** The hd.host module says what the binary carries:
**   host.embedded(name) -> text, path | nil     host.embedded_names(prefix) -> names
**   host.gen_dir() -> the --gen-dir directory | nil
**   host.hash(text) -> 16 hex digits (FNV-1a, 64 bit): a cache key, not a MAC
**   host.base64(data) -> the standard base64 text (RFC 4648, padded): the
**     report's embedded figures (megabytes: a Lua loop takes seconds)
**   host.model_abi                               (HD_MODEL_ABI)
**   host.build, host.version                     ("0.9.0+HASH" of the sources, "0.9.0")
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lualib.h>

#include "embedded.h"
#include "humpdyn/build.h"
#include "humpdyn/model.h"
#include "lguard.h"
#include "lhost.h"

const hd_embedded_file *hd_embedded_find(const char *name)
{
  const hd_embedded_file *f;
  for (f = hd_embedded; f->name != NULL; f++)
    if (strcmp(f->name, name) == 0)
      return f;
  return NULL;
}

/* Read a whole file into a Lua string on the stack; returns 0 or -1. */
static int push_file(lua_State *L, const char *path)
{
  FILE *f = fopen(path, "rb");
  luaL_Buffer b;
  char buf[4096];
  size_t n;
  if (f == NULL)
    return -1;
  luaL_buffinit(L, &b);
  while ((n = fread(buf, 1, sizeof buf, f)) > 0)
    luaL_addlstring(&b, buf, n);
  fclose(f);
  luaL_pushresult(&b);
  return 0;
}

/* Searcher: upvalue 1 is the --gen-dir (or nil). */
static int searcher(lua_State *L)
{
  const char *name = luaL_checkstring(L, 1);
  const char *gen_dir = lua_tostring(L, lua_upvalueindex(1));
  const hd_embedded_file *f;
  if (gen_dir != NULL && strncmp(name, "gen.", 4) == 0) {
    lua_pushfstring(L, "%s/%s.lua", gen_dir, name + 4);
    const char *path = lua_tostring(L, -1);
    if (push_file(L, path) != 0) {
      lua_pushfstring(L, "\n\tno file '%s' (--gen-dir)", path);
      return 1;
    }
    size_t len;
    const char *text = lua_tolstring(L, -1, &len);
    lua_pushfstring(L, "@%s", path);
    if (luaL_loadbufferx(L, text, len, lua_tostring(L, -1), "t") != LUA_OK)
      return lua_error(L);
    lua_pushstring(L, path);
    return 2;
  }
  f = hd_embedded_find(name);
  if (f == NULL) {
    lua_pushfstring(L, "\n\tno embedded module '%s'", name);
    return 1;
  }
  lua_pushfstring(L, "@%s", f->path);
  if (luaL_loadbufferx(L, f->text, f->len, lua_tostring(L, -1), "t") != LUA_OK)
    return lua_error(L);
  lua_pushstring(L, f->path);
  return 2;
}

void hd_lhost_setup(lua_State *L, const char *gen_dir)
{
  lua_getglobal(L, "package");
  lua_newtable(L); /* new searchers: preload, then ours */
  lua_getfield(L, -2, "searchers");
  lua_rawgeti(L, -1, 1); /* the preload searcher */
  lua_rawseti(L, -3, 1);
  lua_pop(L, 1);
  if (gen_dir != NULL)
    lua_pushstring(L, gen_dir);
  else
    lua_pushnil(L);
  lua_pushcclosure(L, searcher, 1);
  lua_rawseti(L, -2, 2);
  lua_setfield(L, -2, "searchers");
  if (gen_dir != NULL) {
    lua_pushstring(L, gen_dir);
    lua_setfield(L, LUA_REGISTRYINDEX, "hd.gen_dir");
  }
  lua_pushstring(L, "");
  lua_setfield(L, -2, "path");
  lua_pushstring(L, "");
  lua_setfield(L, -2, "cpath");
  lua_pop(L, 1);
}

static int l_embedded(lua_State *L)
{
  const hd_embedded_file *f = hd_embedded_find(luaL_checkstring(L, 1));
  if (f == NULL)
    return 0;
  lua_pushlstring(L, f->text, f->len);
  lua_pushstring(L, f->path);
  return 2;
}

/* host.embedded_names([prefix]): the embedded files' names that start
   with prefix, in the embedding's order. */
static int l_embedded_names(lua_State *L)
{
  const char *prefix = luaL_optstring(L, 1, "");
  size_t n = strlen(prefix);
  int i = 0;
  lua_newtable(L);
  for (const hd_embedded_file *f = hd_embedded; f->name != NULL; f++) {
    if (strncmp(f->name, prefix, n) == 0) {
      lua_pushstring(L, f->name);
      lua_rawseti(L, -2, ++i);
    }
  }
  return 1;
}

static int l_gen_dir(lua_State *L)
{
  lua_getfield(L, LUA_REGISTRYINDEX, "hd.gen_dir");
  return 1;
}

/* host.hash(text): FNV-1a 64 of text as 16 hex digits (a cache key). */
static int l_hash(lua_State *L)
{
  size_t len, i;
  const unsigned char *s = (const unsigned char *)luaL_checklstring(L, 1, &len);
  unsigned long long h = 14695981039346656037ULL; /* the FNV offset basis */
  char out[17];
  for (i = 0; i < len; i++) {
    h ^= s[i];
    h *= 1099511628211ULL;
  }
  snprintf(out, sizeof out, "%016llx", h);
  lua_pushstring(L, out);
  return 1;
}

/* base64(data) -> text, in one buffer (luaL_Buffer grows by copying). */
static int l_base64(lua_State *L)
{
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  size_t n;
  const unsigned char *d = (const unsigned char *)luaL_checklstring(L, 1, &n);
  size_t m = 4 * ((n + 2) / 3);
  luaL_Buffer b;
  char *o = luaL_buffinitsize(L, &b, m > 0 ? m : 1);
  size_t i = 0, k = 0;
  for (; i + 2 < n; i += 3) {
    unsigned v = (unsigned)d[i] << 16 | (unsigned)d[i + 1] << 8 | d[i + 2];
    o[k++] = digits[v >> 18], o[k++] = digits[(v >> 12) & 63], o[k++] = digits[(v >> 6) & 63], o[k++] = digits[v & 63];
  }
  if (i < n) {
    unsigned v = (unsigned)d[i] << 16 | (i + 1 < n ? (unsigned)d[i + 1] << 8 : 0u);
    o[k++] = digits[v >> 18], o[k++] = digits[(v >> 12) & 63];
    o[k++] = i + 1 < n ? digits[(v >> 6) & 63] : '=';
    o[k++] = '=';
  }
  luaL_pushresultsize(&b, k);
  return 1;
}

static const luaL_Reg host_funcs[] = {
  {"base64", l_base64},
  {"embedded", l_embedded},
  {"embedded_names", l_embedded_names},
  {"gen_dir", l_gen_dir},
  {"hash", l_hash},
  {NULL, NULL},
};

/* The hd.host module, with the model ABI, the build id and the version
   the cache and the journal keys use. */
static int luaopen_hd_host(lua_State *L)
{
  luaL_newlib(L, host_funcs);
  lua_pushinteger(L, HD_MODEL_ABI);
  lua_setfield(L, -2, "model_abi");
  lua_pushstring(L, hd_build_id());
  lua_setfield(L, -2, "build");
  lua_pushstring(L, hd_build_version());
  lua_setfield(L, -2, "version");
  return 1;
}

/* Is source ("@path") one of the chunks the searcher loads: an embedded
   module's path, or a generator module under --gen-dir? */
int hd_lhost_is_host_source(lua_State *L, const char *source)
{
  if (source == NULL || source[0] != '@')
    return 0;
  const char *path = source + 1;
  for (const hd_embedded_file *f = hd_embedded; f->name != NULL; f++)
    if (strncmp(f->name, "model:", 6) != 0 && strncmp(f->name, "header:", 7) != 0 && strcmp(f->path, path) == 0)
      return 1;
  int host = 0;
  if (lua_getfield(L, LUA_REGISTRYINDEX, "hd.gen_dir") == LUA_TSTRING) {
    size_t n;
    const char *dir = lua_tolstring(L, -1, &n);
    host = strncmp(path, dir, n) == 0 && path[n] == '/' && strchr(path + n + 1, '/') == NULL;
  }
  lua_pop(L, 1);
  return host;
}

int luaopen_hd_os(lua_State *L);
int luaopen_hd_guard(lua_State *L);
int luaopen_hd_record(lua_State *L);
int luaopen_hd_rows(lua_State *L);
int luaopen_hd_sim(lua_State *L);
int luaopen_hd_bench(lua_State *L);
int luaopen_hd_eigen(lua_State *L);
int luaopen_hd_optim(lua_State *L);
int luaopen_hd_roughness(lua_State *L);
int luaopen_hd_matio(lua_State *L);
int luaopen_hd_zip(lua_State *L);
int luaopen_hd_version(lua_State *L);

void hd_lhost_open_bindings(lua_State *L)
{
  /* the guard keeps a coroutine's budget in its extra space, which new
     coroutines copy from the main thread's: Lua leaves that one unset */
  lua_rawgeti(L, LUA_REGISTRYINDEX, LUA_RIDX_MAINTHREAD);
  *(void **)lua_getextraspace(lua_tothread(L, -1)) = NULL;
  lua_pop(L, 1);
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
  lua_pushcfunction(L, luaopen_hd_host);
  lua_setfield(L, -2, "hd.host");
  lua_pushcfunction(L, luaopen_hd_os);
  lua_setfield(L, -2, "hd.os");
  lua_pushcfunction(L, luaopen_hd_guard);
  lua_setfield(L, -2, "hd.guard");
  lua_pushcfunction(L, luaopen_hd_record);
  lua_setfield(L, -2, "hd.record");
  lua_pushcfunction(L, luaopen_hd_rows);
  lua_setfield(L, -2, "hd.rows");
  lua_pushcfunction(L, luaopen_hd_sim);
  lua_setfield(L, -2, "hd.sim");
  lua_pushcfunction(L, luaopen_hd_bench);
  lua_setfield(L, -2, "hd.bench");
  lua_pushcfunction(L, luaopen_hd_eigen);
  lua_setfield(L, -2, "hd.eigen");
  lua_pushcfunction(L, luaopen_hd_optim);
  lua_setfield(L, -2, "hd.optim");
  lua_pushcfunction(L, luaopen_hd_roughness);
  lua_setfield(L, -2, "hd.roughness");
  lua_pushcfunction(L, luaopen_hd_matio);
  lua_setfield(L, -2, "hd.matio");
  lua_pushcfunction(L, luaopen_hd_zip);
  lua_setfield(L, -2, "hd.zip");
  lua_pushcfunction(L, luaopen_hd_version);
  lua_setfield(L, -2, "hd.version");
  lua_pop(L, 1);
  hd_pattern_install(L);
}
