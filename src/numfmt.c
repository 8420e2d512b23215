/*
** src/numfmt.c: numbers as printf's %.Pg writes them (src/numfmt.h).
*/
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "numfmt.h"

typedef unsigned __int128 u128;

/* 10^k, k = 0 .. 22 (beyond 10^19 in 128 bits). */
static u128 pow10_u128(int k)
{
  u128 v = 1;
  while (k-- > 0)
    v *= 10;
  return v;
}

static const uint64_t IPOW10[18] = {1ULL,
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
                                    1000000000000000ULL,
                                    10000000000000000ULL,
                                    100000000000000000ULL};

/* x (positive, finite) rounded to prec significant digits, exactly, as
   printf rounds (to nearest, a tie to even): the digits as an integer *d
   in [10^(prec-1), 10^prec) and the decimal exponent of the first one.
   x = m 2^q with m an integer of 53 bits; x 10^k is then an integer part
   and a remainder over a unit, both in 128-bit integers, exact while
   |k| <= 22 and x < 2^74: beyond that 0, for printf to do. */
static int digits(double x, int prec, uint64_t *d, int *exp10)
{
  int e2;
  double fr = frexp(x, &e2);
  uint64_t m = (uint64_t)ldexp(fr, 53);
  int q = e2 - 53;
  if (q > 74 - 53)
    return 0;
  int e = (int)floor(log10(x));
  for (int tries = 0; tries < 3; tries++) {
    int k = prec - 1 - e;
    if (k > 22 || k < -22)
      return 0;
    u128 n, rem, unit;
    if (k >= 0) { /* m 10^k 2^q: below 2^127 */
      u128 v = (u128)m * pow10_u128(k);
      if (q >= 0) {
        n = v << q;
        rem = 0;
        unit = 1;
      } else if (-q >= 127) {
        return 0;
      } else {
        unit = (u128)1 << -q;
        n = v >> -q;
        rem = v & (unit - 1);
      }
    } else if (q >= 0) { /* m 2^q / 10^j, m 2^q < 2^74 */
      u128 v = (u128)m << q;
      unit = pow10_u128(-k);
      n = v / unit;
      rem = v % unit;
    } else { /* m / (10^j 2^-q): the unit below 2^74 2^53 */
      unit = pow10_u128(-k) << -q;
      n = m / unit;
      rem = m % unit;
    }
    if (n < IPOW10[prec - 1]) { /* log10 said one too many */
      e--;
      continue;
    }
    if (n >= IPOW10[prec]) {
      e++;
      continue;
    }
    u128 twice = rem * 2;
    if (twice > unit || (twice == unit && (n & 1) != 0))
      n++;
    if (n == IPOW10[prec]) { /* 9.99... rounded up to 10.0 */
      n = IPOW10[prec - 1];
      e++;
    }
    *d = (uint64_t)n;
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
  if (prec < 1 || prec > 17 || !isfinite(x) || size < 32)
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
  char dig[18];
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
