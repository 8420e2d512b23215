/*
** src/leigen.c: the hd.eigen Lua module, a thin binding of src/modes.c.
**
**   eigen.undamped(n, M, K)        -> freqs_hz, shapes (list of columns)
**   eigen.damped(n, M, C, K)       -> { {re=, im=, vec = { {re, im}, ... }}, ... }
**   eigen.frf(n, M, C, K, w, f)    -> q  (f, q: lists of {re, im})
** Matrices are flat row-major lists of n*n numbers.  Every array is
** scratch memory owned by a userdata (src/lsim.h), so an error leaks none.
*/
#include <complex.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/modes.h"
#include "lsim.h"

static double *flat(lua_State *L, int idx, int count)
{
  luaL_checktype(L, idx, LUA_TTABLE);
  return hd_lsim_numbers(L, idx, NULL, count);
}

/* eigen.undamped(n, M, K): natural frequencies (Hz) and mode shapes. */
static int l_undamped(lua_State *L)
{
  int n = (int)luaL_checkinteger(L, 1);
  double *M = flat(L, 2, n * n), *K = flat(L, 3, n * n);
  double *f = hd_lsim_scratch(L, (size_t)n * sizeof *f), *V = hd_lsim_scratch(L, (size_t)n * n * sizeof *V);
  hd_status rc = hd_modes_undamped(n, M, K, f, V);
  if (rc == HD_ENOMEM)
    return luaL_error(L, "modes: out of memory");
  if (rc != HD_OK)
    return luaL_error(L, "modes: the mass matrix is not positive definite");
  lua_createtable(L, n, 0);
  for (int k = 0; k < n; k++) {
    lua_pushnumber(L, f[k]);
    lua_rawseti(L, -2, k + 1);
  }
  lua_createtable(L, n, 0);
  for (int k = 0; k < n; k++) {
    lua_createtable(L, n, 0);
    for (int i = 0; i < n; i++) {
      lua_pushnumber(L, V[i * n + k]);
      lua_rawseti(L, -2, i + 1);
    }
    lua_rawseti(L, -2, k + 1);
  }
  return 2;
}

static void push_complex(lua_State *L, double complex z)
{
  lua_createtable(L, 2, 0);
  lua_pushnumber(L, creal(z));
  lua_rawseti(L, -2, 1);
  lua_pushnumber(L, cimag(z));
  lua_rawseti(L, -2, 2);
}

/* eigen.damped(n, M, C, K): the eigenvalues of the first-order form and
   their coordinate vectors. */
static int l_damped(lua_State *L)
{
  int n = (int)luaL_checkinteger(L, 1), N = 2 * n;
  double *M = flat(L, 2, n * n), *C = flat(L, 3, n * n), *K = flat(L, 4, n * n);
  double complex *lam = hd_lsim_scratch(L, (size_t)N * sizeof *lam);
  double complex *vec = hd_lsim_scratch(L, (size_t)n * N * sizeof *vec);
  hd_status rc = hd_modes_damped(n, M, C, K, lam, vec);
  if (rc == HD_ENOMEM)
    return luaL_error(L, "modes: out of memory");
  if (rc != HD_OK)
    return luaL_error(L, "modes: the state matrix has no eigen-decomposition (mass matrix not positive definite?)");
  lua_createtable(L, N, 0);
  for (int k = 0; k < N; k++) {
    lua_createtable(L, 0, 3);
    lua_pushnumber(L, creal(lam[k]));
    lua_setfield(L, -2, "re");
    lua_pushnumber(L, cimag(lam[k]));
    lua_setfield(L, -2, "im");
    lua_createtable(L, n, 0);
    for (int i = 0; i < n; i++) {
      push_complex(L, vec[i * N + k]);
      lua_rawseti(L, -2, i + 1);
    }
    lua_setfield(L, -2, "vec");
    lua_rawseti(L, -2, k + 1);
  }
  return 1;
}

/* eigen.frf(n, M, C, K, w, f): the complex response q to a harmonic
   force f at w rad/s. */
static int l_frf(lua_State *L)
{
  int n = (int)luaL_checkinteger(L, 1);
  double *M = flat(L, 2, n * n), *C = flat(L, 3, n * n), *K = flat(L, 4, n * n);
  double w = luaL_checknumber(L, 5);
  double complex *f = hd_lsim_scratch(L, (size_t)n * sizeof *f), *q = hd_lsim_scratch(L, (size_t)n * sizeof *q);
  luaL_checktype(L, 6, LUA_TTABLE);
  for (int i = 0; i < n; i++) {
    lua_rawgeti(L, 6, i + 1);
    lua_rawgeti(L, -1, 1);
    lua_rawgeti(L, -2, 2);
    f[i] = lua_tonumber(L, -2) + I * lua_tonumber(L, -1);
    lua_pop(L, 3);
  }
  hd_status rc = hd_frf_solve(n, M, C, K, w, f, q);
  if (rc == HD_ENOMEM)
    return luaL_error(L, "frf: out of memory");
  if (rc != HD_OK)
    return luaL_error(L, "frf: the dynamic stiffness matrix is singular at %f rad/s", w);
  lua_createtable(L, n, 0);
  for (int i = 0; i < n; i++) {
    push_complex(L, q[i]);
    lua_rawseti(L, -2, i + 1);
  }
  return 1;
}

static const luaL_Reg eigen_funcs[] = {
  {"undamped", l_undamped},
  {"damped", l_damped},
  {"frf", l_frf},
  {NULL, NULL},
};

int luaopen_hd_eigen(lua_State *L);
int luaopen_hd_eigen(lua_State *L)
{
  luaL_newlib(L, eigen_funcs);
  return 1;
}
