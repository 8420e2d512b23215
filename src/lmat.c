/*
** src/lmat.c: the hd.matio Lua module, the thin binding of src/mat.c.
**
**   matio.write(path, { {name, value}, ... })
**
** writes a MAT v5 file of the named variables, in order.  A value is
**   a number or a boolean          1 x 1 double
**   a string                       1 x n char (UTF-8)
**   {class = "double", rows =, cols =, data = {row-major...}}
**                                  a matrix; a missing or non-number entry is NaN
**   {class = "cell", n =, data = {...}}
**                                  an n x 1 cell array of values
**   {class = "struct", fields = { {name, value}, ... }}
**                                  a 1 x 1 struct
** Names of variables and fields must be MATLAB identifiers.  A mistake
** raises an error naming the variable and the file, and leaves no file.
*/
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/mat.h"
#include "los.h"

typedef struct build {
  lua_State *L;
  char err[512];
  const char *var; /* the variable being built, for messages */
} build;

static matvar_t *value(build *b, int idx, const char *name);

/* The field "k" of the table at idx as a size (>= 0), or -1. */
static long size_field(lua_State *L, int idx, const char *k)
{
  lua_Integer n;
  int ok;
  lua_getfield(L, idx, k);
  n = lua_tointegerx(L, -1, &ok);
  lua_pop(L, 1);
  return ok && n >= 0 ? (long)n : -1;
}

/* A double matrix {rows =, cols =, data = {row-major...}} (a missing or
   non-number entry NaN); NULL with b->err naming the variable. */
static matvar_t *matrix(build *b, int idx, const char *name)
{
  lua_State *L = b->L;
  long rows = size_field(L, idx, "rows"), cols = size_field(L, idx, "cols");
  matvar_t *v;
  if (rows < 0 || cols < 0) {
    snprintf(b->err, sizeof b->err, "variable %s: a matrix needs rows and cols", b->var);
    return NULL;
  }
  size_t n = (size_t)rows * (size_t)cols;
  double *a = lua_newuserdatauv(L, (n > 0 ? n : 1) * sizeof *a, 0);
  lua_getfield(L, idx, "data");
  for (size_t i = 0; i < n; i++) {
    int isnum = 0;
    lua_rawgeti(L, -1, (lua_Integer)i + 1);
    double x = lua_tonumberx(L, -1, &isnum);
    a[i] = isnum && lua_type(L, -1) == LUA_TNUMBER ? x : NAN;
    lua_pop(L, 1);
  }
  v = hd_mat_matrix(name, (size_t)rows, (size_t)cols, a);
  lua_pop(L, 2);
  if (v == NULL)
    snprintf(b->err, sizeof b->err, "variable %s: out of memory", b->var);
  return v;
}

/* An n x 1 cell array {n =, data = {...}} of values (nil an empty
   string); NULL with b->err. */
static matvar_t *cell(build *b, int idx, const char *name)
{
  lua_State *L = b->L;
  long n = size_field(L, idx, "n");
  matvar_t *c;
  if (n < 0) {
    snprintf(b->err, sizeof b->err, "variable %s: a cell array needs n", b->var);
    return NULL;
  }
  c = hd_mat_cell(name, (size_t)n);
  if (c == NULL) {
    snprintf(b->err, sizeof b->err, "variable %s: out of memory", b->var);
    return NULL;
  }
  lua_getfield(L, idx, "data");
  int data = lua_gettop(L);
  for (long i = 0; i < n; i++) {
    lua_rawgeti(L, data, (lua_Integer)i + 1);
    matvar_t *e = lua_isnil(L, -1) ? hd_mat_string(NULL, "", 0) : value(b, lua_gettop(L), NULL);
    lua_pop(L, 1);
    if (e == NULL || hd_mat_cell_set(c, (size_t)i, e) != HD_OK) {
      if (b->err[0] == '\0')
        snprintf(b->err, sizeof b->err, "variable %s: out of memory", b->var);
      Mat_VarFree(c);
      lua_pop(L, 1);
      return NULL;
    }
  }
  lua_pop(L, 1);
  return c;
}

/* A 1 x 1 struct {fields = {{name, value}, ...}}, fields in order; NULL
   with b->err. */
static matvar_t *structure(build *b, int idx, const char *name)
{
  lua_State *L = b->L;
  matvar_t *s = hd_mat_struct(name);
  if (s == NULL) {
    snprintf(b->err, sizeof b->err, "variable %s: out of memory", b->var);
    return NULL;
  }
  lua_getfield(L, idx, "fields");
  int fields = lua_gettop(L);
  lua_Integer nf = lua_istable(L, fields) ? (lua_Integer)lua_rawlen(L, fields) : 0;
  for (lua_Integer k = 1; k <= nf; k++) {
    lua_rawgeti(L, fields, k);
    int pair = lua_gettop(L);
    lua_rawgeti(L, pair, 1);
    const char *field = lua_tostring(L, -1);
    matvar_t *e = NULL;
    if (field == NULL || !hd_mat_is_identifier(field)) {
      snprintf(b->err, sizeof b->err, "variable %s: field name '%s' is not a MATLAB identifier "
               "(a letter, then letters, digits or _, at most 63)", b->var, field ? field : "?");
    } else {
      lua_rawgeti(L, pair, 2);
      e = value(b, lua_gettop(L), NULL);
      lua_pop(L, 1);
      if (e != NULL && hd_mat_field(s, field, e) != HD_OK) {
        snprintf(b->err, sizeof b->err, "variable %s: cannot add field %s (twice?)", b->var, field);
        e = NULL;
      }
    }
    lua_pop(L, 2);
    if (e == NULL) {
      Mat_VarFree(s);
      lua_pop(L, 1);
      return NULL;
    }
  }
  lua_pop(L, 1);
  return s;
}

/* The value at idx as a MAT variable named name (NULL inside containers);
   NULL with b->err set on a mistake. */
static matvar_t *value(build *b, int idx, const char *name)
{
  lua_State *L = b->L;
  matvar_t *v = NULL;
  switch (lua_type(L, idx)) {
  case LUA_TNUMBER:
  case LUA_TBOOLEAN: {
    double x = lua_type(L, idx) == LUA_TBOOLEAN ? (double)lua_toboolean(L, idx) : lua_tonumber(L, idx);
    v = hd_mat_matrix(name, 1, 1, &x);
    break;
  }
  case LUA_TSTRING: {
    size_t len;
    const char *s = lua_tolstring(L, idx, &len);
    v = hd_mat_string(name, s, len);
    break;
  }
  case LUA_TTABLE: {
    lua_getfield(L, idx, "class");
    const char *cls = lua_tostring(L, -1);
    lua_pop(L, 1); /* the class is a literal, alive in the table */
    if (cls != NULL && strcmp(cls, "double") == 0)
      return matrix(b, idx, name);
    if (cls != NULL && strcmp(cls, "cell") == 0)
      return cell(b, idx, name);
    if (cls != NULL && strcmp(cls, "struct") == 0)
      return structure(b, idx, name);
    snprintf(b->err, sizeof b->err, "variable %s: a table value needs class = double, cell or struct", b->var);
    return NULL;
  }
  default:
    snprintf(b->err, sizeof b->err, "variable %s: cannot store a %s", b->var, luaL_typename(L, idx));
    return NULL;
  }
  if (v == NULL)
    snprintf(b->err, sizeof b->err, "variable %s: out of memory", b->var);
  return v;
}

/* A plain message (no position: the caller knows the option or line). */
static int raise(lua_State *L, const char *fmt, const char *a, const char *b)
{
  lua_pushfstring(L, fmt, a, b);
  return lua_error(L);
}

/* write(dir, name, shown, { {name, value}, ... }): the file name in the
   hd.os directory handle dir (the safe file layer); shown names it in
   messages. */
static int l_write(lua_State *L)
{
  int dfd = hd_los_dirfd(L, 1);
  const char *fname = luaL_checkstring(L, 2);
  const char *path = luaL_checkstring(L, 3);
  char err[512];
  build b;
  luaL_checktype(L, 4, LUA_TTABLE);
  memset(&b, 0, sizeof b);
  b.L = L;
  lua_Integer n = (lua_Integer)lua_rawlen(L, 4);
  for (lua_Integer k = 1; k <= n; k++) {
    lua_rawgeti(L, 4, k);
    lua_rawgeti(L, -1, 1);
    const char *name = lua_tostring(L, -1);
    if (name == NULL || !hd_mat_is_identifier(name))
      return raise(L, "%s: variable name '%s' is not a MATLAB identifier", path, name ? name : "?");
    lua_pop(L, 2);
  }
  hd_mat_file *f = hd_mat_create(dfd, fname, path, err, sizeof err);
  if (f == NULL)
    return raise(L, "%s%s", err, "");
  for (lua_Integer k = 1; k <= n; k++) {
    lua_rawgeti(L, 4, k);
    int pair = lua_gettop(L);
    lua_rawgeti(L, pair, 1);
    b.var = lua_tostring(L, -1);
    lua_rawgeti(L, pair, 2);
    matvar_t *v = value(&b, lua_gettop(L), b.var);
    if (v == NULL) {
      hd_mat_discard(f);
      return raise(L, "%s: %s", path, b.err);
    }
    if (hd_mat_put(f, v, err, sizeof err) != HD_OK) {
      hd_mat_discard(f);
      return raise(L, "%s%s", err, "");
    }
    lua_settop(L, 4);
  }
  if (hd_mat_commit(f, err, sizeof err) != HD_OK)
    return raise(L, "%s%s", err, "");
  return 0;
}

/* is_identifier(name) -> boolean */
static int l_is_identifier(lua_State *L)
{
  lua_pushboolean(L, hd_mat_is_identifier(luaL_checkstring(L, 1)));
  return 1;
}

static const luaL_Reg matio_funcs[] = {
  { "write", l_write },
  { "is_identifier", l_is_identifier },
  { NULL, NULL },
};

int luaopen_hd_matio(lua_State *L);
int luaopen_hd_matio(lua_State *L)
{
  luaL_newlib(L, matio_funcs);
  return 1;
}
