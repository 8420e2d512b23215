"""tests/python/test_seat.py: the multi-axis evaluation at the seat
(catalogue source "seat", src/seat.c) against an independent computation
in NumPy/SciPy of the same signals: the ride model's seat fore-aft and
vertical accelerations and the floor under the seat, recorded by
`humpdyn simulate`, weighted here by scipy.signal.lsim of the analogue Wd
(x) and Wk (z, floor) of ISO 8041, then r.m.s. and VDV by trapz, the k
factors of ISO 2631-1 for health (1.4, 1.4, 1) and comfort (1, 1, 1),
Annex C's comfort band, Annex B's caution zone, the crossings a day to
Directive 2002/44/EC's action and limit values, and SEAT; compared with
`humpdyn sweep --units si`'s seat columns for the same case."""
import csv

import numpy as np
from scipy import signal

from tap import done, humpdyn, ok


def table(text):
    rows = list(csv.DictReader(text.splitlines()))
    out = {}
    for k in rows[0]:
        try:
            out[k] = np.array([float(r[k]) for r in rows])
        except ValueError:
            out[k] = [r[k] for r in rows]
    return out


def w(f):
    return 2 * np.pi * f


def band(num, den):
    """The ISO 8041 band limits (0.4 Hz high pass, 100 Hz low pass, Q = 1/sqrt 2) times num/den."""
    q = 1 / np.sqrt(2)
    for b, a in (([1, 0, 0], [1, w(0.4) / q, w(0.4) ** 2]), ([w(100) ** 2], [1, w(100) / q, w(100) ** 2])):
        num, den = np.polymul(num, b), np.polymul(den, a)
    return num, den


def transition(f3, f4, q4):
    return [w(f4) ** 2 / w(f3), w(f4) ** 2], [1, w(f4) / q4, w(f4) ** 2]


def wk():
    n, d = transition(12.5, 12.5, 0.63)
    n2, d2 = [1, w(2.37) / 0.91, w(2.37) ** 2], [1, w(3.35) / 0.91, w(3.35) ** 2]
    return band(np.polymul(n, n2), np.polymul(d, d2))


def wd():
    n, d = transition(2.0, 2.0, 0.63)
    return band(np.array(n), np.array(d))


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


def comfort(av):
    for lo, name in ((2.0, "extremely uncomfortable"), (1.25, "very uncomfortable"), (0.8, "uncomfortable"),
                     (0.5, "fairly uncomfortable"), (0.315, "a little uncomfortable")):
        if av >= lo:
            return name
    return "not uncomfortable"


ROAD = "circular{n=3, height=0.075, gap_ratio=2, tire_radius=0.381}"
for speed in (15, 30):
    common = ["--road", ROAD, "--input", "tandem", "--window", "passage", "--rate", "4000", "--rtol", "1e-9",
              "--atol", "1e-12"]
    ts = table(humpdyn("simulate", "full_car_ride", "--speed", str(speed), *common))
    sw = table(humpdyn("sweep", "full_car_ride", "--speeds", str(speed), "--units", "si", "-j", "1", *common))
    t = ts["t_s"]
    T = t[-1] - t[0]
    _, ax, _ = signal.lsim(wd(), ts["a_driver_x"], t)
    _, az, _ = signal.lsim(wk(), ts["a_driver"], t)
    _, af, _ = signal.lsim(wk(), ts["a_floor"], t)
    rms = lambda a: np.sqrt(np.trapz(a ** 2, t) / T)
    vdv = lambda a: np.trapz(a ** 4, t) ** 0.25
    g = lambda k: sw[k][0]
    ax_r, az_r, vx, vz, vf = rms(ax), rms(az), vdv(ax), vdv(az), vdv(af)
    tol = 5e-3
    ok(rel(g("aw_x_driver"), ax_r) < tol, "%d km/h: Wd r.m.s. of the seat's x = scipy (%.1e)" % (speed, rel(g("aw_x_driver"), ax_r)))
    ok(rel(g("aw_z_driver"), az_r) < tol, "%d km/h: Wk r.m.s. of the seat's z = scipy (%.1e)" % (speed, rel(g("aw_z_driver"), az_r)))
    ok(rel(g("vdv_x_driver"), vx) < tol, "%d km/h: VDV of Wd x = scipy (%.1e)" % (speed, rel(g("vdv_x_driver"), vx)))
    ok(rel(g("vdv_z_driver"), vz) < tol, "%d km/h: VDV of Wk z = scipy (%.1e)" % (speed, rel(g("vdv_z_driver"), vz)))
    av = np.sqrt(ax_r ** 2 + az_r ** 2)
    av_h = np.sqrt((1.4 * ax_r) ** 2 + az_r ** 2)
    ok(rel(g("av_driver"), av) < tol, "%d km/h: a_v with comfort's k = 1, 1, 1 (%.3f m/s^2)" % (speed, av))
    ok(rel(g("av_health_driver"), av_h) < tol, "%d km/h: a_v with health's k = 1.4, 1.4, 1 (%.3f m/s^2)" % (speed, av_h))
    amax = max(1.4 * ax_r, az_r)
    ok(rel(g("awmax_health_driver"), amax) < tol, "%d km/h: the highest k-weighted axis (health)" % speed)
    vt = ((1.4 * vx) ** 4 + vz ** 4) ** 0.25
    vmax = max(1.4 * vx, vz)
    ok(rel(g("vdv_total_driver"), vt) < tol, "%d km/h: total VDV, root-sum-of-fourth-powers of the k-weighted axes (%.3f)" % (speed, vt))
    ok(rel(g("vdvmax_health_driver"), vmax) < tol, "%d km/h: the highest k-weighted axis's VDV" % speed)
    ok(sw["comfort_driver"][0] == comfort(av), "%d km/h: Annex C's reaction to a_v: %s" % (speed, comfort(av)))
    zone = "below" if vmax < 8.5 else ("within" if vmax <= 17 else "above")
    ok(sw["hgcz_seat_driver"][0] == zone, "%d km/h: Annex B's caution zone by VDV: %s" % (speed, zone))
    ok(rel(g("eu_action_crossings_driver"), (9.1 / vmax) ** 4) < 4 * tol, "%d km/h: crossings a day to the Directive's action VDV 9.1" % speed)
    ok(rel(g("eu_limit_crossings_driver"), (21 / vmax) ** 4) < 4 * tol, "%d km/h: crossings a day to the limit VDV 21" % speed)
    n_a8 = 0.5 ** 2 * 28800 / max(1.4 ** 2 * np.trapz(ax ** 2, t), np.trapz(az ** 2, t))
    ok(rel(g("eu_action_crossings_a8_driver"), n_a8) < 2 * tol, "%d km/h: crossings a day to the action A(8) 0.5 m/s^2" % speed)
    ok(rel(g("seat_driver"), 100 * vz / vf) < tol, "%d km/h: SEAT = 100 VDV(seat) / VDV(floor) = %.1f %%" % (speed, 100 * vz / vf))
    ok(np.max(np.abs(ax)) > 0.05 * np.max(np.abs(az)), "%d km/h: the longitudinal force gives the seat a fore-aft vibration" % speed)

done()
