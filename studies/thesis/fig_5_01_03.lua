-- studies/thesis/fig_5_01_03.lua: Figures 5.1-5.3 (and 5.10, from the same
-- cases): VDV of the driver against speed over 2, 5 and 10 humps, gaps 0,
-- S_cr and 2 S_cr, tyre R_T2, heights h1 and h2.
local C = include "common.lua"

local vary = { { "n", { 2, 5, 10 } }, { "gap_ratio", { 0, 1, 2 } }, { "height", { C.h1, C.h2 } } }
local function road(c) return C.road { n = c.n, height = c.height, R = C.RT2, gap_ratio = c.gap_ratio } end

local vary_f = { table.unpack(vary) }
vary_f[#vary_f + 1] = { "speed", C.speeds }
local res = cases(C.spec(C.faithful, { vary = vary_f, road = road }))
C.label(res, function(r) return r.n, r.height, C.RT2, r.gap_ratio * S_cr(r.height, C.RT2) end)
C.csv("fig_5_01_03.csv", res)
local vary_c = { table.unpack(vary) }
vary_c[#vary_c + 1] = { "speed", C.speeds_corrected }
local cor = cases(C.spec(C.corrected, { vary = vary_c, road = road, tire_radius = C.RT2 }))
csv("fig_5_01_03_corrected.csv", cor)

local fig = { [2] = "5.1", [5] = "5.2", [10] = "5.3" }
local panel = { [0] = "a", [1] = "b", [2] = "c" }
local gapname = { [0] = "S = 0 (extension)", [1] = "S = S_{cr}", [2] = "S = 2 S_{cr}" }
local label = function(h) return string.format("h = %g cm", 100 * h) end
local P51 = "section 5.1, paragraph 1 (Figures 5.1-5.3)"
local EXT = "panel (a), S = 0 < S_cr, runs on humpdyn's extension of Appendix C (the thesis's code covers S >= S_cr only); its checks are counted, and shown apart."
for _, n in ipairs({ 2, 5, 10 }) do
  local files, corrected, regimes = {}, {}, {}
  for _, q in ipairs({ 0, 1, 2 }) do
    local base = string.format("fig_%s%s", fig[n]:gsub("%.", "_"), panel[q])
    local sub = res:where { n = n, gap_ratio = q }
    files[#files + 1] = figure { file = base .. ".svg",
      title = string.format("Fig %s(%s): driver, %d humps, %s, R_{T2}", fig[n], panel[q], n, gapname[q]),
      xlabel = "speed (km/h)", ylabel = C.UNITS.vdv, bands = C.speed_bands(sub),
      series = C.series(res, "height", { C.h1, C.h2 }, "vdv_driver", label, { n = n, gap_ratio = q }) }
    if q == 0 then regimes[files[#files]] = "extension" end
    corrected[#corrected + 1] = figure { file = base .. "_corrected.svg",
      title = string.format("Fig %s(%s) corrected: ride model, tandem tyre, whole passage, Wk", fig[n], panel[q]),
      xlabel = "speed (km/h)", ylabel = C.UNITS.vdv_wk,
      series = C.series(cor, "height", { C.h1, C.h2 }, "vdv_wk_driver", label, { n = n, gap_ratio = q }) }
  end
  -- (a) higher humps transmit more: at every gap and speed of the range
  local held, of, held_ext, of_ext = 0, 0, 0, 0
  for _, q in ipairs({ 0, 1, 2 }) do
    for _, a in ipairs(C.in_range(res:where { n = n, gap_ratio = q, height = C.h1 }, C.V0)) do
      local b = res:where { n = n, gap_ratio = q, height = C.h2, speed_kmh = a.speed_kmh }.rows[1]
      if b.window == "passage" then
        local ok = b.vdv_driver > a.vdv_driver
        of = of + 1; held = held + (ok and 1 or 0)
        if q == 0 then of_ext = of_ext + 1; held_ext = held_ext + (ok and 1 or 0) end
      end
    end
  end
  local groups = {}
  for _, q in ipairs({ 0, 1, 2 }) do
    for _, h in ipairs({ C.h1, C.h2 }) do groups[#groups + 1] = { n = n, gap_ratio = q, height = h } end
  end
  local pb = C.trend_part(res, groups, "vdv_driver", C.V0, 100, -1, "VDV decreases as the approaching speed increases (6 curves: S = 0, S_cr, 2 S_cr; h1, h2)")
  local fc = 0
  for _, g in ipairs(groups) do if C.trend(cor:where(g), "vdv_wk_driver", C.V0, 100) <= -C.TREND then fc = fc + 1 end end
  pb.evidence = pb.evidence .. string.format(" (the corrected evaluation: %d of 6 fall)", fc)
  section { id = "fig" .. fig[n], title = string.format("Figure %s: VDV of the driver, %d humps (R_T2; h1, h2)", fig[n], n),
    caption = string.format("VDV vs. Speed for tire size R_T2 crossing over %d humps for Driver when: (a) S = 0, (b) S = S_cr, and (c) S = 2.0 x S_cr", n),
    quotes = { { where = P51, text = "As a general observation, the amount of vibrational dose represented by VDV measure shows that the higher the humps, the more vibration does transfer to the driver. The effect of approaching speed shows that VDV value decreases as the approaching speed increases." } },
    parts = {
      { text = "the higher hump (h2 = 10 cm) gives the larger VDV (every gap and speed)", held = held, of = of, range = "20-100 km/h",
        evidence = string.format("h2 above h1 at %d of %d points; at S = 0 (extension) %d of %d", held, of, held_ext, of_ext) },
      pb,
    },
    regime = "mixed", regime_note = EXT, figure_regimes = regimes, figures = files, corrected = corrected }
end

-- "when the spacing is twice the critical spacing whether the numbers of
-- humps are 2, 5, or 10 the behavior of VDV is almost the same with
-- respect to crossing speed of 30 km/hr and above"
local held, of, worst = 0, 0, 0
for _, h in ipairs({ C.h1, C.h2 }) do
  for _, v in ipairs(range(30, 100)) do
    local vals, inside = {}, true
    for _, n in ipairs({ 2, 5, 10 }) do
      local r = res:where { n = n, gap_ratio = 2, height = h, speed_kmh = v }.rows[1]
      vals[#vals + 1] = r.vdv_driver
      inside = inside and r.window == "passage"
    end
    if inside then
      local sp = C.spread(vals)
      of = of + 1
      if sp <= C.SAME then held = held + 1 end
      worst = math.max(worst, sp)
    end
  end
end
section { id = "fig5.1-3-2scr", title = "Figures 5.1-5.3 (c): 2, 5 and 10 humps at 2 S_cr",
  quotes = { { where = P51, text = "It is also observed that when the spacing is twice the critical spacing whether the numbers of humps are 2, 5, or 10 the behavior of VDV is almost the same with respect to crossing speed of 30 km/hr and above." } },
  parts = { { text = "at S = 2 S_cr the VDV of 2, 5 and 10 humps is almost the same (within 25 % of the largest), at each speed and height",
    held = held, of = of, range = "30-100 km/h", evidence = string.format("largest spread %s", C.pct(worst)) } } }

-- "It is clear that the optimal crossing speed is less than 50 km/hr."
local decreasing, discomfort, min_above, min_above_all, at_1 = 0, 0, 0, 0, 0
local curves = {}
for _, n in ipairs({ 2, 5, 10 }) do
  for _, q in ipairs({ 0, 1, 2 }) do
    for _, h in ipairs({ C.h1, C.h2 }) do curves[#curves + 1] = { n = n, gap_ratio = q, height = h } end
  end
end
for _, cond in ipairs(curves) do
  local sub = res:where(cond)
  if C.trend(sub, "vdv_driver", 50, 100) <= -C.TREND then decreasing = decreasing + 1 end
  local lo_s, lo_n, hi_s, hi_n = 0, 0, 0, 0
  local best, bv = math.huge, nil
  for _, r in ipairs(C.in_range(sub, C.V0)) do
    if r.speed_kmh < 50 then lo_s, lo_n = lo_s + r.vdv_driver, lo_n + 1 else hi_s, hi_n = hi_s + r.vdv_driver, hi_n + 1 end
    if r.vdv_driver < best then best, bv = r.vdv_driver, r.speed_kmh end
  end
  if lo_s / lo_n > hi_s / hi_n then discomfort = discomfort + 1 end
  if bv >= 50 then min_above = min_above + 1 end
  local best_all, bv_all = math.huge, nil
  for _, r in ipairs(sub.rows) do if r.vdv_driver < best_all then best_all, bv_all = r.vdv_driver, r.speed_kmh end end
  if bv_all >= 50 then min_above_all = min_above_all + 1 elseif bv_all == 1 then at_1 = at_1 + 1 end
end
local Q_TRADE = { where = "section 6.1 (conclusions)", text = "If the vehicle speed is less than 50 km/hr, the driver will experience discomfort and if the vehicle speed is higher than the 50 km/hr, the VDV is decreasing and vehicle safety effect is increasing. In fact, these humps are trade between discomfort of the driver and vehicle safety." }
local SAFETY = "the thesis computes no frequency content, component load, damage or safety measure: its measures (VDV, peak acceleration and jerk) speak of the occupants' comfort only"
section { id = "fig5.1-3-optimal", title = "Figures 5.1-5.3 and section 6.1: the optimal crossing speed",
  quotes = {
    { where = P51, text = "This does not imply that it is recommended to speed up when crossing these short humps since higher crossing speeds excite higher frequencies on the vehicle body which can create unforeseen defects in the vehicle components as looseness of bolts for example. It is clear that the optimal crossing speed is less than 50 km/hr." },
    { where = "section 6.1 (conclusions)", text = "The optimal approaching speed is less than 50 km/hr." },
  },
  parts = {
    { text = "higher crossing speeds excite higher frequencies on the vehicle body, which can create defects in its components", open = SAFETY },
    { text = "the optimal crossing speed is less than 50 km/h", open = string.format(
      "the thesis's optimum is a trade between the driver's discomfort and vehicle safety (section 6.1, next section) and it gives no weighting of the two, so its own measures cannot place it; by the VDV alone the optimum would lie at or above 50 km/h: the smallest VDV at 20-100 km/h is at 50 km/h or above on %d of the %d curves of Figures 5.1-5.3 (over 1-100 km/h on %d; on %d more it is at 1 km/h, where the 2 s window holds a fraction of the passage)",
      min_above, #curves, min_above_all, at_1) },
  },
  regime = "mixed", regime_note = EXT }
section { id = "fig5.1-3-trade", title = "Section 6.1: discomfort below 50 km/h, decreasing VDV above",
  quotes = { Q_TRADE },
  parts = {
    { text = "below 50 km/h the driver experiences more discomfort: the mean VDV at 20-49 km/h exceeds that at 50-100 km/h", held = discomfort, of = #curves,
      range = "20-100 km/h", evidence = "the 18 curves of Figures 5.1-5.3 (h1, h2; S = 0, S_cr, 2 S_cr; 2, 5, 10 humps)" },
    { text = "above 50 km/h the VDV is decreasing (Spearman's rho <= -0.5)", held = decreasing, of = #curves, range = "50-100 km/h",
      evidence = "the same 18 curves" },
    { text = "above 50 km/h the vehicle safety effect is increasing", open = SAFETY },
  },
  regime = "mixed", regime_note = EXT }

return { faithful = res, corrected = cor }
