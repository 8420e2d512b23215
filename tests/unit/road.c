/*
** tests/unit/road.c: wheel-input profiles: the critical spacing of Eq 4.1
** against Table 4.1, the thesis profile against an independent
** transcription of Appendix C's if/elseif chain, the boundary rule, and
** the analytic slopes and curvatures of every piece kind, and a road with
** per-input profiles (a cushion's: aligned, measured and freed with its
** tracks), and the simulator's reading of a cubic (its polynomial, set by
** hd_profile_push) against the Hermite form the road documents.
*/
#include <math.h>
#include <stdlib.h>

#include "humpdyn/road.h"
#include "piece.h"
#include "tap.h"

/* Appendix C (C10h_span_greater_Scr.m) for n humps: the profile height at
   time t, with the script's boundary times accumulated as printed and its
   branch order (the first matching branch wins). */
static double appendix_c(double t, double v, double r, double R, double S, int n, double t0)
{
  double th = asin(R / (R + r)), xs = r * cos(th);
  double S_cr = 2 * (R + r) * cos(th) - 2 * r;
  double tk[64];
  tk[0] = t0;
  for (int k = 1; k < 2 * n; k++)
    tk[k] = tk[k - 1] + (k % 2 == 1 ? (2 * xs) / v : (S - S_cr) / v);
  if (t < tk[0])
    return 0.0;
  for (int k = 0; k < 2 * n - 1; k++) {
    if (t >= tk[k] && t <= tk[k + 1]) {
      if (k % 2 == 1)
        return 0.0;
      double q = v * (t - tk[k]);
      return sqrt(r * r - q * q + 2 * q * xs - xs * xs);
    }
  }
  return 0.0;
}

static void table_4_1(void)
{
  /* Table 4.1 prints centimetres but the values are metres; the tyres are
     13, 15, 19 in taken as radii R = inch * 2.54 / 100 (Appendix A) */
  const double inch[3] = {13, 15, 19}, h[2] = {0.075, 0.10};
  const double printed[3][2] = {{0.3197, 0.3515}, {0.3511, 0.3872}, {0.4086, 0.4527}};
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 2; j++) {
      double s = hd_critical_spacing(h[j], inch[i] * 2.54 / 100);
      char name[96];
      snprintf(name, sizeof name, "S_cr(R = %g in, h = %g m) = %.4f m matches Table 4.1 (%.4f)", inch[i], h[j], s,
               printed[i][j]);
      tap_near(s, printed[i][j], 0.6e-4, name);
    }
}

static void appendix_c_profile(void)
{
  const double R = 15 * 2.54 / 100, r = 0.10, S = 0.5, v = 20 / 3.6;
  hd_profile pr;
  tap_ok(hd_profile_thesis_circular(&pr, 10, r, R, S) == 0, "10-hump thesis profile builds");
  tap_ok(pr.n == 19, "10 caps and 9 flats");
  double worst_front = 0, worst_rear = 0;
  double delay = 2.814 / v;
  for (int k = 0; k <= 20000; k++) {
    double t = 1e-4 * k, z, dz, ddz;
    hd_profile_eval(&pr, v * t, &z, &dz, &ddz);
    double e = fabs(z - appendix_c(t, v, r, R, S, 10, 0.0));
    if (e > worst_front)
      worst_front = e;
    hd_profile_eval(&pr, v * t - 2.814, &z, &dz, &ddz);
    e = fabs(z - appendix_c(t, v, r, R, S, 10, delay));
    if (e > worst_rear)
      worst_rear = e;
  }
  tap_ok(worst_front < 1e-12, "front profile = Appendix C at t = 0:1e-4:2 (max error %.2g m)", worst_front);
  tap_ok(worst_rear < 1e-12, "rear profile = Appendix C delayed by car_span/v (max error %.2g m)", worst_rear);
  double z, dz, ddz;
  hd_profile_eval(&pr, 0.0, &z, &dz, &ddz);
  tap_near(z, r * R / (R + r), 1e-15, "at t = 0 the front wheel is already on the first hump (r sin theta)");
  /* boundary rule: the end of a cap belongs to the cap, the start of the
     next cap to the flat before it */
  double s1 = pr.pieces[0].s1, s2 = pr.pieces[1].s1;
  hd_profile_eval(&pr, s1, &z, &dz, &ddz);
  tap_ok(z > 0.07, "at the end of hump 1 Appendix C gives the hump formula");
  hd_profile_eval(&pr, s2, &z, &dz, &ddz);
  tap_ok(z == 0.0, "at the start of hump 2 Appendix C gives the flat (first matching branch)");
  hd_profile_free(&pr);

  /* below S_cr: continuous heights at the inner joins, no flats */
  tap_ok(hd_profile_thesis_circular(&pr, 3, r, R, 0.1) == 0 && pr.n == 3, "S < S_cr: three caps, no flats");
  double th2 = acos((0.1 / 2 + r) / (R + r));
  double za, zb, d1, d2;
  hd_piece_eval(&pr.pieces[0], pr.pieces[0].s1, &za, &d1, &ddz);
  hd_piece_eval(&pr.pieces[1], pr.pieces[1].s0, &zb, &d2, &ddz);
  tap_near(za, r * sin(th2), 1e-15, "S < S_cr: a cap ends at Appendix A's h*_2 = r sin(theta_2)");
  tap_near(zb, za, 1e-15, "S < S_cr: the next cap starts at the same height");
  hd_profile_free(&pr);
  hd_profile_thesis_circular(&pr, 2, r, R, hd_critical_spacing(r, R));
  tap_ok(pr.n == 2 || (pr.n == 3 && pr.pieces[1].s1 - pr.pieces[1].s0 < 1e-15),
         "at S = S_cr the two definitions meet (no flat)");
  hd_profile_free(&pr);
  tap_ok(hd_profile_thesis_circular(&pr, 0, r, R, 0.5) != 0, "n = 0 is refused");
  tap_ok(hd_profile_thesis_circular(&pr, 2, r, R, -0.1) != 0, "a negative gap is refused");
}

/* slopes and curvatures against central differences */
static void piece_derivatives(void)
{
  hd_piece p[4] = {
    {0.0, 2.0, HD_PIECE_LINE, {0.1, 0.05, 0, 0}, {0, 0, 0, 0}},
    {0.0, 1.0, HD_PIECE_ARC, {0.5, -3.0, 3.2, 1.0}, {0, 0, 0, 0}},
    {0.0, 1.5, HD_PIECE_SINE, {0.05, 2 * M_PI / 1.5, 0.06, -M_PI / 2}, {0, 0, 0, 0}},
    {0.0, 0.7, HD_PIECE_CUBIC, {0.0, 0.3, 0.05, -0.2}, {0, 0, 0, 0}},
  };
  const char *names[4] = {"line", "arc", "sine", "cubic"};
  for (int k = 0; k < 4; k++) {
    double worst1 = 0, worst2 = 0;
    for (int i = 1; i < 20; i++) {
      double s = p[k].s0 + (p[k].s1 - p[k].s0) * i / 20.0, h = 1e-5;
      double z0, d0, c0, zp, dp, cp, zm, dm, cm;
      hd_piece_eval(&p[k], s, &z0, &d0, &c0);
      hd_piece_eval(&p[k], s + h, &zp, &dp, &cp);
      hd_piece_eval(&p[k], s - h, &zm, &dm, &cm);
      worst1 = fmax(worst1, fabs((zp - zm) / (2 * h) - d0));
      worst2 = fmax(worst2, fabs((dp - dm) / (2 * h) - c0));
    }
    tap_ok(worst1 < 1e-8 && worst2 < 1e-6, "%s piece: slope and curvature agree with differences (%.1e, %.1e)", names[k],
           worst1, worst2);
  }
  double z, dz, ddz;
  hd_piece_eval(&p[3], 0.0, &z, &dz, &ddz);
  int ok = fabs(z) < 1e-15 && fabs(dz - 0.3) < 1e-15;
  hd_piece_eval(&p[3], 0.7, &z, &dz, &ddz);
  tap_ok(ok && fabs(z - 0.05) < 1e-15 && fabs(dz + 0.2) < 1e-14, "cubic piece meets its end values and slopes");
}

/* A line from s0 to s1 rising by h. */
static void push_ramp(hd_profile *pr, double s0, double s1, double h)
{
  hd_piece p = {.s0 = s0, .s1 = s1, .kind = HD_PIECE_LINE, .c = {0.0, h / (s1 - s0), 0.0, 0.0}};
  hd_profile_push(pr, &p);
}

static void per_input_road(void)
{
  hd_road r;
  hd_road_init(&r);
  tap_ok(r.n_inputs == 0 && r.inputs == NULL, "a new road has no per-input profiles");
  push_ramp(&r.track[1], 3.0, 4.0, 0.1);
  r.inputs = calloc(3, sizeof *r.inputs);
  r.n_inputs = 3;
  for (int j = 0; j < 3; j++)
    hd_profile_init(&r.inputs[j]);
  push_ramp(&r.inputs[0], 2.0, 2.5, 0.075); /* the earliest onset of all */
  push_ramp(&r.inputs[1], 2.5, 6.0, 0.075); /* the longest */
  /* input 3 stays flat: no pieces */
  double origin = hd_road_align(&r);
  tap_ok(origin == 2.0 && r.x_origin == 2.0, "the origin is the earliest onset of the tracks and the inputs (%g)", origin);
  tap_ok(r.inputs[0].pieces[0].s0 == 0.0 && r.inputs[1].pieces[0].s0 == 0.5 && r.track[1].pieces[0].s0 == 1.0,
         "tracks and inputs move together");
  tap_ok(hd_road_length(&r) == 4.0, "the length is the last end of any profile (%g)", hd_road_length(&r));
  hd_road_free(&r);
  tap_ok(r.n_inputs == 0 && r.inputs == NULL, "freed with the road");
}

/* A cubic pushed onto a profile is read by the simulator through its
   polynomial in s - s0 (hd_piece_read): the same value, slope and
   curvature as the Hermite form to rounding, clamped at the ends alike;
   the other kinds are read by the formula itself, bit for bit. */
static void cubic_polynomial(void)
{
  hd_profile pr;
  hd_profile_init(&pr);
  hd_piece c = {1.25, 1.2573, HD_PIECE_CUBIC, {0.0312, 0.81, 0.0367, 0.64}, {0, 0, 0, 0}};
  hd_piece a = {0.0, 1.0, HD_PIECE_ARC, {0.5, -3.0, 3.2, 1.0}, {0, 0, 0, 0}};
  tap_ok(hd_profile_push(&pr, &c) == HD_OK && hd_profile_push(&pr, &a) == HD_OK, "pushed");
  double worst = 0.0;
  int same = 1;
  for (int i = -2; i <= 102; i++) {
    double s = c.s0 + (c.s1 - c.s0) * i / 100.0, z, dz, ddz, z2, dz2, ddz2;
    hd_piece_formula(&pr.pieces[0], s, &z, &dz, &ddz);
    hd_piece_read(&pr.pieces[0], s, &z2, &dz2, &ddz2);
    double e[3] = {fabs(z2 - z) / (fabs(z) + 1e-3), fabs(dz2 - dz) / (fabs(dz) + 1e-1), fabs(ddz2 - ddz) / (fabs(ddz) + 1.0)};
    for (int k = 0; k < 3; k++)
      worst = e[k] > worst ? e[k] : worst;
    s = a.s0 + (a.s1 - a.s0) * i / 100.0;
    hd_piece_formula(&pr.pieces[1], s, &z, &dz, &ddz);
    hd_piece_read(&pr.pieces[1], s, &z2, &dz2, &ddz2);
    same &= z == z2 && dz == dz2 && ddz == ddz2;
  }
  tap_ok(worst < 1e-12, "a cubic's polynomial equals its Hermite form to rounding, clamped alike (worst %.1e)", worst);
  tap_ok(same, "an arc is read by its formula, bit for bit");
  hd_profile_free(&pr);
}

int main(void)
{
  cubic_polynomial();
  per_input_road();
  table_4_1();
  appendix_c_profile();
  piece_derivatives();
  return tap_done();
}
