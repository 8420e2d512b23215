/*
** src/recordtext.h: the text of hd.record's data grammar in plain C
** (internal): a growable buffer and the writers of its numbers, strings
** and keys, for the Lua encoder (src/lrecord.c) and for a case's result
** written as its record by the worker thread that ran it (src/lrun.c),
** so that the two write the same bytes by the same rules:
**   an integer by its digits, a float by %.17g with ".0" where it would
**   look integral, NaN and the infinities as 0/0, 1/0, -1/0; a string in
**   double quotes with \ddd escapes for control, non-ASCII, quote and
**   backslash bytes; a key bare where it is a Lua name that is not a
**   reserved word, else ["..."].
*/
#ifndef HD_RECORDTEXT_H
#define HD_RECORDTEXT_H

#include <stddef.h>

typedef struct hd_rtext {
  char *p;      /* the text (not terminated) */
  size_t n, cap;
  int failed;   /* out of memory: the text is incomplete */
} hd_rtext;

void hd_rtext_init(hd_rtext *t);
void hd_rtext_free(hd_rtext *t);
void hd_rtext_add(hd_rtext *t, const char *s, size_t n);
/* Room for n more bytes at once (out of memory: failed). */
void hd_rtext_reserve(hd_rtext *t, size_t n);
void hd_rtext_char(hd_rtext *t, char c);
void hd_rtext_integer(hd_rtext *t, long long v);
void hd_rtext_float(hd_rtext *t, double x);
void hd_rtext_string(hd_rtext *t, const char *s, size_t n);
/* A string key and its '=': bare (a name, not a reserved word) or ["..."]. */
void hd_rtext_key(hd_rtext *t, const char *s, size_t n);

#endif
