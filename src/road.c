/*
** src/road.c: wheel-input profiles (include/humpdyn/road.h).
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"
#include "humpdyn/road.h"
#include "piece.h"

void hd_piece_eval(const hd_piece *p, double s, double *z, double *dz, double *ddz)
{
  hd_piece_formula(p, s, z, dz, ddz);
}

void hd_profile_init(hd_profile *pr)
{
  pr->n = pr->cap = 0;
  pr->pieces = NULL;
  pr->soft = 0;
}

int hd_profile_soft_join(const hd_profile *pr, size_t k)
{
  if (!pr->soft || k == 0 || k >= pr->n)
    return 0;
  const hd_piece *a = &pr->pieces[k - 1], *b = &pr->pieces[k];
  return a->kind == HD_PIECE_CUBIC && b->kind == HD_PIECE_CUBIC && a->c[2] == b->c[0] && a->c[3] == b->c[1];
}

void hd_profile_free(hd_profile *pr)
{
  free(pr->pieces);
  hd_profile_init(pr);
}

/* A cubic's polynomial in x = s - s0 from its Hermite data (value and
   slope at both ends): the same cubic, in the form the simulator reads
   (src/piece.h's hd_piece_read). */
static void cubic_polynomial(hd_piece *p)
{
  double h = p->s1 - p->s0, z0 = p->c[0], d0 = p->c[1], z1 = p->c[2], d1 = p->c[3];
  double q = (z1 - z0) / h;
  p->m[0] = z0;
  p->m[1] = d0;
  p->m[2] = (3.0 * q - 2.0 * d0 - d1) / h;
  p->m[3] = (d0 + d1 - 2.0 * q) / (h * h);
}

hd_status hd_profile_push(hd_profile *pr, const hd_piece *p)
{
  hd_piece *np = hd_grow(pr->pieces, &pr->cap, pr->n + 1, sizeof *np);
  if (np == NULL)
    return HD_ENOMEM;
  pr->pieces = np;
  np = &pr->pieces[pr->n++];
  *np = *p;
  memset(np->m, 0, sizeof np->m);
  if (np->kind == HD_PIECE_CUBIC && np->s1 > np->s0)
    cubic_polynomial(np);
  return HD_OK;
}

/* Moving a piece moves its formula's origin too: the centre of an arc is
   a position (c0); the other kinds are relative to s0 already. */
void hd_profile_shift(hd_profile *pr, double d)
{
  for (size_t k = 0; k < pr->n; k++) {
    hd_piece *p = &pr->pieces[k];
    p->s0 += d;
    p->s1 += d;
    if (p->kind == HD_PIECE_ARC)
      p->c[0] += d;
  }
}

long hd_profile_find(const hd_profile *pr, double s)
{
  size_t lo, hi;
  if (pr->n == 0 || s < pr->pieces[0].s0 || s > pr->pieces[pr->n - 1].s1)
    return -1;
  if (s <= pr->pieces[0].s1)
    return 0;
  /* first k >= 1 with s <= s1 of piece k */
  lo = 1;
  hi = pr->n - 1;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    if (s <= pr->pieces[mid].s1)
      hi = mid;
    else
      lo = mid + 1;
  }
  return (long)lo;
}

void hd_profile_eval(const hd_profile *pr, double s, double *z, double *dz, double *ddz)
{
  long k = hd_profile_find(pr, s);
  if (k < 0) {
    *z = *dz = *ddz = 0.0;
    return;
  }
  hd_piece_eval(&pr->pieces[k], s, z, dz, ddz);
}

double hd_critical_spacing(double r, double R)
{
  double th = asin(R / (R + r));
  return 2.0 * (R + r) * cos(th) - 2.0 * r;
}

/* One cap of the hump circle (centre at road level) from the contact point
   at horizontal offset -x_in to +x_out, starting at s. */
static hd_status push_cap(hd_profile *pr, double s, double r, double x_in, double x_out)
{
  hd_piece p;
  p.s0 = s;
  p.s1 = s + x_in + x_out;
  p.kind = HD_PIECE_ARC;
  p.c[0] = s + x_in;
  p.c[1] = 0.0;
  p.c[2] = r;
  p.c[3] = 1.0;
  return hd_profile_push(pr, &p);
}

static hd_status push_flat(hd_profile *pr, double s0, double s1)
{
  hd_piece p;
  p.s0 = s0;
  p.s1 = s1;
  p.kind = HD_PIECE_LINE;
  p.c[0] = p.c[1] = p.c[2] = p.c[3] = 0.0;
  return hd_profile_push(pr, &p);
}

/* The pieces of hd_profile_thesis_circular; on failure the caller frees. */
static hd_status thesis_circular(hd_profile *pr, int n, double r, double R, double S)
{
  double th = asin(R / (R + r));
  double x_star = r * cos(th);
  double S_cr = hd_critical_spacing(r, R);
  double s = 0.0;
  if (n == 1 || S >= S_cr) {
    /* Appendix C: caps of length 2 x*, flats of length S - S_cr */
    for (int k = 0; k < n; k++) {
      if (k > 0 && S > S_cr) {
        if (push_flat(pr, s, s + (S - S_cr)) != HD_OK)
          return HD_ENOMEM;
        s += S - S_cr;
      }
      if (push_cap(pr, s, r, x_star, x_star) != HD_OK)
        return HD_ENOMEM;
      s += 2.0 * x_star;
    }
    return HD_OK;
  }
  /* S < S_cr: inner edges at Appendix A's theta_2, no flats */
  {
    double th2 = acos((S / 2.0 + r) / (R + r));
    double x2 = r * cos(th2);
    for (int k = 0; k < n; k++) {
      double x_in = k == 0 ? x_star : x2;
      double x_out = k == n - 1 ? x_star : x2;
      if (push_cap(pr, s, r, x_in, x_out) != HD_OK)
        return HD_ENOMEM;
      s += x_in + x_out;
    }
  }
  return HD_OK;
}

/* The caps are placed by a running sum, and a piece's end s + x_in + x_out
   may differ in the last bit from the next start s + (x_in + x_out): each
   piece then starts exactly where the previous one ends (the profile's
   invariant, road.h). */
hd_status hd_profile_thesis_circular(hd_profile *pr, int n, double r, double R, double S)
{
  hd_profile_init(pr);
  if (n < 1 || !(r > 0.0) || !(R > 0.0) || !(S >= 0.0))
    return HD_EINPUT;
  if (thesis_circular(pr, n, r, R, S) != HD_OK) { /* out of memory: nothing half-built is left */
    hd_profile_free(pr);
    return HD_ENOMEM;
  }
  for (size_t k = 1; k < pr->n; k++)
    pr->pieces[k].s0 = pr->pieces[k - 1].s1;
  return HD_OK;
}

void hd_road_init(hd_road *r)
{
  memset(r, 0, sizeof *r);
  for (int k = 0; k < 2; k++) {
    hd_profile_init(&r->track[k]);
    hd_profile_init(&r->slope[k]);
  }
}

void hd_road_free(hd_road *r)
{
  for (int k = 0; k < 2; k++) {
    hd_profile_free(&r->track[k]);
    hd_profile_free(&r->slope[k]);
  }
  for (size_t j = 0; j < r->n_inputs; j++) {
    hd_profile_free(&r->inputs[j]);
    if (r->input_slopes != NULL)
      hd_profile_free(&r->input_slopes[j]);
  }
  free(r->inputs);
  free(r->input_slopes);
  r->inputs = NULL;
  r->input_slopes = NULL;
  r->n_inputs = 0;
}

/* The profiles of a road: its two tracks, then its per-input profiles. */
static size_t road_profiles(const hd_road *r) { return 2 + r->n_inputs; }

static const hd_profile *road_profile(const hd_road *r, size_t k)
{
  return k < 2 ? &r->track[k] : &r->inputs[k - 2];
}

/* The origin is the earliest onset of the two tracks (0 for a flat road),
   and both move by it, so t = 0 is when the first wheel input leaves 0. */
double hd_road_align(hd_road *r)
{
  double origin = HUGE_VAL;
  for (size_t k = 0; k < road_profiles(r); k++) {
    const hd_profile *pr = road_profile(r, k);
    if (pr->n > 0 && pr->pieces[0].s0 < origin)
      origin = pr->pieces[0].s0;
  }
  if (origin == HUGE_VAL)
    origin = 0.0;
  for (int k = 0; k < 2; k++) {
    hd_profile_shift(&r->track[k], -origin);
    hd_profile_shift(&r->slope[k], -origin);
  }
  for (size_t j = 0; j < r->n_inputs; j++) {
    hd_profile_shift(&r->inputs[j], -origin);
    if (r->input_slopes != NULL)
      hd_profile_shift(&r->input_slopes[j], -origin);
  }
  r->x_origin = origin;
  return origin;
}

double hd_road_length(const hd_road *r)
{
  double len = 0.0;
  for (size_t k = 0; k < road_profiles(r); k++) {
    const hd_profile *pr = road_profile(r, k);
    if (pr->n > 0 && pr->pieces[pr->n - 1].s1 > len)
      len = pr->pieces[pr->n - 1].s1;
  }
  return len;
}

void hd_road_slope(const hd_road *r, int k, double s, double *slope, double *dslope)
{
  double z, dz, ddz;
  if (r->slope[k].n > 0) {
    hd_profile_eval(&r->slope[k], s, slope, dslope, &ddz);
    return;
  }
  hd_profile_eval(&r->track[k], s, &z, &dz, &ddz);
  *slope = dz;
  *dslope = ddz;
}
