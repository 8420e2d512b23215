/*
** src/lguard.c: the hd.guard Lua module, what keeps a user's script (a
** study, a model file, a road expression) inside its limits:
**
**   guard.limit(co, budget, name)   a count hook on coroutine co: after
**       `budget` VM instructions (and the steps the pattern matcher
**       charges, src/lpattern.c) every further hook raises "NAME:LINE:
**       stopped after N instructions ..."; a SIGINT/SIGTERM held by a
**       study (hd.sim.catch_interrupts) is raised at the next hook as the
**       interruption error, so a study in a loop stops at once
**   guard.fatal()                   raise the error a script may not catch
**       (budget, interruption), if one is due; guard.pending() says whether
**   guard.charge(steps)             work done in C on a script's behalf
**   guard.share(co)                 a coroutine the host makes inside a script
**       counts against the script's budget
**   guard.hold(on)                  defer the interruption (not the budget)
**       while the host finishes something that must be whole
**   guard.used(co) -> instructions charged so far
**   guard.error(status, message [, signal]) -> a host error object
**   guard.is_error(v) -> true for a host error object
**   guard.normalize(v [, co]) -> a string or a valid host error, computed
**       without running any code of v's: a user's table, a table with
**       metamethods, a number, nil ... become a message located at the
**       user's line (the innermost frame of co, or of the caller, in a
**       file that is not humpdyn's); a host error is checked (a status
**       of the documented set, a message; an interruption only when a
**       signal arrived); a string keeps its text, less any position in
**       humpdyn's own source, which is replaced by the user's line
**   guard.strip(message) -> message without positions in humpdyn's
**       source, and whether it had one
**   guard.where([co]) -> "file:line" of the innermost user frame | nil
**
** A host error is a plain table {status=, message=, signal=} recorded in
** a weak set: only the host makes them (hd.status), so a script cannot
** forge an exit status by raising {status = 0} or {code = 137}.
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/interrupt.h"
#include "humpdyn/status.h"
#include "lguard.h"

#define ERRORS_KEY "hd.guard.errors"
#define BUDGETS_KEY "hd.guard.budgets"
#define HOOK_STEP 10000

typedef struct budget {
  lua_Integer limit, used;
  int hold;      /* > 0: interruptions deferred */
  int exhausted; /* the budget ran out */
  char name[200];
} budget;

static budget *current(lua_State *L)
{
  return *(budget **)lua_getextraspace(L);
}

/* A weak-keyed table in the registry under key (created once). */
static void push_weak_set(lua_State *L, const char *key)
{
  if (lua_getfield(L, LUA_REGISTRYINDEX, key) == LUA_TTABLE)
    return;
  lua_pop(L, 1);
  lua_newtable(L);
  lua_createtable(L, 0, 1);
  lua_pushliteral(L, "k");
  lua_setfield(L, -2, "__mode");
  lua_setmetatable(L, -2);
  lua_pushvalue(L, -1);
  lua_setfield(L, LUA_REGISTRYINDEX, key);
}

void hd_guard_push_error(lua_State *L, int status, const char *message, int signal)
{
  lua_createtable(L, 0, 3);
  lua_pushinteger(L, status);
  lua_setfield(L, -2, "status");
  lua_pushstring(L, message);
  lua_setfield(L, -2, "message");
  if (signal > 0) {
    lua_pushinteger(L, signal);
    lua_setfield(L, -2, "signal");
  }
  push_weak_set(L, ERRORS_KEY);
  lua_pushvalue(L, -2);
  lua_pushboolean(L, 1);
  lua_rawset(L, -3);
  lua_pop(L, 1);
}

/* Is the value at idx a host error object (one hd.status made, recorded
   in the weak set), so that its fields can be trusted? */
static int is_host_error(lua_State *L, int idx)
{
  idx = lua_absindex(L, idx);
  if (lua_type(L, idx) != LUA_TTABLE)
    return 0;
  push_weak_set(L, ERRORS_KEY);
  lua_pushvalue(L, idx);
  int r = lua_rawget(L, -2) == LUA_TBOOLEAN;
  lua_pop(L, 2);
  return r;
}

/* "file:line" of the innermost frame of co in a user's file, pushed;
   returns 0 (nothing pushed) when there is none. */
static int push_where(lua_State *L, lua_State *co)
{
  lua_Debug ar;
  for (int level = 0; lua_getstack(co, level, &ar); level++) {
    if (!lua_getinfo(co, "Sl", &ar) || ar.currentline <= 0)
      continue;
    if ((ar.source[0] == '@' || ar.source[0] == '=') && !hd_lhost_is_host_source(L, ar.source)) {
      lua_pushfstring(L, "%s:%d", ar.source + 1, ar.currentline);
      return 1;
    }
  }
  return 0;
}

/* Is s[0..n) a position "PATH:DIGITS: " in humpdyn's own source?
   Returns the length of the position, or 0. */
static size_t host_position(lua_State *L, const char *s)
{
  const char *colon = NULL;
  for (const char *p = s; *p && *p != '\n' && *p != ' '; p++)
    if (p[0] == ':' && p[1] >= '0' && p[1] <= '9') {
      colon = p;
      break;
    }
  if (colon == NULL || colon == s)
    return 0;
  const char *d = colon + 1;
  while (*d >= '0' && *d <= '9')
    d++;
  if (d[0] != ':' || d[1] != ' ')
    return 0;
  size_t n = (size_t)(colon - s);
  char src[512];
  if (n + 2 > sizeof src)
    return 0;
  src[0] = '@';
  memcpy(src + 1, s, n);
  src[n + 1] = '\0';
  return hd_lhost_is_host_source(L, src) ? (size_t)(d + 2 - s) : 0;
}

/* Push msg without the positions in humpdyn's source it holds (at its
   start or after a space); returns whether there was one. */
static int push_stripped(lua_State *L, const char *msg, size_t len)
{
  luaL_Buffer b;
  int found = 0;
  luaL_buffinit(L, &b);
  for (size_t i = 0; i < len;) {
    if (i == 0 || msg[i - 1] == ' ' || msg[i - 1] == '\n' || msg[i - 1] == '\t') {
      size_t k = host_position(L, msg + i);
      if (k > 0) {
        found = 1;
        i += k;
        continue;
      }
    }
    luaL_addchar(&b, msg[i]);
    i++;
  }
  luaL_pushresult(&b);
  return found;
}

/* Does the message start with a "something:LINE: " position? */
static int has_position(const char *s)
{
  for (const char *p = s; *p && *p != '\n'; p++)
    if (p[0] == ':' && p[1] >= '0' && p[1] <= '9') {
      const char *d = p + 1;
      while (*d >= '0' && *d <= '9')
        d++;
      return d[0] == ':' && d[1] == ' ';
    }
  return 0;
}

/* Raw integer field k of the table at idx, or dflt. */
static lua_Integer raw_int(lua_State *L, int idx, const char *k, lua_Integer dflt)
{
  lua_pushstring(L, k);
  lua_rawget(L, idx);
  lua_Integer v = lua_isinteger(L, -1) ? lua_tointeger(L, -1) : dflt;
  lua_pop(L, 1);
  return v;
}

void hd_guard_normalize(lua_State *L, lua_State *co)
{
  int v = lua_gettop(L);
  lua_State *from = co ? co : L;
  int t = lua_type(L, v);
  if (t == LUA_TSTRING) {
    size_t len;
    const char *msg = lua_tolstring(L, v, &len);
    if (push_stripped(L, msg, len) && !has_position(lua_tostring(L, -1)) && push_where(L, from)) {
      lua_pushfstring(L, "%s: %s", lua_tostring(L, -1), lua_tostring(L, -2));
      lua_replace(L, -3);
      lua_pop(L, 1);
    }
    lua_replace(L, v);
    return;
  }
  if (is_host_error(L, v)) {
    lua_Integer st = raw_int(L, v, "status", HD_EINPUT), sig = raw_int(L, v, "signal", 0);
    lua_pushliteral(L, "message");
    lua_rawget(L, v);
    int ok_msg = lua_type(L, -1) == LUA_TSTRING;
    int ok_status = st > HD_OK && st < HD_STATUS_COUNT;
    if (st == HD_EINTR)
      ok_status = sig > 0 && sig < 65 && atomic_load(hd_interrupt_flag()) == sig;
    if (ok_msg && ok_status) {
      lua_pop(L, 1);
      return;
    }
    const char *m = ok_msg ? lua_tostring(L, -1) : hd_strerror((int)st);
    char buf[1024];
    snprintf(buf, sizeof buf, "%s", m);
    lua_pop(L, 1);
    hd_guard_push_error(L, ok_status ? (int)st : HD_EINPUT, buf, ok_status ? (int)sig : 0);
    lua_replace(L, v);
    return;
  }
  /* anything else a script raised: a message at its line, from raw reads */
  const char *text = NULL;
  if (t == LUA_TTABLE) {
    lua_pushliteral(L, "message");
    lua_rawget(L, v);
    if (lua_type(L, -1) == LUA_TSTRING)
      text = lua_tostring(L, -1);
  }
  int where = push_where(L, from);
  if (text != NULL)
    lua_pushfstring(L, "%s%s%s", where ? lua_tostring(L, -1) : "", where ? ": " : "", text);
  else
    lua_pushfstring(L, "%s%serror raised with a %s value, not a message (raise a string: error(\"what went wrong\"))",
                    where ? lua_tostring(L, -1) : "", where ? ": " : "", lua_typename(L, t));
  lua_replace(L, v);
  lua_settop(L, v);
}

/* Raise the budget's error or the held interruption, if either is due. */
static void check(lua_State *L, budget *b)
{
  if (b->used > b->limit) {
    b->exhausted = 1;
    lua_Debug ar;
    int line = 0;
    for (int level = 0; line == 0 && level < 4 && lua_getstack(L, level, &ar); level++)
      if (lua_getinfo(L, "Sl", &ar) && ar.currentline > 0 && !hd_lhost_is_host_source(L, ar.source))
        line = ar.currentline;
    if (line > 0)
      lua_pushfstring(L, "%s:%d: stopped after %I instructions (the script's instruction budget): does it loop forever? (--budget raises it)",
                      b->name, line, b->limit);
    else
      lua_pushfstring(L, "%s: stopped after %I instructions (the script's instruction budget): does it loop forever? (--budget raises it)",
                      b->name, b->limit);
    lua_error(L);
  }
  int sig = atomic_load(hd_interrupt_flag());
  if (sig != 0 && b->hold == 0) {
    char msg[64];
    snprintf(msg, sizeof msg, "interrupted by signal %d", sig);
    hd_guard_push_error(L, HD_EINTR, msg, sig);
    lua_error(L);
  }
}

static void hook(lua_State *L, lua_Debug *ar)
{
  (void)ar;
  budget *b = current(L);
  if (b == NULL)
    return;
  b->used += HOOK_STEP;
  check(L, b);
}

void hd_guard_charge(lua_State *L, long steps)
{
  budget *b = current(L);
  if (b == NULL)
    return;
  b->used += steps;
  check(L, b);
}

/* guard.limit(co, budget, name) */
static int l_limit(lua_State *L)
{
  lua_State *co = lua_tothread(L, 1);
  luaL_argexpected(L, co != NULL, 1, "coroutine");
  lua_Integer limit = luaL_checkinteger(L, 2);
  const char *name = luaL_checkstring(L, 3);
  budget *b = lua_newuserdatauv(L, sizeof *b, 0);
  memset(b, 0, sizeof *b);
  b->limit = limit;
  snprintf(b->name, sizeof b->name, "%s", name[0] == '@' || name[0] == '=' ? name + 1 : name);
  push_weak_set(L, BUDGETS_KEY); /* co -> its budget, which lives as long as co */
  lua_pushvalue(L, 1);
  lua_pushvalue(L, -3);
  lua_rawset(L, -3);
  lua_pop(L, 2);
  *(budget **)lua_getextraspace(co) = b;
  lua_sethook(co, hook, LUA_MASKCOUNT, HOOK_STEP);
  return 0;
}

/* guard.share(co): coroutine co (made by the host inside a guarded
   script: optimize{}'s objectives) counts against the running script's
   budget, with its hook; a new coroutine copies neither from its maker. */
static int l_share(lua_State *L)
{
  lua_State *co = lua_tothread(L, 1);
  luaL_argexpected(L, co != NULL, 1, "coroutine");
  budget *b = current(L);
  if (b == NULL)
    return 0;
  push_weak_set(L, BUDGETS_KEY);
  lua_pushvalue(L, 1);
  lua_pushthread(L);
  lua_rawget(L, -3); /* the running thread's budget userdata: it lives as long as either */
  lua_rawset(L, -3);
  lua_pop(L, 1);
  *(budget **)lua_getextraspace(co) = b;
  lua_sethook(co, hook, LUA_MASKCOUNT, HOOK_STEP);
  return 0;
}

/* guard.fatal(): raise the error a script may not catch, if one is due
   (the sandbox's pcall and xpcall call it after catching). */
static int l_fatal(lua_State *L)
{
  budget *b = current(L);
  if (b == NULL)
    return 0;
  if (b->exhausted && b->used <= b->limit)
    b->used = b->limit + 1;
  check(L, b);
  return 0;
}

/* guard.pending() -> true when the error a script may not catch is due
   (its budget ran out, or a held signal came).  Lua runs a message
   handler (xpcall's) with hooks off when the error came from a hook, so
   the sandbox's xpcall does not call a script's handler then. */
static int l_pending(lua_State *L)
{
  budget *b = current(L);
  lua_pushboolean(L, b != NULL && (b->exhausted || b->used > b->limit ||
                                   (atomic_load(hd_interrupt_flag()) != 0 && b->hold == 0)));
  return 1;
}

/* guard.charge(steps): work done on the script's behalf (a table.move) */
static int l_charge(lua_State *L)
{
  lua_Number n = luaL_checknumber(L, 1);
  if (n > 0)
    hd_guard_charge(L, n > 1e15 ? (long)1e15 : (long)n);
  return 0;
}

static int l_hold(lua_State *L)
{
  budget *b = current(L);
  if (b != NULL) {
    b->hold += lua_toboolean(L, 1) ? 1 : -1;
    if (b->hold < 0)
      b->hold = 0;
  }
  return 0;
}

static int l_used(lua_State *L)
{
  lua_State *co = lua_tothread(L, 1);
  budget *b = co ? *(budget **)lua_getextraspace(co) : current(L);
  lua_pushinteger(L, b ? b->used : 0);
  return 1;
}

static int l_error(lua_State *L)
{
  int st = (int)luaL_checkinteger(L, 1);
  const char *msg = luaL_checkstring(L, 2);
  hd_guard_push_error(L, st, msg, (int)luaL_optinteger(L, 3, 0));
  return 1;
}

static int l_is_error(lua_State *L)
{
  lua_pushboolean(L, is_host_error(L, 1));
  return 1;
}

static int l_normalize(lua_State *L)
{
  lua_State *co = lua_tothread(L, 2);
  lua_settop(L, 1);
  hd_guard_normalize(L, co);
  return 1;
}

static int l_strip(lua_State *L)
{
  size_t len;
  const char *msg = luaL_checklstring(L, 1, &len);
  int found = push_stripped(L, msg, len);
  lua_pushboolean(L, found);
  return 2;
}

static int l_where(lua_State *L)
{
  lua_State *co = lua_tothread(L, 1);
  if (co == NULL)
    co = L;
  return push_where(L, co);
}

static const luaL_Reg guard_funcs[] = {
  {"limit", l_limit},   {"fatal", l_fatal},         {"hold", l_hold},           {"used", l_used},
  {"error", l_error},   {"is_error", l_is_error},   {"normalize", l_normalize}, {"strip", l_strip},
  {"where", l_where},   {"pending", l_pending},     {"charge", l_charge},      {"share", l_share},
  {NULL, NULL},
};

int luaopen_hd_guard(lua_State *L);
int luaopen_hd_guard(lua_State *L)
{
  luaL_newlib(L, guard_funcs);
  return 1;
}
