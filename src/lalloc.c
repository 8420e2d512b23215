/*
** src/lalloc.c: the Lua state's allocator (src/lalloc.h).
**
** A study's main thread allocates and frees millions of small blocks
** (tables, strings, closures of a few dozen bytes); through malloc they
** cost a fifth of its time.  Here a block of up to MAX_SMALL bytes comes
** from a free list of its 16-byte size class, refilled from 64 KiB slabs;
** a larger one from malloc.  A small block is never given back to malloc:
** freed, it goes to the list of the class of its size (a block that kept a
** larger size than the one Lua now gives, where a shrink could not be
** served, goes to a list its room covers), so the lists hold only blocks
** at least as large as their class.  The slabs are freed with the
** allocator, after lua_close.  Not built under AddressSanitizer: its
** checks need each block from malloc.
*/
#include <stdlib.h>
#include <string.h>

#include <lua.h>

#include "lalloc.h"

enum {
  GRAIN = 16,          /* size classes and alignment */
  MAX_SMALL = 512,     /* the largest block from the lists */
  NCLASS = MAX_SMALL / GRAIN,
  SLAB = 64 * 1024     /* bytes per slab, its header included */
};

typedef struct slab {
  struct slab *next;
  char pad[GRAIN - sizeof(struct slab *)]; /* (keeps the blocks aligned) */
} slab;
_Static_assert(sizeof(slab) == GRAIN, "a slab's header is one grain");

struct hd_lalloc {
  void *free[NCLASS]; /* per class: a list linked through each block's first word */
  char *bump, *end;   /* the rest of the newest slab */
  slab *slabs;
};

/* The class of a small size (0 .. MAX_SMALL): class c holds (c + 1) GRAIN bytes. */
static int class_of(size_t size)
{
  return size == 0 ? 0 : (int)((size - 1) / GRAIN);
}

/* A block of class c: from its list, else carved from a slab. */
static void *obtain(hd_lalloc *a, int c)
{
  void *p = a->free[c];
  if (p != NULL) {
    memcpy(&a->free[c], p, sizeof(void *));
    return p;
  }
  size_t bytes = (size_t)(c + 1) * GRAIN;
  if (a->bump == NULL || (size_t)(a->end - a->bump) < bytes) {
    slab *s = malloc(SLAB);
    if (s == NULL)
      return NULL;
    s->next = a->slabs;
    a->slabs = s;
    a->bump = (char *)s + sizeof(slab);
    a->end = (char *)s + SLAB;
  }
  p = a->bump;
  a->bump += bytes;
  return p;
}

/* A block of `size` bytes that Lua frees: small ones to their list. */
static void release(hd_lalloc *a, void *p, size_t size)
{
  if (size > MAX_SMALL) {
    free(p);
    return;
  }
  int c = class_of(size);
  memcpy(p, &a->free[c], sizeof(void *));
  a->free[c] = p;
}

/* Lua's lua_Alloc: osize is the block's size when ptr is not NULL. */
static void *allocate(void *ud, void *ptr, size_t osize, size_t nsize)
{
  hd_lalloc *a = ud;
  if (nsize == 0) {
    if (ptr != NULL)
      release(a, ptr, osize);
    return NULL;
  }
  if (ptr == NULL)
    return nsize <= MAX_SMALL ? obtain(a, class_of(nsize)) : malloc(nsize);
  if (osize > MAX_SMALL && nsize > MAX_SMALL)
    return realloc(ptr, nsize);
  if (osize <= MAX_SMALL && nsize <= MAX_SMALL && class_of(osize) == class_of(nsize))
    return ptr;
  void *np = nsize <= MAX_SMALL ? obtain(a, class_of(nsize)) : malloc(nsize);
  if (np == NULL)
    /* Lua counts on a shrink succeeding: the block keeps its room (and
       goes to a list that room covers when it is freed) */
    return nsize < osize ? ptr : NULL;
  memcpy(np, ptr, osize < nsize ? osize : nsize);
  release(a, ptr, osize);
  return np;
}

hd_lalloc *hd_lalloc_install(lua_State *L)
{
#if defined(__SANITIZE_ADDRESS__)
  (void)L;
  (void)allocate; /* (built, not installed: AddressSanitizer checks malloc's blocks) */
  return NULL;
#else
  hd_lalloc *a = calloc(1, sizeof *a);
  if (a != NULL)
    lua_setallocf(L, allocate, a);
  return a;
#endif
}

void hd_lalloc_free(hd_lalloc *a)
{
  if (a == NULL)
    return;
  for (slab *s = a->slabs, *next; s != NULL; s = next) {
    next = s->next;
    free(s);
  }
  free(a);
}
