/*
** src/numfmt.h: numbers as text, the same bytes as printf's %.Pg, faster
** (internal).
**
** The outputs write hundreds of thousands of numbers (%.10g in CSV and
** gnuplot data, %.7g in the report's charts, %.12g in results' index
** keys, %.17g in the resume journal).  hd_format_g finds the P
** significant digits exactly in 128-bit integers (the double's 53-bit
** integer times a power of ten and of two) and hands what is out of that
** range (a power of ten beyond 1e22, numbers of 2^74 and more, P > 17,
** NaN or an infinity) to snprintf; tests/unit/numfmt.c compares it with
** snprintf.
*/
#ifndef HD_NUMFMT_H
#define HD_NUMFMT_H

#include <stddef.h>

/* The text of snprintf(buf, size, "%.*g", prec, x) into buf (size >= 32);
   returns its length. */
int hd_format_g(char *buf, size_t size, int prec, double x);

#endif
