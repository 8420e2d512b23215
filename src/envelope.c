/*
** src/envelope.c: the rigid-tyre envelope (include/humpdyn/envelope.h).
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"
#include "humpdyn/envelope.h"
#include "maxsearch.h"

typedef struct best {
  double g; /* z(t) + sqrt(R^2 - (t - s)^2) */
  double t; /* where */
} best;

static double disc(double R, double t, double s)
{
  double d = t - s, q = R * R - d * d;
  return q > 0.0 ? sqrt(q) : 0.0;
}

static void consider(best *b, double g, double t)
{
  if (g > b->g) {
    b->g = g;
    b->t = t;
  }
}

/* g at t for piece p (z by the piece's own formula) */
static double g_at(const hd_piece *p, double R, double s, double t)
{
  double z, dz, ddz;
  hd_piece_eval(p, t, &z, &dz, &ddz);
  return z + disc(R, t, s);
}

/* g of one piece and disc centre for hd_max_sampled */
typedef struct env_point {
  const hd_piece *p;
  double R, s;
} env_point;

static double env_g(double t, const void *ctx)
{
  const env_point *e = ctx;
  return g_at(e->p, e->R, e->s, t);
}

/* The maximum of g over [a, b] for a piece: closed form where g is
   concave (lines, upper arcs), else samples refined by golden section. */
static void piece_max(const hd_piece *p, double R, double s, double a, double b, best *out)
{
  if (b < a)
    return;
  consider(out, g_at(p, R, s, a), a);
  consider(out, g_at(p, R, s, b), b);
  if (p->kind == HD_PIECE_LINE) {
    double m = p->c[1];
    double t = s + R * m / sqrt(1.0 + m * m); /* z' = (t - s)/sqrt(R^2 - (t - s)^2) */
    if (t > a && t < b)
      consider(out, g_at(p, R, s, t), t);
    return;
  }
  if (p->kind == HD_PIECE_ARC && p->c[3] > 0.0) {
    double c = p->c[0], rho = p->c[2];
    double t = c + rho * (s - c) / (rho + R); /* on the line of centres */
    if (t > a && t < b)
      consider(out, g_at(p, R, s, t), t);
    return;
  }
  env_point ctx = {p, R, s};
  double g[3], t[3];
  hd_max_sampled(env_g, &ctx, a, b, g, t);
  for (int k = 0; k < 3; k++)
    consider(out, g[k], t[k]);
}

double hd_dilation_at(const hd_profile *surf, double R, double s, double *slope, double *contact)
{
  best b = {-HUGE_VAL, s};
  double lo = s - R, hi = s + R;
  double first = surf->n > 0 ? surf->pieces[0].s0 : HUGE_VAL;
  double last = surf->n > 0 ? surf->pieces[surf->n - 1].s1 : -HUGE_VAL;
  /* the flat road before and after the surface */
  if (lo < first) {
    double t = fmin(s, first);
    consider(&b, disc(R, t, s), t);
  }
  if (hi > last) {
    double t = fmax(s, last);
    consider(&b, disc(R, t, s), t);
  }
  /* the first piece that reaches lo: pieces are sorted, so bisect (a
     measured profile has thousands of pieces and the disc spans a few) */
  size_t k0 = 0, k1 = surf->n;
  while (k0 < k1) {
    size_t mid = k0 + (k1 - k0) / 2;
    if (surf->pieces[mid].s1 < lo)
      k0 = mid + 1;
    else
      k1 = mid;
  }
  for (size_t k = k0; k < surf->n; k++) {
    const hd_piece *p = &surf->pieces[k];
    if (p->s0 > hi)
      break;
    piece_max(p, R, s, fmax(p->s0, lo), fmin(p->s1, hi), &b);
  }
  double d = b.t - s;
  if (slope != NULL) {
    double q = R * R - d * d;
    *slope = q > 0.0 ? d / sqrt(q) : (d > 0 ? HUGE_VAL : -HUGE_VAL);
  }
  if (contact != NULL)
    *contact = b.t;
  return b.g - R;
}

/* ------------------------------------------------------------ building */

typedef struct node {
  double s, e, d; /* position, value, slope (the right-hand slope at a kink) */
  double dl;      /* slope from the left (differs from d at a kink) */
  double t;       /* contact point */
} node;

typedef struct nodes {
  node *a;
  size_t n, cap;
} nodes;

static hd_status push(nodes *ns, node x)
{
  node *na = hd_grow(ns->a, &ns->cap, ns->n + 1, sizeof *na);
  if (na == NULL)
    return HD_ENOMEM;
  ns->a = na;
  ns->a[ns->n++] = x;
  return HD_OK;
}

static int compare_doubles(const void *pa, const void *pb)
{
  double a = *(const double *)pa, b = *(const double *)pb;
  return (a > b) - (a < b);
}

static node make_node(const hd_profile *surf, double R, double s)
{
  node x;
  x.s = s;
  x.e = hd_dilation_at(surf, R, s, &x.d, &x.t);
  x.dl = x.d;
  return x;
}

static double hermite(const node *a, const node *b, double s)
{
  double h = b->s - a->s, u = (s - a->s) / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * a->e + (u3 - 2 * u2 + u) * h * a->d + (-2 * u3 + 3 * u2) * b->e +
         (u3 - u2) * h * b->dl;
}

/* The contact jumps between a and b: a concave kink; find it. */
static int is_jump(const node *a, const node *b)
{
  return fabs(b->t - a->t) > 4.0 * (b->s - a->s) + 1e-12;
}

/* Bisect to the kink of the envelope between a and b (where the tyre's
   contact jumps from one piece to the next): the node there, with the
   slope on its left kept as dl. */
static node locate_kink(const hd_profile *surf, double R, node a, node b)
{
  for (int it = 0; it < 200 && b.s - a.s > 1e-13; it++) {
    node m = make_node(surf, R, 0.5 * (a.s + b.s));
    if (fabs(m.t - a.t) <= fabs(b.t - m.t))
      a = m;
    else
      b = m;
  }
  /* the kink: the value is continuous, the slope jumps from a's to b's */
  node k = b;
  k.dl = a.d;
  return k;
}

/* Refine [a, b] until the Hermite cubic matches e at three interior
   points; append the nodes after a. */
static hd_status refine(const hd_profile *surf, double R, double tol, node a, node b, int depth, nodes *out,
                  double *err, long *budget)
{
  double worst = 0.0;
  /* every call costs a few dilations; a profile whose contact point keeps
     jumping (many kinks closer than the tolerance can resolve) would split
     without end, so the whole build has a budget */
  if ((*budget -= 4) < 0)
    return HD_EMAXITER;
  /* a vertical tangent: the disc's side meets the surface at the height of
     its centre, at the top of a drop higher than the radius; beyond it the
     tyre leaves the surface and the envelope jumps */
  if (!isfinite(a.d) || !isfinite(b.d) || !isfinite(b.dl))
    return HD_EDISCONT;
  if (is_jump(&a, &b) && depth < 60) {
    node k = locate_kink(surf, R, a, b);
    double eps = 1e-10 * (1.0 + fabs(k.s));
    if (k.s - a.s <= eps) {
      /* the kink is node a (already written): the cell starts with the right slope */
      a.d = k.d;
      out->a[out->n - 1].d = k.d;
    } else if (b.s - k.s <= eps) {
      /* the kink is node b: the cell ends with the left slope */
      b.dl = k.dl;
    } else {
      hd_status st = refine(surf, R, tol, a, k, depth + 1, out, err, budget);
      if (st != HD_OK)
        return st;
      return refine(surf, R, tol, k, b, depth + 1, out, err, budget);
    }
  }
  for (int q = 1; q <= 3; q++) {
    double s = a.s + 0.25 * q * (b.s - a.s);
    double e = hd_dilation_at(surf, R, s, NULL, NULL);
    double d = fabs(hermite(&a, &b, s) - e);
    if (d > worst)
      worst = d;
  }
  if (worst > tol && depth < 40 && b.s - a.s > 1e-7) {
    node m = make_node(surf, R, 0.5 * (a.s + b.s));
    hd_status st = refine(surf, R, tol, a, m, depth + 1, out, err, budget);
    if (st != HD_OK)
      return st;
    return refine(surf, R, tol, m, b, depth + 1, out, err, budget);
  }
  if (worst > *err)
    *err = worst;
  return push(out, b);
}

hd_status hd_envelope_build(const hd_profile *surf, double R, double tol, hd_profile *out, double *err_bound)
{
  nodes ns = {NULL, 0, 0};
  double err = 0.0;
  hd_profile_init(out);
  if (!(R > 0.0))
    return HD_EINPUT;
  if (surf->n == 0) {
    *err_bound = 0.0;
    return HD_OK;
  }
  double s0 = surf->pieces[0].s0 - R, s1 = surf->pieces[surf->n - 1].s1 + R;
  /* initial grid: every piece boundary (+-R, where the disc starts and
     stops reaching it) and a spacing of at most R/8 */
  size_t cap = 4 * surf->n + 8, nb = 0;
  long budget = HD_ENVELOPE_BUDGET_BASE + HD_ENVELOPE_BUDGET_PER_PIECE * (long)surf->n;
  /* every step of that spacing refines at least once (4 of the budget):
     a road longer than the budget can walk (a gap of 1e45 m) is refused
     here, as too long, before a step count could overflow an int */
  if (!(4.0 * ceil((s1 - s0) / (R / 8.0)) <= (double)budget))
    return HD_EINPUT;
  double *b = malloc(cap * sizeof *b);
  if (b == NULL)
    return HD_ENOMEM;
  for (size_t k = 0; k <= surf->n; k++) {
    double x = k < surf->n ? surf->pieces[k].s0 : surf->pieces[surf->n - 1].s1;
    b[nb++] = x - R;
    b[nb++] = x;
    b[nb++] = x + R;
  }
  qsort(b, nb, sizeof *b, compare_doubles);
  hd_status st = HD_OK;
  node prev = make_node(surf, R, s0);
  if (push(&ns, prev) != HD_OK)
    goto oom;
  for (size_t i = 0; i < nb; i++) {
    if (b[i] <= prev.s + 1e-12)
      continue;
    double target = b[i] > s1 ? s1 : b[i];
    int steps = (int)ceil((target - prev.s) / (R / 8.0));
    double start = prev.s;
    for (int k = 1; k <= steps; k++) {
      node x = make_node(surf, R, k == steps ? target : start + (target - start) * k / steps);
      if ((st = refine(surf, R, tol, prev, x, 0, &ns, &err, &budget)) != HD_OK)
        goto fail;
      prev = ns.a[ns.n - 1];
    }
    if (target >= s1)
      break;
  }
  free(b);
  b = NULL;
  /* pieces: exact zero stretches as lines, the rest Hermite cubics */
  for (size_t i = 0; i + 1 < ns.n; i++) {
    const node *a = &ns.a[i], *c = &ns.a[i + 1];
    hd_piece p;
    p.s0 = a->s;
    p.s1 = c->s;
    if (a->e == 0.0 && c->e == 0.0 && a->d == 0.0 && c->dl == 0.0 &&
        hd_dilation_at(surf, R, 0.5 * (a->s + c->s), NULL, NULL) == 0.0) {
      p.kind = HD_PIECE_LINE;
      p.c[0] = p.c[1] = p.c[2] = p.c[3] = 0.0;
      if (out->n > 0 && out->pieces[out->n - 1].kind == HD_PIECE_LINE && out->pieces[out->n - 1].c[0] == 0.0 &&
          out->pieces[out->n - 1].c[1] == 0.0) {
        out->pieces[out->n - 1].s1 = p.s1;
        continue;
      }
    } else {
      p.kind = HD_PIECE_CUBIC;
      p.c[0] = a->e;
      p.c[1] = a->d;
      p.c[2] = c->e;
      p.c[3] = c->dl;
    }
    if (hd_profile_push(out, &p) != HD_OK)
      goto oom;
  }
  /* drop the zero lead-in and lead-out: the profile is zero outside anyway */
  while (out->n > 0 && out->pieces[0].kind == HD_PIECE_LINE && out->pieces[0].c[0] == 0.0) {
    memmove(out->pieces, out->pieces + 1, (out->n - 1) * sizeof *out->pieces);
    out->n--;
  }
  while (out->n > 0 && out->pieces[out->n - 1].kind == HD_PIECE_LINE && out->pieces[out->n - 1].c[0] == 0.0)
    out->n--;
  free(ns.a);
  *err_bound = err;
  return HD_OK;
oom:
  st = HD_ENOMEM;
fail:
  free(b);
  free(ns.a);
  hd_profile_free(out);
  return st;
}
