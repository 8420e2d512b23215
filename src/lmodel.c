/*
** src/lmodel.c: model handles of the hd.sim Lua module (src/lsim.h).
**
**   sim.builtin(name)          -> model | nil    (compiled into the binary)
**   sim.builtin_models()       -> { {name=, hash=}, ... }
**   sim.load_shared(dir, name, digest) -> model | nil, message   (the model
**                              cache: checked before it is loaded)
**   sim.file_digest(dir, name) -> digest | nil, message
**   sim.matrix_model(spec)     -> model | nil, message   (the matrix engine)
**   model:info()               -> table of sizes and names
**   sim.eval(model, params|nil, x, u, ud, udd) -> dxdt, outputs, dfdx, dfdt, xdd
**                                 (the generated functions at one state:
**                                 differential tests)
*/
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/digest.h"
#include "humpdyn/engine.h"
#include "humpdyn/file.h"
#include "humpdyn/sim.h"
#include "los.h"
#include "lsim.h"
#include "registry.h"

typedef struct lmodel {
  const hd_model_type *t;
  void *dl;           /* dlopen handle, or NULL */
  hd_model_type *own; /* matrix engine descriptor, or NULL */
} lmodel;

static lmodel *push_model(lua_State *L, const hd_model_type *t)
{
  lmodel *m = lua_newuserdatauv(L, sizeof *m, 0);
  m->t = t;
  m->dl = NULL;
  m->own = NULL;
  luaL_setmetatable(L, HD_MODEL_MT);
  return m;
}

void hd_lsim_push_model(lua_State *L, const hd_model_type *t)
{
  push_model(L, t);
}

const hd_model_type *hd_lsim_model(lua_State *L, int idx)
{
  lmodel *m = luaL_checkudata(L, idx, HD_MODEL_MT);
  luaL_argcheck(L, m->t != NULL, idx, "a model that was freed");
  return m->t;
}

/* A model handle collected: its matrix model freed, its library closed. */
static int model_gc(lua_State *L)
{
  lmodel *m = luaL_checkudata(L, 1, HD_MODEL_MT);
  if (m->own != NULL)
    hd_matrix_model_free(m->own);
  if (m->dl != NULL)
    dlclose(m->dl);
  m->own = NULL;
  m->dl = NULL;
  m->t = NULL;
  return 0;
}

static void set_strings(lua_State *L, const char *field, const char *const *list, int n)
{
  lua_createtable(L, n, 0);
  for (int i = 0; list != NULL && i < n; i++) {
    lua_pushstring(L, list[i] != NULL ? list[i] : "");
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, field);
}

static void set_integer(lua_State *L, const char *field, lua_Integer v)
{
  lua_pushinteger(L, v);
  lua_setfield(L, -2, field);
}

static void set_string(lua_State *L, const char *field, const char *s)
{
  lua_pushstring(L, s != NULL ? s : "");
  lua_setfield(L, -2, field);
}

/* model:info(): the model's descriptor as a table (name, title, source,
   hash, sizes, the names of its coordinates, inputs, parameters and
   outputs, output units, check messages, its contact laws). */
static int model_info(lua_State *L)
{
  const hd_model_type *t = hd_lsim_model(L, 1);
  lua_newtable(L);
  set_string(L, "name", t->name);
  set_string(L, "title", t->title);
  set_string(L, "source", t->source);
  set_string(L, "hash", t->hash);
  set_integer(L, "n_dof", t->n_dof);
  set_integer(L, "n_input", t->n_input);
  set_integer(L, "n_param", t->n_param);
  set_integer(L, "n_output", t->n_output);
  set_integer(L, "n_work", t->n_work);
  lua_pushboolean(L, t->nonlinear);
  lua_setfield(L, -2, "nonlinear");
  set_strings(L, "dof_names", t->dof_names, t->n_dof);
  set_strings(L, "input_names", t->input_names, t->n_input);
  set_strings(L, "param_names", t->param_names, t->param_names ? t->n_param : 0);
  set_strings(L, "output_names", t->output_names, t->n_output);
  set_strings(L, "output_units", t->output_units, t->n_output);
  set_strings(L, "check_messages", t->check_messages, t->check_messages ? t->n_check : 0);
  {
    /* the switching functions of contact laws, in order (a result's contact rows) */
    const char **laws = lua_newuserdatauv(L, (size_t)(t->n_event > 0 ? t->n_event : 1) * sizeof *laws, 0);
    int n = hd_model_contact_laws(t, laws);
    lua_insert(L, -2); /* the list under the info table while it is filled */
    set_strings(L, "contact_laws", laws, n);
    lua_remove(L, -2);
  }
  lua_createtable(L, t->n_param, 0);
  for (int i = 0; t->param_defaults != NULL && i < t->n_param; i++) {
    lua_pushnumber(L, t->param_defaults[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_setfield(L, -2, "param_defaults");
  return 1;
}

static int l_builtin(lua_State *L)
{
  const hd_model_type *t = hd_builtin_model(luaL_checkstring(L, 1));
  if (t == NULL)
    return 0;
  push_model(L, t);
  return 1;
}

/* sim.builtin_models(): the models compiled into the binary, with their
   hashes. */
static int l_builtin_models(lua_State *L)
{
  int i = 0;
  lua_newtable(L);
  for (const hd_model_type *const *m = hd_builtin_models; *m != NULL; m++) {
    lua_createtable(L, 0, 2);
    set_string(L, "name", (*m)->name);
    set_string(L, "hash", (*m)->hash);
    lua_rawseti(L, -2, ++i);
  }
  return 1;
}

/* The name dlopen gets for descriptor fd: /proc/self/fd/N, spelled
   differently for every load of the process.  glibc returns an object
   already loaded under the same name without opening the file again, and
   a descriptor's number is reused once closed: a second model loaded
   through the same number would get the first one's code.  The k-th load
   walks the bits of k as "fd/../" (1) or "./" (0) before fd/N, so no two
   names are equal and each resolves to the same descriptor. */
static void fd_path(char *path, size_t size, int fd)
{
  static unsigned long loads;
  unsigned long k = ++loads;
  size_t n = (size_t)snprintf(path, size, "/proc/self/");
  for (; k != 0 && n + 32 < size; k >>= 1)
    n += (size_t)snprintf(path + n, size - n, "%s", (k & 1) ? "fd/../" : "./");
  snprintf(path + n, size - n, "fd/%d", fd);
}

/* The hex digest the model cache records for a library's bytes. */
static void digest_of(const char *data, size_t len, char out[33])
{
  hd_digest h;
  hd_digest_init(&h);
  hd_digest_add(&h, data, len);
  hd_digest_hex(&h, out);
}

/* sim.load_shared(dir, name, digest) -> model | nil, message: a compiled
   model from the cache, checked before anything of it runs: the file is
   opened beneath the cache's directory handle without following a link,
   must be a regular file of this user's that nobody else may write, and
   its bytes must have the digest recorded when it was compiled; only then
   is it loaded, by its descriptor (/proc/self/fd/N), so what was checked
   is what runs.  The handle is made before dlopen, so a memory error
   cannot leak the library; it is closed by the handle's __gc from then on. */
static int l_load_shared(lua_State *L)
{
  int dfd = hd_los_dirfd(L, 1);
  const char *name = luaL_checkstring(L, 2);
  const char *want = luaL_checkstring(L, 3);
  int fd = hd_file_open_at(dfd, name, NULL, 0);
  if (fd < 0) {
    lua_pushnil(L);
    lua_pushfstring(L, "%s: %s", name, hd_file_strerror(fd));
    return 2;
  }
  struct stat st;
  if (fstat(fd, &st) != 0 || st.st_uid != geteuid() || (st.st_mode & 022) != 0) {
    close(fd);
    lua_pushnil(L);
    lua_pushfstring(L, "%s: %s", name, hd_file_strerror(HD_FILE_EOWNER));
    return 2;
  }
  char *data;
  size_t len;
  int rc = hd_file_read_fd(fd, 0, &data, &len);
  if (rc != 0) {
    close(fd);
    lua_pushnil(L);
    lua_pushfstring(L, "%s: %s", name, hd_file_strerror(rc));
    return 2;
  }
  char got[33];
  digest_of(data, len, got);
  free(data);
  if (strcmp(got, want) != 0) {
    close(fd);
    lua_pushnil(L);
    lua_pushfstring(L, "%s: its contents are not those recorded when it was compiled", name);
    return 2;
  }
  char path[512];
  fd_path(path, sizeof path, fd);
  lmodel *m = push_model(L, NULL);
  m->dl = dlopen(path, RTLD_NOW | RTLD_LOCAL);
  close(fd);
  if (m->dl == NULL) {
    lua_pushnil(L);
    lua_pushstring(L, dlerror());
    return 2;
  }
  const hd_model_type *(*entry)(void);
  *(void **)(&entry) = dlsym(m->dl, "hd_model_export");
  const hd_model_type *t = entry != NULL ? entry() : NULL;
  if (t == NULL || t->abi != HD_MODEL_ABI) {
    dlclose(m->dl);
    m->dl = NULL;
    lua_pushnil(L);
    lua_pushfstring(L, "%s is not a humpdyn model of this version (ABI %d)", name, HD_MODEL_ABI);
    return 2;
  }
  m->t = t;
  return 1;
}

/* sim.file_digest(dir, name) -> 32 hex digits | nil, message: the digest
   load_shared checks, of a file beneath a directory handle. */
static int l_file_digest(lua_State *L)
{
  int dfd = hd_los_dirfd(L, 1);
  const char *name = luaL_checkstring(L, 2);
  char *data;
  size_t len;
  int rc = hd_file_read_at(dfd, name, 0, &data, &len, NULL, 0);
  if (rc != 0) {
    lua_pushnil(L);
    lua_pushfstring(L, "%s: %s", name, hd_file_strerror(rc));
    return 2;
  }
  char got[33];
  digest_of(data, len, got);
  free(data);
  lua_pushstring(L, got);
  return 1;
}

/* n strings from the list in field of the table at idx, into scratch
   (they stay alive in that table during the call). */
static const char **string_list(lua_State *L, int idx, const char *field, int n)
{
  const char **a = hd_lsim_scratch(L, (size_t)(n > 0 ? n : 1) * sizeof *a);
  lua_getfield(L, idx, field);
  for (int i = 0; i < n; i++) {
    lua_rawgeti(L, -1, i + 1);
    a[i] = lua_tostring(L, -1);
    lua_pop(L, 1);
  }
  lua_pop(L, 1);
  return a;
}

static int field_int(lua_State *L, int idx, const char *k)
{
  lua_getfield(L, idx, k);
  int v = (int)luaL_checkinteger(L, -1);
  lua_pop(L, 1);
  return v;
}

/* sim.matrix_model{n =, m =, o =, M =, C =, K =, Bk =, Bc =, ...}: a
   model run by the matrix engine (the reference for generated code). */
static int l_matrix_model(lua_State *L)
{
  hd_matrix_spec sp;
  char err[256];
  luaL_checktype(L, 1, LUA_TTABLE);
  luaL_checkstack(L, 40, NULL);
  int n = sp.n = field_int(L, 1, "n"), m = sp.m = field_int(L, 1, "m"), o = sp.o = field_int(L, 1, "o");
  lua_getfield(L, 1, "name");
  sp.name = luaL_checkstring(L, -1);
  sp.M = hd_lsim_numbers(L, 1, "M", n * n);
  sp.C = hd_lsim_numbers(L, 1, "C", n * n);
  sp.K = hd_lsim_numbers(L, 1, "K", n * n);
  sp.Bk = hd_lsim_numbers(L, 1, "Bk", n * m);
  sp.Bc = hd_lsim_numbers(L, 1, "Bc", n * m);
  sp.Oq = hd_lsim_numbers(L, 1, "Oq", o * n);
  sp.Ov = hd_lsim_numbers(L, 1, "Ov", o * n);
  sp.Oa = hd_lsim_numbers(L, 1, "Oa", o * n);
  sp.Ou = hd_lsim_numbers(L, 1, "Ou", o * m);
  sp.Oud = hd_lsim_numbers(L, 1, "Oud", o * m);
  sp.input_x = hd_lsim_numbers(L, 1, "input_x", m);
  sp.input_y = hd_lsim_numbers(L, 1, "input_y", m);
  sp.dof_names = string_list(L, 1, "dof_names", n);
  sp.input_names = string_list(L, 1, "input_names", m);
  sp.output_names = string_list(L, 1, "output_names", o);
  sp.output_units = string_list(L, 1, "output_units", o);
  lmodel *lm = push_model(L, NULL); /* first, so that the descriptor has an owner at once */
  hd_model_type *t = hd_matrix_model_new(&sp, err, sizeof err);
  if (t == NULL) {
    lua_pushnil(L);
    lua_pushstring(L, err);
    return 2;
  }
  lm->t = t;
  lm->own = t;
  return 1;
}

/* The model's functions at one state; the model is prepared and freed
   before anything is pushed. */
static int l_eval(lua_State *L)
{
  const hd_model_type *t = hd_lsim_model(L, 1);
  hd_model m;
  int n = 2 * t->n_dof, ni = t->n_input, no = t->n_output, check = 0;
  double *p = lua_isnil(L, 2) ? NULL : hd_lsim_numbers(L, 2, NULL, t->n_param);
  double *x = hd_lsim_numbers(L, 3, NULL, n), *u = hd_lsim_numbers(L, 4, NULL, ni);
  double *ud = hd_lsim_numbers(L, 5, NULL, ni), *udd = hd_lsim_numbers(L, 6, NULL, ni);
  double *f = hd_lsim_scratch(L, (size_t)(3 * n + no + n * n) * sizeof *f);
  double *y = f + n, *ft = y + no, *xdd = ft + n, *J = xdd + n;
  if (hd_model_init(&m, t, p, &check) != HD_OK)
    return check > 0 ? luaL_error(L, "parameter check %d failed", check) : luaL_error(L, "out of memory");
  t->rhs(x, u, ud, m.w, f);
  t->outputs(x, u, ud, m.w, y);
  memset(J, 0, (size_t)n * (size_t)n * sizeof *J); /* (the model writes its pattern only) */
  t->jacobian(x, u, ud, udd, m.w, J, ft);
  t->state_accel(x, u, ud, udd, m.w, f, xdd);
  hd_model_free(&m);
  const double *rows[5] = {f, y, J, ft, xdd};
  size_t nrow[5] = {1, 1, (size_t)n, 1, 1}, ncol[5] = {(size_t)n, (size_t)no, (size_t)n, (size_t)n, (size_t)n};
  for (int k = 0; k < 5; k++) {
    hd_lsim_push_matrix(L, rows[k], nrow[k], ncol[k]);
    if (nrow[k] == 1) { /* a vector: the only row */
      lua_rawgeti(L, -1, 1);
      lua_remove(L, -2);
    }
  }
  return 5;
}

static const luaL_Reg model_methods[] = {
  {"info", model_info},
  {NULL, NULL},
};

static const luaL_Reg model_funcs[] = {
  {"builtin", l_builtin},
  {"builtin_models", l_builtin_models},
  {"load_shared", l_load_shared},
  {"file_digest", l_file_digest},
  {"matrix_model", l_matrix_model},
  {"eval", l_eval},
  {NULL, NULL},
};

void hd_lsim_open_models(lua_State *L)
{
  hd_lsim_metatable(L, HD_MODEL_MT, model_methods, model_gc);
  luaL_setfuncs(L, model_funcs, 0);
}
