/*
** src/los.c: the hd.os Lua module, the operating system's services Lua's
** own os and io libraries do not give (in the manner of Lua's loslib.c):
** files written atomically, directories, a process run without a shell,
** clocks, paths.
**
**   os.write_atomic(path, text)   os.mkdir_p(path)   os.is_dir(path)
**   os.exists(path)   os.listdir(dir) -> sorted names | nil, message
**   os.realpath(path) -> path | nil, message   os.exe_path() -> path | nil, message
**   os.spawn{argv...} -> exit status | -1, message   os.isatty(fd)
**   os.start{argv...} -> pid | nil, message (runs on)  os.wait(pid) -> exit status
**   os.pid()   os.clock() -> monotonic wall time, process CPU time (s)
*/
#define _XOPEN_SOURCE 700 /* realpath */
#include <dirent.h>
#include <errno.h>
#include <limits.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

extern char **environ;

#include <lauxlib.h>
#include <lua.h>

#include "grow.h"

/* write_atomic(path, text): write path.tmp.PID, then rename over path, so
   readers never see half a file.  Errors name the path. */
static int l_write_atomic(lua_State *L)
{
  size_t len;
  const char *path = luaL_checkstring(L, 1);
  const char *text = luaL_checklstring(L, 2, &len);
  char tmp[4096];
  FILE *f;
  if (snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid()) >= (int)sizeof tmp)
    return luaL_error(L, "path too long: %s", path);
  f = fopen(tmp, "wb");
  if (f == NULL)
    return luaL_error(L, "cannot write %s: %s", path, strerror(errno));
  if (fwrite(text, 1, len, f) != len || fclose(f) != 0) {
    int e = errno;
    remove(tmp);
    return luaL_error(L, "cannot write %s: %s", path, strerror(e));
  }
  if (rename(tmp, path) != 0) {
    int e = errno;
    remove(tmp);
    return luaL_error(L, "cannot write %s: %s", path, strerror(e));
  }
  return 0;
}

/* isatty(fd) -> boolean */
static int l_isatty(lua_State *L)
{
  lua_pushboolean(L, isatty((int)luaL_checkinteger(L, 1)));
  return 1;
}

/* Start argv (table at idx) without a shell, so no argument is ever
   reinterpreted: its pid, or -1 with a message pushed.  With `detach` the
   program runs in its own process group, so a ^C at the terminal (which
   the study holds, to stop between cases) does not kill it halfway
   through writing a file. */
static pid_t start(lua_State *L, int idx, int detach)
{
  luaL_checktype(L, idx, LUA_TTABLE);
  int n = (int)lua_rawlen(L, idx);
  if (n < 1)
    luaL_error(L, "spawn: empty command");
  char **argv = lua_newuserdatauv(L, (size_t)(n + 1) * sizeof(char *), 0);
  for (int i = 0; i < n; i++) {
    lua_rawgeti(L, idx, i + 1);
    argv[i] = (char *)luaL_checkstring(L, -1);
    lua_pop(L, 1); /* the string stays alive in the table */
  }
  argv[n] = NULL;
  const char *prog = argv[0]; /* (the string lives in the table) */
  pid_t pid;
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  if (detach) {
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
  }
  int rc = posix_spawnp(&pid, prog, NULL, &attr, argv, environ);
  posix_spawnattr_destroy(&attr);
  lua_pop(L, 1);
  if (rc != 0) {
    lua_pushfstring(L, "cannot run %s: %s", prog, strerror(rc));
    return -1;
  }
  return pid;
}

/* Wait for pid: pushes its exit status (128 + N when killed by signal
   N), or -1 and a message. */
static int finish(lua_State *L, pid_t pid)
{
  int status;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) {
      lua_pushinteger(L, -1);
      lua_pushfstring(L, "waiting for process %d: %s", (int)pid, strerror(errno));
      return 2;
    }
  lua_pushinteger(L, WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
  return 1;
}

/* spawn{argv...} -> exit status (or -1 with a message). */
static int l_spawn(lua_State *L)
{
  pid_t pid = start(L, 1, 0);
  if (pid < 0) {
    lua_pushinteger(L, -1);
    lua_insert(L, -2);
    return 2;
  }
  return finish(L, pid);
}

/* start{argv...} -> pid (or nil with a message): the program runs on, in
   its own process group, while the caller goes on; wait(pid) collects it. */
static int l_start(lua_State *L)
{
  pid_t pid = start(L, 1, 1);
  if (pid < 0) {
    lua_pushnil(L);
    lua_insert(L, -2);
    return 2;
  }
  lua_pushinteger(L, (lua_Integer)pid);
  return 1;
}

/* wait(pid) -> exit status (or -1 with a message). */
static int l_wait(lua_State *L)
{
  return finish(L, (pid_t)luaL_checkinteger(L, 1));
}

/* mkdir_p(path): create a directory and its parents (mode 0755). */
static int l_mkdir_p(lua_State *L)
{
  char buf[4096];
  const char *path = luaL_checkstring(L, 1);
  if (strlen(path) >= sizeof buf)
    return luaL_error(L, "path too long: %s", path);
  strcpy(buf, path);
  for (char *p = buf + 1; *p; p++) {
    if (*p == '/') {
      *p = 0;
      if (mkdir(buf, 0755) != 0 && errno != EEXIST)
        return luaL_error(L, "cannot create directory %s: %s", buf, strerror(errno));
      *p = '/';
    }
  }
  if (mkdir(buf, 0755) != 0 && errno != EEXIST)
    return luaL_error(L, "cannot create directory %s: %s", buf, strerror(errno));
  return 0;
}

/* is_dir(path), exists(path) -> boolean */
static int l_is_dir(lua_State *L)
{
  struct stat st;
  lua_pushboolean(L, stat(luaL_checkstring(L, 1), &st) == 0 && S_ISDIR(st.st_mode));
  return 1;
}

static int l_exists(lua_State *L)
{
  struct stat st;
  lua_pushboolean(L, stat(luaL_checkstring(L, 1), &st) == 0);
  return 1;
}

static int l_pid(lua_State *L)
{
  lua_pushinteger(L, (lua_Integer)getpid());
  return 1;
}

/* clock() -> monotonic wall time and process CPU time, in seconds */
static int l_clock(lua_State *L)
{
  struct timespec a, b;
  clock_gettime(CLOCK_MONOTONIC, &a);
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &b);
  lua_pushnumber(L, (double)a.tv_sec + 1e-9 * (double)a.tv_nsec);
  lua_pushnumber(L, (double)b.tv_sec + 1e-9 * (double)b.tv_nsec);
  return 2;
}

/* realpath(path) -> the absolute path without links, or nil, message */
static int l_realpath(lua_State *L)
{
  const char *path = luaL_checkstring(L, 1);
  char buf[PATH_MAX];
  if (realpath(path, buf) == NULL) {
    luaL_pushfail(L);
    lua_pushfstring(L, "%s: %s", path, strerror(errno));
    return 2;
  }
  lua_pushstring(L, buf);
  return 1;
}

/* exe_path() -> the running program's absolute path (for job scripts),
   or nil, message */
static int l_exe_path(lua_State *L)
{
  char buf[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", buf, sizeof buf);
  if (n <= 0 || (size_t)n >= sizeof buf) {
    luaL_pushfail(L);
    lua_pushstring(L, n <= 0 ? strerror(errno) : "/proc/self/exe: path too long");
    return 2;
  }
  buf[n] = '\0';
  lua_pushstring(L, buf);
  return 1;
}

static int compare_names(const void *a, const void *b)
{
  return strcmp(*(char *const *)a, *(char *const *)b);
}

/* listdir(dir) -> sorted list of entry names (no . and ..), or nil,
   message.  The names are collected and the directory closed before any
   Lua call, so an error while pushing cannot leak it. */
static int l_listdir(lua_State *L)
{
  const char *dir = luaL_checkstring(L, 1);
  DIR *d = opendir(dir);
  if (d == NULL) {
    luaL_pushfail(L);
    lua_pushfstring(L, "%s: %s", dir, strerror(errno));
    return 2;
  }
  char **names = NULL;
  size_t n = 0, cap = 0;
  int oom = 0;
  struct dirent *e;
  while (!oom && (e = readdir(d)) != NULL) {
    if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
      continue;
    char **nn = hd_grow(names, &cap, n + 1, sizeof *nn);
    if (nn == NULL) {
      oom = 1;
      break;
    }
    names = nn;
    if ((names[n] = strdup(e->d_name)) == NULL)
      oom = 1;
    else
      n++;
  }
  closedir(d);
  if (!oom)
    qsort(names, n, sizeof *names, compare_names);
  lua_createtable(L, oom ? 0 : (int)n, 0);
  for (size_t i = 0; i < n; i++) {
    if (!oom) {
      lua_pushstring(L, names[i]);
      lua_rawseti(L, -2, (lua_Integer)i + 1);
    }
    free(names[i]);
  }
  free(names);
  if (oom)
    return luaL_error(L, "listdir %s: out of memory", dir);
  return 1;
}

static const luaL_Reg os_funcs[] = {
  {"realpath", l_realpath},
  {"exe_path", l_exe_path},
  {"listdir", l_listdir},
  {"spawn", l_spawn},
  {"start", l_start},
  {"wait", l_wait},
  {"mkdir_p", l_mkdir_p},
  {"is_dir", l_is_dir},
  {"exists", l_exists},
  {"pid", l_pid},
  {"clock", l_clock},
  {"write_atomic", l_write_atomic},
  {"isatty", l_isatty},
  {NULL, NULL},
};

int luaopen_hd_os(lua_State *L);
int luaopen_hd_os(lua_State *L)
{
  luaL_newlib(L, os_funcs);
  return 1;
}
