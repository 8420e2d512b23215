/*
** src/tandem.c: enveloping tyre inputs (include/humpdyn/tandem.h): the
** cams of the tandem two-point follower, the fixed-footprint filter, and
** the builder that turns either into cubic Hermite profiles.
*/
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "grow.h"
#include "humpdyn/tandem.h"
#include "maxsearch.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

const char *hd_cam_check(const hd_cam *cam, double L)
{
  if (!(cam->a > 0.0) || !isfinite(cam->a))
    return "a_e";
  if (!(cam->b > 0.0) || !isfinite(cam->b))
    return "b_e";
  if (!(cam->c >= 1.0) || !isfinite(cam->c))
    return "c_e";
  if (cam->n < 1 || cam->n > HD_CAM_MAX)
    return "cams";
  if (!(L > 0.0))
    return "contact_length";
  if (!(cam->ls >= 0.0) || !isfinite(cam->ls) || (cam->n >= 2 && !(cam->ls > 0.0)) || cam->ls > L)
    return "l_s";
  return NULL;
}

/* lift(d) = b (1 - (1 - u^c)^(1/c)), u = |d|/a; near the bottom (u^c
   tiny) by its series, so it keeps its digits; the ellipse (c = 2) and
   the cone (c = 1) without pow. */
double hd_cam_lift(const hd_cam *cam, double d, double *dlift)
{
  double u = fabs(d) / cam->a;
  if (u > 1.0) {
    if (dlift != NULL)
      *dlift = d > 0 ? HUGE_VAL : -HUGE_VAL;
    return HUGE_VAL;
  }
  const double c = cam->c, ic = 1.0 / c;
  double uc = c == 2.0 ? u * u : c == 1.0 ? u : pow(u, c);
  double r; /* (1 - u^c)^(1/c) */
  double lift;
  if (uc < 1e-4) {
    /* the bottom: 1 - (1 - x)^(1/c) by its series, exact to O(x^4) ~ 1e-16 */
    lift = cam->b * uc * ic * (1.0 + uc * (c - 1.0) * ic * (0.5 + uc * (2.0 * c - 1.0) * ic / 6.0));
    r = 1.0 - lift / cam->b;
  } else {
    r = c == 2.0 ? sqrt(1.0 - uc) : c == 1.0 ? 1.0 - uc : pow(1.0 - uc, ic);
    lift = cam->b * (1.0 - r);
  }
  if (dlift != NULL) {
    double dl;
    if (u == 0.0)
      dl = 0.0; /* the bottom (a subgradient for the cone c = 1: hd_cam_height treats it) */
    else if (uc >= 1.0)
      dl = c == 1.0 ? cam->b / cam->a : HUGE_VAL;
    else
      dl = cam->b / cam->a * (uc / u) * r / (1.0 - uc); /* (b/a) u^(c-1) (1 - u^c)^(1/c - 1) */
    *dlift = d < 0 ? -dl : dl;
  }
  return lift;
}

/* ------------------------------------------------------------ one cam */

typedef struct best {
  double g; /* z(t) - lift(t - X) */
  double t; /* where */
} best;

static void consider(best *b, double g, double t)
{
  if (g > b->g) {
    b->g = g;
    b->t = t;
  }
}

static double g_at(const hd_piece *p, const hd_cam *cam, double X, double t)
{
  double z, dz, ddz;
  hd_piece_eval(p, t, &z, &dz, &ddz);
  return z - hd_cam_lift(cam, t - X, NULL);
}

/* lift'(d) alone (the root finder's need): (b/a) u^(c-1) (1 - u^c)^(1/c - 1),
   with the powers of the ellipse (c = 2) and the cone (c = 1) in closed form */
static double lift_slope(const hd_cam *cam, double d)
{
  double u = fabs(d) / cam->a, dl;
  if (u == 0.0)
    return 0.0;
  if (u >= 1.0)
    return d > 0 ? HUGE_VAL : -HUGE_VAL;
  if (cam->c == 2.0)
    dl = cam->b / cam->a * u / sqrt(1.0 - u * u);
  else if (cam->c == 1.0)
    dl = cam->b / cam->a;
  else {
    double uc = pow(u, cam->c);
    dl = cam->b / cam->a * (uc / u) * pow(1.0 - uc, 1.0 / cam->c - 1.0);
  }
  return d < 0 ? -dl : dl;
}

/* dg/dt = z'(t) - lift'(t - X) (decreasing where g is concave) */
static double g_slope(const hd_piece *p, const hd_cam *cam, double X, double t)
{
  double z, dz, ddz;
  hd_piece_eval(p, t, &z, &dz, &ddz);
  return dz - lift_slope(cam, t - X);
}

/* The root of g_slope, decreasing on [a, b] with f(a) > 0 > f(b): the
   Illinois variant of false position (superlinear), a bisection step
   where an end is infinite (an arc's vertical side) or the bracket fails
   to halve in three steps; to 1e-15 relative. */
static double slope_root(const hd_piece *p, const hd_cam *cam, double X, double a, double b, double fa, double fb)
{
  int side = 0;
  double width = b - a;
  for (int it = 0; it < 200 && b - a > 1e-15 * (1.0 + fabs(a)); it++) {
    double t;
    if (it % 3 == 2 && b - a > 0.5 * width)
      t = 0.5 * (a + b);
    else if (isfinite(fa) && isfinite(fb))
      t = b - fb * (b - a) / (fb - fa);
    else
      t = 0.5 * (a + b);
    if (it % 3 == 2)
      width = b - a;
    if (!(t > a && t < b))
      t = 0.5 * (a + b);
    double ft = g_slope(p, cam, X, t);
    if (ft == 0.0)
      return t;
    if (ft > 0.0) {
      a = t;
      fa = ft;
      if (side > 0)
        fb *= 0.5;
      side = 1;
    } else {
      b = t;
      fb = ft;
      if (side < 0)
        fa *= 0.5;
      side = -1;
    }
  }
  return 0.5 * (a + b);
}

static void sampled_max(const hd_piece *p, const hd_cam *cam, double X, double a, double b, best *out);

/* The maximum of g over [a, b] where z is concave (so g is: lift is
   convex on each side of the cam's bottom): where g' changes sign. */
static void concave_max(const hd_piece *p, const hd_cam *cam, double X, double a, double b, best *out)
{
  consider(out, g_at(p, cam, X, a), a);
  consider(out, g_at(p, cam, X, b), b);
  if (!(b > a))
    return;
  double fa = g_slope(p, cam, X, a), fb = g_slope(p, cam, X, b);
  if (!(fa > 0.0) || !(fb < 0.0))
    return; /* the maximum is at an end */
  double t = slope_root(p, cam, X, a, b, fa, fb);
  if (t > a && t < b)
    consider(out, g_at(p, cam, X, t), t);
}

/* The inflection points of a sine or cubic piece inside (a, b), sorted,
   into cut (at most 8); returns how many. */
static int inflections(const hd_piece *p, double a, double b, double *cut)
{
  int n = 0;
  if (p->kind == HD_PIECE_CUBIC) {
    /* z'' is linear: (12 t - 6) c0 + (6 t - 4) h c1 + (-12 t + 6) c2 + (6 t - 2) h c3 over h^2 */
    double h = p->s1 - p->s0, k1 = 12 * p->c[0] + 6 * h * p->c[1] - 12 * p->c[2] + 6 * h * p->c[3];
    double k0 = -6 * p->c[0] - 4 * h * p->c[1] + 6 * p->c[2] - 2 * h * p->c[3];
    if (k1 != 0.0) {
      double t = p->s0 - k0 / k1 * h;
      if (t > a && t < b)
        cut[n++] = t;
    }
  } else if (p->kind == HD_PIECE_SINE && p->c[1] > 0.0) {
    /* z'' = 0 where c1 (t - s0) + c3 = k pi */
    double k = ceil((p->c[1] * (a - p->s0) + p->c[3]) / M_PI);
    for (; n < 8; k += 1.0) {
      double t = p->s0 + (k * M_PI - p->c[3]) / p->c[1];
      if (!(t < b))
        break;
      if (t > a)
        cut[n++] = t;
    }
    if (n == 8)
      return -1; /* too many waves in reach: sample them all */
  }
  return n;
}

/* The maximum of g over [a, b], on one side of the cam's bottom (where
   lift is smooth and convex): lines and upper arcs are concave, so g is
   too (concave_max); sines and cubics are split at their inflections and
   their concave parts done alike; the rest is sampled and refined by
   golden section. */
static void side_max(const hd_piece *p, const hd_cam *cam, double X, double a, double b, best *out)
{
  if (p->kind == HD_PIECE_LINE || (p->kind == HD_PIECE_ARC && p->c[3] > 0.0)) {
    concave_max(p, cam, X, a, b, out);
    return;
  }
  double cut[10];
  int nc = b > a ? inflections(p, a, b, cut + 1) : -1;
  if (nc >= 0) {
    cut[0] = a;
    cut[nc + 1] = b;
    for (int i = 0; i <= nc; i++) {
      double lo = cut[i], hi = cut[i + 1], z, dz, ddz;
      hd_piece_eval(p, 0.5 * (lo + hi), &z, &dz, &ddz);
      if (ddz <= 0.0)
        concave_max(p, cam, X, lo, hi, out);
      else
        sampled_max(p, cam, X, lo, hi, out);
    }
    return;
  }
  sampled_max(p, cam, X, a, b, out);
}

/* g of one piece and cam position for hd_max_sampled */
typedef struct cam_point {
  const hd_piece *p;
  const hd_cam *cam;
  double X;
} cam_point;

static double cam_g(double t, const void *ctx)
{
  const cam_point *c = ctx;
  return g_at(c->p, c->cam, c->X, t);
}

/* The maximum of g over [a, b] by 64 samples refined by golden section. */
static void sampled_max(const hd_piece *p, const hd_cam *cam, double X, double a, double b, best *out)
{
  consider(out, g_at(p, cam, X, a), a);
  consider(out, g_at(p, cam, X, b), b);
  if (!(b > a))
    return;
  cam_point ctx = {p, cam, X};
  double g[3], t[3];
  hd_max_sampled(cam_g, &ctx, a, b, g, t);
  for (int k = 0; k < 3; k++)
    consider(out, g[k], t[k]);
}

/* The cam's bottom X splits [a, b] into the two sides of side_max; X
   itself is a candidate first, so a contact at the bottom is exactly X. */
static void piece_max(const hd_piece *p, const hd_cam *cam, double X, double a, double b, best *out)
{
  if (b < a)
    return;
  if (a <= X && X <= b)
    consider(out, g_at(p, cam, X, X), X);
  if (a < X && X < b) {
    side_max(p, cam, X, a, X, out);
    side_max(p, cam, X, X, b, out);
  } else {
    side_max(p, cam, X, a, b, out);
  }
}

/* The piece under s from the right (s0 <= s < s1, the last piece's end
   included) or from the left (s0 < s <= s1, the first piece's start
   included); NULL on the flat road. */
static const hd_piece *piece_at(const hd_profile *pr, double s, int side)
{
  if (pr->n == 0 || s < pr->pieces[0].s0 || s > pr->pieces[pr->n - 1].s1)
    return NULL;
  size_t lo = 0, hi = pr->n - 1;
  while (lo < hi) { /* first piece with s1 > s (right) or s1 >= s (left) */
    size_t mid = lo + (hi - lo) / 2;
    int past = side > 0 ? pr->pieces[mid].s1 <= s : pr->pieces[mid].s1 < s;
    if (past)
      lo = mid + 1;
    else
      hi = mid;
  }
  return &pr->pieces[lo];
}

/* z and dz/ds from one side (0 on the flat road). */
static double z_side(const hd_profile *pr, double s, int side, double *dz)
{
  const hd_piece *p = piece_at(pr, s, side);
  double z = 0.0, d = 0.0, dd;
  if (p != NULL)
    hd_piece_eval(p, s, &z, &d, &dd);
  if (dz != NULL)
    *dz = d;
  return z;
}

/* The first piece whose end reaches lo (pieces are sorted). */
static size_t first_reaching(const hd_profile *pr, double lo)
{
  size_t k0 = 0, k1 = pr->n;
  while (k0 < k1) {
    size_t mid = k0 + (k1 - k0) / 2;
    if (pr->pieces[mid].s1 < lo)
      k0 = mid + 1;
    else
      k1 = mid;
  }
  return k0;
}

/* An upper bound of z over a piece: the highest point of a line, an
   arc, a sine; for a cubic Hermite piece its ends' convex combination
   plus the slopes' largest lift (|h10|, |h11| <= 4/27). */
static double piece_top(const hd_piece *p)
{
  const double *c = p->c;
  switch (p->kind) {
  case HD_PIECE_LINE:
    return c[0] + fmax(0.0, c[1] * (p->s1 - p->s0));
  case HD_PIECE_ARC:
    return c[3] > 0.0 ? c[1] + c[2] : c[1];
  case HD_PIECE_SINE:
    return c[2] + fabs(c[0]);
  case HD_PIECE_CUBIC:
    return fmax(c[0], c[2]) + 4.0 / 27.0 * (p->s1 - p->s0) * (fmax(c[1], 0.0) + fmax(-c[3], 0.0));
  default:
    return HUGE_VAL;
  }
}

/* t is (within rounding) a breakpoint of the surface or its ends. */
static int at_breakpoint(const hd_profile *pr, double t)
{
  if (pr->n == 0)
    return 0;
  size_t k = first_reaching(pr, t);
  double eps = 1e-12 * (1.0 + fabs(t));
  for (size_t j = k > 0 ? k - 1 : 0; j <= k && j < pr->n; j++)
    if (fabs(pr->pieces[j].s0 - t) <= eps || fabs(pr->pieces[j].s1 - t) <= eps)
      return 1;
  return 0;
}

double hd_cam_height(const hd_profile *surf, const hd_cam *cam, double X, double *slope, double *contact)
{
  best b = {-HUGE_VAL, X};
  double lo = X - cam->a, hi = X + cam->a;
  double first = surf->n > 0 ? surf->pieces[0].s0 : HUGE_VAL;
  double last = surf->n > 0 ? surf->pieces[surf->n - 1].s1 : -HUGE_VAL;
  /* the flat road before and after the surface: its closest point to X */
  if (lo < first) {
    double t = fmin(X, first);
    consider(&b, -hd_cam_lift(cam, t - X, NULL), t);
  }
  if (hi > last) {
    double t = fmax(X, last);
    consider(&b, -hd_cam_lift(cam, t - X, NULL), t);
  }
  /* the piece under the cam's bottom first (it usually holds the
     maximum), then the others unless their highest point, less the
     cam's least lift over them, cannot beat what was found */
  size_t k0 = first_reaching(surf, lo), kx = surf->n;
  for (size_t k = k0; k < surf->n && surf->pieces[k].s0 <= hi; k++)
    if (surf->pieces[k].s0 <= X && X <= surf->pieces[k].s1) {
      kx = k;
      piece_max(&surf->pieces[k], cam, X, fmax(surf->pieces[k].s0, lo), fmin(surf->pieces[k].s1, hi), &b);
      break;
    }
  for (size_t k = k0; k < surf->n; k++) {
    const hd_piece *p = &surf->pieces[k];
    if (p->s0 > hi)
      break;
    if (k == kx)
      continue;
    double a0 = fmax(p->s0, lo), a1 = fmin(p->s1, hi);
    double gap = X < a0 ? a0 - X : X > a1 ? X - a1 : 0.0;
    if (piece_top(p) - hd_cam_lift(cam, gap, NULL) < b.g)
      continue;
    piece_max(p, cam, X, a0, a1, &b);
  }
  if (slope != NULL) {
    /* dw/dX = lift'(t* - X) (the envelope theorem); a contact at the
       cam's bottom follows the surface there (for the cone c = 1, whose
       bottom is a corner, that is its slope; for c > 1 it is flat), and
       so does a contact at the cam's side sliding down a surface steeper
       than the cam's contour, where the reach |t - X| <= a binds (the
       cone c = 1, or c so close to 1 that its contour's slope b/a holds
       to the side); at a corner of the surface the side hangs (lift' is
       infinite for c > 1: the height jumps) */
    if (b.t == X)
      z_side(surf, X, 1, slope);
    else if (fabs(fabs(b.t - X) - cam->a) <= 1e-12 * (1.0 + cam->a) && !at_breakpoint(surf, b.t))
      z_side(surf, b.t, 1, slope); /* the side slides down a slope steeper than the cam's contour */
    else
      hd_cam_lift(cam, b.t - X, slope);
  }
  if (contact != NULL)
    *contact = b.t;
  return b.g;
}

/* The cam positions relative to s: spread evenly over l_s, centred. */
static double cam_offset(const hd_cam *cam, int k)
{
  return cam->n == 1 ? 0.0 : cam->ls * ((double)k / (double)(cam->n - 1) - 0.5);
}

/* The tandem from its cams' heights w[k] and slopes dw[k]: the mean, and
   the least-squares slope against the positions (one cam: its slope). */
static void tandem_combine(const hd_cam *cam, const double *w, const double *dw, double out[4])
{
  double sw = 0.0, sd = 0.0, xw = 0.0, xd = 0.0, xx = 0.0;
  for (int k = 0; k < cam->n; k++) {
    double x = cam_offset(cam, k);
    sw += w[k];
    sd += dw[k];
    xw += x * w[k];
    xd += x * dw[k];
    xx += x * x;
  }
  out[0] = sw / cam->n;
  out[1] = sd / cam->n;
  if (cam->n == 1) {
    out[2] = dw[0];
    out[3] = 0.0; /* not known here (the height's curvature); the builder fits the height only */
  } else {
    out[2] = xw / xx;
    out[3] = xd / xx;
  }
}

void hd_tandem_at(const hd_profile *surf, const hd_cam *cam, double s, double out[4])
{
  double w[HD_CAM_MAX], dw[HD_CAM_MAX];
  for (int k = 0; k < cam->n; k++)
    w[k] = hd_cam_height(surf, cam, s + cam_offset(cam, k), &dw[k], NULL);
  tandem_combine(cam, w, dw, out);
}

/* ---------------------------------------------------------- footprint */

/* The integral of piece p from its start to x (clamped to the piece). */
static double piece_integral(const hd_piece *p, double x)
{
  const double *c = p->c;
  if (x < p->s0)
    x = p->s0;
  if (x > p->s1)
    x = p->s1;
  double h = x - p->s0;
  switch (p->kind) {
  case HD_PIECE_LINE:
    return c[0] * h + 0.5 * c[1] * h * h;
  case HD_PIECE_ARC: { /* c1 + c3 sqrt(rho^2 - u^2): the area under a circle */
    double rho = c[2];
    double u1 = x - c[0], u0 = p->s0 - c[0];
    double F1 = 0.5 * (u1 * sqrt(fmax(rho * rho - u1 * u1, 0.0)) + rho * rho * asin(fmax(-1.0, fmin(1.0, u1 / rho))));
    double F0 = 0.5 * (u0 * sqrt(fmax(rho * rho - u0 * u0, 0.0)) + rho * rho * asin(fmax(-1.0, fmin(1.0, u0 / rho))));
    return c[1] * h + c[3] * (F1 - F0);
  }
  case HD_PIECE_SINE:
    return c[0] / c[1] * (cos(c[3]) - cos(c[1] * h + c[3])) + c[2] * h;
  case HD_PIECE_CUBIC: {
    double len = p->s1 - p->s0;
    if (!(len > 0.0))
      return 0.0;
    double u = h / len, u2 = u * u, u3 = u2 * u, u4 = u3 * u;
    double H00 = 0.5 * u4 - u3 + u, H10 = 0.25 * u4 - u3 * 2.0 / 3.0 + 0.5 * u2;
    double H01 = -0.5 * u4 + u3, H11 = 0.25 * u4 - u3 / 3.0;
    return len * (c[0] * H00 + len * c[1] * H10 + c[2] * H01 + len * c[3] * H11);
  }
  default:
    return 0.0;
  }
}

/* The integral of the surface over [lo, hi] (zero outside its pieces). */
static double surface_integral(const hd_profile *surf, double lo, double hi)
{
  double sum = 0.0;
  for (size_t k = first_reaching(surf, lo); k < surf->n; k++) {
    const hd_piece *p = &surf->pieces[k];
    if (p->s0 >= hi)
      break;
    double a = fmax(lo, p->s0), b = fmin(hi, p->s1);
    if (b > a)
      sum += piece_integral(p, b) - piece_integral(p, a);
  }
  return sum;
}

double hd_footprint_at(const hd_profile *surf, double L, double s, double *dw)
{
  if (dw != NULL)
    *dw = (z_side(surf, s + 0.5 * L, 1, NULL) - z_side(surf, s - 0.5 * L, 1, NULL)) / L;
  return surface_integral(surf, s - 0.5 * L, s + 0.5 * L) / L;
}

/* ------------------------------------------------------------ builder */

/* A node of the fitted function: value and derivative of each component
   (the right-hand derivative; dl from the left differs at a kink) and the
   contact point of each cam (to find the kinks: where one jumps). */
typedef struct fnode {
  double s;
  double v[2], d[2], dl[2];
  double t[HD_CAM_MAX];
} fnode;

typedef struct fitter {
  const hd_profile *surf;
  const hd_cam *cam; /* the tandem, or NULL: the footprint of length L */
  double L;
  int m;             /* components: 2 (height, slope) or 1 (height) */
  int nc;            /* contacts */
  double tol;
  long budget;
  double err;
  fnode *a;
  size_t n, cap;
} fitter;

/* The function at s from one side: the tandem's height and slope with
   each cam's contact, or the footprint's height. */
static fnode eval_node(const fitter *f, double s, int side)
{
  fnode x;
  memset(&x, 0, sizeof x);
  x.s = s;
  if (f->cam != NULL) {
    double w[HD_CAM_MAX], dw[HD_CAM_MAX], out[4];
    for (int k = 0; k < f->cam->n; k++)
      w[k] = hd_cam_height(f->surf, f->cam, s + cam_offset(f->cam, k), &dw[k], &x.t[k]);
    tandem_combine(f->cam, w, dw, out);
    x.v[0] = out[0];
    x.d[0] = out[1];
    x.v[1] = out[2];
    x.d[1] = out[3];
  } else {
    x.v[0] = surface_integral(f->surf, s - 0.5 * f->L, s + 0.5 * f->L) / f->L;
    x.d[0] = (z_side(f->surf, s + 0.5 * f->L, side, NULL) - z_side(f->surf, s - 0.5 * f->L, side, NULL)) / f->L;
  }
  for (int i = 0; i < 2; i++)
    x.dl[i] = x.d[i];
  return x;
}

static hd_status push_node(fitter *f, fnode x)
{
  fnode *na = hd_grow(f->a, &f->cap, f->n + 1, sizeof *na);
  if (na == NULL)
    return HD_ENOMEM;
  f->a = na;
  f->a[f->n++] = x;
  return HD_OK;
}

static double hermite(double s0, double v0, double d0, double s1, double v1, double d1, double s)
{
  double h = s1 - s0, u = (s - s0) / h, u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * v0 + (u3 - 2 * u2 + u) * h * d0 + (-2 * u3 + 3 * u2) * v1 + (u3 - u2) * h * d1;
}

/* The cam whose contact jumps between a and b (a concave kink), or -1. */
static int jumping_cam(const fitter *f, const fnode *a, const fnode *b)
{
  for (int k = 0; k < f->nc; k++)
    if (fabs(b->t[k] - a->t[k]) > 4.0 * (b->s - a->s) + 1e-12)
      return k;
  return -1;
}

/* Bisect [a, b] to the jump of cam k's contact: the kink, with the
   derivatives from the left (a's) and the right (b's). */
static fnode locate_kink(const fitter *f, int k, fnode a, fnode b)
{
  for (int it = 0; it < 200 && b.s - a.s > 1e-13; it++) {
    fnode m = eval_node(f, 0.5 * (a.s + b.s), 1);
    if (fabs(m.t[k] - a.t[k]) <= fabs(b.t[k] - m.t[k]))
      a = m;
    else
      b = m;
  }
  fnode x = b;
  for (int i = 0; i < f->m; i++)
    x.dl[i] = a.d[i];
  return x;
}

static int finite_node(const fitter *f, const fnode *x)
{
  for (int i = 0; i < f->m; i++)
    if (!isfinite(x->v[i]) || !isfinite(x->d[i]) || !isfinite(x->dl[i]))
      return 0;
  return 1;
}

/* Refine [a, b] until each component's Hermite cubic matches the
   function at three interior points; append the nodes after a. */
static hd_status refine(fitter *f, fnode a, fnode b, int depth)
{
  /* each call costs a few evaluations; a function whose contacts keep
     jumping (kinks closer than the tolerance resolves) would split
     without end, so the whole build has a budget */
  if ((f->budget -= 4) < 0)
    return HD_EMAXITER;
  /* a vertical tangent: a cam's side meets a wall higher than b_e */
  if (!finite_node(f, &a) || !finite_node(f, &b))
    return HD_EDISCONT;
  int k = jumping_cam(f, &a, &b);
  if (k >= 0 && depth < 60) {
    fnode x = locate_kink(f, k, a, b);
    if (!finite_node(f, &x))
      return HD_EDISCONT;
    double eps = 1e-10 * (1.0 + fabs(x.s));
    if (x.s - a.s <= eps) {
      /* the kink is node a (already written): the cell starts with the right slope */
      for (int i = 0; i < f->m; i++)
        a.d[i] = f->a[f->n - 1].d[i] = x.d[i];
    } else if (b.s - x.s <= eps) {
      for (int i = 0; i < f->m; i++) /* the kink is node b: the cell ends with the left slope */
        b.dl[i] = x.dl[i];
    } else {
      hd_status st = refine(f, a, x, depth + 1);
      return st != HD_OK ? st : refine(f, x, b, depth + 1);
    }
  }
  double worst = 0.0;
  for (int q = 1; q <= 3; q++) {
    fnode y = eval_node(f, a.s + 0.25 * q * (b.s - a.s), 1);
    for (int i = 0; i < f->m; i++) {
      double e = fabs(hermite(a.s, a.v[i], a.d[i], b.s, b.v[i], b.dl[i], y.s) - y.v[i]);
      if (!(e <= worst)) /* NaN counts as the worst */
        worst = isnan(e) ? HUGE_VAL : e;
    }
  }
  if (worst > f->tol && depth < 40 && b.s - a.s > 1e-7) {
    fnode m = eval_node(f, 0.5 * (a.s + b.s), 1);
    hd_status st = refine(f, a, m, depth + 1);
    return st != HD_OK ? st : refine(f, m, b, depth + 1);
  }
  if (!isfinite(worst))
    return HD_EDISCONT;
  /* a cell too small to split whose ends differ by more than its slopes
     explain: the function jumps (a cam hangs by its side on a drop deeper
     than b_e and falls when the edge leaves its reach) */
  if (worst > f->tol) {
    double h = b.s - a.s;
    for (int i = 0; i < f->m; i++)
      if (fabs(b.v[i] - a.v[i]) > 1e3 * f->tol + 2.0 * h * (fabs(a.d[i]) + fabs(b.dl[i])))
        return HD_EDISCONT;
  }
  if (worst > f->err)
    f->err = worst;
  return push_node(f, b);
}

static int compare_doubles(const void *pa, const void *pb)
{
  double a = *(const double *)pa, b = *(const double *)pb;
  return (a > b) - (a < b);
}

/* Every node at which the function may kink without a contact jump: each
   surface breakpoint seen by each cam (its bottom and both sides) or by
   either end of the footprint; sorted into *grid (n of them). */
static hd_status make_grid(const fitter *f, double **grid, size_t *n)
{
  const hd_profile *surf = f->surf;
  size_t per = f->cam != NULL ? 3 * (size_t)f->cam->n : 2;
  size_t cap = (surf->n + 1) * per, nb = 0;
  double *b = malloc(cap * sizeof *b);
  if (b == NULL)
    return HD_ENOMEM;
  for (size_t k = 0; k <= surf->n; k++) {
    double x = k < surf->n ? surf->pieces[k].s0 : surf->pieces[surf->n - 1].s1;
    if (f->cam != NULL) {
      for (int j = 0; j < f->cam->n; j++) {
        double o = cam_offset(f->cam, j);
        b[nb++] = x - o - f->cam->a;
        b[nb++] = x - o;
        b[nb++] = x - o + f->cam->a;
      }
    } else {
      b[nb++] = x - 0.5 * f->L;
      b[nb++] = x + 0.5 * f->L;
    }
  }
  qsort(b, nb, sizeof *b, compare_doubles);
  *grid = b;
  *n = nb;
  return HD_OK;
}

/* The profiles of the fitted nodes: exact zero stretches (every
   component) as lines, the rest cubic Hermite pieces, every profile on
   the same breakpoints; the zero lead-in and lead-out dropped. */
static hd_status emit(const fitter *f, hd_profile *out[2])
{
  for (size_t i = 0; i + 1 < f->n; i++) {
    const fnode *a = &f->a[i], *c = &f->a[i + 1];
    int zero = 1;
    for (int j = 0; j < f->m; j++)
      zero = zero && a->v[j] == 0.0 && c->v[j] == 0.0 && a->d[j] == 0.0 && c->dl[j] == 0.0;
    if (zero) {
      fnode mid = eval_node(f, 0.5 * (a->s + c->s), 1);
      for (int j = 0; j < f->m; j++)
        zero = zero && mid.v[j] == 0.0;
    }
    for (int j = 0; j < f->m; j++) {
      hd_profile *pr = out[j];
      hd_piece p;
      p.s0 = a->s;
      p.s1 = c->s;
      if (zero) {
        p.kind = HD_PIECE_LINE;
        p.c[0] = p.c[1] = p.c[2] = p.c[3] = 0.0;
        hd_piece *prev = pr->n > 0 ? &pr->pieces[pr->n - 1] : NULL;
        if (prev != NULL && prev->kind == HD_PIECE_LINE && prev->c[0] == 0.0 && prev->c[1] == 0.0) {
          prev->s1 = p.s1;
          continue;
        }
      } else {
        p.kind = HD_PIECE_CUBIC;
        p.c[0] = a->v[j];
        p.c[1] = a->d[j];
        p.c[2] = c->v[j];
        p.c[3] = c->dl[j];
      }
      if (hd_profile_push(pr, &p) != HD_OK)
        return HD_ENOMEM;
    }
  }
  for (int j = 0; j < f->m; j++) {
    hd_profile *pr = out[j];
    pr->soft = 1; /* the nodes between kinks are smooth joins, not breakpoints */
    while (pr->n > 0 && pr->pieces[0].kind == HD_PIECE_LINE && pr->pieces[0].c[0] == 0.0) {
      memmove(pr->pieces, pr->pieces + 1, (pr->n - 1) * sizeof *pr->pieces);
      pr->n--;
    }
    while (pr->n > 0 && pr->pieces[pr->n - 1].kind == HD_PIECE_LINE && pr->pieces[pr->n - 1].c[0] == 0.0)
      pr->n--;
  }
  return HD_OK;
}

/* Fit the function of f over [s0, s1]: the grid of make_grid, cells of
   at most `spacing`, refined; then the profiles. */
static hd_status fit(fitter *f, double s0, double s1, double spacing, hd_profile *out[2])
{
  /* every cell refines at least once (4 of the budget): a road longer
     than the budget can walk (a gap of 1e45 m) is refused here, as too
     long, before a step count could overflow an int */
  if (!(4.0 * ceil((s1 - s0) / spacing) <= (double)f->budget))
    return HD_EINPUT;
  double *grid = NULL;
  size_t ng = 0;
  hd_status st = make_grid(f, &grid, &ng);
  if (st != HD_OK)
    return st;
  fnode prev = eval_node(f, s0, 1);
  if ((st = push_node(f, prev)) != HD_OK)
    goto done;
  for (size_t i = 0; i < ng; i++) {
    if (grid[i] <= prev.s + 1e-12)
      continue;
    double target = grid[i] > s1 ? s1 : grid[i];
    int steps = (int)ceil((target - prev.s) / spacing);
    double start = prev.s;
    for (int k = 1; k <= steps; k++) {
      double s = k == steps ? target : start + (target - start) * k / steps;
      fnode x = eval_node(f, s, 1);
      if (k == steps && f->cam == NULL) { /* a footprint node on the grid: its left derivative */
        fnode l = eval_node(f, s, -1);
        x.dl[0] = l.d[0];
      }
      if ((st = refine(f, prev, x, 0)) != HD_OK)
        goto done;
      prev = f->a[f->n - 1];
    }
    if (target >= s1)
      break;
  }
  st = emit(f, out);
done:
  free(grid);
  return st;
}

hd_status hd_tandem_build(const hd_profile *surf, const hd_cam *cam, double tol, hd_profile *height, hd_profile *slope,
                          double *err_bound)
{
  hd_profile_init(height);
  hd_profile_init(slope);
  *err_bound = 0.0;
  if (hd_cam_check(cam, HUGE_VAL) != NULL || !(tol > 0.0))
    return HD_EINPUT;
  if (surf->n == 0)
    return HD_OK;
  fitter f;
  memset(&f, 0, sizeof f);
  f.surf = surf;
  f.cam = cam;
  f.m = cam->n > 1 ? 2 : 1; /* one cam: the slope is the height's derivative (an empty slope profile) */
  f.nc = cam->n;
  f.tol = tol;
  f.budget = HD_TANDEM_BUDGET_BASE + HD_TANDEM_BUDGET_PER_PIECE * (long)surf->n * cam->n;
  double reach = cam->a + 0.5 * cam->ls;
  double spacing = cam->a / 8.0; /* the refinement resolves what is finer (a short tandem base) */
  hd_profile *out[2] = {height, slope};
  hd_status st = fit(&f, surf->pieces[0].s0 - reach, surf->pieces[surf->n - 1].s1 + reach, spacing, out);
  free(f.a);
  if (st != HD_OK) {
    hd_profile_free(height);
    hd_profile_free(slope);
    return st;
  }
  *err_bound = f.err;
  return HD_OK;
}

hd_status hd_footprint_build(const hd_profile *surf, double L, double tol, hd_profile *height, double *err_bound)
{
  hd_profile_init(height);
  *err_bound = 0.0;
  if (!(L > 0.0) || !isfinite(L) || !(tol > 0.0))
    return HD_EINPUT;
  if (surf->n == 0)
    return HD_OK;
  fitter f;
  memset(&f, 0, sizeof f);
  f.surf = surf;
  f.L = L;
  f.m = 1;
  f.tol = tol;
  f.budget = HD_TANDEM_BUDGET_BASE + HD_TANDEM_BUDGET_PER_PIECE * (long)surf->n;
  hd_profile unused;
  hd_profile_init(&unused);
  hd_profile *out[2] = {height, &unused};
  hd_status st = fit(&f, surf->pieces[0].s0 - 0.5 * L, surf->pieces[surf->n - 1].s1 + 0.5 * L, L / 4.0, out);
  free(f.a);
  if (st != HD_OK) {
    hd_profile_free(height);
    return st;
  }
  *err_bound = f.err;
  return HD_OK;
}
