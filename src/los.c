/*
** src/los.c: the hd.os Lua module, the operating system's services Lua's
** own os and io libraries do not give (in the manner of Lua's loslib.c):
** the safe file layer (include/humpdyn/file.h) as directory handles, a
** process run without a shell, clocks, paths.
**
**   os.dir(path [, create]) -> dir | nil, message   (the user's directory;
**       beneath it nothing is reached through a link)
**     dir:write(name, text)       replace name (temporary + rename); errors
**     dir:append(name, text)      one O_APPEND write; errors
**     dir:read(name [, max])      -> text | nil, message (a regular file)
**     dir:open(name [, create [, mode]])   -> dir | nil, message
**     dir:info() -> {uid =, mode =}   dir:chmod(mode)
**     dir:stat(name)              -> {kind = "file"|"dir"|"link"|"other",
**                                     uid=, mode=, size=} | nil (absent) | nil, message
**     dir:rename(from, to)  dir:remove(name [, is_dir])  -> true | nil, message
**     dir:mktemp(prefix) -> name (a private directory)   dir:rmtemp(name)
**     dir:list() -> sorted names   dir:path([name]) -> a path for messages
**     dir:close()
**   os.write_file(path, text)     replace a file the user named (an option)
**   os.read_file(path [, max])    -> text | nil, message (a regular file)
**   os.exists(path)   os.is_dir(path)   os.listdir(dir) -> sorted names | nil, message
**   os.realpath(path) -> path | nil, message   os.exe_path() -> path | nil, message
**   os.spawn({argv...} [, {cwd = dir, capture = true}]) -> exit status [, output]
**       | -1, message
**   os.start({argv...} [, {cwd = dir}]) -> pid | nil, message (runs on, in its
**       own process group)   os.wait(pid) -> exit status | -1, message
**   os.isatty(fd)   os.pid()   os.euid()   os.clock() -> monotonic wall time, CPU time (s)
**
** Errors are plain messages naming the path (never a position in
** humpdyn's own source): the caller knows which option or study line
** asked for the file.
*/
#define _GNU_SOURCE /* posix_spawn_file_actions_addfchdir_np, realpath */
#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <spawn.h>
#include <stdarg.h>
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
#include "humpdyn/file.h"
#include "los.h"

#define DIR_MT "hd.dir"

typedef struct dir_handle {
  int fd; /* -1 when closed */
} dir_handle;

/* Raise a plain message (no position: the caller's line is not ours). */
static int fail(lua_State *L, const char *fmt, ...)
{
  va_list ap;
  va_start(ap, fmt);
  lua_pushvfstring(L, fmt, ap);
  va_end(ap);
  return lua_error(L);
}

/* A directory handle's display path is its user value 1. */
static dir_handle *check_dir(lua_State *L, int i)
{
  dir_handle *d = luaL_checkudata(L, i, DIR_MT);
  if (d->fd < 0)
    fail(L, "hd.os: a closed directory handle");
  return d;
}

static const char *dir_display(lua_State *L, int i)
{
  lua_getiuservalue(L, i, 1);
  const char *s = lua_tostring(L, -1);
  lua_pop(L, 1); /* the string stays referenced by the handle */
  return s ? s : "?";
}

/* Push "DIR/name" (or DIR for an empty name). */
static const char *push_joined(lua_State *L, const char *dir, const char *name)
{
  if (name == NULL || name[0] == '\0')
    return lua_pushstring(L, dir);
  if (strcmp(dir, ".") == 0)
    return lua_pushstring(L, name);
  size_t n = strlen(dir);
  return lua_pushfstring(L, "%s%s%s", dir, n > 0 && dir[n - 1] == '/' ? "" : "/", name);
}

/* Push the message of a failed operation on name in directory i: "PATH:
   REASON", and "(at PART)" when a directory on the way failed. */
static const char *push_error(lua_State *L, int i, const char *name, int code, const char *at)
{
  const char *dir = dir_display(L, i);
  push_joined(L, dir, name);
  if (at != NULL && at[0] != '\0' && strcmp(at, name) != 0) {
    push_joined(L, dir, at);
    lua_pushfstring(L, "%s: %s is %s", lua_tostring(L, -2), lua_tostring(L, -1),
                    -code == HD_FILE_ELINK ? "a symbolic link (humpdyn does not follow links beneath the directory it was given)"
                                           : hd_file_strerror(code));
    lua_replace(L, -3);
    lua_pop(L, 1);
  } else {
    lua_pushfstring(L, "%s: %s", lua_tostring(L, -1), hd_file_strerror(code));
    lua_replace(L, -2);
  }
  return lua_tostring(L, -1);
}

/* A new handle for descriptor fd, shown as display. */
static void push_dir(lua_State *L, int fd, const char *display)
{
  dir_handle *d = lua_newuserdatauv(L, sizeof *d, 1);
  d->fd = fd;
  luaL_setmetatable(L, DIR_MT);
  lua_pushstring(L, display);
  lua_setiuservalue(L, -2, 1);
}

/* os.dir(path [, create]) */
static int l_dir(lua_State *L)
{
  const char *path = luaL_checkstring(L, 1);
  int fd = hd_dir_open(path, lua_toboolean(L, 2));
  if (fd < 0) {
    luaL_pushfail(L);
    lua_pushfstring(L, "%s: %s", path, fd == -ENOTDIR ? "not a directory" : hd_file_strerror(fd));
    return 2;
  }
  push_dir(L, fd, path);
  return 1;
}

/* dir:write(name, text): replace name beneath the handle (an O_EXCL
   temporary renamed over it); an error naming the path. */
static int d_write(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  const char *name = luaL_checkstring(L, 2);
  size_t len;
  const char *text = luaL_checklstring(L, 3, &len);
  char at[HD_FILE_PATH_MAX + 1] = "";
  int rc = hd_file_replace_at(d->fd, name, text, len, at, sizeof at);
  if (rc != 0) {
    push_error(L, 1, name, rc, at);
    return fail(L, "cannot write %s", lua_tostring(L, -1));
  }
  return 0;
}

/* dir:append(name, text): one O_APPEND write to a regular file beneath
   the handle; an error naming the path. */
static int d_append(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  const char *name = luaL_checkstring(L, 2);
  size_t len;
  const char *text = luaL_checklstring(L, 3, &len);
  char at[HD_FILE_PATH_MAX + 1] = "";
  int rc = hd_file_append_at(d->fd, name, text, len, at, sizeof at);
  if (rc != 0) {
    push_error(L, 1, name, rc, at);
    return fail(L, "cannot write %s", lua_tostring(L, -1));
  }
  return 0;
}

/* dir:read(name [, max]): a regular file's text, or fail and a message
   naming the path (and the link or kind that refused it). */
static int d_read(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  const char *name = luaL_checkstring(L, 2);
  lua_Integer max = luaL_optinteger(L, 3, 0);
  char at[HD_FILE_PATH_MAX + 1] = "";
  char *data;
  size_t len;
  int rc = hd_file_read_at(d->fd, name, max > 0 ? (size_t)max : 0, &data, &len, at, sizeof at);
  if (rc != 0) {
    luaL_pushfail(L);
    push_error(L, 1, name, rc, at);
    return 2;
  }
  lua_pushlstring(L, data, len); /* (a memory error here leaks one buffer: acceptable) */
  free(data);
  return 1;
}

/* dir:open(name [, create [, mode]]): a handle on a directory beneath
   this one, reached without links. */
static int d_open(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  const char *name = luaL_checkstring(L, 2);
  char at[HD_FILE_PATH_MAX + 1] = "";
  int fd = hd_dir_open_at(d->fd, name, lua_toboolean(L, 3), (unsigned)luaL_optinteger(L, 4, 0), at, sizeof at);
  if (fd < 0) {
    luaL_pushfail(L);
    push_error(L, 1, name, fd, at);
    return 2;
  }
  push_joined(L, dir_display(L, 1), name);
  push_dir(L, fd, lua_tostring(L, -1));
  return 1;
}

/* dir:stat(name): kind, owner, mode and size of name (a link is
   reported, not followed); nothing when it is absent. */
static int d_stat(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  const char *name = luaL_checkstring(L, 2);
  char at[HD_FILE_PATH_MAX + 1] = "";
  hd_file_info info;
  int rc = hd_file_stat_at(d->fd, name, &info, at, sizeof at);
  if (rc != 0) {
    luaL_pushfail(L);
    push_error(L, 1, name, rc, at);
    return 2;
  }
  if (info.kind == 0)
    return 0;
  lua_createtable(L, 0, 4);
  lua_pushstring(L, info.kind == 'f' ? "file" : info.kind == 'd' ? "dir" : info.kind == 'l' ? "link" : "other");
  lua_setfield(L, -2, "kind");
  lua_pushinteger(L, (lua_Integer)info.uid);
  lua_setfield(L, -2, "uid");
  lua_pushinteger(L, (lua_Integer)info.mode);
  lua_setfield(L, -2, "mode");
  lua_pushinteger(L, (lua_Integer)info.size);
  lua_setfield(L, -2, "size");
  return 1;
}

/* dir:info() -> {uid =, mode =} of the directory itself */
static int d_info(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  struct stat st;
  if (fstat(d->fd, &st) != 0) {
    luaL_pushfail(L);
    lua_pushfstring(L, "%s: %s", dir_display(L, 1), strerror(errno));
    return 2;
  }
  lua_createtable(L, 0, 2);
  lua_pushinteger(L, (lua_Integer)st.st_uid);
  lua_setfield(L, -2, "uid");
  lua_pushinteger(L, (lua_Integer)(st.st_mode & 07777));
  lua_setfield(L, -2, "mode");
  return 1;
}

/* dir:chmod(mode) -> true | nil, message (the directory itself) */
static int d_chmod(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  if (fchmod(d->fd, (mode_t)luaL_checkinteger(L, 2)) != 0) {
    luaL_pushfail(L);
    lua_pushfstring(L, "%s: %s", dir_display(L, 1), strerror(errno));
    return 2;
  }
  lua_pushboolean(L, 1);
  return 1;
}

/* The descriptor of the directory handle at idx (for other bindings:
   src/los.h). */
int hd_los_dirfd(lua_State *L, int idx)
{
  return check_dir(L, idx)->fd;
}

/* dir:rename(from, to): beneath the handle, replacing to (absent or a
   regular file; neither reached through a link). */
static int d_rename(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  const char *from = luaL_checkstring(L, 2), *to = luaL_checkstring(L, 3);
  char at[HD_FILE_PATH_MAX + 1] = "";
  int rc = hd_file_rename_at(d->fd, from, to, at, sizeof at);
  if (rc != 0) {
    luaL_pushfail(L);
    push_error(L, 1, at[0] ? at : to, rc, NULL);
    return 2;
  }
  lua_pushboolean(L, 1);
  return 1;
}

/* dir:remove(name [, is_dir]): a file, or an empty directory. */
static int d_remove(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  const char *name = luaL_checkstring(L, 2);
  char at[HD_FILE_PATH_MAX + 1] = "";
  int rc = hd_file_remove_at(d->fd, name, lua_toboolean(L, 3), at, sizeof at);
  if (rc != 0) {
    luaL_pushfail(L);
    push_error(L, 1, name, rc, at);
    return 2;
  }
  lua_pushboolean(L, 1);
  return 1;
}

/* dir:mktemp(prefix): a private directory (0700, a fresh name) beneath
   the handle; its name. */
static int d_mktemp(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  const char *prefix = luaL_checkstring(L, 2);
  char name[HD_FILE_NAME_MAX + 1];
  int rc = hd_dir_mktemp_at(d->fd, prefix, name, sizeof name);
  if (rc != 0) {
    luaL_pushfail(L);
    push_error(L, 1, prefix, rc, NULL);
    return 2;
  }
  lua_pushstring(L, name);
  return 1;
}

/* dir:rmtemp(name): a private directory made by mktemp and the regular
   files in it (anything else there makes it fail). */
static int d_rmtemp(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  const char *name = luaL_checkstring(L, 2);
  int rc = hd_dir_remove_temp_at(d->fd, name);
  if (rc != 0) {
    luaL_pushfail(L);
    push_error(L, 1, name, rc, NULL);
    return 2;
  }
  lua_pushboolean(L, 1);
  return 1;
}

static int compare_names(const void *a, const void *b)
{
  return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Push the sorted entry names of an open DIR (closed here), or raise a
   memory error after closing it. */
static int push_names(lua_State *L, DIR *d, const char *what)
{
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
    return fail(L, "listing %s: out of memory", what);
  return 1;
}

/* dir:list(): the names in the directory, sorted. */
static int d_list(lua_State *L)
{
  dir_handle *d = check_dir(L, 1);
  int fd = dup(d->fd);
  DIR *dd = fd >= 0 ? fdopendir(fd) : NULL;
  if (dd == NULL) {
    if (fd >= 0)
      close(fd);
    luaL_pushfail(L);
    lua_pushfstring(L, "%s: %s", dir_display(L, 1), strerror(errno));
    return 2;
  }
  rewinddir(dd);
  return push_names(L, dd, dir_display(L, 1));
}

static int d_path(lua_State *L)
{
  luaL_checkudata(L, 1, DIR_MT);
  push_joined(L, dir_display(L, 1), luaL_optstring(L, 2, NULL));
  return 1;
}

static int d_close(lua_State *L)
{
  dir_handle *d = luaL_checkudata(L, 1, DIR_MT);
  if (d->fd >= 0)
    close(d->fd);
  d->fd = -1;
  return 0;
}

static int d_tostring(lua_State *L)
{
  luaL_checkudata(L, 1, DIR_MT);
  lua_pushfstring(L, "directory %s", dir_display(L, 1));
  return 1;
}

/* write_file(path, text): replace a file the user named. */
static int l_write_file(lua_State *L)
{
  size_t len;
  const char *path = luaL_checkstring(L, 1);
  const char *text = luaL_checklstring(L, 2, &len);
  int rc = hd_file_replace(path, text, len);
  if (rc != 0)
    return fail(L, "cannot write %s: %s", path, hd_file_strerror(rc));
  return 0;
}

/* read_file(path [, max]) -> text | nil, message */
static int l_read_file(lua_State *L)
{
  const char *path = luaL_checkstring(L, 1);
  lua_Integer max = luaL_optinteger(L, 2, 0);
  char *data;
  size_t len;
  int rc = hd_file_read(path, max > 0 ? (size_t)max : 0, &data, &len);
  if (rc != 0) {
    luaL_pushfail(L);
    lua_pushfstring(L, "%s: %s", path, hd_file_strerror(rc));
    return 2;
  }
  lua_pushlstring(L, data, len);
  free(data);
  return 1;
}

/* isatty(fd) -> boolean */
static int l_isatty(lua_State *L)
{
  lua_pushboolean(L, isatty((int)luaL_checkinteger(L, 1)));
  return 1;
}

/* Start argv (the table at idx) without a shell, so no argument is ever
   reinterpreted; options at oidx (a table, or 0): cwd = a directory
   handle (fchdir in the child: no path is resolved again), capture
   (standard output and error into a pipe, whose reading end *out gets).
   With detach the program runs in its own process group, so a ^C at the
   terminal (which a study holds, to stop between cases) does not kill it
   halfway through writing a file.  Returns the pid, or -1 with a message
   pushed. */
static pid_t start(lua_State *L, int idx, int oidx, int detach, int *out)
{
  luaL_checktype(L, idx, LUA_TTABLE);
  int n = (int)lua_rawlen(L, idx);
  if (n < 1) {
    lua_pushstring(L, "spawn: empty command");
    return -1;
  }
  char **argv = lua_newuserdatauv(L, (size_t)(n + 1) * sizeof(char *), 0);
  for (int i = 0; i < n; i++) {
    lua_rawgeti(L, idx, i + 1);
    argv[i] = (char *)luaL_checkstring(L, -1);
    lua_pop(L, 1); /* the string stays alive in the table */
  }
  argv[n] = NULL;
  int cwd = -1, capture = 0;
  if (oidx != 0 && lua_istable(L, oidx)) {
    if (lua_getfield(L, oidx, "cwd") != LUA_TNIL)
      cwd = check_dir(L, -1)->fd;
    lua_pop(L, 1);
    lua_getfield(L, oidx, "capture");
    capture = lua_toboolean(L, -1);
    lua_pop(L, 1);
  }
  const char *prog = argv[0]; /* (the string lives in the table) */
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  int pipefd[2] = {-1, -1};
  if (capture) {
    if (pipe(pipefd) != 0) {
      posix_spawn_file_actions_destroy(&fa);
      lua_pop(L, 1);
      lua_pushfstring(L, "cannot run %s: %s", prog, strerror(errno));
      return -1;
    }
    posix_spawn_file_actions_adddup2(&fa, pipefd[1], 1);
    posix_spawn_file_actions_adddup2(&fa, pipefd[1], 2);
    posix_spawn_file_actions_addclose(&fa, pipefd[0]);
    posix_spawn_file_actions_addclose(&fa, pipefd[1]);
  }
  if (cwd >= 0)
    posix_spawn_file_actions_addfchdir_np(&fa, cwd);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  if (detach) {
    posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP);
    posix_spawnattr_setpgroup(&attr, 0);
  }
  pid_t pid;
  int rc = posix_spawnp(&pid, prog, &fa, &attr, argv, environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&fa);
  if (capture)
    close(pipefd[1]);
  if (rc != 0) {
    if (capture)
      close(pipefd[0]);
    lua_pop(L, 1);
    lua_pushfstring(L, "cannot run %s: %s", prog, strerror(rc));
    return -1;
  }
  lua_pop(L, 1);
  if (out != NULL)
    *out = capture ? pipefd[0] : -1;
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

/* spawn({argv...} [, {cwd = dir, capture = bool}]) -> exit status [,
   output] (or -1 with a message): runs a program and waits for it; with
   capture its standard output and error are returned. */
static int l_spawn(lua_State *L)
{
  int out = -1;
  pid_t pid = start(L, 1, 2, 0, &out);
  if (pid < 0) {
    lua_pushinteger(L, -1);
    lua_insert(L, -2);
    return 2;
  }
  if (out >= 0) {
    luaL_Buffer b;
    luaL_buffinit(L, &b);
    char buf[4096];
    for (;;) {
      ssize_t r = read(out, buf, sizeof buf);
      if (r < 0 && errno == EINTR)
        continue;
      if (r <= 0)
        break;
      luaL_addlstring(&b, buf, (size_t)r);
    }
    close(out);
    luaL_pushresult(&b);
    int n = finish(L, pid);
    if (n == 2) /* -1, message: the output is dropped */
      return 2;
    lua_insert(L, -2); /* status, output */
    return 2;
  }
  return finish(L, pid);
}

/* start({argv...} [, {cwd = dir}]) -> pid (or nil with a message): the
   program runs on, in its own process group, while the caller goes on;
   wait(pid) collects it. */
static int l_start(lua_State *L)
{
  if (lua_istable(L, 2)) {
    lua_getfield(L, 2, "capture");
    int capture = lua_toboolean(L, -1);
    lua_pop(L, 1);
    if (capture)
      return luaL_error(L, "start: capture is spawn's");
  }
  pid_t pid = start(L, 1, 2, 1, NULL);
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

/* is_dir(path), exists(path) -> boolean (the user's paths) */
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

static int l_euid(lua_State *L)
{
  lua_pushinteger(L, (lua_Integer)geteuid());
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
  return push_names(L, d, dir);
}

static const luaL_Reg dir_methods[] = {
  {"write", d_write}, {"append", d_append}, {"read", d_read},     {"open", d_open},
  {"stat", d_stat},   {"rename", d_rename}, {"remove", d_remove}, {"mktemp", d_mktemp},
  {"rmtemp", d_rmtemp}, {"list", d_list},   {"path", d_path},     {"close", d_close},
  {"info", d_info},     {"chmod", d_chmod},
  {NULL, NULL},
};

static const luaL_Reg os_funcs[] = {
  {"dir", l_dir},           {"write_file", l_write_file}, {"read_file", l_read_file},
  {"realpath", l_realpath}, {"exe_path", l_exe_path},     {"listdir", l_listdir},
  {"spawn", l_spawn},       {"start", l_start},           {"wait", l_wait},
  {"is_dir", l_is_dir},     {"exists", l_exists},
  {"pid", l_pid},           {"euid", l_euid},             {"clock", l_clock},
  {"isatty", l_isatty},     {NULL, NULL},
};

int luaopen_hd_os(lua_State *L);
int luaopen_hd_os(lua_State *L)
{
  if (luaL_newmetatable(L, DIR_MT)) {
    luaL_newlib(L, dir_methods);
    lua_setfield(L, -2, "__index");
    lua_pushcfunction(L, d_close);
    lua_setfield(L, -2, "__gc");
    lua_pushcfunction(L, d_close);
    lua_setfield(L, -2, "__close");
    lua_pushcfunction(L, d_tostring);
    lua_setfield(L, -2, "__tostring");
  }
  lua_pop(L, 1);
  luaL_newlib(L, os_funcs);
  return 1;
}
