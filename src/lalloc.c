/*
** src/lalloc.c: the Lua state's allocator (src/lalloc.h).
**
** A study's main thread allocates and frees millions of small blocks
** (tables, strings, closures of a few dozen bytes); through malloc they
** cost a fifth of its time.  Here a block of up to MAX_SMALL bytes comes
** from a free list of its 16-byte size class, refilled from slabs of SLAB
** bytes aligned to their size; a larger one from malloc.  Whether a block
** is a slab's is known from its address (its slab's base, in a small hash
** set), so a block from malloc (a large one, or one the state allocated
** before this allocator was installed) always goes back to realloc and
** free, and the lists hold only slab blocks, each at least as large as its
** list's class.  Freeing the slabs, after lua_close, frees everything the
** lists hold.  Not installed under AddressSanitizer: its checks need each
** block from malloc.
*/
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <lua.h>

#include "lalloc.h"

#if defined(__SANITIZE_ADDRESS__)
#define HD_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define HD_ASAN 1
#endif
#endif

enum {
  GRAIN = 16,          /* size classes and alignment */
  MAX_SMALL = 512,     /* the largest block from the lists */
  NCLASS = MAX_SMALL / GRAIN,
  SLAB = 64 * 1024     /* bytes per slab, and its alignment */
};

struct hd_lalloc {
  void *free[NCLASS]; /* per class: a list linked through each block's first word */
  char *bump, *end;   /* the rest of the newest slab */
  uintptr_t *bases;   /* the slabs' addresses, an open-addressed set (0: empty) */
  size_t n_bases, cap_bases;
};

/* The class of a small size (0 .. MAX_SMALL): class c holds (c + 1) GRAIN bytes. */
static int class_of(size_t size)
{
  return size == 0 ? 0 : (int)((size - 1) / GRAIN);
}

/* Where slab base b goes in a set of cap (a power of two) places. */
static size_t slot_of(uintptr_t b, size_t cap)
{
  return (size_t)(((uint64_t)(b / SLAB) * UINT64_C(0x9E3779B97F4A7C15)) >> 20) & (cap - 1);
}

/* Whether p lies in one of the slabs. */
static int in_slab(const hd_lalloc *a, const void *p)
{
  if (a->cap_bases == 0)
    return 0;
  uintptr_t b = (uintptr_t)p & ~(uintptr_t)(SLAB - 1);
  for (size_t i = slot_of(b, a->cap_bases);; i = (i + 1) & (a->cap_bases - 1)) {
    if (a->bases[i] == b)
      return 1;
    if (a->bases[i] == 0)
      return 0;
  }
}

/* Add slab base b to the set, growing it at half full; 0 or -1. */
static int add_base(hd_lalloc *a, uintptr_t b)
{
  if (2 * (a->n_bases + 1) > a->cap_bases) {
    size_t cap = a->cap_bases ? 2 * a->cap_bases : 64;
    uintptr_t *nb = calloc(cap, sizeof *nb);
    if (nb == NULL)
      return -1;
    for (size_t k = 0; k < a->cap_bases; k++)
      if (a->bases[k] != 0) {
        size_t i = slot_of(a->bases[k], cap);
        while (nb[i] != 0)
          i = (i + 1) & (cap - 1);
        nb[i] = a->bases[k];
      }
    free(a->bases);
    a->bases = nb, a->cap_bases = cap;
  }
  size_t i = slot_of(b, a->cap_bases);
  while (a->bases[i] != 0)
    i = (i + 1) & (a->cap_bases - 1);
  a->bases[i] = b;
  a->n_bases++;
  return 0;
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
    char *s = aligned_alloc(SLAB, SLAB);
    if (s == NULL)
      return NULL;
    if (add_base(a, (uintptr_t)s) != 0) {
      free(s);
      return NULL;
    }
    a->bump = s, a->end = s + SLAB;
  }
  p = a->bump;
  a->bump += bytes;
  return p;
}

/* Lua frees a block of `size` bytes: a slab's to its list, else to free. */
static void release(hd_lalloc *a, void *p, size_t size)
{
  if (size > MAX_SMALL || !in_slab(a, p)) {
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
  if (osize > MAX_SMALL || !in_slab(a, ptr)) {
    /* a block from malloc: realloc keeps it one (small or large) */
    return realloc(ptr, nsize);
  }
  if (nsize <= MAX_SMALL && class_of(osize) == class_of(nsize))
    return ptr;
  void *np = nsize <= MAX_SMALL ? obtain(a, class_of(nsize)) : malloc(nsize);
  if (np == NULL)
    /* Lua counts on a shrink succeeding: the slab block keeps its room
       (and goes to a list that room covers when it is freed) */
    return nsize < osize ? ptr : NULL;
  memcpy(np, ptr, osize < nsize ? osize : nsize);
  release(a, ptr, osize);
  return np;
}

hd_lalloc *hd_lalloc_install(lua_State *L)
{
#if defined(HD_ASAN)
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
  for (size_t k = 0; k < a->cap_bases; k++)
    free((void *)a->bases[k]);
  free(a->bases);
  free(a);
}
