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
**   host.rows(rows, n, kind [, names]) -> the text of a table's rows, each
**     followed by a newline, their first n fields (or with names, a list of
**     n keys, the fields row[names[1]], ..., row[names[n]]): kind "csv" as
**     hd.csv writes a field, "dat" as gnuplot's data blocks (hd.plot); the
**     outputs' tens of thousands of numbers are formatted here, not one
**     string.format each
**   host.columns(columns, n, kind) -> the same text of n rows given as
**     columns: row r's fields columns[1][r], columns[2][r], ... (a
**     figure's x and y lists)
**   host.same_lists(lists) -> whether every list of lists has the first's
**     length (#) and elements (==, so a NaN is not its own equal): the
**     report's charts whose series share their x values
**   host.json_numbers(list, n) -> "[v1,...,vn]": the report's chart data, a
**     number to 7 significant digits (%.7g), anything else (a hole, a
**     text, NaN, an infinity) null (report.lua's rule, tens of thousands
**     of numbers)
**   host.where(res, cond) -> the rows of res (a hd.results table) whose
**     fields have cond's values, or nil, or false when a key of cond is not
**     a string (the caller's Lua does those): res.indexes[names] is an
**     index by the sorted names of cond's fields, key -> the rows (in
**     order) with that key, made on first use; a key is each field's value
**     to 12 significant digits (so 0.1 + 0.2 finds 0.3) or as tostring
**     says, joined by "\0" (results.lua's rule; a study looks up tens of
**     thousands of times)
**   host.model_abi                               (HD_MODEL_ABI)
**   host.build, host.version                     ("0.9.0+HASH" of the sources, "0.9.0")
*/
#include <ctype.h>
#include <math.h>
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
#include "numfmt.h"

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

/* One field of host.rows, the value on top of the stack (above b's box),
   into b (the value popped).  csv: nil empty, NaN "nan", zero "0", an
   integer as tostring, a float %.10g, anything else its tostring, quoted
   ("" for ") where it holds a comma, a quote or a newline.  dat: nil and
   NaN "NaN", a number %.10g, anything else its tostring with white space,
   control characters and '#' (gnuplot's comment) as "_" (hd.plot's data
   sink: a text never splits a field, a line or the rest of a row).  (A luaL_Buffer's box must be on top at each of its calls:
   numbers are formatted and popped first, texts added by luaL_addvalue.) */
static int dat_special(char c)
{
  return isspace((unsigned char)c) || iscntrl((unsigned char)c) || c == '#';
}

/* The value on top of the stack as one field of a row, by the rules
   above (CSV or gnuplot data), popped. */
static void row_field(lua_State *L, luaL_Buffer *b, int dat)
{
  char num[64];
  int t = lua_type(L, -1);
  if (t == LUA_TNIL) {
    lua_pop(L, 1);
    if (dat)
      luaL_addstring(b, "NaN");
    return;
  }
  if (t == LUA_TNUMBER && (dat || !lua_isinteger(L, -1))) {
    double v = lua_tonumber(L, -1);
    lua_pop(L, 1);
    if (v != v)
      luaL_addstring(b, dat ? "NaN" : "nan");
    else if (!dat && v == 0)
      luaL_addchar(b, '0');
    else {
      hd_format_g(num, sizeof num, 10, v);
      luaL_addstring(b, num);
    }
    return;
  }
  if (t == LUA_TNUMBER && lua_tointeger(L, -1) == 0) {
    lua_pop(L, 1);
    luaL_addchar(b, '0'); /* csv: an integer zero */
    return;
  }
  size_t n;
  const char *s = luaL_tolstring(L, -1, &n);
  lua_remove(L, -2); /* the value; its text stays on top */
  int change = 0;
  for (size_t i = 0; i < n && !change; i++)
    change = dat ? dat_special(s[i]) : s[i] == ',' || s[i] == '"' || s[i] == '\n';
  if (change) { /* the text changed, in a buffer of its own above it */
    luaL_Buffer q;
    luaL_buffinit(L, &q);
    if (!dat)
      luaL_addchar(&q, '"');
    for (size_t i = 0; i < n; i++) {
      char c = s[i];
      if (dat && dat_special(c))
        c = '_';
      if (!dat && c == '"')
        luaL_addchar(&q, '"');
      luaL_addchar(&q, c);
    }
    if (!dat)
      luaL_addchar(&q, '"');
    luaL_pushresult(&q);
    lua_remove(L, -2); /* the original text */
  }
  luaL_addvalue(b);
}

/* rows(rows, n, kind [, names]) -> text (see the file's comment). */
static int l_rows(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_Integer n = luaL_checkinteger(L, 2);
  static const char *const kinds[] = {"csv", "dat", NULL};
  int dat = luaL_checkoption(L, 3, NULL, kinds);
  int named = !lua_isnoneornil(L, 4);
  if (named)
    luaL_checktype(L, 4, LUA_TTABLE);
  lua_settop(L, 4);
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  for (lua_Integer r = 1;; r++) {
    int t = lua_geti(L, 1, r);
    lua_pop(L, 1);
    if (t == LUA_TNIL)
      break;
    for (lua_Integer i = 1; i <= n; i++) {
      if (i > 1)
        luaL_addchar(&b, dat ? ' ' : ',');
      lua_geti(L, 1, r);
      if (named) {
        lua_geti(L, 4, i);
        lua_gettable(L, -2);
      } else
        lua_geti(L, -1, i);
      lua_remove(L, -2);
      row_field(L, &b, dat);
    }
    luaL_addchar(&b, '\n');
  }
  luaL_pushresult(&b);
  return 1;
}

/* same_lists(lists) -> boolean (see the file's comment). */
static int l_same_lists(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_settop(L, 1);
  lua_Integer n = (lua_Integer)lua_rawlen(L, 1);
  int same = 1;
  if (n > 0) {
    lua_rawgeti(L, 1, 1); /* 2: the first */
    lua_Integer len = luaL_len(L, 2);
    for (lua_Integer i = 1; same && i <= n; i++) {
      lua_rawgeti(L, 1, i); /* 3 */
      same = luaL_len(L, 3) == len;
      for (lua_Integer k = 1; same && k <= len; k++) {
        lua_geti(L, 3, k);
        lua_geti(L, 2, k);
        same = lua_compare(L, -2, -1, LUA_OPEQ);
        lua_pop(L, 2);
      }
      lua_settop(L, 2);
    }
  }
  lua_pushboolean(L, same);
  return 1;
}

/* columns(columns, n, kind) -> text (see the file's comment). */
static int l_columns(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  lua_Integer n = luaL_checkinteger(L, 2);
  static const char *const kinds[] = {"csv", "dat", NULL};
  int dat = luaL_checkoption(L, 3, NULL, kinds);
  lua_settop(L, 3);
  lua_Integer nc = (lua_Integer)lua_rawlen(L, 1);
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  for (lua_Integer r = 1; r <= n; r++) {
    for (lua_Integer i = 1; i <= nc; i++) {
      if (i > 1)
        luaL_addchar(&b, dat ? ' ' : ',');
      lua_geti(L, 1, i);
      lua_geti(L, -1, r);
      lua_remove(L, -2);
      row_field(L, &b, dat);
    }
    luaL_addchar(&b, '\n');
  }
  luaL_pushresult(&b);
  return 1;
}

/* json_numbers(list, n) -> text (see the file's comment): list[1..n]
   read as Lua reads them (metamethods too). */
static int l_json_numbers(lua_State *L)
{
  lua_Integer n = luaL_checkinteger(L, 2);
  lua_settop(L, 2);
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  luaL_addchar(&b, '[');
  for (lua_Integer i = 1; i <= n; i++) {
    char num[64];
    const char *text = "null";
    if (lua_geti(L, 1, i) == LUA_TNUMBER) {
      double v = lua_tonumber(L, -1);
      if (v == v && v != HUGE_VAL && v != -HUGE_VAL) {
        hd_format_g(num, sizeof num, 7, v);
        text = num;
      }
    }
    lua_pop(L, 1);
    if (i > 1)
      luaL_addchar(&b, ',');
    luaL_addstring(&b, text);
  }
  luaL_addchar(&b, ']');
  luaL_pushresult(&b);
  return 1;
}

/* The numbers' texts of host.where's keys (at most 2^16, then afresh),
   pushed: a table in the registry. */
#define KEY_MEMO "hd.host.key_memo"
static long key_memo_entries;
static int memo_table(lua_State *L)
{
  if (lua_getfield(L, LUA_REGISTRYINDEX, KEY_MEMO) != LUA_TTABLE || key_memo_entries >= 65536) {
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    lua_setfield(L, LUA_REGISTRYINDEX, KEY_MEMO);
    key_memo_entries = 0;
  }
  return lua_gettop(L);
}

/* The key of the table at t over the n names of the list at names
   (host.where), pushed; a NaN is refused as results.lua's key memo
   refuses it. */
static void push_key(lua_State *L, int t, int names, lua_Integer n, int memo)
{
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  for (lua_Integer i = 1; i <= n; i++) {
    if (i > 1)
      luaL_addchar(&b, '\0');
    lua_geti(L, names, i);
    lua_gettable(L, t);
    if (lua_type(L, -1) == LUA_TNUMBER) {
      double v = lua_tonumber(L, -1);
      if (v != v)
        luaL_error(L, "table index is NaN");
      /* a number's text is remembered (studies ask for the same few), but
         not a zero's: -0.0 and 0 are one key of a table, not one text */
      int known = 0;
      if (v != 0) {
        lua_pushvalue(L, -1);
        known = lua_rawget(L, memo) == LUA_TSTRING;
        if (!known)
          lua_pop(L, 1);
      }
      if (!known) {
        char num[64];
        hd_format_g(num, sizeof num, 12, v);
        lua_pushstring(L, num);
        if (v != 0) {
          lua_pushvalue(L, -2);
          lua_pushvalue(L, -2);
          lua_rawset(L, memo);
          key_memo_entries++;
        }
      }
      lua_remove(L, -2); /* the number; its text on top for the buffer */
      luaL_addvalue(&b);
    } else {
      luaL_tolstring(L, -1, NULL);
      lua_remove(L, -2); /* the value; its text on top for the buffer */
      luaL_addvalue(&b);
    }
  }
  luaL_pushresult(&b);
}

/* The index of the rows at rows (as ipairs gives them) over the n names
   of the list at names, pushed: key -> the rows with that key, in order. */
static void push_index(lua_State *L, int rows, int names, lua_Integer n, int memo)
{
  lua_newtable(L);
  int index = lua_gettop(L);
  for (lua_Integer r = 1; lua_geti(L, rows, r) != LUA_TNIL; r++) {
    int row = lua_gettop(L);
    push_key(L, row, names, n, memo);
    lua_pushvalue(L, -1);
    if (lua_rawget(L, index) == LUA_TNIL) { /* a new key: its list */
      lua_pop(L, 1);
      lua_createtable(L, 1, 0);
      lua_pushvalue(L, -2);
      lua_pushvalue(L, -2);
      lua_rawset(L, index);
    }
    lua_pushvalue(L, row);
    lua_rawseti(L, -2, (lua_Integer)lua_rawlen(L, -2) + 1);
    lua_settop(L, index);
  }
  lua_pop(L, 1); /* the nil that ended the rows */
}

/* where(res, cond) -> rows | nil | false (see the file's comment).  The
   names are sorted by Lua's own comparison (as table.sort sorts them). */
static int l_where(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_checktype(L, 2, LUA_TTABLE);
  lua_settop(L, 2);
  lua_newtable(L); /* 3: the names */
  int memo = memo_table(L);
  lua_Integer n = 0;
  lua_pushnil(L);
  while (lua_next(L, 2) != 0) {
    lua_pop(L, 1);
    if (lua_type(L, -1) != LUA_TSTRING) {
      lua_pushboolean(L, 0);
      return 1;
    }
    lua_pushvalue(L, -1);
    lua_rawseti(L, 3, ++n);
  }
  for (lua_Integer i = 2; i <= n; i++) { /* insertion sort (a few names) */
    lua_rawgeti(L, 3, i);
    lua_Integer j = i - 1;
    for (; j >= 1; j--) {
      lua_rawgeti(L, 3, j);
      int less = lua_compare(L, -2, -1, LUA_OPLT);
      if (!less) {
        lua_pop(L, 1);
        break;
      }
      lua_rawseti(L, 3, j + 1);
    }
    lua_rawseti(L, 3, j + 1);
  }
  luaL_Buffer b; /* the names' key of the index */
  luaL_buffinit(L, &b);
  for (lua_Integer i = 1; i <= n; i++) {
    if (i > 1)
      luaL_addchar(&b, '\0');
    lua_rawgeti(L, 3, i);
    luaL_addvalue(&b);
  }
  luaL_pushresult(&b);
  int iname = lua_gettop(L);
  if (lua_getfield(L, 1, "indexes") == LUA_TNIL) {
    lua_pop(L, 1);
    lua_newtable(L);
    lua_pushvalue(L, -1);
    lua_setfield(L, 1, "indexes");
  }
  int indexes = lua_gettop(L);
  lua_pushvalue(L, iname);
  if (lua_gettable(L, indexes) == LUA_TNIL) { /* its index, made now */
    lua_pop(L, 1);
    lua_getfield(L, 1, "rows");
    int rows = lua_gettop(L);
    push_index(L, rows, 3, n, memo);
    lua_remove(L, rows);
    lua_pushvalue(L, iname);
    lua_pushvalue(L, -2);
    lua_settable(L, indexes);
  }
  int index = lua_gettop(L);
  push_key(L, 2, 3, n, memo);
  lua_gettable(L, index);
  return 1;
}

static const luaL_Reg host_funcs[] = {
  {"base64", l_base64},
  {"where", l_where},
  {"json_numbers", l_json_numbers},
  {"columns", l_columns},
  {"same_lists", l_same_lists},
  {"rows", l_rows},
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
