/*
** src/lrecord.c: the hd.record Lua module: records of results as one line
** of text, their checksums and the keys of cases, in C so that a journal
** of a hundred thousand cases costs little to write and to read, and so
** that reading one runs no code: the decoder accepts data only (tables,
** numbers, strings, booleans), never Lua.
**
**   record.encode(v) -> text       a canonical data literal: {1,2,key=v,...}
**       (the array part in order, then the string keys sorted; floats
**       that look integral keep a ".0", NaN and infinities as 0/0, 1/0,
**       -1/0; strings with \ddd escapes for control and non-ASCII bytes)
**   record.decode(text) -> v | nil, message   (the same grammar; depth and
**       length bounded)
**   record.digest(...) -> 32 hex digits: a 128-bit hash of the arguments
**       (strings, numbers by their IEEE bits, booleans, nil, and arrays of
**       them, recursively), each with its type and length, so that
**       ("ab", "c") and ("a", "bc") differ; a key, not a MAC
**   record.check(text) -> 16 hex digits: FNV-1a 64 of text (a checksum:
**       any one changed byte changes it)
**   record.journal_line(key, v) -> "KEY<TAB>RECORD<TAB>CHECK\n"
**   record.journal_lines(list [, prefix]) -> prefix and the lines of
**       entries {key, v}, in one text (v a string: the text of a record
**       encoded already)
**   record.parse_journal(text, build) -> entries (key -> value), n, damaged
**       ({ {line =, why =}, ... }), foreign (records of another build),
**       lines (key -> its line)
**       A journal is lines "# humpdyn-journal 2 build=ID" (a header, at
**       the start of each writer's first append) and records; a record
**       whose checksum, key or text is wrong, or which is cut short at the
**       end of the file, is listed in damaged by its line and not used.
*/
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/digest.h"
#include "recordtext.h"

#define MAX_DEPTH 32
#define MAX_LINE (1 << 20)

/* ---- hashing ---------------------------------------------------------- */

typedef hd_digest hash128;

/* A value's type and its length (or bits), as two words. */
static void h_tag(hash128 *h, char tag, uint64_t len)
{
  hd_digest_word(h, (uint64_t)(unsigned char)tag);
  hd_digest_word(h, len);
}

/* Hash the value at idx (depth-limited arrays). */
static void h_value(lua_State *L, hash128 *h, int idx, int depth)
{
  switch (lua_type(L, idx)) {
  case LUA_TNIL:
    h_tag(h, 'z', 0);
    break;
  case LUA_TBOOLEAN:
    h_tag(h, 'b', (uint64_t)lua_toboolean(L, idx));
    break;
  case LUA_TNUMBER: {
    double x = lua_tonumber(L, idx);
    uint64_t bits;
    if (x != x)
      x = NAN;
    memcpy(&bits, &x, sizeof bits);
    h_tag(h, 'n', bits);
    break;
  }
  case LUA_TSTRING: {
    size_t n;
    const char *s = lua_tolstring(L, idx, &n);
    h_tag(h, 's', n);
    hd_digest_add(h, s, n);
    break;
  }
  case LUA_TTABLE: {
    if (depth > MAX_DEPTH)
      luaL_error(L, "record.digest: nesting too deep");
    lua_Unsigned n = lua_rawlen(L, idx);
    h_tag(h, 't', (uint64_t)n);
    for (lua_Unsigned i = 1; i <= n; i++) {
      lua_rawgeti(L, idx, (lua_Integer)i);
      h_value(L, h, lua_gettop(L), depth + 1);
      lua_pop(L, 1);
    }
    break;
  }
  default:
    luaL_error(L, "record.digest: cannot hash a %s", luaL_typename(L, idx));
  }
}

/* record.digest(...): the 128-bit digest of the arguments, typed and
   length-prefixed, as 32 hex digits. */
static int l_digest(lua_State *L)
{
  hash128 h;
  hd_digest_init(&h);
  int n = lua_gettop(L);
  h_tag(&h, 'a', (uint64_t)n);
  for (int i = 1; i <= n; i++)
    h_value(L, &h, i, 0);
  char out[33];
  hd_digest_hex(&h, out);
  lua_pushstring(L, out);
  return 1;
}

static uint64_t fnv64(const char *s, size_t n)
{
  uint64_t h = 14695981039346656037ULL;
  for (size_t i = 0; i < n; i++)
    h = (h ^ (unsigned char)s[i]) * 1099511628211ULL;
  return h;
}

static int l_check(lua_State *L)
{
  size_t n;
  const char *s = luaL_checklstring(L, 1, &n);
  char out[17];
  snprintf(out, sizeof out, "%016llx", (unsigned long long)fnv64(s, n));
  lua_pushstring(L, out);
  return 1;
}

/* ---- encoding --------------------------------------------------------- */

/* The output buffer: a userdata (its memory freed by __gc), so an error
   halfway through leaks nothing and values may be pushed while encoding.
   Its text follows the grammar's rules in src/recordtext.c. */
#define SBUF_MT "hd.record.buffer"
typedef hd_rtext sbuf;

static int sbuf_gc(lua_State *L)
{
  hd_rtext_free(luaL_checkudata(L, 1, SBUF_MT));
  return 0;
}

/* A growable output buffer owned by a userdata (freed by its __gc if an
   error unwinds the encoder). */
static sbuf *sbuf_new(lua_State *L)
{
  sbuf *b = lua_newuserdatauv(L, sizeof *b, 0);
  hd_rtext_init(b);
  if (luaL_newmetatable(L, SBUF_MT)) {
    lua_pushcfunction(L, sbuf_gc);
    lua_setfield(L, -2, "__gc");
  }
  lua_setmetatable(L, -2);
  return b;
}

/* Out of memory while writing: a Lua error. */
static void sb_check(lua_State *L, sbuf *b)
{
  if (b->failed)
    luaL_error(L, "record: out of memory");
}

/* Append n bytes to the buffer. */
static void sb_add(lua_State *L, sbuf *b, const char *s, size_t n)
{
  hd_rtext_add(b, s, n);
  sb_check(L, b);
}

static void sb_str(lua_State *L, sbuf *b, const char *s) { sb_add(L, b, s, strlen(s)); }
static void sb_chr(lua_State *L, sbuf *b, char c) { sb_add(L, b, &c, 1); }

/* A number as the decoder reads it back bit for bit (hd_rtext_integer,
   hd_rtext_float). */
static void enc_number(lua_State *L, sbuf *b, int idx)
{
  if (lua_isinteger(L, idx))
    hd_rtext_integer(b, (long long)lua_tointeger(L, idx));
  else
    hd_rtext_float(b, lua_tonumber(L, idx));
  sb_check(L, b);
}

/* A string in double quotes with its escapes (hd_rtext_string). */
static void enc_string(lua_State *L, sbuf *b, const char *s, size_t n)
{
  hd_rtext_string(b, s, n);
  sb_check(L, b);
}

static int cmp_str(const void *a, const void *b)
{
  return strcmp(*(const char *const *)a, *(const char *const *)b);
}

static int cmp_int(const void *a, const void *b)
{
  lua_Integer x = *(const lua_Integer *)a, y = *(const lua_Integer *)b;
  return x < y ? -1 : x > y;
}

static void enc_value(lua_State *L, sbuf *b, int idx, int depth);

/* A table: the array part in order, then the string keys sorted, then
   the integer keys beyond the array part in order.  The keys are
   gathered in userdata arrays (collected with the rest on an error). */
static void enc_table(lua_State *L, sbuf *b, int idx, int depth)
{
  if (depth > MAX_DEPTH)
    luaL_error(L, "record: nesting too deep");
  luaL_checkstack(L, 8, "record: nesting too deep");
  lua_Unsigned n = lua_rawlen(L, idx);
  size_t nstr = 0, nint = 0;
  lua_pushnil(L);
  while (lua_next(L, idx) != 0) {
    lua_pop(L, 1);
    if (lua_type(L, -1) == LUA_TSTRING)
      nstr++;
    else if (lua_isinteger(L, -1)) {
      lua_Integer k = lua_tointeger(L, -1);
      if (k < 1 || (lua_Unsigned)k > n)
        nint++;
    } else
      luaL_error(L, "record: cannot record a key of type %s", luaL_typename(L, -1));
  }
  const char **strs = lua_newuserdatauv(L, (nstr ? nstr : 1) * sizeof *strs, 0);
  lua_Integer *ints = lua_newuserdatauv(L, (nint ? nint : 1) * sizeof *ints, 0);
  size_t is = 0, ii = 0;
  lua_pushnil(L);
  while (lua_next(L, idx) != 0) {
    lua_pop(L, 1);
    if (lua_type(L, -1) == LUA_TSTRING && is < nstr)
      strs[is++] = lua_tostring(L, -1); /* alive: the key is in the table */
    else if (lua_isinteger(L, -1) && ii < nint) {
      lua_Integer k = lua_tointeger(L, -1);
      if (k < 1 || (lua_Unsigned)k > n)
        ints[ii++] = k;
    }
  }
  qsort(strs, is, sizeof *strs, cmp_str);
  qsort(ints, ii, sizeof *ints, cmp_int);
  sb_chr(L, b, '{');
  int first = 1;
  for (lua_Unsigned i = 1; i <= n; i++) {
    if (!first)
      sb_chr(L, b, ',');
    first = 0;
    lua_rawgeti(L, idx, (lua_Integer)i);
    enc_value(L, b, lua_gettop(L), depth + 1);
    lua_pop(L, 1);
  }
  for (size_t i = 0; i < is; i++) {
    if (!first)
      sb_chr(L, b, ',');
    first = 0;
    hd_rtext_key(b, strs[i], strlen(strs[i]));
    sb_check(L, b);
    lua_pushstring(L, strs[i]);
    lua_rawget(L, idx);
    enc_value(L, b, lua_gettop(L), depth + 1);
    lua_pop(L, 1);
  }
  for (size_t i = 0; i < ii; i++) {
    if (!first)
      sb_chr(L, b, ',');
    first = 0;
    char kb[40];
    snprintf(kb, sizeof kb, "[" LUA_INTEGER_FMT "]=", (LUAI_UACINT)ints[i]);
    sb_str(L, b, kb);
    lua_rawgeti(L, idx, ints[i]);
    enc_value(L, b, lua_gettop(L), depth + 1);
    lua_pop(L, 1);
  }
  sb_chr(L, b, '}');
  lua_pop(L, 2);
}

/* One value of the data grammar (number, string, boolean, table); any
   other type is an error. */
static void enc_value(lua_State *L, sbuf *b, int idx, int depth)
{
  switch (lua_type(L, idx)) {
  case LUA_TNUMBER:
    enc_number(L, b, idx);
    break;
  case LUA_TSTRING: {
    size_t n;
    const char *s = lua_tolstring(L, idx, &n);
    enc_string(L, b, s, n);
    break;
  }
  case LUA_TBOOLEAN:
    sb_str(L, b, lua_toboolean(L, idx) ? "true" : "false");
    break;
  case LUA_TTABLE:
    enc_table(L, b, idx, depth);
    break;
  default:
    luaL_error(L, "record: cannot record a %s", luaL_typename(L, idx));
  }
}

static int l_encode(lua_State *L)
{
  luaL_checkany(L, 1);
  lua_settop(L, 1);
  sbuf *b = sbuf_new(L);
  enc_value(L, b, 1, 0);
  lua_pushlstring(L, b->p ? b->p : "", b->n);
  return 1;
}

/* One journal line "KEY\tRECORD\tCHECK\n" appended to b: the key (a
   string at index ki), the record of the value at vi (with texts, a
   string is the text of a record encoded already), and the checksum of
   the two. */
static void add_journal_line(lua_State *L, sbuf *b, int ki, int vi, int texts)
{
  size_t kl, start = b->n;
  const char *key = luaL_checklstring(L, ki, &kl);
  sb_add(L, b, key, kl);
  sb_chr(L, b, '\t');
  if (texts && lua_type(L, vi) == LUA_TSTRING) {
    size_t tl;
    const char *text = lua_tolstring(L, vi, &tl);
    sb_add(L, b, text, tl);
  } else {
    enc_value(L, b, vi, 0);
  }
  char check[24];
  snprintf(check, sizeof check, "\t%016llx\n", (unsigned long long)fnv64(b->p + start, b->n - start));
  sb_str(L, b, check);
}

/* journal_line(key, v) -> "KEY\tRECORD\tCHECK\n" */
static int l_journal_line(lua_State *L)
{
  luaL_checklstring(L, 1, NULL);
  luaL_checkany(L, 2);
  lua_settop(L, 2);
  sbuf *b = sbuf_new(L);
  add_journal_line(L, b, 1, 2, 0);
  lua_pushlstring(L, b->p, b->n);
  return 1;
}

/* journal_lines(list [, prefix]) -> prefix and the lines of the entries
   {key, value} of list (add_journal_line), in one text: a table value
   encoded, a string the text of a record encoded already (a study's
   results, written by the workers in C: src/caserecord.c) */
static int l_journal_lines(lua_State *L)
{
  luaL_checktype(L, 1, LUA_TTABLE);
  size_t pl;
  const char *prefix = luaL_optlstring(L, 2, "", &pl);
  lua_settop(L, 2);
  sbuf *b = sbuf_new(L); /* 3 */
  lua_Integer n = (lua_Integer)lua_rawlen(L, 1);
  size_t room = 0; /* the texts' lengths and 64 bytes a line: one allocation */
  for (lua_Integer i = 1; i <= n; i++) {
    if (lua_rawgeti(L, 1, i) == LUA_TTABLE && lua_rawgeti(L, -1, 2) == LUA_TSTRING)
      room += lua_rawlen(L, -1);
    room += 64;
    lua_settop(L, 3);
  }
  hd_rtext_reserve(b, room + pl);
  sb_add(L, b, prefix, pl);
  for (lua_Integer i = 1; i <= n; i++) {
    lua_rawgeti(L, 1, i);
    int e = lua_gettop(L);
    luaL_checktype(L, e, LUA_TTABLE);
    lua_rawgeti(L, e, 1);
    lua_rawgeti(L, e, 2);
    add_journal_line(L, b, e + 1, e + 2, 1);
    lua_settop(L, 3);
  }
  lua_pushlstring(L, b->p ? b->p : "", b->n);
  return 1;
}

/* ---- decoding --------------------------------------------------------- */

typedef struct dec {
  lua_State *L;
  const char *p, *end;
  const char *err;
} dec;

static void skip_space(dec *d)
{
  while (d->p < d->end && (*d->p == ' ' || *d->p == '\t'))
    d->p++;
}

static int dec_value(dec *d, int depth);

/* A quoted string with \ddd escapes (0-255), pushed; 0 with d->err on a
   bad escape or a missing closing quote. */
static int dec_string(dec *d)
{
  const char *p = d->p + 1; /* after the quote */
  luaL_Buffer b;
  luaL_buffinit(d->L, &b);
  while (p < d->end && *p != '"') {
    if (*p == '\\') {
      if (d->end - p < 4 || p[1] < '0' || p[1] > '9' || p[2] < '0' || p[2] > '9' || p[3] < '0' || p[3] > '9') {
        d->err = "a bad escape in a string";
        luaL_pushresult(&b);
        lua_pop(d->L, 1);
        return 0;
      }
      int c = (p[1] - '0') * 100 + (p[2] - '0') * 10 + (p[3] - '0');
      if (c > 255) {
        d->err = "a bad escape in a string";
        luaL_pushresult(&b);
        lua_pop(d->L, 1);
        return 0;
      }
      luaL_addchar(&b, (char)c);
      p += 4;
    } else if ((unsigned char)*p < 0x20) {
      d->err = "a control character in a string";
      luaL_pushresult(&b);
      lua_pop(d->L, 1);
      return 0;
    } else {
      luaL_addchar(&b, *p);
      p++;
    }
  }
  luaL_pushresult(&b);
  if (p >= d->end) {
    lua_pop(d->L, 1);
    d->err = "an unfinished string";
    return 0;
  }
  d->p = p + 1;
  return 1;
}

/* A number, pushed: 0/0, 1/0, -1/0, else the longest run of number
   characters read by Lua's own conversion (an integer stays an integer). */
static int dec_number(dec *d)
{
  const char *p = d->p;
  if (d->end - p >= 3 && memcmp(p, "0/0", 3) == 0) {
    lua_pushnumber(d->L, (lua_Number)NAN);
    d->p += 3;
    return 1;
  }
  if (d->end - p >= 3 && memcmp(p, "1/0", 3) == 0) {
    lua_pushnumber(d->L, (lua_Number)HUGE_VAL);
    d->p += 3;
    return 1;
  }
  if (d->end - p >= 4 && memcmp(p, "-1/0", 4) == 0) {
    lua_pushnumber(d->L, (lua_Number)-HUGE_VAL);
    d->p += 4;
    return 1;
  }
  char buf[64];
  size_t n = 0;
  while (p + n < d->end && n < sizeof buf - 1 && strchr("0123456789+-.eE", p[n]) != NULL && p[n] != '\0')
    n++;
  memcpy(buf, p, n);
  buf[n] = '\0';
  if (n == 0 || n == sizeof buf - 1 || lua_stringtonumber(d->L, buf) != n + 1) {
    d->err = "a bad number";
    return 0;
  }
  d->p += n;
  return 1;
}

/* A key: an identifier, ["string"] or [integer]; pushed. */
static int dec_key(dec *d)
{
  if (*d->p == '[') {
    d->p++;
    skip_space(d);
    int ok;
    if (d->p < d->end && *d->p == '"')
      ok = dec_string(d);
    else {
      ok = dec_number(d);
      if (ok && !lua_isinteger(d->L, -1)) {
        lua_pop(d->L, 1);
        d->err = "a key that is not a string or a whole number";
        return 0;
      }
    }
    if (!ok)
      return 0;
    skip_space(d);
    if (d->p >= d->end || *d->p != ']') {
      lua_pop(d->L, 1);
      d->err = "a key without ']'";
      return 0;
    }
    d->p++;
    return 1;
  }
  const char *s = d->p;
  while (d->p < d->end && ((*d->p >= 'a' && *d->p <= 'z') || (*d->p >= 'A' && *d->p <= 'Z') || *d->p == '_' ||
                           (d->p > s && *d->p >= '0' && *d->p <= '9')))
    d->p++;
  if (d->p == s) {
    d->err = "an unexpected character";
    return 0;
  }
  lua_pushlstring(d->L, s, (size_t)(d->p - s));
  return 1;
}

/* A table literal: positional values in order and KEY = value pairs (a
   name, ["string"] or [integer]: dec_key), commas between; depth bounded;
   pushed, or 0 with d->err. */
static int dec_table(dec *d, int depth)
{
  lua_State *L = d->L;
  if (depth > MAX_DEPTH) {
    d->err = "nesting too deep";
    return 0;
  }
  if (!lua_checkstack(L, 8)) {
    d->err = "nesting too deep";
    return 0;
  }
  d->p++; /* { */
  lua_newtable(L);
  lua_Integer next_index = 1;
  for (;;) {
    skip_space(d);
    if (d->p >= d->end) {
      d->err = "an unfinished table";
      break;
    }
    if (*d->p == '}') {
      d->p++;
      return 1;
    }
    /* key = value, or a positional value */
    const char *save = d->p;
    int keyed = 0;
    if (*d->p == '[' || (*d->p >= 'a' && *d->p <= 'z') || (*d->p >= 'A' && *d->p <= 'Z') || *d->p == '_') {
      if (!(d->end - d->p >= 4 && memcmp(d->p, "true", 4) == 0) && !(d->end - d->p >= 5 && memcmp(d->p, "false", 5) == 0)) {
        if (!dec_key(d))
          break;
        skip_space(d);
        if (d->p < d->end && *d->p == '=') {
          d->p++;
          keyed = 1;
        } else {
          lua_pop(L, 1);
          d->p = save;
          d->err = "a key without '='";
          break;
        }
      }
    }
    skip_space(d);
    if (!dec_value(d, depth + 1)) {
      if (keyed)
        lua_pop(L, 1);
      break;
    }
    if (keyed) {
      if (lua_type(L, -2) == LUA_TNUMBER && lua_tonumber(L, -2) != lua_tonumber(L, -2)) {
        lua_pop(L, 2);
        d->err = "a NaN key";
        break;
      }
      lua_rawset(L, -3);
    } else {
      lua_rawseti(L, -2, next_index++);
    }
    skip_space(d);
    if (d->p < d->end && *d->p == ',') {
      d->p++;
      continue;
    }
    if (d->p < d->end && *d->p == '}') {
      d->p++;
      return 1;
    }
    d->err = "expected ',' or '}'";
    break;
  }
  lua_pop(L, 1);
  return 0;
}

/* One value: a table, a string, true, false or a number; 0 with d->err
   on anything else (no names, no calls: data only). */
static int dec_value(dec *d, int depth)
{
  skip_space(d);
  if (d->p >= d->end) {
    d->err = "a value is missing";
    return 0;
  }
  char c = *d->p;
  if (c == '{')
    return dec_table(d, depth);
  if (c == '"')
    return dec_string(d);
  if (d->end - d->p >= 4 && memcmp(d->p, "true", 4) == 0) {
    lua_pushboolean(d->L, 1);
    d->p += 4;
    return 1;
  }
  if (d->end - d->p >= 5 && memcmp(d->p, "false", 5) == 0) {
    lua_pushboolean(d->L, 0);
    d->p += 5;
    return 1;
  }
  if ((c >= '0' && c <= '9') || c == '-' || c == '+' || c == '.')
    return dec_number(d);
  d->err = "an unexpected character";
  return 0;
}

/* Decode s[0..n) as one value; pushes it, or returns 0 with d->err. */
static int decode(lua_State *L, const char *s, size_t n, const char **err)
{
  dec d = {L, s, s + n, NULL};
  if (n > MAX_LINE) {
    *err = "too long";
    return 0;
  }
  if (!dec_value(&d, 0)) {
    *err = d.err ? d.err : "not a record";
    return 0;
  }
  skip_space(&d);
  if (d.p != d.end) {
    lua_pop(L, 1);
    *err = "text after the record";
    return 0;
  }
  return 1;
}

/* record.decode(text): the value, or fail and the decoder's message. */
static int l_decode(lua_State *L)
{
  size_t n;
  const char *s = luaL_checklstring(L, 1, &n);
  const char *err;
  if (!decode(L, s, n, &err)) {
    luaL_pushfail(L);
    lua_pushstring(L, err);
    return 2;
  }
  return 1;
}

static int is_hex(const char *s, size_t n)
{
  for (size_t i = 0; i < n; i++)
    if (!((s[i] >= '0' && s[i] <= '9') || (s[i] >= 'a' && s[i] <= 'f')))
      return 0;
  return 1;
}

/* Add {line = L, why = W} to the damaged list at index dmg. */
static void damaged(lua_State *L, int dmg, lua_Integer line, const char *why)
{
  lua_createtable(L, 0, 2);
  lua_pushinteger(L, line);
  lua_setfield(L, -2, "line");
  lua_pushstring(L, why);
  lua_setfield(L, -2, "why");
  lua_rawseti(L, dmg, (lua_Integer)lua_rawlen(L, dmg) + 1);
}

/* parse_journal(text, build) -> entries, n, damaged, foreign */
static int l_parse_journal(lua_State *L)
{
  size_t len;
  const char *text = luaL_checklstring(L, 1, &len);
  size_t bl;
  const char *build = luaL_checklstring(L, 2, &bl);
  lua_settop(L, 2);
  lua_newtable(L); /* 3: entries */
  lua_newtable(L); /* 4: damaged */
  lua_newtable(L); /* 5: the line of each key */
  lua_Integer count = 0, foreign = 0, lineno = 0;
  int ours = 1; /* the records below a header of another build are not */
  const char *p = text, *end = text + len;
  while (p < end) {
    const char *nl = memchr(p, '\n', (size_t)(end - p));
    const char *e = nl ? nl : end;
    lineno++;
    size_t n = (size_t)(e - p);
    if (n > 0 && p[0] == '#') {
      static const char head[] = "# humpdyn-journal 2 build=";
      if (n >= sizeof head - 1 && memcmp(p, head, sizeof head - 1) == 0) {
        const char *id = p + sizeof head - 1;
        size_t il = (size_t)(e - id);
        ours = il == bl && memcmp(id, build, bl) == 0;
      }
    } else if (n > 0) {
      const char *t1 = memchr(p, '\t', n);
      const char *t2 = t1 ? memchr(t1 + 1, '\t', (size_t)(e - t1 - 1)) : NULL;
      if (nl == NULL) {
        damaged(L, 4, lineno, "cut short (the end of an interrupted write)");
      } else if (t1 == NULL || t2 == NULL || t1 - p != 32 || !is_hex(p, 32) || e - t2 - 1 != 16 || !is_hex(t2 + 1, 16)) {
        damaged(L, 4, lineno, "not a journal record");
      } else {
        char check[17];
        snprintf(check, sizeof check, "%016llx", (unsigned long long)fnv64(p, (size_t)(t2 - p)));
        const char *err;
        if (memcmp(check, t2 + 1, 16) != 0) {
          damaged(L, 4, lineno, "its checksum does not match");
        } else if (!ours) {
          foreign++;
        } else if (!decode(L, t1 + 1, (size_t)(t2 - t1 - 1), &err)) {
          damaged(L, 4, lineno, err);
        } else {
          lua_pushlstring(L, p, 32);
          lua_insert(L, -2);
          lua_pushvalue(L, -2);
          if (lua_rawget(L, 3) == LUA_TNIL)
            count++;
          lua_pop(L, 1);
          lua_rawset(L, 3); /* entries[key] = value (the last one wins) */
          lua_pushlstring(L, p, 32);
          lua_pushinteger(L, lineno);
          lua_rawset(L, 5);
        }
      }
    }
    p = nl ? nl + 1 : end;
  }
  lua_pushvalue(L, 3);
  lua_pushinteger(L, count);
  lua_pushvalue(L, 4);
  lua_pushinteger(L, foreign);
  lua_pushvalue(L, 5);
  return 5;
}

static const luaL_Reg record_funcs[] = {
  {"encode", l_encode},           {"decode", l_decode}, {"digest", l_digest},
  {"check", l_check},             {"journal_line", l_journal_line}, {"parse_journal", l_parse_journal},
  {"journal_lines", l_journal_lines},
  {NULL, NULL},
};

int luaopen_hd_record(lua_State *L);
int luaopen_hd_record(lua_State *L)
{
  luaL_newlib(L, record_funcs);
  return 1;
}
