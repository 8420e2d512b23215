/*
** src/numfmt.c: numbers as printf's %.Pg writes them (src/numfmt.h).
*/
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "numfmt.h"

/* The powers of ten a double holds exactly. */
static const double POW10[23] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
static const uint64_t IPOW10[16] = {1ULL,
                                    10ULL,
                                    100ULL,
                                    1000ULL,
                                    10000ULL,
                                    100000ULL,
                                    1000000ULL,
                                    10000000ULL,
                                    100000000ULL,
                                    1000000000ULL,
                                    10000000000ULL,
                                    100000000000ULL,
                                    1000000000000ULL,
                                    10000000000000ULL,
                                    100000000000000ULL,
                                    1000000000000000ULL};

/* x (positive, finite) rounded to prec significant digits: the digits as
   an integer *d in [10^(prec-1), 10^prec) and the decimal exponent of the
   first one.  x 10^k is one rounded product (or quotient) of x and an
   exact power of ten, within half its ulp of the true value, so its
   rounding to an integer is the true one unless its fraction is within
   an ulp of one half: then (and beyond 1e22) 0, for printf to decide. */
static int digits(double x, int prec, uint64_t *d, int *exp10)
{
  int e = (int)floor(log10(x));
  for (int tries = 0; tries < 3; tries++) {
    int k = prec - 1 - e;
    if (k > 22 || k < -22)
      return 0;
    double s = k >= 0 ? x * POW10[k] : x / POW10[-k];
    if (s < (double)IPOW10[prec - 1]) { /* log10 said one too many */
      e--;
      continue;
    }
    if (s >= (double)IPOW10[prec]) {
      e++;
      continue;
    }
    double whole = floor(s), f = s - whole;
    if (fabs(f - 0.5) <= nextafter(s, INFINITY) - s)
      return 0;
    uint64_t v = (uint64_t)whole + (f > 0.5);
    if (v == IPOW10[prec]) { /* 9.99... rounded up to 10.0 */
      v = IPOW10[prec - 1];
      e++;
    }
    *d = v;
    *exp10 = e;
    return 1;
  }
  return 0;
}

/* The decimal digits of an exponent (at least two, as %e writes them). */
static char *put_exponent(char *p, int x)
{
  *p++ = 'e';
  *p++ = x < 0 ? '-' : '+';
  unsigned a = (unsigned)(x < 0 ? -x : x);
  char t[8];
  int n = 0;
  do {
    t[n++] = (char)('0' + a % 10);
    a /= 10;
  } while (a > 0);
  if (n < 2)
    t[n++] = '0';
  while (n > 0)
    *p++ = t[--n];
  return p;
}

int hd_format_g(char *buf, size_t size, int prec, double x)
{
  if (prec == 0)
    prec = 1;
  if (prec < 1 || prec > 15 || !isfinite(x) || size < 32)
    return snprintf(buf, size, "%.*g", prec, x);
  char *p = buf;
  double a = x;
  if (signbit(x)) {
    *p++ = '-';
    a = -x;
  }
  if (a == 0) {
    *p++ = '0';
    *p = '\0';
    return (int)(p - buf);
  }
  uint64_t d;
  int e;
  if (!digits(a, prec, &d, &e))
    return snprintf(buf, size, "%.*g", prec, x);
  char dig[16];
  for (int i = prec - 1; i >= 0; i--) {
    dig[i] = (char)('0' + d % 10);
    d /= 10;
  }
  int nd = prec; /* the digits but trailing zeros (%g drops them) */
  while (nd > 1 && dig[nd - 1] == '0')
    nd--;
  if (e < -4 || e >= prec) { /* %e style */
    *p++ = dig[0];
    if (nd > 1) {
      *p++ = '.';
      memcpy(p, dig + 1, (size_t)nd - 1);
      p += nd - 1;
    }
    p = put_exponent(p, e);
  } else if (e >= 0) { /* %f style: e + 1 digits before the point */
    memcpy(p, dig, (size_t)e + 1);
    p += e + 1;
    if (nd > e + 1) {
      *p++ = '.';
      memcpy(p, dig + e + 1, (size_t)(nd - e - 1));
      p += nd - e - 1;
    }
  } else { /* 0.000ddd */
    *p++ = '0';
    *p++ = '.';
    for (int i = 0; i < -e - 1; i++)
      *p++ = '0';
    memcpy(p, dig, (size_t)nd);
    p += nd;
  }
  *p = '\0';
  return (int)(p - buf);
}
