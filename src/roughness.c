/*
** src/roughness.c: random road profiles of ISO 8608 classes on two
** correlated tracks (include/humpdyn/roughness.h).
*/
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fft_halfcomplex.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sf_bessel.h>
#include <gsl/gsl_sf_gamma.h>

#include "humpdyn/roughness.h"

double hd_iso8608_class_gd0(char cls)
{
  if (cls < 'A' || cls > 'H')
    return -1.0;
  return 16e-6 * pow(4.0, (double)(cls - 'A'));
}

double hd_isotropic_coherency(double n, double track, double waviness)
{
  double nu = 0.5 * waviness, u = 2.0 * M_PI * fabs(n) * track;
  if (u == 0.0)
    return 1.0;
  if (u > 700.0)
    return 0.0;
  gsl_sf_result k;
  if (gsl_sf_bessel_Knu_e(nu, u, &k) != GSL_SUCCESS)
    return 0.0;
  return exp((1.0 - nu) * M_LN2 + nu * log(u) + log(k.val) - gsl_sf_lngamma(nu));
}

/* D in [0, pi] with sin(D) / D = g (g in [0, 1]), by bisection: the
   half-width of the uniform phase difference whose mean cosine is g. */
static double phase_halfwidth(double g)
{
  if (g >= 1.0)
    return 0.0;
  if (g <= 0.0)
    return M_PI;
  double lo = 0.0, hi = M_PI;
  for (int i = 0; i < 200 && hi - lo > 1e-15; i++) {
    double mid = 0.5 * (lo + hi);
    if (sin(mid) / mid > g)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

void hd_roughness_free(hd_roughness *r)
{
  for (int t = 0; t < 2; t++) {
    free(r->z[t]);
    free(r->dz[t]);
    r->z[t] = r->dz[t] = NULL;
  }
  r->n = 0;
}

/* Heights (deriv = 0) or slopes (deriv = 1) at the N nodes from the line
   amplitudes and phases: a backward half-complex FFT of length N of
   (A_k / 2) e^(i phi_k), times i 2 pi n_k for the slopes. */
static int synthesise(size_t N, size_t k0, size_t k1, double L, const double *amp, const double *phase, int deriv,
                      double *out, gsl_fft_halfcomplex_wavetable *wt, gsl_fft_real_workspace *ws)
{
  memset(out, 0, N * sizeof *out);
  for (size_t k = k0; k <= k1; k++) {
    double a = 0.5 * amp[k - k0], ph = phase[k - k0];
    double re = a * cos(ph), im = a * sin(ph);
    if (deriv) {
      double w = 2.0 * M_PI * (double)k / L;
      double r2 = -w * im, i2 = w * re;
      re = r2;
      im = i2;
    }
    out[2 * k - 1] = re;
    out[2 * k] = im;
  }
  /* the backward transform sums over +-k: 2 Re((A/2) e^(i phi) e^(2 pi i k j / N)) */
  return gsl_fft_halfcomplex_backward(out, 1, N, wt, ws) == GSL_SUCCESS ? 0 : -1;
}

hd_status hd_roughness_generate(const hd_roughness_spec *s, hd_roughness *out, char *err, size_t errlen)
{
  memset(out, 0, sizeof *out);
  if (!(s->gd0 > 0.0) || !(s->n0 > 0.0) || !(s->waviness > 0.0) || !(s->length > 0.0) || !(s->dx > 0.0) ||
      !(s->n_lo > 0.0) || !(s->n_hi > s->n_lo) || !(s->track >= 0.0) || !isfinite(s->length)) {
    snprintf(err, errlen, "a random road needs G_d(n0), n0, waviness, length, dx > 0, 0 < n_lo < n_hi and track >= 0");
    return HD_EINPUT;
  }
  double L = s->length;
  size_t k0 = (size_t)ceil(s->n_lo * L - 1e-9), k1 = (size_t)floor(s->n_hi * L + 1e-9);
  if (k0 < 1)
    k0 = 1;
  if (k1 < k0) {
    snprintf(err, errlen, "no spectral line k / L (L = %g m) lies in [%g, %g] cycles/m: a longer road, or a wider band", L,
             s->n_lo, s->n_hi);
    return HD_EINPUT;
  }
  /* nodes: at most dx apart, and more than twice the highest line's index */
  double want = ceil(L / s->dx);
  if (want < 2.0 * (double)k1 + 2.0)
    want = 2.0 * (double)k1 + 2.0;
  if (want > 1e6) { /* 44 km at the default spacing; more would only cost memory */
    snprintf(err, errlen, "the road would need %.0f nodes (length %g m at dx %g m): at most 1e6", want, L, s->dx);
    return HD_EINPUT;
  }
  size_t N = (size_t)want;
  size_t nl = k1 - k0 + 1;
  double *amp = malloc(nl * sizeof *amp), *ph[2], *buf = malloc(N * sizeof *buf);
  ph[0] = malloc(nl * sizeof(double));
  ph[1] = malloc(nl * sizeof(double));
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_fft_halfcomplex_wavetable *wt = gsl_fft_halfcomplex_wavetable_alloc(N);
  gsl_fft_real_workspace *ws = gsl_fft_real_workspace_alloc(N);
  hd_status rc = HD_ENOMEM;
  if (amp == NULL || ph[0] == NULL || ph[1] == NULL || buf == NULL || rng == NULL || wt == NULL || ws == NULL) {
    snprintf(err, errlen, "out of memory");
    goto done;
  }
  gsl_rng_set(rng, s->seed);
  for (size_t k = k0; k <= k1; k++) {
    double n = (double)k / L;
    double g = s->gd0 * pow(n / s->n0, -s->waviness);
    amp[k - k0] = sqrt(2.0 * g / L);
    /* every line draws the same numbers whatever the coherence model, so
       the left track of a seed is the same under every model */
    double phi = 2.0 * M_PI * gsl_rng_uniform(rng);
    double v = gsl_rng_uniform(rng);
    double gamma = s->coherence == HD_COHERENCE_IDENTICAL     ? 1.0
                   : s->coherence == HD_COHERENCE_INDEPENDENT ? 0.0
                                                              : hd_isotropic_coherency(n, s->track, s->waviness);
    double D = phase_halfwidth(gamma);
    ph[1][k - k0] = phi;
    ph[0][k - k0] = phi + D * (2.0 * v - 1.0);
  }
  out->n = N;
  out->length = L;
  out->lines = nl;
  for (int t = 0; t < 2; t++) {
    out->z[t] = malloc((N + 1) * sizeof(double));
    out->dz[t] = malloc((N + 1) * sizeof(double));
    if (out->z[t] == NULL || out->dz[t] == NULL) {
      snprintf(err, errlen, "out of memory");
      goto done;
    }
    for (int d = 0; d < 2; d++) {
      double *dst = d ? out->dz[t] : out->z[t];
      if (synthesise(N, k0, k1, L, amp, ph[t], d, buf, wt, ws) != 0) {
        snprintf(err, errlen, "FFT of %zu points failed", N);
        rc = HD_ENUMERIC;
        goto done;
      }
      memcpy(dst, buf, N * sizeof(double));
      dst[N] = dst[0]; /* periodic in L */
    }
  }
  rc = HD_OK;
done:
  if (rc != HD_OK)
    hd_roughness_free(out);
  free(amp);
  free(ph[0]);
  free(ph[1]);
  free(buf);
  if (rng != NULL)
    gsl_rng_free(rng);
  if (wt != NULL)
    gsl_fft_halfcomplex_wavetable_free(wt);
  if (ws != NULL)
    gsl_fft_real_workspace_free(ws);
  return rc;
}
