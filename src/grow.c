/*
** src/grow.c: the growable array (src/grow.h).
*/
#include <stdint.h>
#include <stdlib.h>

#include "grow.h"

/* The capacity hd_grow and hd_grow_fresh move to, 0 when it overflows. */
static size_t grown(size_t cap, size_t need, size_t size)
{
  size_t n = cap > 0 ? cap : 16;
  while (n < need) {
    if (n > SIZE_MAX / 2)
      return 0;
    n *= 2;
  }
  if (size > 0 && n > SIZE_MAX / size)
    return 0;
  return n;
}

void *hd_grow(void *a, size_t *cap, size_t need, size_t size)
{
  if (need <= *cap && a != NULL)
    return a;
  size_t n = grown(*cap, need, size);
  if (n == 0)
    return NULL;
  void *b = realloc(a, n * size);
  if (b == NULL)
    return NULL;
  *cap = n;
  return b;
}

void *hd_grow_fresh(void *a, size_t *cap, size_t need, size_t size)
{
  if (need <= *cap && a != NULL)
    return a;
  size_t n = grown(*cap, need, size);
  void *b = n > 0 ? malloc(n * size) : NULL;
  if (b == NULL)
    return NULL;
  free(a);
  *cap = n;
  return b;
}
