/*
** tests/unit/numfmt.c: hd_format_g (src/numfmt.h) writes the bytes
** snprintf's %.Pg writes, for every precision the outputs use and more:
** random bit patterns over the whole range, numbers of a few digits (the
** speeds, heights and gaps of a study), integers past 2^53, exact ties
** (0.125, 12345678905) and the doubles on either side of them, random
** doubles of the range it decides alone, the neighbours of every power
** of ten, negative zero, subnormals, infinities and NaN.
*/
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "numfmt.h"
#include "tap.h"

static uint64_t rng = 88172645463325252ULL;
static uint64_t next_u64(void)
{
  rng ^= rng << 13;
  rng ^= rng >> 7;
  rng ^= rng << 17;
  return rng;
}

static long checked, wrong;
static char first_wrong[256];

static void check(double x, int prec)
{
  char want[64], got[64];
  snprintf(want, sizeof want, "%.*g", prec, x);
  int n = hd_format_g(got, sizeof got, prec, x);
  checked++;
  if (strcmp(want, got) != 0 || n != (int)strlen(want)) {
    if (wrong++ == 0)
      snprintf(first_wrong, sizeof first_wrong, "%%.%dg of %a: printf \"%s\", hd_format_g \"%s\"", prec, x, want, got);
  }
}

/* x and its neighbours, at every precision 1 .. 17 */
static void around(double x)
{
  double y[5] = {x, nextafter(x, INFINITY), nextafter(x, -INFINITY), -x, nextafter(nextafter(x, INFINITY), INFINITY)};
  for (int p = 1; p <= 17; p++)
    for (int i = 0; i < 5; i++)
      check(y[i], p);
}

int main(void)
{
  static const int precs[] = {7, 10, 12, 17, 15, 16};
  for (int i = 0; i < 600000; i++) { /* any bits */
    uint64_t b = next_u64();
    double x;
    memcpy(&x, &b, sizeof x);
    check(x, precs[i % 6]);
  }
  tap_ok(wrong == 0, "random doubles of every exponent: as printf (%ld checked) %s", checked, first_wrong);
  long before = wrong;
  for (int i = 0; i < 600000; i++) { /* random doubles from 1e-22 to 2^80, where no printf is asked */
    double x = ldexp((double)(next_u64() >> 11), (int)(next_u64() % 150) - 126);
    check(x, precs[i % 6]);
  }
  tap_ok(wrong == before, "random doubles of the exact range: as printf %s", first_wrong);
  before = wrong;
  for (int i = 0; i < 400000; i++) { /* values of a few digits, and their arithmetic */
    double x = (double)(next_u64() % 200001) / pow(10.0, (double)(next_u64() % 7));
    check(x, precs[i % 6]);
    check(x * 3.6, precs[i % 6]);
    check(x / 3.6, precs[i % 6]);
    check(0.1 * (double)(i % 1000) + 0.2, precs[i % 6]);
  }
  tap_ok(wrong == before, "numbers of a few digits and their products: as printf %s", first_wrong);
  before = wrong;
  for (int k = -30; k <= 30; k++)
    around(pow(10.0, k));
  for (int i = 1; i < 2000; i++) {
    around((double)i + 0.5);                      /* ties */
    around((double)i * 0.125);                    /* dyadic ties at two and three digits */
    around(12345678905.0 + 10.0 * i);             /* integer ties at ten digits */
    around(ldexp(1.0, i % 1100 - 550));           /* powers of two */
    around(9.99999999995 * pow(10.0, i % 40 - 20)); /* rounding up to the next power of ten */
  }
  tap_ok(wrong == before, "ties, powers of ten and two, and their neighbours at precisions 1-17: as printf %s", first_wrong);
  before = wrong;
  double specials[] = {0.0, -0.0, 5e-324, -5e-324, 2.2250738585072014e-308, 1.7976931348623157e308, INFINITY, -INFINITY,
                       NAN, 9007199254740993.0, 123456789012.0, 1e21, 1e15, 999999999999999.0};
  for (size_t i = 0; i < sizeof specials / sizeof *specials; i++)
    for (int p = 0; p <= 20; p++)
      check(specials[i], p);
  tap_ok(wrong == before, "zeros, subnormals, the extremes, infinities and NaN at precisions 0-20: as printf %s", first_wrong);
  return tap_done();
}
