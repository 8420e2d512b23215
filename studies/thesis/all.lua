-- studies/thesis/all.lua: the whole reproduction of the thesis (chapter 4's
-- profiles and every figure of chapter 5), and its report, report.html.
--   humpdyn run studies/thesis/all.lua --out build/thesis      (or: make thesis)
-- Each figure script can also run alone.  docs/thesis-notes.md lists what
-- the thesis leaves open and how each choice was made.
local C = include "common.lua"

include "fig_4_profiles.lua"
local d13 = include "fig_5_01_03.lua"
include "fig_5_04_09.lua"
include "fig_5_10.lua"
include "fig_5_11_13.lua"
include "fig_5_14_19.lua"
include "fig_5_20_27.lua"
include "fig_5_28_31.lua"

-- What changes, and why: Figure 5.3(b) (10 humps at S_cr, h2, R_T2), one
-- correction at a time, every VDV in m/s^1.75 (the thesis's g values times 9.81)
-- section text is HTML: these sentences carry no markup (< and & escaped)
local function esc_free(t) return (t:gsub("&", "&amp;"):gsub("<", "&lt;")) end
local function road(c) return C.road { n = 10, height = C.h2, R = C.RT2, gap_ratio = 1 } end
local sp = C.speeds_corrected
local steps = {
  { "thesis", cases(C.spec(C.faithful, { vary = { { "speed", sp } }, road = road })), "vdv_driver", 9.81 },
  { "+ whole passage", cases(C.spec(C.faithful, { vary = { { "speed", sp } }, road = road, window = "passage" })), "vdv_driver", 9.81 },
  { "+ tyre envelope", cases(C.spec(C.faithful, { vary = { { "speed", sp } }, road = road, window = "passage",
    input = "envelope", tire_radius = C.RT2 })), "vdv_driver", 9.81 },
  { "+ Wk weighting", cases(C.spec(C.envelope_wk, { vary = { { "speed", sp } }, road = road, tire_radius = C.RT2 })), "vdv_wk_driver", 1 },
  { "+ ride model, tandem tyre (corrected)", cases(C.spec(C.corrected, { vary = { { "speed", sp } }, road = road,
    tire_radius = C.RT2 })), "vdv_wk_driver", 1 },
}
local series = {}
for i, st in ipairs(steps) do
  for _, r in ipairs(st[2].rows) do r.vdv_si = math.abs(r[st[3]]) * st[4] end
  series[i] = { rows = st[2], x = "speed_kmh", y = "vdv_si", title = st[1] }
end
local f = figure { file = "changes_fig_5_3b.svg", title = "Fig 5.3(b), 10 humps at S_{cr}: one correction at a time",
  xlabel = "speed (km/h)", ylabel = "driver VDV (m/s^{1.75})", series = series }
local function at(k, v) return steps[k][2]:where { speed_kmh = v }.rows[1].vdv_si end
local txt = {}
for _, v in ipairs({ 10, 30, 60, 100 }) do
  txt[#txt + 1] = string.format("%d km/h: %.2f, %.2f, %.2f, %.2f, %.2f", v, at(1, v), at(2, v), at(3, v), at(4, v), at(5, v))
end
-- how much of the passage the 2 s window holds: 10 humps at S_cr end, in the
-- thesis profile, after 10 * 2 x* + 9 (S - S_cr) = 1.22 m; the rear axle
-- leaves them 2.814 m later
local Lx = 10 * 2 * C.h2 * math.cos(math.asin(C.RT2 / (C.RT2 + C.h2)))
local vmin = (Lx + 2.814) / 2 * 3.6
section { id = "changes", title = "What changes with the corrected evaluation, and why",
  text = esc_free("Not a claim of the thesis (no verdict): how its evaluation (Appendix C's contact-point input, a fixed 2 s window, the unweighted VDV of the acceleration in g) moves the numbers. Driver's VDV (m/s^1.75) for the thesis, then with the whole passage, then with the exact tyre envelope, then Wk-weighted, then on the ride model with the enveloping tyre (the corrected evaluation): " ..
    table.concat(txt, "; ") .. string.format(". The 2 s window holds the whole passage of these 10 humps by the rear axle only above %.1f km/h; below, it cuts the rear axle's crossing short, so the thesis's low-speed VDV is too small. The envelope spreads each hump over 2 (R + r) cos(theta) = %.2f m instead of the thesis's %.2f m and removes the jumps, so the input is gentler, the more so at speed. Wk takes away most of the low-frequency body motion (0.48 at 1 Hz) and of the wheel-hop content above 20 Hz. The ride model (models/full_car_ride.lua) adds what the thesis car lacks: tyres that push but never pull, bump and rebound stops, tyre damping, fore-aft motion with the longitudinal tyre force, and a seat the occupant can leave; its tandem tyre envelops each hump over its contact patch (docs/tyres.md). studies/ride_refinements.lua takes these one at a time.",
      vmin, 2 * (C.RT2 + C.h2) * math.cos(math.asin(C.RT2 / (C.RT2 + C.h2))), 2 * C.h2 * math.cos(math.asin(C.RT2 / (C.RT2 + C.h2))))),
  figures = { f } }

report { file = "report.html", title = "humpdyn: reproduction of Al-Hindi (2009), short periodic speed humps",
  intro = string.format([[<p>Every figure of chapter 5 of the thesis (and the hump profiles of chapter 4), computed by
<code>humpdyn run studies/thesis/all.lua</code>. Each section quotes the claims the thesis's text draws from the figure,
word for word and with where they stand, splits each claim into the parts its words assert, tests every part on the
numbers and gives its verdict by the one rule below, and shows the <b>thesis-faithful</b> figure (Appendix C's input, a
2 s window, the unweighted VDV of the acceleration in g, exactly as the thesis's MATLAB code) beside the <b>corrected</b>
one (the ride model <code>models/full_car_ride.lua</code> &mdash; the thesis car with tyre damping, one-sided tyres and
seat, bump and rebound stops, fore-aft motion and the longitudinal tyre force &mdash; on the enveloping tyre's tandem
cams, the whole passage, ISO 2631-1 Wk-weighted VDV in m/s<sup>1.75</sup>; its CSV files also hold the multi-axis
evaluation at the seat: a<sub>v</sub>, the total VDV, Annex C's comfort, the caution zone, the Directive's values).</p>
<p><b>Agreement with the thesis's code.</b> The runs of this report (humpdyn's default tolerances, rtol 1e-6) agree with the
thesis's MATLAB code run in Octave at a tight tolerance (RelTol 1e-10) to %s relative in every VDV, peak and jerk of
the cases compared: one hump with each tyre, 10 humps at S<sub>cr</sub>, 5 and 2 humps at 2 S<sub>cr</sub>, 10&ndash;100 km/h
(19 cases; <code>tests/thesis/test_agreement.sh</code> checks 8 of them on every run, all 19 with AGREEMENT_FULL=1; the
figures of Sections 5.10&ndash;5.31 run the same model and input with other parameters and are not compared case by case; at rtol 1e-10 humpdyn agrees to 4e-9, <code>tests/thesis/test_octave.sh</code>).
The thesis's own numbers came from ode45 at its default tolerance (RelTol 1e-3, AbsTol 1e-6), which is less exact than
both: measured against these runs, it differs by up to 5 %% in the driver's VDV over one hump and up to 4.4 %% over 10 humps,
its signed peaks change sign where the positive and negative peaks are close, and over one hump at 100 km/h (R_T2) it
steps over the rear hump: the body's VDV comes out 32 %% below this report's (this report's is 47 %% above it), its peak
acceleration 35 %% below. Where a verdict rests on such a point (the body at 100 km/h in Figures 5.7&ndash;5.9), the
thesis's figure carries ode45's error, not the model's. The thesis's own inconsistencies are in
<code>docs/thesis-notes.md</code>.</p>]], (string.format("%.0e", C.AGREEMENT):gsub("e%-0", "e-"))) }
