/*
** src/grow.h: the one growable array of the C core (internal).
**
**   hd_piece *np = hd_grow(pr->pieces, &pr->cap, pr->n + 1, sizeof *np);
**   if (np == NULL) return HD_ENOMEM;   (the old array is still valid)
**   pr->pieces = np;
*/
#ifndef HD_GROW_H
#define HD_GROW_H

#include <stddef.h>

/* Make room for at least `need` elements of `size` bytes in array a of
   *cap elements: returns a (unchanged) when it is large enough, else the
   array reallocated to twice its capacity or more (at least 16) with *cap
   updated, or NULL when out of memory or the size overflows (a and *cap
   unchanged then). */
void *hd_grow(void *a, size_t *cap, size_t need, size_t size);

/* hd_grow for an array whose contents are not kept (a case's result
   arrays, rewritten whole): a larger one is a new block, the old one
   freed, so nothing is copied; on failure NULL, a and *cap unchanged. */
void *hd_grow_fresh(void *a, size_t *cap, size_t need, size_t size);

#endif
