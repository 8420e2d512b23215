/*
** tests/unit/tandem.c: the enveloping inputs (include/humpdyn/tandem.h)
** against answers known in closed form: one cam shaped as the tyre's
** circle is the rigid envelope (hd_dilation_at) exactly; on a flat road
** every input is zero; on a long gentle ramp the effective slope is the
** ramp's and the effective height the road's plus the cam's constant
** offset on that slope (computed independently); over a step each cam
** rises along its own contour mirrored, so the tandem's effective
** height is the mean of two shifted contours (the published two-stage
** shape) and the footprint a straight ramp over the contact length; the
** built profiles stay within their stated error bound of the exact
** functions; bad cam parameters are named.
*/
#include <stdlib.h>
#include <string.h>

#include "humpdyn/envelope.h"
#include "humpdyn/tandem.h"
#include "tap.h"

static void push(hd_profile *pr, double s0, double s1, int kind, double c0, double c1, double c2, double c3)
{
  hd_piece p = {s0, s1, kind, {c0, c1, c2, c3}, {0, 0, 0, 0}};
  if (hd_profile_push(pr, &p) != HD_OK)
    abort();
}

/* n circular humps of radius r (centre at road level), gap S */
static void humps(hd_profile *pr, int n, double r, double S)
{
  double x = 0.0;
  for (int k = 0; k < n; k++) {
    if (k > 0) {
      push(pr, x, x + S, HD_PIECE_LINE, 0, 0, 0, 0);
      x += S;
    }
    push(pr, x, x + 2 * r, HD_PIECE_ARC, x + r, 0, r, 1);
    x += 2 * r;
  }
}

static void disc_is_envelope(void)
{
  const double R = 0.381;
  hd_cam disc = {R, R, 2.0, 0.0, 1};
  hd_profile surf[3];
  for (int i = 0; i < 3; i++)
    hd_profile_init(&surf[i]);
  humps(&surf[0], 3, 0.1, 0.4);
  push(&surf[1], 0, 0.5, HD_PIECE_SINE, 0.05, 2 * M_PI / 0.5, 0.05, -M_PI / 2); /* a haversine */
  push(&surf[2], 0, 0.05, HD_PIECE_LINE, 0.02, 0, 0, 0);                        /* a bar */
  push(&surf[2], 0.05, 0.3, HD_PIECE_LINE, 0, 0, 0, 0);
  push(&surf[2], 0.3, 0.35, HD_PIECE_LINE, 0.02, 0, 0, 0);
  const char *names[3] = {"three circular humps", "a haversine", "two bars"};
  for (int i = 0; i < 3; i++) {
    double worst = 0.0, worst_d = 0.0;
    for (int k = 0; k <= 400; k++) {
      double s = -0.5 + 2.5 * k / 400.0, de, dw;
      double e = hd_dilation_at(&surf[i], R, s, &de, NULL);
      double w = hd_cam_height(&surf[i], &disc, s, &dw, NULL);
      worst = fmax(worst, fabs(w - e));
      if (isfinite(de))
        worst_d = fmax(worst_d, fabs(dw - de));
    }
    tap_ok(worst < 1e-12, "one elliptical cam with a_e = b_e = R, c_e = 2 is the rigid envelope over %s (worst %.2g m)",
           names[i], worst);
    tap_ok(worst_d < 1e-6, "... and so is its slope (worst %.2g)", worst_d);
    hd_profile_free(&surf[i]);
  }
}

/* The published default ratios (include/humpdyn/tandem.h's source, the
   TNO example file of docs/tyres.md) for a tyre of radius R. */
static hd_cam tnocam(double R)
{
  hd_cam c = {1.471 * R, 0.9622 * R, 1.5174, 0.8335 * 0.4204 * R, 2};
  return c;
}

static void flat_and_ramp(void)
{
  hd_cam cam = tnocam(0.381);
  hd_profile flat;
  hd_profile_init(&flat);
  push(&flat, 0, 5, HD_PIECE_LINE, 0, 0, 0, 0);
  double worst = 0.0;
  for (int k = 0; k <= 100; k++) {
    double out[4];
    hd_tandem_at(&flat, &cam, -1 + 7 * k / 100.0, out);
    for (int i = 0; i < 4; i++)
      worst = fmax(worst, fabs(out[i]));
    worst = fmax(worst, fabs(hd_footprint_at(&flat, 0.16, -1 + 7 * k / 100.0, NULL)));
  }
  tap_ok(worst == 0.0, "a flat road: the tandem's height and slope and the footprint are zero");
  hd_profile ph, ps;
  double err;
  tap_ok(hd_tandem_build(&flat, &cam, 1e-9, &ph, &ps, &err) == HD_OK && ph.n == 0 && ps.n == 0,
         "a flat road: the built profiles have no pieces");
  hd_profile_free(&ph);
  hd_profile_free(&ps);
  hd_profile_free(&flat);

  /* a ramp of slope m, 100 m long */
  const double m = 0.002;
  hd_profile ramp;
  hd_profile_init(&ramp);
  push(&ramp, 0, 100, HD_PIECE_LINE, 0, m, 0, 0);
  /* the cam's offset above the road on slope m: max over d of m d - lift(d)
     (the convex conjugate), by brute force over a million points */
  double off = 0.0;
  for (int k = -1000000; k <= 1000000; k++) {
    double d = cam.a * k / 1000000.0;
    double g = m * d - hd_cam_lift(&cam, d, NULL);
    if (g > off)
      off = g;
  }
  double wh = 0.0, ws = 0.0, wf = 0.0;
  for (int k = 0; k <= 200; k++) {
    double s = 10 + 80 * k / 200.0, out[4];
    hd_tandem_at(&ramp, &cam, s, out);
    wh = fmax(wh, fabs(out[0] - (m * s + off)));
    ws = fmax(ws, fabs(out[2] - m) + fabs(out[1] - m));
    wf = fmax(wf, fabs(hd_footprint_at(&ramp, 0.16, s, NULL) - m * s));
  }
  tap_ok(off < 1e-7, "a gentle ramp (slope %g): the cam rides %.3g m above the road (less than 0.1 um)", m, off);
  tap_ok(wh < 1e-12, "a gentle ramp: the tandem's effective height is the road's plus that offset (worst %.2g m)", wh);
  tap_ok(ws < 1e-10, "a gentle ramp: the effective slope and the height's derivative are the ramp's (worst %.2g)", ws);
  tap_ok(wf < 1e-12, "a gentle ramp: the footprint is the road (worst %.2g m)", wf);
  hd_profile_free(&ramp);
}

/* One cam over a step of height h at xs, in closed form: its contour
   mirrored (the nearest point of the step's top edge touches it). */
static double cam_over_step(const hd_cam *cam, double h, double xs, double X)
{
  if (X >= xs)
    return h;
  double d = xs - X;
  if (d > cam->a)
    return 0.0;
  return fmax(0.0, h - hd_cam_lift(cam, d, NULL));
}

static void step(void)
{
  const double h = 0.05, xs = 1.0;
  hd_cam cam = tnocam(0.381);
  hd_profile st;
  hd_profile_init(&st);
  push(&st, 0, xs, HD_PIECE_LINE, 0, 0, 0, 0);
  push(&st, xs, xs + 3, HD_PIECE_LINE, h, 0, 0, 0);
  hd_profile ph, ps, pf;
  double err, errf;
  hd_status s1 = hd_tandem_build(&st, &cam, 1e-9, &ph, &ps, &err);
  tap_ok(s1 == HD_OK, "a step: the tandem builds (%zu pieces, error bound %.2g m)", ph.n, err);
  hd_status s2 = hd_footprint_build(&st, 0.16, 1e-9, &pf, &errf);
  tap_ok(s2 == HD_OK, "a step: the footprint builds (%zu pieces)", pf.n);
  double wa = 0.0, wp = 0.0, wsl = 0.0, wfp = 0.0;
  for (int k = 0; k <= 2000; k++) {
    double s = 0.2 + 1.2 * k / 2000.0, out[4];
    double wf = cam_over_step(&cam, h, xs, s + cam.ls / 2), wr = cam_over_step(&cam, h, xs, s - cam.ls / 2);
    hd_tandem_at(&st, &cam, s, out);
    wa = fmax(wa, fabs(out[0] - 0.5 * (wf + wr)));
    wsl = fmax(wsl, fabs(out[2] - (wf - wr) / cam.ls));
    double z, dz, ddz;
    hd_profile_eval(&ph, s, &z, &dz, &ddz);
    wp = fmax(wp, fabs(z - 0.5 * (wf + wr)));
    hd_profile_eval(&ps, s, &z, &dz, &ddz);
    wp = fmax(wp, fabs(z - (wf - wr) / cam.ls));
    double ramp = fmin(h, fmax(0.0, h * (s + 0.08 - xs) / 0.16));
    hd_profile_eval(&pf, s, &z, &dz, &ddz);
    wfp = fmax(wfp, fabs(z - ramp) + fabs(hd_footprint_at(&st, 0.16, s, NULL) - ramp));
  }
  tap_ok(wa < 1e-12, "a step: the tandem's height is the mean of the two cams' mirrored contours (worst %.2g m)", wa);
  tap_ok(wsl < 1e-10, "a step: its slope is their difference over l_s (worst %.2g)", wsl);
  tap_ok(wp <= 1.5 * err + 1e-12 && err <= 1e-9, "a step: the built profiles are within their bound (worst %.2g m)", wp);
  tap_ok(wfp < 2e-9, "a step: the footprint is a ramp over the contact length (worst %.2g m)", wfp);
  /* the two stages: the front cam reaches the step l_s earlier than the rear */
  double out_a[4], out_b[4];
  hd_tandem_at(&st, &cam, xs - cam.ls / 2, out_a); /* the front cam at the edge: half the height */
  hd_tandem_at(&st, &cam, xs + cam.ls / 2, out_b); /* both on top */
  tap_near(out_a[0], 0.5 * (h + cam_over_step(&cam, h, xs, xs - cam.ls)), 1e-12,
           "a step: with the front cam on the edge the height is (h + the rear cam's) / 2");
  tap_near(out_b[0], h, 1e-15, "a step: with both cams past the edge the height is h");
  hd_profile_free(&ph);
  hd_profile_free(&ps);
  hd_profile_free(&pf);
  hd_profile_free(&st);
}

static void built_humps(void)
{
  hd_cam cam = tnocam(0.381);
  hd_profile surf, ph, ps, pf;
  hd_profile_init(&surf);
  humps(&surf, 10, 0.1, 0.5);
  double err, errf;
  hd_status st = hd_tandem_build(&surf, &cam, 1e-9, &ph, &ps, &err);
  tap_ok(st == HD_OK, "ten circular humps: the tandem builds (%zu pieces, bound %.2g m)", ph.n, err);
  tap_ok(ph.n == ps.n, "the height and slope profiles share their pieces (%zu, %zu)", ph.n, ps.n);
  int same = 1;
  for (size_t k = 0; k < ph.n && k < ps.n; k++)
    same = same && ph.pieces[k].s0 == ps.pieces[k].s0 && ph.pieces[k].s1 == ps.pieces[k].s1;
  tap_ok(same, "... on the same breakpoints");
  double wh = 0.0, wsl = 0.0;
  for (int k = 0; k <= 5000; k++) {
    double s = -0.6 + 8.5 * k / 5000.0, out[4], z, dz, ddz;
    hd_tandem_at(&surf, &cam, s, out);
    hd_profile_eval(&ph, s, &z, &dz, &ddz);
    wh = fmax(wh, fabs(z - out[0]));
    hd_profile_eval(&ps, s, &z, &dz, &ddz);
    wsl = fmax(wsl, fabs(z - out[2]));
  }
  tap_ok(wh <= 1.5 * err + 1e-12 && wsl <= 1.5 * err + 1e-12,
         "ten humps: the profiles match the exact tandem at 5001 points (%.2g m, %.2g)", wh, wsl);
  st = hd_footprint_build(&surf, 0.16, 1e-9, &pf, &errf);
  double wf = 0.0;
  for (int k = 0; k <= 5000 && st == HD_OK; k++) {
    double s = -0.6 + 8.5 * k / 5000.0, z, dz, ddz;
    hd_profile_eval(&pf, s, &z, &dz, &ddz);
    wf = fmax(wf, fabs(z - hd_footprint_at(&surf, 0.16, s, NULL)));
  }
  tap_ok(st == HD_OK && wf <= 1.5 * errf + 1e-12, "ten humps: the footprint profile matches (%zu pieces, %.2g m)", pf.n, wf);
  hd_profile_free(&ph);
  hd_profile_free(&ps);
  hd_profile_free(&pf);
  hd_profile_free(&surf);
}

static void wall(void)
{
  hd_cam cam = tnocam(0.381); /* b_e = 0.367 m */
  hd_profile surf, ph, ps;
  hd_profile_init(&surf);
  push(&surf, 0, 0.5, HD_PIECE_LINE, 0.5, 0, 0, 0); /* a block higher than b_e */
  double err;
  tap_ok(hd_tandem_build(&surf, &cam, 1e-9, &ph, &ps, &err) == HD_EDISCONT,
         "a wall higher than b_e: the tandem is refused as discontinuous");
  hd_profile_free(&surf);
}

static void checks(void)
{
  hd_cam ok = tnocam(0.381);
  tap_ok(hd_cam_check(&ok, 0.16) == NULL, "the default cam is valid");
  struct {
    hd_cam c;
    double L;
    const char *name;
  } bad[] = {
    {{0.5, 0.0, 1.5, 0.1, 2}, 0.16, "b_e"},  {{0.5, -1, 1.5, 0.1, 2}, 0.16, "b_e"},
    {{0.5, 0.3, 0.9, 0.1, 2}, 0.16, "c_e"},  {{0.0, 0.3, 1.5, 0.1, 2}, 0.16, "a_e"},
    {{0.5, 0.3, 1.5, 0.2, 2}, 0.16, "l_s"},  {{0.5, 0.3, 1.5, 0.0, 2}, 0.16, "l_s"},
    {{0.5, 0.3, 1.5, 0.1, 0}, 0.16, "cams"}, {{0.5, 0.3, 1.5, 0.1, 2}, 0.0, "contact_length"},
  };
  for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
    const char *got = hd_cam_check(&bad[i].c, bad[i].L);
    tap_ok(got != NULL && strcmp(got, bad[i].name) == 0, "a bad cam is refused naming %s (got %s)", bad[i].name,
           got ? got : "nothing");
  }
}

int main(void)
{
  disc_is_envelope();
  flat_and_ramp();
  step();
  built_humps();
  wall();
  checks();
  return tap_done();
}
