/*
** tools/fuzz/fuzz_envelope.c: libFuzzer on the C road core without Lua:
** the bytes become a contiguous profile of up to eight pieces (lines,
** upper arcs, sines, cubics, with parameters in physical ranges) and a
** tyre radius; the exact dilation and the envelope builder must return
** finite values with a stated error bound, so must the enveloping
** inputs' builders (tandem cams and footprint, include/humpdyn/tandem.h)
** or refuse cleanly, and the thesis profile builder must accept or refuse
** its arguments cleanly.
*/
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "humpdyn/envelope.h"
#include "humpdyn/road.h"
#include "humpdyn/tandem.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

typedef struct reader {
  const uint8_t *p;
  size_t n;
} reader;

/* The next byte as a number in [lo, hi] (zero bytes once the input ends). */
static double next(reader *r, double lo, double hi)
{
  unsigned v = 0;
  if (r->n > 0) {
    v = *r->p++;
    r->n--;
  }
  return lo + (hi - lo) * (double)v / 255.0;
}

/* A broken promise of the API: say which, then abort (the fuzzer keeps
   the input). */
#define check(cond)                                                              \
  do {                                                                           \
    if (!(cond)) {                                                               \
      fprintf(stderr, "fuzz_envelope.c:%d: check failed: %s\n", __LINE__, #cond); \
      abort();                                                                   \
    }                                                                            \
  } while (0)

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  reader r = {data, size};
  hd_profile pr, env;
  hd_profile_init(&pr);
  hd_profile_init(&env);
  double R = next(&r, 0.05, 0.6);
  int npieces = 1 + (int)next(&r, 0, 7.99);
  double s = next(&r, 0, 2);
  double z = 0;
  for (int k = 0; k < npieces; k++) {
    hd_piece p;
    memset(&p, 0, sizeof p);
    int kind = (int)next(&r, 0, 3.99);
    double len = next(&r, 1e-4, 2);
    p.s0 = s;
    p.s1 = s + len;
    p.kind = kind;
    switch (kind) {
    case HD_PIECE_LINE:
      p.c[0] = z;
      p.c[1] = next(&r, -1, 1);
      z += p.c[1] * len;
      break;
    case HD_PIECE_ARC: { /* an upper arc through (s0, z) spanning the piece */
      double rho = len / 2 + next(&r, 0, 1);
      p.c[0] = s + len / 2;
      p.c[2] = rho;
      p.c[1] = z - sqrt(rho * rho - (len / 2) * (len / 2));
      p.c[3] = 1;
      break;
    }
    case HD_PIECE_SINE:
      p.c[0] = next(&r, -0.2, 0.2);
      p.c[1] = next(&r, 0.1, 20);
      p.c[2] = z;
      p.c[3] = 0;
      z = p.c[0] * sin(p.c[1] * len) + z;
      break;
    default:
      p.c[0] = z;
      p.c[1] = next(&r, -2, 2);
      p.c[2] = z + next(&r, -0.2, 0.2);
      p.c[3] = next(&r, -2, 2);
      z = p.c[2];
      break;
    }
    check(hd_profile_push(&pr, &p) == 0);
    s += len;
  }
  for (int k = 0; k <= 64; k++) {
    double q = pr.pieces[0].s0 - R + (s - pr.pieces[0].s0 + 2 * R) * k / 64.0, slope, contact;
    double e = hd_dilation_at(&pr, R, q, &slope, &contact);
#ifdef FUZZ_DEBUG
    if (!(isfinite(e) && isfinite(slope))) {
      fprintf(stderr, "R=%.17g s=%.17g e=%g slope=%g contact=%g\n", R, q, e, slope, contact);
      for (size_t i = 0; i < pr.n; i++)
        fprintf(stderr, "piece %zu: [%.17g, %.17g] kind %d c = %.17g %.17g %.17g %.17g\n", i, pr.pieces[i].s0,
                pr.pieces[i].s1, pr.pieces[i].kind, pr.pieces[i].c[0], pr.pieces[i].c[1], pr.pieces[i].c[2], pr.pieces[i].c[3]);
    }
#endif
    /* the slope is infinite only at the disc's side (envelope.h) */
    check(isfinite(e) && (isfinite(slope) || fabs(fabs(q - contact) - R) <= 1e-9 * R));
  }
  double err = -1;
  if (hd_envelope_build(&pr, R, 1e-6, &env, &err) == 0) {
    check(err >= 0 && isfinite(err));
    for (size_t k = 0; k + 1 < env.n; k++)
      check(env.pieces[k].s1 == env.pieces[k + 1].s0);
    for (int k = 0; k <= 64; k++) {
      double zz, dz, ddz;
      hd_profile_eval(&env, pr.pieces[0].s0 - R + (s - pr.pieces[0].s0 + 2 * R) * k / 64.0, &zz, &dz, &ddz);
      check(isfinite(zz) && isfinite(dz));
    }
  }
  hd_profile_free(&env);
  /* the enveloping inputs over the same surface */
  hd_cam cam = {next(&r, 0.05, 0.8), next(&r, 0.02, 0.6), next(&r, 1.0, 4.0), next(&r, 0.0, 0.3), 1 + (int)next(&r, 0, 3.99)};
  if (cam.n > 1 && cam.ls <= 0)
    cam.ls = 0.1;
  hd_profile th, tsl, fp;
  hd_status st = hd_tandem_build(&pr, &cam, 1e-7, &th, &tsl, &err);
  check(st == HD_OK || st == HD_EDISCONT || st == HD_EMAXITER);
  if (st == HD_OK) {
    check(err >= 0 && isfinite(err) && (cam.n == 1 ? tsl.n == 0 : tsl.n == th.n));
    for (size_t k = 0; k + 1 < th.n; k++)
      check(th.pieces[k].s1 == th.pieces[k + 1].s0);
    for (int k = 0; k <= 32; k++) {
      double zz, dz, ddz, q = pr.pieces[0].s0 + (s - pr.pieces[0].s0) * k / 32.0, out[4];
      hd_profile_eval(&th, q, &zz, &dz, &ddz);
      hd_tandem_at(&pr, &cam, q, out);
      check(isfinite(zz) && isfinite(dz) && isfinite(out[0]));
    }
  }
  hd_profile_free(&th);
  hd_profile_free(&tsl);
  double L = next(&r, 0.01, 0.4);
  st = hd_footprint_build(&pr, L, 1e-7, &fp, &err);
  check(st == HD_OK || st == HD_EMAXITER);
  if (st == HD_OK)
    for (int k = 0; k <= 32; k++) {
      double zz, dz, ddz;
      hd_profile_eval(&fp, pr.pieces[0].s0 + (s - pr.pieces[0].s0) * k / 32.0, &zz, &dz, &ddz);
      check(isfinite(zz) && isfinite(dz));
    }
  hd_profile_free(&fp);
  hd_profile tp;
  hd_profile_init(&tp);
  int n = (int)next(&r, -1, 20);
  double rr = next(&r, -0.01, 0.2), RR = next(&r, -0.01, 0.6), S = next(&r, -0.1, 3);
  if (hd_profile_thesis_circular(&tp, n, rr, RR, S) == 0) {
    check(n >= 1 && rr > 0 && RR > 0 && S >= 0);
    for (size_t k = 0; k < tp.n; k++) {
      double zz, dz, ddz;
      hd_piece_eval(&tp.pieces[k], 0.5 * (tp.pieces[k].s0 + tp.pieces[k].s1), &zz, &dz, &ddz);
      check(isfinite(zz));
    }
  }
  hd_profile_free(&tp);
  hd_profile_free(&pr);
  return 0;
}
