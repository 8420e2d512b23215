/*
** src/recordtext.c: hd.record's data grammar as text (src/recordtext.h).
*/
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numfmt.h"
#include "recordtext.h"

void hd_rtext_init(hd_rtext *t)
{
  memset(t, 0, sizeof *t);
}

void hd_rtext_free(hd_rtext *t)
{
  free(t->p);
  hd_rtext_init(t);
}

void hd_rtext_reserve(hd_rtext *t, size_t n)
{
  if (t->failed || t->n + n <= t->cap)
    return;
  size_t cap = t->cap ? t->cap : 256;
  while (cap < t->n + n)
    cap *= 2;
  char *p = realloc(t->p, cap);
  if (p == NULL) {
    t->failed = 1;
    return;
  }
  t->p = p;
  t->cap = cap;
}

/* Append n bytes, doubling the room as needed (out of memory: failed). */
void hd_rtext_add(hd_rtext *t, const char *s, size_t n)
{
  hd_rtext_reserve(t, n);
  if (t->failed)
    return;
  memcpy(t->p + t->n, s, n);
  t->n += n;
}

void hd_rtext_char(hd_rtext *t, char c)
{
  hd_rtext_add(t, &c, 1);
}

void hd_rtext_integer(hd_rtext *t, long long v)
{
  char buf[32];
  int n = snprintf(buf, sizeof buf, "%lld", v);
  hd_rtext_add(t, buf, (size_t)n);
}

void hd_rtext_float(hd_rtext *t, double x)
{
  char buf[64];
  if (x != x)
    strcpy(buf, "0/0");
  else if (x > 1.7976931348623157e308)
    strcpy(buf, "1/0");
  else if (x < -1.7976931348623157e308)
    strcpy(buf, "-1/0");
  else {
    hd_format_g(buf, sizeof buf - 2, 17, x); /* %.17g */
    if (strpbrk(buf, ".en") == NULL)
      strcat(buf, ".0"); /* a float stays a float */
  }
  hd_rtext_add(t, buf, strlen(buf));
}

/* Runs of plain bytes are copied at once. */
void hd_rtext_string(hd_rtext *t, const char *s, size_t n)
{
  hd_rtext_char(t, '"');
  size_t run = 0;
  for (size_t i = 0; i < n; i++) {
    unsigned char c = (unsigned char)s[i];
    if (c < 0x20 || c >= 0x7f || c == '"' || c == '\\') {
      hd_rtext_add(t, s + i - run, run);
      run = 0;
      char e[8];
      snprintf(e, sizeof e, "\\%03u", c);
      hd_rtext_add(t, e, 4);
    } else {
      run++;
    }
  }
  hd_rtext_add(t, s + n - run, run);
  hd_rtext_char(t, '"');
}

/* A table key that may be written bare: a Lua name that is not a
   reserved word. */
static int is_name(const char *s, size_t n)
{
  if (n == 0 || !((s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z') || s[0] == '_'))
    return 0;
  for (size_t i = 1; i < n; i++)
    if (!((s[i] >= 'a' && s[i] <= 'z') || (s[i] >= 'A' && s[i] <= 'Z') || (s[i] >= '0' && s[i] <= '9') || s[i] == '_'))
      return 0;
  static const struct {
    const char *word;
    size_t n;
  } reserved[] = {{"and", 3},   {"break", 5}, {"do", 2},       {"else", 4}, {"elseif", 6}, {"end", 3},
                  {"false", 5}, {"for", 3},   {"function", 8}, {"goto", 4}, {"if", 2},     {"in", 2},
                  {"local", 5}, {"nil", 3},   {"not", 3},      {"or", 2},   {"repeat", 6}, {"return", 6},
                  {"then", 4},  {"true", 4},  {"until", 5},    {"while", 5}};
  if (n > 8)
    return 1; /* longer than every reserved word */
  for (size_t i = 0; i < sizeof reserved / sizeof *reserved; i++)
    if (reserved[i].n == n && memcmp(reserved[i].word, s, n) == 0)
      return 0;
  return 1;
}

void hd_rtext_key(hd_rtext *t, const char *s, size_t n)
{
  if (is_name(s, n)) {
    hd_rtext_add(t, s, n);
  } else {
    hd_rtext_char(t, '[');
    hd_rtext_string(t, s, n);
    hd_rtext_char(t, ']');
  }
  hd_rtext_char(t, '=');
}
