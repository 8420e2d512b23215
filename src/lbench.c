/*
** src/lbench.c: the hd.bench Lua module, a thin binding of src/bench.c.
**
**   bench.rhs_ns(model, params|nil, calls)          -> ns per call
**   bench.handwritten_rhs_ns(calls)                 -> ns per call (Appendix B as printed)
**   bench.handwritten_best_rhs_ns(calls)            -> ns per call (the best by hand)
**   bench.handwritten_model()                       -> that RHS as a model handle (sim.run)
**   bench.children_cpu()                            -> CPU seconds of waited-for children
**   bench.blas                                      -> "openblas" | "gslcblas" (GSL's linear algebra)
**   bench.vector_kernels                            -> "avx2" | "baseline" (the simulator's, sim_impl.h)
**   bench.handwritten_case(road, v, t_end, n, stepper, rtol, atol)
**                      -> {t=, a_driver=, a_body=, n_rhs=, cpu_s=} | nil, message
**   bench.cpu()                                     -> thread CPU seconds
*/
#include <sys/resource.h>
#include <time.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/bench.h"
#include "humpdyn/handwritten.h"
#include "lsim.h"
#include "sim_impl.h"

/* The model is prepared and freed around the measurement, between Lua
   calls that could raise an error. */
static int l_rhs_ns(lua_State *L)
{
  const hd_model_type *t = hd_lsim_model(L, 1);
  double *p = lua_isnil(L, 2) ? NULL : hd_lsim_numbers(L, 2, NULL, t->n_param);
  long calls = (long)luaL_checkinteger(L, 3);
  hd_model m;
  int check = 0;
  if (hd_model_init(&m, t, p, &check) != HD_OK)
    return check > 0 ? luaL_error(L, "parameter check %d failed", check) : luaL_error(L, "out of memory");
  double ns = hd_bench_rhs_ns(&m, calls);
  hd_model_free(&m);
  lua_pushnumber(L, ns);
  return 1;
}

static int l_handwritten_rhs_ns(lua_State *L)
{
  lua_pushnumber(L, hd_bench_handwritten_rhs_ns((long)luaL_checkinteger(L, 1)));
  return 1;
}

static int l_handwritten_best_rhs_ns(lua_State *L)
{
  lua_pushnumber(L, hd_bench_handwritten_best_rhs_ns((long)luaL_checkinteger(L, 1)));
  return 1;
}

static int l_handwritten_model(lua_State *L)
{
  hd_lsim_push_model(L, &hd_handwritten_model);
  return 1;
}

/* user + system CPU of the children waited for so far (the thesis
   reproduction run as a command, and its gnuplot) */
static int l_children_cpu(lua_State *L)
{
  struct rusage ru;
  getrusage(RUSAGE_CHILDREN, &ru);
  lua_pushnumber(L, (double)ru.ru_utime.tv_sec + 1e-6 * (double)ru.ru_utime.tv_usec + (double)ru.ru_stime.tv_sec +
                      1e-6 * (double)ru.ru_stime.tv_usec);
  return 1;
}

static double cpu(void)
{
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void push_array(lua_State *L, const double *a, size_t n)
{
  lua_createtable(L, (int)n, 0);
  for (size_t i = 0; i < n; i++) {
    lua_pushnumber(L, a[i]);
    lua_rawseti(L, -2, (int)i + 1);
  }
}

/* bench.handwritten_case(road, v, t_end, n, stepper, rtol, atol): the
   hand-written Appendix B model in a plain gsl_odeiv2_driver_apply loop
   over the road by position (hd_bench_handwritten_case), with its CPU
   time and right-hand-side calls (nil and a message if it failed). */
static int l_handwritten_case(lua_State *L)
{
  const hd_road *road = hd_lsim_road(L, 1);
  double v = luaL_checknumber(L, 2), t_end = luaL_checknumber(L, 3);
  size_t n = (size_t)luaL_checkinteger(L, 4);
  int stepper = hd_stepper_find(luaL_checkstring(L, 5));
  double rtol = luaL_checknumber(L, 6), atol = luaL_checknumber(L, 7);
  double *buf = hd_lsim_scratch(L, 3 * n * sizeof *buf);
  long nrhs = 0;
  double c0 = cpu();
  hd_status rc = hd_bench_handwritten_case(road, v, t_end, n, stepper, rtol, atol, buf, buf + n, buf + 2 * n, &nrhs);
  double c1 = cpu();
  if (rc != HD_OK) {
    lua_pushnil(L);
    lua_pushstring(L, "the hand-written case failed");
    return 2;
  }
  lua_createtable(L, 0, 5);
  push_array(L, buf, n);
  lua_setfield(L, -2, "t");
  push_array(L, buf + n, n);
  lua_setfield(L, -2, "a_driver");
  push_array(L, buf + 2 * n, n);
  lua_setfield(L, -2, "a_body");
  lua_pushinteger(L, nrhs);
  lua_setfield(L, -2, "n_rhs");
  lua_pushnumber(L, c1 - c0);
  lua_setfield(L, -2, "cpu_s");
  return 1;
}

static int l_cpu(lua_State *L)
{
  lua_pushnumber(L, cpu());
  return 1;
}

static const luaL_Reg bench_funcs[] = {
  {"rhs_ns", l_rhs_ns},
  {"handwritten_rhs_ns", l_handwritten_rhs_ns},
  {"handwritten_best_rhs_ns", l_handwritten_best_rhs_ns},
  {"handwritten_model", l_handwritten_model},
  {"children_cpu", l_children_cpu},
  {"handwritten_case", l_handwritten_case},
  {"cpu", l_cpu},
  {NULL, NULL},
};

int luaopen_hd_bench(lua_State *L);
int luaopen_hd_bench(lua_State *L)
{
  luaL_newlib(L, bench_funcs);
#ifdef HD_OPENBLAS
  lua_pushstring(L, "openblas");
#else
  lua_pushstring(L, "gslcblas");
#endif
  lua_setfield(L, -2, "blas");
  lua_pushstring(L, sim_vector_avx2() ? "avx2" : "baseline");
  lua_setfield(L, -2, "vector_kernels");
  return 1;
}
