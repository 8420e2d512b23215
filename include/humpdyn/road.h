/*
** include/humpdyn/road.h: road inputs as functions of distance.
**
** A wheel-input profile is a piecewise function z(s) of the distance s
** along one wheel track, zero outside its pieces.  It is what a wheel's
** road input sees: for the `thesis` input model, the Appendix C contact-
** point profile; for `point`, the surface; for `envelope`, the path of a
** rigid tyre's centre (minus its radius).  A profile does not depend on
** speed: wheel j at time t reads z(v t - offset_j), so the same profile
** serves every speed of a sweep.
**
** Piece boundaries are the profile's breakpoints: the simulator stops and
** restarts there, and inside a step it evaluates the piece's own formula
** (one-sided limits at its ends), so a step that ends on a hump edge never
** sees the value after the jump.
*/
#ifndef HUMPDYN_ROAD_H
#define HUMPDYN_ROAD_H

#include <stddef.h>

#include "humpdyn/status.h"

typedef enum hd_piece_kind {
  HD_PIECE_LINE,      /* z = c0 + c1 (s - s0) */
  HD_PIECE_ARC,       /* z = c1 + c3 sqrt(c2^2 - (s - c0)^2): circle centre (c0, c1), radius c2, c3 = +1 upper half, -1 lower */
  HD_PIECE_SINE,      /* z = c0 sin(c1 (s - s0) + c3) + c2 (half sines, haversines) */
  HD_PIECE_CUBIC      /* Hermite: z(s0) = c0, z'(s0) = c1, z(s1) = c2, z'(s1) = c3 */
} hd_piece_kind;

typedef struct hd_piece {
  double s0, s1; /* extent [s0, s1] */
  int kind;      /* hd_piece_kind */
  double c[4];
  double m[4];   /* a cubic's polynomial in s - s0, m0 + m1 x + m2 x^2 + m3 x^3 (hd_profile_push
                    sets it from c; the simulator reads a cubic by it: no division per call) */
} hd_piece;

typedef struct hd_profile {
  size_t n;          /* pieces, contiguous: pieces[k].s1 == pieces[k+1].s0 */
  size_t cap;
  hd_piece *pieces;  /* z = 0 before pieces[0].s0 and after pieces[n-1].s1 */
  int soft;          /* 1: where two cubic pieces meet with the same value and
                        slope (a node of a fitted function, tandem.h) the join is
                        not a breakpoint: the simulator reads the profile by
                        position across it; 0 (default): every join is one */
} hd_profile;

/* Value, slope and curvature of a piece at s (s is clamped to the piece,
   so the formula gives one-sided limits at its ends). */
void hd_piece_eval(const hd_piece *p, double s, double *z, double *dz, double *ddz);

void hd_profile_init(hd_profile *pr);
void hd_profile_free(hd_profile *pr);
/* Append a piece; returns HD_OK or HD_ENOMEM. */
hd_status hd_profile_push(hd_profile *pr, const hd_piece *p);
/* Move every piece by d along s. */
void hd_profile_shift(hd_profile *pr, double d);

/* The join before piece k (0 < k < n) of a soft profile is smooth: both
   pieces cubic, the same value and slope there (exactly, as the fitted
   profiles of tandem.h make them). */
int hd_profile_soft_join(const hd_profile *pr, size_t k);

/* Index of the piece that holds s, with the boundary rule of the thesis's
   Appendix C: before the first piece (s < s0 of piece 0) and after the
   last, -1 (z = 0); the first piece is closed, [s0, s1]; later pieces are
   (s0, s1], so at a shared boundary the earlier piece wins. */
long hd_profile_find(const hd_profile *pr, double s);

/* z, dz/ds, d2z/ds2 at s by hd_profile_find's rule. */
void hd_profile_eval(const hd_profile *pr, double s, double *z, double *dz, double *ddz);

/* Critical spacing of the thesis (Eq 4.1): the gap at which a tyre of
   radius R rests on two circular humps of radius (= height) r and on the
   road at once: S_cr = 2 (R + r) cos(theta) - 2 r, theta = asin(R/(R+r)). */
double hd_critical_spacing(double r, double R);

/* The thesis's wheel input over a train of n circular humps of height
   (= radius) r with edge-to-edge gap S, for a tyre of radius R (Appendix C):
   each hump is the cap of the hump circle between the contact angles,
   traversed by the contact point at the vehicle's speed, starting at s = 0.
   For S >= S_cr (Appendix C) the caps run between +-x* = +-r cos(theta)
   and are separated by flats of length S - S_cr; for S < S_cr (not covered
   by Appendix C) the inner edges use Appendix A's contact angle theta_2 =
   acos((S/2 + r)/(R + r)), where the tyre rests on two humps, and there is
   no flat: see docs/thesis-notes.md.  Returns HD_OK, HD_EINPUT (n < 1,
   r <= 0, R <= 0, S < 0) or HD_ENOMEM (nothing is left allocated then). */
hd_status hd_profile_thesis_circular(hd_profile *pr, int n, double r, double R, double S);

/* The road of a case: a profile per track and where it starts.  A road
   whose height varies across the lane (cushion{}) is built for one model's
   inputs: then input j < n_inputs reads its own profile inputs[j] (the
   road under its lateral position and tyre width), not a track, and
   n_inputs must be the model's number of inputs. */
typedef struct hd_road {
  hd_profile track[2];     /* 0: right track (inputs with y < 0), 1: left (y >= 0) */
  hd_profile slope[2];     /* each track's effective slope (an enveloping tyre's, tandem.h);
                              no pieces: the slope is d(track)/ds */
  double track_offset[2];  /* distance added before each track's profile starts */
  double x_origin;         /* front wheel centre position (m, x = 0 at the first obstacle's
                              leading foot) when the profile's s = 0 passes under it */
  size_t n_inputs;         /* 0, or the number of inputs of the model it was built for */
  hd_profile *inputs;      /* per input, when n_inputs > 0 (owned by the road) */
  hd_profile *input_slopes; /* per input beside inputs: its effective slope (an enveloping
                              tyre's); no pieces: the slope is d(inputs[j])/ds */
} hd_road;

void hd_road_init(hd_road *r);
void hd_road_free(hd_road *r);

/* Put s = 0 where the first wheel input of either track (or of any
   per-input profile) leaves zero: all (and their slopes) move back by the
   earliest of their first pieces' starts, which becomes x_origin (0 for a
   road without pieces) and is returned. */
double hd_road_align(hd_road *r);

/* The distance the wheel inputs cover from s = 0: the largest end of the
   tracks' and per-input profiles' last pieces (0 without pieces). */
double hd_road_length(const hd_road *r);

/* Track k's effective slope and its derivative at s: the slope profile's,
   or d/ds and d2/ds2 of the track where it has none. */
void hd_road_slope(const hd_road *r, int k, double s, double *slope, double *dslope);

#endif
