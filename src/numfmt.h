/*
** src/numfmt.h: numbers as text, the same bytes as printf's %.Pg, faster
** (internal).
**
** The outputs write hundreds of thousands of numbers (%.10g in CSV and
** gnuplot data, %.7g in the report's charts, %.12g in results' index
** keys).  hd_format_g finds the P significant digits with one scaling by
** an exact power of ten and an integer rounding, and hands every case it
** cannot decide exactly (a rounding within the scaling's error of a tie,
** a power of ten beyond 1e22, P > 15, NaN or an infinity) to snprintf;
** tests/unit/numfmt.c compares it with snprintf.
*/
#ifndef HD_NUMFMT_H
#define HD_NUMFMT_H

#include <stddef.h>

/* The text of snprintf(buf, size, "%.*g", prec, x) into buf (size >= 32);
   returns its length. */
int hd_format_g(char *buf, size_t size, int prec, double x);

#endif
