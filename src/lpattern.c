/*
** src/lpattern.c: Lua's pattern matching (string.find, match, gmatch,
** gsub, with the semantics of Lua 5.4's manual, section 6.4.1), written
** again so that the work it does is counted: a backtracking match can
** take time exponential in the pattern ("a-a-a-...b" against "aaa..."),
** and the C code of the standard library runs below the VM's count hook,
** where a script's instruction budget cannot see it.  Every step of this
** matcher (a character tried, a backtrack) is charged to the running
** script's budget (src/lguard.c), so such a match stops with the budget's
** message; outside a script it is free.
**
** hd_pattern_install puts these functions into the string library itself
** (strings' methods use it), keeping the originals as hd.pattern.lua_find
** and so on for the differential tests (tests/lua/test_guard.lua and the
** `pattern` fuzz target).
*/
#include <ctype.h>
#include <stddef.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "lguard.h"

#define MAX_CAPTURES 32
#define MAX_DEPTH 200   /* recursion of the matcher ("pattern too complex") */
#define CHARGE_EVERY 1024
#define ESC '%'
#define SPECIALS "^$*+?.([%-"

#define CAP_UNFINISHED (-1)
#define CAP_POSITION (-2)

typedef struct matcher {
  const char *src, *src_end; /* the subject */
  const char *pat, *pat_end;
  lua_State *L;
  int depth; /* recursion left */
  int level; /* captures open or closed */
  long steps;
  struct {
    const char *init;
    ptrdiff_t len; /* or CAP_UNFINISHED, CAP_POSITION */
  } cap[MAX_CAPTURES];
} matcher;

static const char *match(matcher *m, const char *s, const char *p);

/* One unit of work; every CHARGE_EVERY units go to the budget. */
static void step(matcher *m)
{
  if (++m->steps >= CHARGE_EVERY) {
    hd_guard_charge(m->L, m->steps);
    m->steps = 0;
  }
}

static void reset(matcher *m)
{
  m->level = 0;
  m->depth = MAX_DEPTH;
}

static void m_init(matcher *m, lua_State *L, const char *s, size_t ls, const char *p, size_t lp)
{
  m->L = L;
  m->src = s;
  m->src_end = s + ls;
  m->pat = p;
  m->pat_end = p + lp;
  m->steps = 0;
  reset(m);
}

/* The end of the single-character class at p (%x, [set], or one char). */
static const char *class_end(matcher *m, const char *p)
{
  char c = *p++;
  if (c == ESC) {
    if (p >= m->pat_end)
      luaL_error(m->L, "malformed pattern (ends with '%%')");
    return p + 1;
  }
  if (c == '[') {
    if (*p == '^')
      p++;
    do { /* the first character is taken literally, even ']' */
      if (p >= m->pat_end)
        luaL_error(m->L, "malformed pattern (missing ']')");
      c = *p++;
      if (c == ESC && p < m->pat_end)
        p++;
    } while (*p != ']');
    return p + 1;
  }
  return p;
}

/* Does character c belong to class %cl? */
static int class_has(int c, int cl)
{
  int r;
  switch (tolower(cl)) {
  case 'a': r = isalpha(c); break;
  case 'c': r = iscntrl(c); break;
  case 'd': r = isdigit(c); break;
  case 'g': r = isgraph(c); break;
  case 'l': r = islower(c); break;
  case 'p': r = ispunct(c); break;
  case 's': r = isspace(c); break;
  case 'u': r = isupper(c); break;
  case 'w': r = isalnum(c); break;
  case 'x': r = isxdigit(c); break;
  case 'z': r = (c == 0); break; /* Lua 5.1's class, which 5.4 still reads */
  default: return cl == c;
  }
  if (isupper(cl))
    r = !r;
  return r != 0;
}

/* Does c belong to the set [..] from p ('[') to close (its ']')? */
static int set_has(int c, const char *p, const char *close)
{
  int yes = 1;
  if (p[1] == '^') {
    yes = 0;
    p++;
  }
  while (++p < close) {
    if (*p == ESC) {
      p++;
      if (class_has(c, (unsigned char)*p))
        return yes;
    } else if (p[1] == '-' && p + 2 < close) {
      p += 2;
      if ((unsigned char)p[-2] <= c && c <= (unsigned char)*p)
        return yes;
    } else if ((unsigned char)*p == c) {
      return yes;
    }
  }
  return !yes;
}

/* Does the character at s match the class from p to ep? */
static int one(matcher *m, const char *s, const char *p, const char *ep)
{
  step(m);
  if (s >= m->src_end)
    return 0;
  int c = (unsigned char)*s;
  switch (*p) {
  case '.': return 1;
  case ESC: return class_has(c, (unsigned char)p[1]);
  case '[': return set_has(c, p, ep - 1);
  default: return (unsigned char)*p == c;
  }
}

/* %bxy at s (p at x) */
static const char *balance(matcher *m, const char *s, const char *p)
{
  if (p >= m->pat_end - 1)
    luaL_error(m->L, "malformed pattern (missing arguments to '%%b')");
  if (s >= m->src_end || *s != *p)
    return NULL;
  int open = *p, close = p[1], depth = 1;
  while (++s < m->src_end) {
    step(m);
    if (*s == close) {
      if (--depth == 0)
        return s + 1;
    } else if (*s == open) {
      depth++;
    }
  }
  return NULL;
}

/* The longest run of the class at s, then the rest, backing off. */
static const char *greedy(matcher *m, const char *s, const char *p, const char *ep)
{
  ptrdiff_t n = 0;
  while (one(m, s + n, p, ep))
    n++;
  for (; n >= 0; n--) {
    const char *r = match(m, s + n, ep + 1);
    if (r != NULL)
      return r;
  }
  return NULL;
}

/* The shortest run of the class at s for which the rest matches. */
static const char *lazy(matcher *m, const char *s, const char *p, const char *ep)
{
  for (;;) {
    const char *r = match(m, s, ep + 1);
    if (r != NULL)
      return r;
    if (!one(m, s, p, ep))
      return NULL;
    s++;
  }
}

/* '(' or '()': open capture `what` (unfinished, or a position) at s and
   match the rest; undone if the rest fails. */
static const char *open_capture(matcher *m, const char *s, const char *p, ptrdiff_t what)
{
  if (m->level >= MAX_CAPTURES)
    luaL_error(m->L, "too many captures");
  m->cap[m->level].init = s;
  m->cap[m->level].len = what;
  m->level++;
  const char *r = match(m, s, p);
  if (r == NULL)
    m->level--;
  return r;
}

/* ')': close the innermost unfinished capture at s and match the rest;
   reopened if the rest fails. */
static const char *close_capture(matcher *m, const char *s, const char *p)
{
  int l = m->level - 1;
  while (l >= 0 && m->cap[l].len != CAP_UNFINISHED)
    l--;
  if (l < 0)
    luaL_error(m->L, "invalid pattern capture");
  m->cap[l].len = s - m->cap[l].init;
  const char *r = match(m, s, p);
  if (r == NULL)
    m->cap[l].len = CAP_UNFINISHED;
  return r;
}

/* The capture index of digit d (%1 .. %9), checked. */
static int capture_index(matcher *m, int d)
{
  int l = d - '1';
  if (l < 0 || l >= m->level || m->cap[l].len == CAP_UNFINISHED)
    luaL_error(m->L, "invalid capture index %%%d", l + 1);
  return l;
}

/* %1-%9: the text of capture d again at s, its length charged to the
   budget; NULL where it does not follow. */
static const char *backref(matcher *m, const char *s, int d)
{
  int l = capture_index(m, d);
  ptrdiff_t len = m->cap[l].len;
  if (len < 0 || m->src_end - s < len)
    return NULL;
  m->steps += len;
  if (memcmp(m->cap[l].init, s, (size_t)len) != 0)
    return NULL;
  return s + len;
}

/* Match pattern p at subject s: the end of the match, or NULL. */
static const char *match(matcher *m, const char *s, const char *p)
{
  if (m->depth-- == 0)
    luaL_error(m->L, "pattern too complex");
  while (s != NULL && p != m->pat_end) {
    step(m);
    const char *ep;
    switch (*p) {
    case '(':
      s = p[1] == ')' ? open_capture(m, s, p + 2, CAP_POSITION) : open_capture(m, s, p + 1, CAP_UNFINISHED);
      goto done;
    case ')':
      s = close_capture(m, s, p + 1);
      goto done;
    case '$':
      if (p + 1 == m->pat_end) {
        s = s == m->src_end ? s : NULL;
        goto done;
      }
      break;
    case ESC:
      if (p[1] == 'b') {
        s = balance(m, s, p + 2);
        if (s != NULL)
          p += 4;
        continue;
      }
      if (p[1] == 'f') {
        p += 2;
        if (*p != '[')
          luaL_error(m->L, "missing '[' after '%%f' in pattern");
        ep = class_end(m, p);
        int prev = s == m->src ? '\0' : (unsigned char)s[-1];
        int cur = s < m->src_end ? (unsigned char)*s : '\0';
        if (!set_has(prev, p, ep - 1) && set_has(cur, p, ep - 1)) {
          p = ep;
          continue;
        }
        s = NULL;
        goto done;
      }
      if (p[1] >= '0' && p[1] <= '9') {
        s = backref(m, s, (unsigned char)p[1]);
        if (s != NULL)
          p += 2;
        continue;
      }
      break;
    default:
      break;
    }
    /* a single-character class, perhaps with a quantifier */
    ep = class_end(m, p);
    if (!one(m, s, p, ep)) {
      if (*ep == '*' || *ep == '?' || *ep == '-') {
        p = ep + 1; /* zero of them */
        continue;
      }
      s = NULL;
      goto done;
    }
    switch (*ep) {
    case '?': {
      const char *r = match(m, s + 1, ep + 1);
      if (r != NULL) {
        s = r;
        goto done;
      }
      p = ep + 1;
      continue;
    }
    case '+':
      s = greedy(m, s + 1, p, ep);
      goto done;
    case '*':
      s = greedy(m, s, p, ep);
      goto done;
    case '-':
      s = lazy(m, s, p, ep);
      goto done;
    default:
      s++;
      p = ep;
      continue;
    }
  }
done:
  m->depth++;
  return s;
}

/* Push capture i of the match s..e (the whole match when there are no
   captures and i is 0); returns 1. */
static int push_capture(matcher *m, int i, const char *s, const char *e)
{
  if (i >= m->level) {
    if (i != 0)
      luaL_error(m->L, "invalid capture index %%%d", i + 1);
    lua_pushlstring(m->L, s, (size_t)(e - s));
    return 1;
  }
  ptrdiff_t len = m->cap[i].len;
  if (len == CAP_UNFINISHED)
    luaL_error(m->L, "unfinished capture");
  if (len == CAP_POSITION)
    lua_pushinteger(m->L, (m->cap[i].init - m->src) + 1);
  else
    lua_pushlstring(m->L, m->cap[i].init, (size_t)len);
  return 1;
}

/* Push every capture (or the whole match, when s is given and there are
   none); returns how many. */
static int push_captures(matcher *m, const char *s, const char *e)
{
  int n = (m->level == 0 && s != NULL) ? 1 : m->level;
  luaL_checkstack(m->L, n, "too many captures");
  for (int i = 0; i < n; i++)
    push_capture(m, i, s, e);
  return n;
}

/* Lua's relative string position for an initial index. */
static size_t start_index(lua_Integer pos, size_t len)
{
  if (pos > 0)
    return (size_t)pos;
  if (pos == 0)
    return 1;
  if (pos < -(lua_Integer)len)
    return 1;
  return len + (size_t)pos + 1;
}

static int plain_pattern(const char *p, size_t lp)
{
  for (size_t i = 0; i < lp; i++)
    if (strchr(SPECIALS, p[i]) != NULL && p[i] != '\0')
      return 0;
  return 1;
}

/* The first occurrence of p (lp bytes) in s (ls bytes), counted. */
static const char *plain_find(matcher *m, const char *s, size_t ls, const char *p, size_t lp)
{
  if (lp == 0)
    return s;
  if (lp > ls)
    return NULL;
  const char *end = s + (ls - lp) + 1;
  while (s < end) {
    const char *c = memchr(s, p[0], (size_t)(end - s));
    if (c == NULL)
      return NULL;
    m->steps += (long)lp;
    step(m);
    if (memcmp(c + 1, p + 1, lp - 1) == 0)
      return c;
    s = c + 1;
  }
  return NULL;
}

/* string.find (find = 1: positions, plain search for plain patterns or
   when asked) and string.match (the captures), Lua's semantics, every
   step charged to the script's budget. */
static int find_or_match(lua_State *L, int find)
{
  size_t ls, lp;
  const char *s = luaL_checklstring(L, 1, &ls);
  const char *p = luaL_checklstring(L, 2, &lp);
  size_t init = start_index(luaL_optinteger(L, 3, 1), ls);
  if (init > ls + 1) {
    luaL_pushfail(L);
    return 1;
  }
  matcher m;
  m_init(&m, L, s, ls, p, lp);
  if (find && (lua_toboolean(L, 4) || plain_pattern(p, lp))) {
    const char *r = plain_find(&m, s + init - 1, ls - init + 1, p, lp);
    hd_guard_charge(L, m.steps);
    if (r == NULL) {
      luaL_pushfail(L);
      return 1;
    }
    lua_pushinteger(L, (r - s) + 1);
    lua_pushinteger(L, (lua_Integer)((r - s) + (ptrdiff_t)lp));
    return 2;
  }
  int anchor = lp > 0 && *p == '^';
  if (anchor) {
    p++;
    lp--;
    m.pat = p;
  }
  const char *s1 = s + init - 1;
  do {
    reset(&m);
    const char *e = match(&m, s1, p);
    if (e != NULL) {
      hd_guard_charge(L, m.steps);
      if (find) {
        lua_pushinteger(L, (s1 - s) + 1);
        lua_pushinteger(L, e - s);
        return push_captures(&m, NULL, NULL) + 2;
      }
      return push_captures(&m, s1, e);
    }
  } while (s1++ < m.src_end && !anchor);
  hd_guard_charge(L, m.steps);
  luaL_pushfail(L);
  return 1;
}

static int p_find(lua_State *L) { return find_or_match(L, 1); }
static int p_match(lua_State *L) { return find_or_match(L, 0); }

typedef struct gmatch_state {
  const char *src; /* where the next search starts */
  const char *last; /* the end of the last match */
  matcher m;
} gmatch_state;

/* The iterator of gmatch: the next match after the last one (an empty
   match where the last ended is skipped), its steps charged. */
static int gmatch_next(lua_State *L)
{
  gmatch_state *g = lua_touserdata(L, lua_upvalueindex(3));
  g->m.L = L;
  g->m.steps = 0;
  for (const char *src = g->src; src <= g->m.src_end; src++) {
    reset(&g->m);
    const char *e = match(&g->m, src, g->m.pat);
    if (e != NULL && e != g->last) {
      hd_guard_charge(L, g->m.steps);
      g->src = g->last = e;
      return push_captures(&g->m, src, e);
    }
  }
  hd_guard_charge(L, g->m.steps);
  return 0;
}

/* string.gmatch(s, p [, init]): the iterator, the strings kept alive as
   its upvalues. */
static int p_gmatch(lua_State *L)
{
  size_t ls, lp;
  const char *s = luaL_checklstring(L, 1, &ls);
  const char *p = luaL_checklstring(L, 2, &lp);
  size_t init = start_index(luaL_optinteger(L, 3, 1), ls) - 1;
  lua_settop(L, 2); /* the strings stay referenced by the closure */
  gmatch_state *g = lua_newuserdatauv(L, sizeof *g, 0);
  if (init > ls)
    init = ls + 1;
  m_init(&g->m, L, s, ls, p, lp);
  g->src = s + init;
  g->last = NULL;
  lua_pushcclosure(L, gmatch_next, 3);
  return 1;
}

/* Append the replacement string (argument 3) for the match s..e. */
static void add_string(matcher *m, luaL_Buffer *b, const char *s, const char *e)
{
  size_t l;
  lua_State *L = m->L;
  const char *r = lua_tolstring(L, 3, &l);
  const char *p;
  while ((p = memchr(r, ESC, l)) != NULL) {
    luaL_addlstring(b, r, (size_t)(p - r));
    p++;
    if (*p == ESC) {
      luaL_addchar(b, *p);
    } else if (*p == '0') {
      luaL_addlstring(b, s, (size_t)(e - s));
    } else if (isdigit((unsigned char)*p)) {
      push_capture(m, *p - '1', s, e);
      luaL_tolstring(L, -1, NULL); /* a position capture is a number */
      lua_remove(L, -2);
      luaL_addvalue(b);
    } else {
      luaL_error(L, "invalid use of '%c' in replacement string", ESC);
    }
    l -= (size_t)(p + 1 - r);
    r = p + 1;
  }
  luaL_addlstring(b, r, l);
}

/* Append the replacement of the match s..e by argument 3 (a string, a
   table, a function); returns whether it changed anything. */
static int add_value(matcher *m, luaL_Buffer *b, const char *s, const char *e, int type)
{
  lua_State *L = m->L;
  if (type == LUA_TFUNCTION) {
    lua_pushvalue(L, 3);
    int n = push_captures(m, s, e);
    lua_call(L, n, 1);
  } else if (type == LUA_TTABLE) {
    push_capture(m, 0, s, e);
    lua_gettable(L, 3);
  } else {
    add_string(m, b, s, e);
    return 1;
  }
  if (!lua_toboolean(L, -1)) {
    lua_pop(L, 1);
    luaL_addlstring(b, s, (size_t)(e - s)); /* keep the original text */
    return 0;
  }
  if (!lua_isstring(L, -1))
    return luaL_error(L, "invalid replacement value (a %s)", luaL_typename(L, -1));
  luaL_addvalue(b);
  return 1;
}

/* string.gsub(s, p, repl [, n]): Lua's semantics (a string with %0-%9,
   a table or a function as repl), matching steps charged to the budget. */
static int p_gsub(lua_State *L)
{
  size_t srcl, lp;
  const char *src = luaL_checklstring(L, 1, &srcl);
  const char *p = luaL_checklstring(L, 2, &lp);
  const char *last = NULL;
  int type = lua_type(L, 3);
  lua_Integer max_n = luaL_optinteger(L, 4, (lua_Integer)srcl + 1);
  luaL_argexpected(L, type == LUA_TNUMBER || type == LUA_TSTRING || type == LUA_TFUNCTION || type == LUA_TTABLE, 3,
                   "string/function/table");
  int anchor = lp > 0 && *p == '^';
  if (anchor) {
    p++;
    lp--;
  }
  luaL_Buffer b;
  luaL_buffinit(L, &b);
  matcher m;
  m_init(&m, L, src, srcl, p, lp);
  lua_Integer n = 0;
  int changed = 0;
  while (n < max_n) {
    reset(&m);
    const char *e = match(&m, src, p);
    if (e != NULL && e != last) {
      n++;
      changed = add_value(&m, &b, src, e, type) | changed;
      src = last = e;
    } else if (src < m.src_end) {
      luaL_addchar(&b, *src++);
    } else {
      break;
    }
    if (anchor)
      break;
  }
  hd_guard_charge(L, m.steps);
  if (!changed) {
    lua_pushvalue(L, 1);
  } else {
    luaL_addlstring(&b, src, (size_t)(m.src_end - src));
    luaL_pushresult(&b);
  }
  lua_pushinteger(L, n);
  return 2;
}

/* string.rep charged by the bytes it makes (a step per 16): the one
   string function that can do much work from a short call. */
static int p_rep(lua_State *L)
{
  size_t l, lsep;
  luaL_checklstring(L, 1, &l);
  lua_Integer n = luaL_checkinteger(L, 2);
  luaL_optlstring(L, 3, "", &lsep);
  if (n > 0) {
    double bytes = ((double)l + (double)lsep) * (double)n;
    hd_guard_charge(L, bytes > 1e15 ? (long)1e15 : (long)(bytes / 16));
  }
  lua_getfield(L, LUA_REGISTRYINDEX, "hd.pattern.originals");
  lua_getfield(L, -1, "rep");
  lua_insert(L, 1);
  lua_pop(L, 1);
  lua_call(L, lua_gettop(L) - 1, 1);
  return 1;
}

static const char *const NAMES[] = {"find", "match", "gmatch", "gsub", "rep"};
static const lua_CFunction FUNCS[] = {p_find, p_match, p_gmatch, p_gsub, p_rep};
#define NFUNCS 5
#define ORIGINALS "hd.pattern.originals"

/* hd.pattern: the matcher's functions, and the standard library's
   originals as lua_find, lua_match, lua_gmatch, lua_gsub. */
static int luaopen_hd_pattern(lua_State *L)
{
  lua_newtable(L);
  lua_getfield(L, LUA_REGISTRYINDEX, ORIGINALS);
  for (int i = 0; i < NFUNCS; i++) {
    lua_pushcfunction(L, FUNCS[i]);
    lua_setfield(L, -3, NAMES[i]);
    lua_getfield(L, -1, NAMES[i]);
    lua_pushfstring(L, "lua_%s", NAMES[i]);
    lua_insert(L, -2);
    lua_settable(L, -4);
  }
  lua_pop(L, 1);
  return 1;
}

void hd_pattern_install(lua_State *L)
{
  lua_getglobal(L, "string");
  if (!lua_istable(L, -1)) {
    lua_pop(L, 1);
    return;
  }
  if (lua_getfield(L, LUA_REGISTRYINDEX, ORIGINALS) != LUA_TTABLE) { /* once */
    lua_pop(L, 1);
    lua_newtable(L);
    for (int i = 0; i < NFUNCS; i++) {
      lua_getfield(L, -2, NAMES[i]);
      lua_setfield(L, -2, NAMES[i]);
    }
    lua_setfield(L, LUA_REGISTRYINDEX, ORIGINALS);
  } else {
    lua_pop(L, 1);
  }
  for (int i = 0; i < NFUNCS; i++) {
    lua_pushcfunction(L, FUNCS[i]);
    lua_setfield(L, -2, NAMES[i]);
  }
  lua_pop(L, 1);
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_PRELOAD_TABLE);
  lua_pushcfunction(L, luaopen_hd_pattern);
  lua_setfield(L, -2, "hd.pattern");
  lua_pop(L, 1);
}
