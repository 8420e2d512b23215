-- studies/thesis/fig_5_11_13.lua: Figures 5.11-5.13: VDV of the driver (a)
-- and the body (b) against speed over 2, 5 and 10 humps of 10 cm, tyre
-- R_T2, at gaps of 0, 0.5, 1, 1.5 and 2 S_cr.
local C = include "common.lua"
local ratios = { 0, 0.5, 1, 1.5, 2 }
local function road(c) return C.road { n = c.n, height = C.h2, R = C.RT2, gap_ratio = c.gap_ratio } end
local res = cases(C.spec(C.faithful, { vary = { { "n", { 2, 5, 10 } }, { "gap_ratio", ratios }, { "speed", C.speeds } }, road = road }))
C.label(res, function(r) return r.n, C.h2, C.RT2, r.gap_ratio * S_cr(C.h2, C.RT2) end)
C.csv("fig_5_11_13.csv", res)
local cor = cases(C.spec(C.corrected, { vary = { { "n", { 2, 5, 10 } }, { "gap_ratio", ratios }, { "speed", C.speeds_corrected } },
  road = road, tire_radius = C.RT2 }))
csv("fig_5_11_13_corrected.csv", cor)
local label = function(q)
  return (q == 0 and "S = 0" or string.format("S = %g S_{cr}", q)) .. (q < 1 and " (extension)" or "")
end

-- VDV of `who` at the five gaps at speed v (nil where the window cuts one)
local function at_gaps(n, who, v)
  local out = {}
  for _, q in ipairs(ratios) do
    local r = res:where { n = n, gap_ratio = q, speed_kmh = v }.rows[1]
    if r.window ~= "passage" then return nil end
    out[q] = r["vdv_" .. who]
  end
  return out
end
local function argext(t, better)
  local bq
  for _, q in ipairs(ratios) do if bq == nil or better(t[q], t[bq]) then bq = q end end
  return bq
end
-- counts a check over speeds [v0, 100] for the panels `whos`
local function count(n, whos, v0, check)
  local held, of = 0, 0
  for _, who in ipairs(whos) do
    for v = v0, 100 do
      local t = at_gaps(n, who, v)
      if t then
        of = of + 1
        if check(t) then held = held + 1 end
      end
    end
  end
  return held, of
end
local function gt(a, b) return a > b end
local function lt(a, b) return a < b end
local P = "section 5.3.1, paragraph 2 (Figures 5.11-5.13)"
local Q_WORST = { where = P, text = "The common points among all these figures is that the critical spacing is relatively the worst case in general in which the VDV is maximum with respect to other hump spacing ratio of the critical spacing for most of the approaching speeds." }
local Q_BEYOND = { where = P, text = "Another observation is that as the spacing is getting bigger beyond the critical spacing, the VDV level is decreasing into small compared to the other spacing ratios in which large spacing ratio posses lower VDV value." }
local Q_PROPER = { where = P, text = "If one turns to the case of 5, 10 repeated humps, it is noted that the proper spacing is when S = 2.0 \u{d7} S_cr at an approximate speed of 30 km/hr and higher for the driver comfort and 50 km/hr for the vehicle body." }
local fig = { [2] = "5.11", [5] = "5.12", [10] = "5.13" }
for _, n in ipairs({ 2, 5, 10 }) do
  local files, corrected, regimes = {}, {}, {}
  for _, who in ipairs({ "driver", "body" }) do
    local p = who == "driver" and "a" or "b"
    local base = "fig_" .. fig[n]:gsub("%.", "_") .. p
    files[#files + 1] = figure { file = base .. ".svg", title = string.format("Fig %s(%s): %s, %d humps, h = 10 cm, R_{T2}", fig[n], p, who, n),
      xlabel = "speed (km/h)", ylabel = C.UNITS.vdv, bands = C.speed_bands(res:where { n = n }),
      series = C.series(res, "gap_ratio", ratios, "vdv_" .. who, label, { n = n }) }
    regimes[files[#files]] = "mixed"
    corrected[#corrected + 1] = figure { file = base .. "_corrected.svg",
      title = string.format("Fig %s(%s) corrected: ride model, tandem tyre, whole passage, Wk", fig[n], p), xlabel = "speed (km/h)",
      ylabel = C.UNITS.vdv_wk, series = C.series(cor, "gap_ratio", ratios, "vdv_wk_" .. who, label, { n = n }) }
  end
  -- (a) S_cr the worst at most speeds, per panel
  local worst_panels, wtxt = 0, {}
  for _, who in ipairs({ "driver", "body" }) do
    local h, o = count(n, { who }, C.V0, function(t) return argext(t, gt) == 1 end)
    if h > C.MOST * o then worst_panels = worst_panels + 1 end
    wtxt[#wtxt + 1] = string.format("%s: S_cr largest at %d of %d speeds", who, h, o)
  end
  local parts = { { text = "S = S_cr gives the largest VDV of the five gaps at most speeds (more than half), in each panel", held = worst_panels, of = 2,
    range = "20-100 km/h", evidence = table.concat(wtxt, "; ") } }
  local quotes = { Q_WORST }
  if n == 2 then
    quotes[#quotes + 1] = { where = P, text = "For the case of 2 repeated humps, spacing below the critical spacing provides relatively less VDV amount." }
    quotes[#quotes + 1] = { where = P, text = "For 2 repeated humps and at speed of 20 km/hr and higher, zero spacing gives relatively low VDV values." }
    local h1, o1 = count(n, { "driver", "body" }, C.V0, function(t) local q = argext(t, lt) return q < 1 end)
    local h2, o2 = count(n, { "driver", "body" }, C.V0, function(t) return t[0] < math.min(t[1], t[1.5], t[2]) end)
    parts[#parts + 1] = { text = "spacing below S_cr gives less VDV: the smallest VDV of the five gaps is at 0 or 0.5 S_cr (both panels)", held = h1, of = o1, range = "20-100 km/h" }
    parts[#parts + 1] = { text = "zero spacing gives relatively low VDV: S = 0 below every gap at or above S_cr (both panels)", held = h2, of = o2, range = "20-100 km/h" }
  elseif n == 5 then
    quotes[#quotes + 1] = { where = P, text = "While for the case of 5 repeated humps, spacing greater than the critical gives less VDV amount." }
    local h1, o1 = count(n, { "driver", "body" }, C.V0, function(t) local q = argext(t, lt) return q > 1 end)
    parts[#parts + 1] = { text = "spacing greater than S_cr gives less VDV: the smallest VDV of the five gaps is at 1.5 or 2 S_cr (both panels)", held = h1, of = o1, range = "20-100 km/h" }
  else
    quotes[#quotes + 1] = { where = P, text = "And, if 2 and 5 repeated humps are compared to other ratios in the case of 10 repeated humps, zero spacing shows greater VDV amount." }
    local h1, o1 = count(n, { "driver", "body" }, C.V0, function(t) return t[0] > math.max(t[1.5], t[2]) end)
    parts[#parts + 1] = { text = "for 10 humps zero spacing shows the greater VDV: S = 0 above 1.5 and 2 S_cr (both panels; the sentence is garbled, this is its reading against the gaps beyond S_cr)",
      held = h1, of = o1, range = "20-100 km/h" }
  end
  quotes[#quotes + 1] = Q_BEYOND
  local hb, ob = count(n, { "driver", "body" }, C.V0, function(t) return t[1] > t[1.5] and t[1.5] > t[2] end)
  parts[#parts + 1] = { text = "beyond S_cr the VDV decreases as the spacing grows: S_cr > 1.5 S_cr > 2 S_cr (both panels)", held = hb, of = ob, range = "20-100 km/h" }
  if n ~= 2 then
    quotes[#quotes + 1] = Q_PROPER
    local hd, od = count(n, { "driver" }, 30, function(t) return argext(t, lt) == 2 end)
    local hg, og = count(n, { "body" }, 50, function(t) return argext(t, lt) == 2 end)
    parts[#parts + 1] = { text = "the proper spacing is 2 S_cr: the smallest VDV of the five gaps, for the driver from 30 km/h", held = hd, of = od, range = "30-100 km/h" }
    parts[#parts + 1] = { text = "... and for the body from 50 km/h", held = hg, of = og, range = "50-100 km/h" }
  end
  section { id = "fig" .. fig[n], title = string.format("Figure %s: VDV at five gaps, %d humps (R_T2, h2)", fig[n], n),
    caption = string.format("VDV vs. Speed for: %d humps, h_2, tire size R_T2 for (a) Driver and (b) Main Body", n),
    quotes = quotes, parts = parts, regime = "mixed",
    regime_note = "the curves at 0 and 0.5 S_cr (S < S_cr) run on humpdyn's extension of Appendix C; the thesis's code covers S_cr, 1.5 and 2 S_cr.",
    figure_regimes = regimes, figures = files, corrected = corrected }
end
return { faithful = res, corrected = cor }
