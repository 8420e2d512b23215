/*
** src/lrows.c: the hd.rows Lua module: a study's rows in C, where Lua
** would take a table or a string.format per field (tens of thousands of
** rows, hundreds of thousands of numbers):
**   rows.text(rows, n, kind [, names]) -> the text of a table's rows, each
**     followed by a newline, their first n fields (or with names, a list of
**     n keys, the fields row[names[1]], ..., row[names[n]]): kind "csv" as
**     hd.csv writes a field, "dat" as gnuplot's data blocks (hd.plot)
**   rows.columns(columns, n, kind) -> the same text of n rows given as
**     columns: row r's fields columns[1][r], columns[2][r], ... (a
**     figure's x and y lists)
**   rows.json_numbers(list, n) -> "[v1,...,vn]": the report's chart data, a
**     number to 7 significant digits (%.7g), anything else (a hole, a
**     text, NaN, an infinity) null (report.lua's rule)
**   rows.where(res, cond) -> the rows of res (a hd.results table) whose
**     fields have cond's values, or nil, or false when a key of cond is not
**     a string (the caller's Lua does those): res.indexes[names] is an
**     index by the sorted names of cond's fields, key -> the rows (in
**     order) with that key, made on first use; a key is each field's value
**     to 12 significant digits (so 0.1 + 0.2 finds 0.3) or as tostring
**     says, joined by "\0" (results.lua's rule)
**   rows.same_lists(lists) -> whether every list of lists has the first's
**     length (#) and elements (==, so a NaN is not its own equal): the
**     report's charts whose series share their x values
**   rows.new_keys(rows, a, b) -> the keys of the rows (as ipairs and pairs
**     give them) that are keys of neither set a nor set b, each once: a
**     study's columns beyond the varied ones
** Numbers are written by src/numfmt.c (printf's %.Pg, the same bytes);
** tests/lua/test_rows.lua checks every function against the rule in Lua
** it replaced.
*/
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "numfmt.h"

/* One field of rows.text, the value on top of the stack (above b's box),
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

/* text(rows, n, kind [, names]) -> text (see the file's comment). */
static int l_text(lua_State *L)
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

/* new_keys(rows, a, b) -> list (see the file's comment). */
static int l_new_keys(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_checktype(L, 2, LUA_TTABLE);
  luaL_checktype(L, 3, LUA_TTABLE);
  lua_settop(L, 3);
  lua_newtable(L); /* 4: the keys found */
  lua_newtable(L); /* 5: their list */
  lua_Integer n = 0;
  for (lua_Integer r = 1; lua_geti(L, 1, r) != LUA_TNIL; r++) {
    luaL_checktype(L, -1, LUA_TTABLE);
    int row = lua_gettop(L);
    lua_pushnil(L);
    while (lua_next(L, row) != 0) {
      lua_pop(L, 1);
      int known = 0;
      for (int set = 2; !known && set <= 4; set++) {
        lua_pushvalue(L, -1);
        known = lua_rawget(L, set) != LUA_TNIL;
        lua_pop(L, 1);
      }
      if (!known) {
        lua_pushvalue(L, -1);
        lua_pushboolean(L, 1);
        lua_rawset(L, 4);
        lua_pushvalue(L, -1);
        lua_rawseti(L, 5, ++n);
      }
    }
    lua_pop(L, 1);
  }
  lua_pop(L, 1); /* the nil that ended the rows */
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
#define KEY_MEMO "hd.rows.key_memo"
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
   (rows.where), pushed; a NaN is refused as results.lua's key memo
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

static const luaL_Reg rows_funcs[] = {
  {"text", l_text},         {"columns", l_columns},   {"json_numbers", l_json_numbers},
  {"where", l_where},       {"same_lists", l_same_lists}, {"new_keys", l_new_keys},
  {NULL, NULL},
};

int luaopen_hd_rows(lua_State *L);
int luaopen_hd_rows(lua_State *L)
{
  luaL_newlib(L, rows_funcs);
  return 1;
}
