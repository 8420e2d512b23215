-- studies/thesis/fig_5_04_09.lua: Figures 5.4-5.9: one 10 cm hump, the
-- three tyres: peak |acceleration| (5.4 driver, 5.7 body), peak |jerk|
-- (5.5, 5.8) and VDV (5.6, 5.9) against speed.
local C = include "common.lua"

local R = { C.tyres[1].R, C.tyres[2].R, C.tyres[3].R }
local function road(c) return C.road { n = 1, height = C.h2, R = c.R } end
local res = cases(C.spec(C.faithful, { vary = { { "R", R }, { "speed", C.speeds } }, road = road }))
C.label(res, function(r) return 1, C.h2, r.R, 0 end)
C.csv("fig_5_04_09.csv", res)
local cor = cases(C.spec(C.corrected, { vary = { { "R", R }, { "speed", C.speeds_corrected } }, road = road,
  tire_radius = function(c) return c.R end, exact_jerk = true }))
csv("fig_5_04_09_corrected.csv", cor)

local names = { [R[1]] = "R_{T1} (13 in)", [R[2]] = "R_{T2} (15 in)", [R[3]] = "R_{T3} (19 in)" }
local label = function(r) return names[r] end
local figs = {
  { "5.4", "amax_driver", "driver", C.UNITS.amax, "amax_driver", C.UNITS.amax_si, "Max Accl. vs. Speed for single hump, h_2 for Driver for tire size R_T1/R_T2/R_T3 having absolute positive values." },
  { "5.5", "jmax_driver", "driver", C.UNITS.jmax, "jmax_exact_driver", C.UNITS.jmax_si, "Max Jerk vs. Speed for single hump, h_2 for Driver for tire size R_T1/R_T2/R_T3 having absolute positive values." },
  { "5.6", "vdv_driver", "driver", C.UNITS.vdv, "vdv_wk_driver", C.UNITS.vdv_wk, "VDV vs. Speed for single hump, h_2 for Driver for tire size R_T1/R_T2/R_T3." },
  { "5.7", "amax_body", "main body", C.UNITS.amax, "amax_body", C.UNITS.amax_si, "Max Accl. vs. Speed for single hump, h_2 for Main Body for tire size R_T1/R_T2/R_T3 having absolute positive values." },
  { "5.8", "jmax_body", "main body", C.UNITS.jmax, "jmax_body", C.UNITS.jmax_si, "Max Jerk vs. Speed for single hump, h_2 for Main Body for tire size R_T1/R_T2/R_T3 having absolute positive values." },
  { "5.9", "vdv_body", "main body", C.UNITS.vdv, "vdv_wk_body", C.UNITS.vdv_wk, "VDV vs. Speed for single hump, h_2 for Main Body for tire size R_T1/R_T2/R_T3." },
}
local P52 = "section 5.2, paragraph 1 (Figures 5.4-5.9)"
local Q_TREND = { where = P52, text = "One should note that the acceleration and jerk magnitudes tend to decrease with increasing of hump crossing speed." }
local Q_JERK = { where = P52, text = "Also, the main body of the vehicle is exposed to a maximum jerk level 300 m/s\u{b3} twice as much as the driver received level 140 m/s\u{b3}." }
local Q_VDV = { where = "section 4.2.2 (vehicle speed)", text = "VDV increases at low speeds and decreases at high speeds." }
local groups = { { R = R[1] }, { R = R[2] }, { R = R[3] } }
-- the largest |y| of a tyre's curve where the window holds the passage
local function peak(r, y)
  local m, at = 0, nil
  for _, row in ipairs(C.in_range(res:where { R = r }, 0)) do
    if math.abs(row[y]) > m then m, at = math.abs(row[y]), row.speed_kmh end
  end
  return m, at
end
for _, f in ipairs(figs) do
  local id, y, who, yl, yc, ylc, caption = table.unpack(f)
  local base = "fig_" .. id:gsub("%.", "_")
  local a = figure { file = base .. ".svg", title = string.format("Fig %s: one 10 cm hump, %s", id, who),
    xlabel = "speed (km/h)", ylabel = yl, series = C.series(res, "R", R, y, label), bands = C.speed_bands(res) }
  local b = figure { file = base .. "_corrected.svg", title = string.format("Fig %s corrected: ride model, tandem tyre, whole passage", id),
    xlabel = "speed (km/h)", ylabel = ylc, series = C.series(cor, "R", R, yc, label) }
  local quotes, parts
  if y:match("^vdv") then
    local rises, at = 0, {}
    for _, r in ipairs(R) do
      local rows = C.in_range(res:where { R = r }, 0)
      local _, v = peak(r, y)
      at[#at + 1] = string.format("%g km/h", v)
      if v > rows[1].speed_kmh and v < C.V0 then rises = rises + 1 end
    end
    quotes = { Q_VDV }
    parts = {
      { text = "VDV increases at low speeds: each tyre's largest VDV lies above the lowest speed the window holds and below 20 km/h", held = rises, of = 3,
        range = string.format("%g-19 km/h", C.in_range(res, 0)[1].speed_kmh), evidence = "largest VDV at " .. table.concat(at, ", ") .. " (R_T1, R_T2, R_T3)" },
      C.trend_part(res, groups, y, C.V0, 100, -1, "VDV decreases at high speeds (each tyre)"),
    }
  else
    quotes = { Q_TREND }
    parts = { C.trend_part(res, groups, y, C.V0, 100, -1, "the " .. (y:match("^amax") and "acceleration" or "jerk") .. " magnitude decreases with increasing crossing speed (each tyre)") }
    if y:match("^jmax") then
      quotes[2] = Q_JERK
      local stated = y == "jmax_body" and 300 or 140
      local near, si, twice, txt, rtxt = 0, 0, 0, {}, {}
      for _, r in ipairs(R) do
        local m, v = peak(r, y)
        local mb, md = peak(r, "jmax_body"), peak(r, "jmax_driver")
        txt[#txt + 1] = string.format("%.0f at %g km/h", m, v)
        rtxt[#rtxt + 1] = string.format("%.2f", mb / md)
        if math.abs(m - stated) <= C.SAME * math.max(m, stated) then near = near + 1 end
        if math.abs(9.81 * m - stated) <= C.SAME * math.max(9.81 * m, stated) then si = si + 1 end
        if math.abs(mb / md - 2) <= C.SAME * math.max(mb / md, 2) then twice = twice + 1 end
      end
      local range = string.format("%g-100 km/h", C.in_range(res, 0)[1].speed_kmh)
      parts[2] = { text = string.format("the %s's maximum jerk is about %d (within 25 %%), as a number", who == "driver" and "driver" or "body", stated),
        held = near, of = 3, range = range, evidence = "largest |jerk| per tyre (g/s): " .. table.concat(txt, ", ") }
      parts[3] = { text = string.format("... in m/s\u{b3}: the code's jerk is the forward difference of the acceleration in g, so its unit is g/s"),
        held = si, of = 3, range = range, evidence = "in m/s\u{b3} the maxima are 9.81 times the numbers above" }
      parts[4] = { text = "the body's maximum jerk is twice the driver's (ratio within 25 % of 2)", held = twice, of = 3, range = range,
        evidence = "ratio per tyre: " .. table.concat(rtxt, ", ") }
    end
  end
  section { id = "fig" .. id, title = string.format("Figure %s: one hump, the three tyres (%s, %s)", id, y, who),
    caption = caption, quotes = quotes, parts = parts, figures = { a }, corrected = { b } }
end
return { faithful = res, corrected = cor }
