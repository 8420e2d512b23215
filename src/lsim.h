/*
** src/lsim.h: what the files of the hd.sim Lua binding share (internal):
**   src/lmodel.c  model handles (compiled in, loaded from the cache, the
**                 matrix engine) and their test hooks
**   src/lroad.c   roads and profiles
**   src/lrun.c    running a list of cases on N threads
**   src/lsim.c    the module itself: constants, the catalogue, weightings
**
** Scratch memory of a binding is a full userdata (hd_lsim_scratch): the
** garbage collector frees it, so no Lua error between allocating and
** returning can leak it.
*/
#ifndef HD_LSIM_H
#define HD_LSIM_H

#include <stddef.h>

#include <lauxlib.h>
#include <lua.h>

#include "humpdyn/model.h"
#include "humpdyn/road.h"

#define HD_MODEL_MT "hd.model"
#define HD_ROAD_MT "hd.road"

/* The descriptor of the model handle at idx (an error if it is none). */
const hd_model_type *hd_lsim_model(lua_State *L, int idx);
/* A handle of a model descriptor that lives as long as the program (the
   bench's hand-written model). */
void hd_lsim_push_model(lua_State *L, const hd_model_type *t);

/* The road at idx (an error if it is none), its build in the background
   (sim.road_start) waited for: a build that failed raises its refusal. */
hd_road *hd_lsim_road(lua_State *L, int idx);
/* The same, NULL when the value at idx is no road. */
hd_road *hd_lsim_road_test(lua_State *L, int idx);

/* `bytes` of scratch memory owned by a new userdata on the stack
   (at least one byte; a memory error is a Lua error). */
void *hd_lsim_scratch(lua_State *L, size_t bytes);

/* Exactly n numbers from the list in field `field` of the table at idx
   (field NULL: the list at idx itself) into scratch memory pushed on the
   stack; errors name the field and the entry. */
double *hd_lsim_numbers(lua_State *L, int idx, const char *field, int n);

/* A rows x cols row-major matrix as a list of row lists. */
void hd_lsim_push_matrix(lua_State *L, const double *a, size_t rows, size_t cols);

/* Make the metatable `name` with methods (may be NULL) as __index and gc
   as __gc (may be NULL), leaving the stack as it was. */
void hd_lsim_metatable(lua_State *L, const char *name, const luaL_Reg *methods, lua_CFunction gc);

/* Register each file's functions (and metatables) into the table on the
   top of the stack. */
void hd_lsim_open_models(lua_State *L);
void hd_lsim_open_roads(lua_State *L);
void hd_lsim_open_runs(lua_State *L);

#endif
