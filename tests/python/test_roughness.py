"""tests/python/test_roughness.py: ISO 8608 random roads (iso8608{}) against
independent estimates in NumPy/SciPy: each class's displacement PSD by
Welch's method, its level G_d(n0) as the geometric mean of G(n) (n/n0)^w
over 0.05-2 cycles/m within the class's band (half to twice its mean), the
waviness as the fitted slope, the two tracks' magnitude-squared coherence
(scipy.signal.coherence) against the isotropic model, itself checked
against a direct integration of the isotropic surface's spectrum; seed
reproducibility; the road starts and ends at road level; bad input."""
import csv
import subprocess

import numpy as np
from scipy import integrate, signal, special

from tap import HUMPDYN, done, humpdyn, ok

N0 = 0.1
CLASSES = {c: 16e-6 * 4 ** i for i, c in enumerate("ABCDEFGH")}


def profile(road, length):
    """Both tracks sampled every 0.05 m (10 m/s at 200 samples/s)."""
    text = humpdyn("profile", "--road", road, "--input", "point", "--speed", "36",
                   "--window", str(length / 10.0), "--rate", "200")
    rows = list(csv.reader(text.splitlines()))
    head = rows[0]
    a = np.array([[float(v) for v in r] for r in rows[1:]])
    col = {h: a[:, i] for i, h in enumerate(head)}
    return col["x_m"], col["front_m"], col["front_right_m"], text


def level(z, dx, w=2.0):
    """Welch PSD and its G_d(n0) by the geometric mean over 0.05-2 cycles/m."""
    f, p = signal.welch(z, fs=1.0 / dx, nperseg=2048)
    m = (f >= 0.05) & (f <= 2.0)
    gd0 = np.exp(np.mean(np.log(p[m] * (f[m] / N0) ** w)))
    slope = np.polyfit(np.log(f[m]), np.log(p[m]), 1)[0]
    return gd0, slope


def isotropic(n, track, w):
    """The coherency of tracks `track` apart on an isotropic surface with a
    profile PSD n^-w: 2^(1-nu) u^nu K_nu(u) / Gamma(nu), nu = w/2, u = 2 pi n B."""
    nu, u = w / 2.0, 2 * np.pi * n * track
    return 2 ** (1 - nu) * u ** nu * special.kv(nu, u) / special.gamma(nu)


def isotropic_by_integration(n, track, w):
    """The same from its definition: the isotropic 2-D spectrum S(k) ~ k^-(w+1)
    integrated across the road with and without the lateral phase."""
    s = lambda m: (n * n + m * m) ** (-(w + 1) / 2.0)
    cross = integrate.quad(s, 0, np.inf, weight="cos", wvar=2 * np.pi * track)[0]
    direct = integrate.quad(s, 0, np.inf)[0]
    return cross / direct


# the coherence model itself, against its definition
for n, w in ((0.05, 2.0), (0.1, 2.0), (0.3, 2.0), (0.1, 3.0), (0.2, 2.5)):
    a, b = isotropic(n, 1.5, w), isotropic_by_integration(n, 1.5, w)
    ok(abs(a - b) < 1e-6, "isotropic coherency at n = %g, w = %g: the Bessel form %.6f equals the integral %.6f" % (n, w, a, b))

# every class: its level lies in its band; the estimate is close to its mean
L = 1000.0
for cls, gd0 in CLASSES.items():
    x, zl, zr, _ = profile('iso8608{class="%s", length=%g, seed=11}' % (cls, L), L)
    dx = x[1] - x[0]
    for name, z in (("left", zl), ("right", zr)):
        g, slope = level(z, dx)
        ok(gd0 / 2 <= g <= 2 * gd0,
           "class %s, %s track: Welch G_d(n0) = %.4g m^3 in the class band [%.4g, %.4g]" % (cls, name, g, gd0 / 2, 2 * gd0))
        ok(abs(g / gd0 - 1) < 0.15, "class %s, %s track: within 15 %% of the class mean (%.3f)" % (cls, name, g / gd0))
        if cls == "C":
            ok(abs(slope + 2) < 0.1, "class C, %s track: the PSD falls as n^-2 (fitted exponent %.3f)" % (name, slope))
    if cls == "C":
        ok(zl[0] == 0 and abs(zl[-1]) < 1e-12 and zr[0] == 0 and abs(zr[-1]) < 1e-12,
           "the road starts and ends at road level")

# waviness 3
x, zl, zr, _ = profile('iso8608{class="D", length=%g, seed=5, waviness=3}' % L, L)
g, slope = level(zl, x[1] - x[0], 3.0)
ok(abs(slope + 3) < 0.1 and abs(g / CLASSES["D"] - 1) < 0.15,
   "waviness = 3: the PSD falls as n^-3 (%.3f), G_d(n0) %.3f of the class mean" % (slope, g / CLASSES["D"]))

# two-track coherence: the isotropic model, independent, identical.  A
# 4 km road gives Welch 71 segments: the estimate of a magnitude-squared
# coherence gamma^2 from K segments is biased up by about (1 - gamma^2)^2 / K
# and scatters by about sqrt(2 / K) gamma (1 - gamma^2) (<= 0.07 here) per
# bin; compare the means of ten bins
x, zl, zr, _ = profile('iso8608{class="C", length=4000, seed=7}', 4000.0)
dx = x[1] - x[0]
f, c = signal.coherence(zl, zr, fs=1.0 / dx, nperseg=2048)
band = (f >= 0.05) & (f <= 2.0)
model = isotropic(f[band], 1.5, 2.0) ** 2
fb, cb, mb = f[band], c[band], model
worst = 0.0
for i in range(0, len(fb) - 9, 10):
    est, mod = cb[i:i + 10].mean(), mb[i:i + 10].mean()
    worst = max(worst, abs(est - mod - (1 - mod) ** 2 / 71))
ok(worst < 0.05, "isotropic coherence (tracks 1.5 m apart): the estimate follows gamma^2(n) within 0.05 (worst %.3f)" % worst)
_, _, _, t1 = profile('iso8608{class="C", length=%g, seed=7}' % L, L)
ok(cb[fb <= 0.08].mean() > 0.55 and cb[fb >= 1.0].mean() < 0.15,
   "coherent at long wavelengths (%.2f at <= 0.08 cycles/m), not at short ones (%.2f at >= 1)" %
   (cb[fb <= 0.08].mean(), cb[fb >= 1.0].mean()))
x, zl, zr, _ = profile('iso8608{class="C", length=4000, seed=7, track=3.0}', 4000.0)
f3, c3 = signal.coherence(zl, zr, fs=1.0 / dx, nperseg=2048)
ok(c3[(f3 >= 0.05) & (f3 <= 0.15)].mean() < cb[fb <= 0.15].mean(),
   "tracks 3 m apart are less coherent than 1.5 m apart")
x, zl, zr, _ = profile('iso8608{class="C", length=4000, seed=7, coherence="independent"}', 4000.0)
f2, c2 = signal.coherence(zl, zr, fs=1.0 / dx, nperseg=2048)
ok(c2[band].mean() < 0.05, "independent tracks: coherence near 0 (mean %.3f)" % c2[band].mean())
x, zl2, zr2, _ = profile('iso8608{class="C", length=%g, seed=7, coherence="identical"}' % L, L)
ok(np.array_equal(zl2, zr2), "identical tracks: the same profile")
ok(np.array_equal(zl2, profile('iso8608{class="C", length=%g, seed=7}' % L, L)[1]),
   "the left track of a seed does not depend on the coherence model")

# seeds
_, _, _, t2 = profile('iso8608{class="C", length=%g, seed=7}' % L, L)
ok(t1 == t2, "the same seed gives the same road, byte for byte")
_, _, _, t3 = profile('iso8608{class="C", length=%g, seed=8}' % L, L)
ok(t1 != t3, "another seed, another road")

# a part of a realisation: [from, to] of the same road, at road level at its ends
x, zl, _, _ = profile('iso8608{class="C", length=200, seed=4}', 200)
xa, za, _, _ = profile('iso8608{class="C", length=200, seed=4, from=50, to=150}', 100)
full = np.interp(xa + 50, x, zl)
line = np.interp(50, x, zl) + (np.interp(150, x, zl) - np.interp(50, x, zl)) * xa / 100
ok(np.max(np.abs(za - (full - line))) < 1e-9, "from/to: the part of the same realisation, less the line through its ends")

# in a sequence with a hump: the realisation's two parts on either side of a
# Watts arc (3.7 m x 0.1 m), each at road level at its ends
xs, zs, _, _ = profile('sequence{iso8608{class="C", length=200, seed=4, to=100}, arc{n=1, height=0.1, length=3.7}, '
                       'iso8608{class="C", length=200, seed=4, from=100}}', 203.7)
_, z1, _, _ = profile('iso8608{class="C", length=200, seed=4, to=100}', 100)
_, z2, _, _ = profile('iso8608{class="C", length=200, seed=4, from=100}', 100)
on = (xs > 100.2) & (xs < 103.5)
rho = (1.85 ** 2 + 0.1 ** 2) / 0.2
arc = 0.1 - rho + np.sqrt(rho ** 2 - (xs[on] - 101.85) ** 2)
before, after = xs <= 100, xs >= 103.7
ok(np.max(np.abs(zs[before] - np.interp(xs[before], np.arange(len(z1)) * 0.05, z1))) < 1e-9
   and np.max(np.abs(zs[after] - np.interp(xs[after] - 103.7, np.arange(len(z2)) * 0.05, z2))) < 1e-9
   and np.max(np.abs(zs[on] - arc)) < 1e-9,
   "sequence{rough, hump, rough}: the two parts of the realisation with the hump between them")

# bad input: exit 2 with a message naming the word
for road, text in (('iso8608{class="Z", length=100}', "unknown ISO 8608 class 'Z'"),
                   ('iso8608{class="C"}', "length must be a number"),
                   ('iso8608{class="C", length=100, seed=1.5}', "seed must be a whole number"),
                   ('iso8608{class="C", length=100, coherence="full"}', "coherence must be"),
                   ('iso8608{class="C", length=100, from=80, to=40}', "from (80) and to (40)"),
                   ('iso8608{class="C", length=5, band={0.011, 0.1}}', "no spectral line"),
                   ('iso8608{class="A", length=1e6}', "at most 1e6")):
    r = subprocess.run([HUMPDYN, "profile", "--road", road, "--input", "point", "--speed", "30"],
                       capture_output=True, text=True)
    ok(r.returncode == 2 and text in r.stderr and "src/" not in r.stderr,
       "bad input %s: exit 2, '%s' (and no humpdyn source named)" % (road, text), r.stderr)

done()
