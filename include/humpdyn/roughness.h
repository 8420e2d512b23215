/*
** include/humpdyn/roughness.h: random road profiles of ISO 8608 classes on
** two correlated wheel tracks.
**
** ISO 8608 reports a road's displacement power spectral density (one-sided,
** m^3, against the spatial frequency n in cycles/m) as
**     G_d(n) = G_d(n0) (n / n0)^-w,   n0 = 0.1 cycles/m,
** and classes it by G_d(n0): the classes A to H have the geometric means
** 16, 64, 256, ... 262 144 x 10^-6 m^3 (each 4 times the last), with limits
** at half and twice the mean.
**
** A profile is the sum of harmonics at the spectral lines n_k = k / L of
** the road's length L in [n_lo, n_hi] (the random phase method of
** Shinozuka and Jan, J. Sound Vib. 25 (1972) 111-128): line k has the
** amplitude sqrt(2 G_d(n_k) / L) on both tracks and a phase uniform in
** [0, 2 pi) from GSL's MT19937 generator seeded with `seed`; the right
** track's phase differs from the left's by delta_k, uniform in
** [-D_k, D_k] with sin(D_k) / D_k = gamma(n_k), so the expected coherency
** (the normalised cross spectrum) is gamma(n_k) while each track keeps the
** spectrum exactly.  Coherence models:
**   isotropic   the surface is a homogeneous, isotropic random field
**               (Dodds and Robson, J. Sound Vib. 31 (1973) 175-183); for a
**               profile spectrum n^-w the coherency of tracks B apart is
**               gamma(n) = 2^(1-nu) u^nu K_nu(u) / Gamma(nu),
**               nu = w / 2, u = 2 pi n B (derived in docs/roads-reference.md)
**   independent gamma = 0 (independent phases)
**   identical   gamma = 1 (the same profile on both tracks)
** Heights and slopes at nodes x_j = j L / N are exact (inverse FFTs of the
** line spectrum and of its derivative); the profile is periodic in L.
*/
#ifndef HUMPDYN_ROUGHNESS_H
#define HUMPDYN_ROUGHNESS_H

#include <stddef.h>

#include "humpdyn/status.h"

typedef enum hd_coherence { HD_COHERENCE_ISOTROPIC, HD_COHERENCE_INDEPENDENT, HD_COHERENCE_IDENTICAL } hd_coherence;

typedef struct hd_roughness_spec {
  double gd0;         /* G_d(n0), m^3 */
  double n0;          /* reference spatial frequency, cycles/m (ISO 8608: 0.1) */
  double waviness;    /* w (ISO 8608: 2) */
  double length;      /* L, m */
  double n_lo, n_hi;  /* the band of the spectral lines, cycles/m */
  double dx;          /* largest node spacing, m */
  double track;       /* B, the lateral distance between the two tracks, m */
  int coherence;      /* hd_coherence */
  unsigned long seed;
} hd_roughness_spec;

/* G_d(n0) of an ISO 8608 class 'A'..'H' (its geometric mean), or -1. */
double hd_iso8608_class_gd0(char cls);

/* The isotropic coherency of tracks `track` apart at n (cycles/m), for a
   profile spectrum of waviness w. */
double hd_isotropic_coherency(double n, double track, double waviness);

typedef struct hd_roughness {
  size_t n;          /* intervals: nodes 0..n, x_j = j * length / n */
  double length;
  double *z[2];      /* heights (m) of the right (0) and left (1) track, n + 1 each */
  double *dz[2];     /* slopes */
  size_t lines;      /* spectral lines used */
} hd_roughness;

/* Generate; returns HD_OK, or with a message in err HD_EINPUT (a bad spec,
   no lines in the band, too many nodes), HD_ENOMEM or HD_ENUMERIC (the FFT
   failed); nothing is left to free then.  Free with hd_roughness_free. */
hd_status hd_roughness_generate(const hd_roughness_spec *spec, hd_roughness *out, char *err, size_t errlen);
void hd_roughness_free(hd_roughness *r);

#endif
