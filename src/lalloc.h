/*
** src/lalloc.h: the Lua state's allocator (internal; src/lalloc.c).
**
**   lua_State *L = luaL_newstate();
**   hd_lalloc *pool = hd_lalloc_install(L);  (NULL: Lua's own allocator stays)
**   ... lua_close(L); hd_lalloc_free(pool);
*/
#ifndef HD_LALLOC_H
#define HD_LALLOC_H

#include <lua.h>

typedef struct hd_lalloc hd_lalloc;

/* Make L allocate through a new pool of small blocks (the blocks L holds
   already, from malloc, go back to free through it); NULL when out of
   memory or under AddressSanitizer (L keeps its allocator). */
hd_lalloc *hd_lalloc_install(lua_State *L);

/* Free the pool's memory: after lua_close of the state it serves. */
void hd_lalloc_free(hd_lalloc *a);

#endif
