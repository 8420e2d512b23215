/*
** src/main.c: the humpdyn command, in the manner of Lua's own lua.c.
**
** Everything runs under one protected call (pmain), so no Lua error can
** escape: a string error is printed as "humpdyn: file:line: message" and
** is bad input; a host error object {status = S, message = "...", signal
** = N} (made by hd.status, recorded by hd.guard) carries an hd_status
** (hd.sim.status in Lua).  Any other value a script raised is turned into
** a message by the message handler without running code of its own
** (hd_guard_normalize: no metamethod, no __tostring), which also drops
** positions in humpdyn's own source; the report below reads raw fields
** only.  A command returns an hd_status too.  This file alone turns
** statuses into process exit statuses (exit_code below), from the
** documented set only.  The command line is handled by the embedded Lua
** module hd.cli.
**
** usage: humpdyn [--gen-dir DIR] COMMAND [ARGS...]
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <gsl/gsl_errno.h>
#include <lauxlib.h>
#include <lua.h>
#include <lualib.h>

#include "humpdyn/interrupt.h"
#include "humpdyn/status.h"
#include "lalloc.h"
#include "lguard.h"
#include "lhost.h"

#ifdef HD_OPENBLAS
/* OpenBLAS's own (cblas.h would bring its whole API) */
void openblas_set_num_threads(int num_threads);
#endif

static const char *progname = "humpdyn";

/* The exit status of a status (README, "Exit status"): 0 success, 1 a
   check failed, 2 bad input (every error a user's file or option causes),
   3 a case could not be computed (a numerical failure, out of memory),
   128 + N after signal N. */
static int exit_code(int status, int signal)
{
  switch (status) {
  case HD_OK:
    return 0;
  case HD_EFAILED:
    return 1;
  case HD_ENUMERIC:
  case HD_ENOMEM:
    return 3;
  case HD_EINTR:
    return 128 + (signal > 0 && signal < 65 ? signal : 2);
  default:
    return 2;
  }
}

/* Message handler: a string or a valid host error, whatever was raised
   (hd_guard_normalize); with HUMPDYN_DEBUG set, a string keeps humpdyn's
   positions and gets a traceback. */
static int msghandler(lua_State *L)
{
  lua_settop(L, 1);
  if (lua_type(L, 1) == LUA_TSTRING && getenv("HUMPDYN_DEBUG") != NULL) {
    luaL_traceback(L, L, lua_tostring(L, 1), 1);
    return 1;
  }
  hd_guard_normalize(L, NULL);
  return 1;
}

/* Everything under one protected call: the libraries, --gen-dir, the
   embedded modules, then hd.cli's main with the arguments; its status
   is left for main() to turn into the exit status. */
static int pmain(lua_State *L)
{
  int argc = (int)lua_tointeger(L, 1);
  char **argv = (char **)lua_touserdata(L, 2);
  const char *gen_dir = NULL;
  int i = 1;
  luaL_openlibs(L);
  while (i < argc && strcmp(argv[i], "--gen-dir") == 0) {
    if (i + 1 >= argc)
      return luaL_error(L, "--gen-dir needs a directory");
    gen_dir = argv[i + 1];
    i += 2;
  }
  hd_lhost_setup(L, gen_dir);
  hd_lhost_open_bindings(L);
  lua_getglobal(L, "require");
  lua_pushstring(L, "hd.cli");
  lua_call(L, 1, 1);
  lua_getfield(L, -1, "main");
  lua_createtable(L, argc - i, 0);
  for (int k = i; k < argc; k++) {
    lua_pushstring(L, argv[k]);
    lua_rawseti(L, -2, k - i + 1);
  }
  lua_call(L, 1, 1);
  return 1;
}

/* Integer field k of the table on the top (a raw read), or dflt. */
static int int_field(lua_State *L, const char *k, int dflt)
{
  lua_pushstring(L, k);
  lua_rawget(L, -2);
  int v = lua_isinteger(L, -1) ? (int)lua_tointeger(L, -1) : dflt;
  lua_pop(L, 1);
  return v;
}

/* Print an error value (a string or a host error, from the message
   handler; raw reads only); return the exit status it asks for. */
static int report(lua_State *L)
{
  int status = HD_EINPUT, signal = 0;
  const char *msg = NULL;
  if (lua_type(L, -1) == LUA_TTABLE) {
    status = int_field(L, "status", HD_EINPUT);
    signal = int_field(L, "signal", 0);
    if (status <= HD_OK || status >= HD_STATUS_COUNT)
      status = HD_EINPUT;
    lua_pushstring(L, "message");
    lua_rawget(L, -2);
    if (lua_type(L, -1) == LUA_TSTRING)
      msg = lua_tostring(L, -1);
    if (msg == NULL)
      msg = hd_strerror(status);
  } else if (lua_type(L, -1) == LUA_TSTRING || lua_type(L, -1) == LUA_TNUMBER) {
    msg = lua_tostring(L, -1);
  }
  if (msg == NULL)
    msg = "(error object is not a string)";
  fprintf(stderr, "%s: %s\n", progname, msg);
  fflush(stderr);
  return exit_code(status, signal);
}

int main(int argc, char **argv)
{
  lua_State *L;
  int status, code = 0;
  gsl_set_error_handler_off();
#ifdef HD_OPENBLAS
  /* the implicit steppers' LU through OpenBLAS, one thread each: the cases
     run on the threads of the pool already */
  openblas_set_num_threads(1);
#endif
#ifdef __GLIBC__
  /* cases allocate and free sample arrays of megabytes: keep that memory in
     the heap instead of mapping and faulting it in again for every case */
  mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
  mallopt(M_TRIM_THRESHOLD, 512 * 1024 * 1024);
#endif
  /* SIGINT and SIGTERM are a request to stop from the first instruction
     on: a signal that comes while the Lua state and the command are set
     up is seen by the command (src/lua/cli.lua), whatever the timing */
  hd_interrupt_catch();
  L = luaL_newstate();
  if (L == NULL) {
    fprintf(stderr, "%s: cannot create the Lua state: not enough memory\n", progname);
    return 2;
  }
  hd_lalloc *pool = hd_lalloc_install(L); /* small blocks from free lists (src/lalloc.c) */
  lua_pushcfunction(L, msghandler);
  lua_pushcfunction(L, pmain);
  lua_pushinteger(L, argc);
  lua_pushlightuserdata(L, argv);
  status = lua_pcall(L, 2, 1, 1);
  if (status != LUA_OK)
    code = report(L);
  else if (lua_isinteger(L, -1) && lua_tointeger(L, -1) >= 0 && lua_tointeger(L, -1) < HD_STATUS_COUNT)
    code = exit_code((int)lua_tointeger(L, -1), 0);
  if (fflush(stdout) != 0 || ferror(stdout)) {
    fprintf(stderr, "%s: error writing to standard output\n", progname);
    if (code == 0)
      code = 2;
  }
  lua_close(L);
  hd_lalloc_free(pool);
  return code;
}
