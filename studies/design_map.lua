-- studies/design_map.lua: a hump design map the thesis could not draw.
--
--   humpdyn run studies/design_map.lua --out out/design_map
--
-- For the ride model (models/full_car_ride.lua: the thesis car with
-- one-sided tyres and seat, stops, fore-aft motion and the longitudinal
-- tyre force; 15 in tyres, the enveloping tyre's tandem cams) crossing a
-- train of three circular humps: the driver's vibration total value a_v,
-- health VDV and the body's peak acceleration, over hump height x speed,
-- one map per gap between the humps.  The regions:
--
--   comfort   the driver's a_v (ISO 2631-1 Eq. (10), 8.2.3: the seat's
--             Wd fore-aft and Wk vertical r.m.s. with comfort's k = 1)
--             against ISO 2631-1:1997 Annex C's scale, which is defined
--             for a_v: below 0.315 m/s^2 "not uncomfortable", from 0.8
--             "uncomfortable", from 2 "extremely uncomfortable"
--   health    ISO 2631-1 Annex B's health guidance caution zone starts at
--             a daily VDV of 8.5 m/s^1.75 on the highest k-weighted axis
--             (vdvmax_health: 1.4 x fore-aft, 1 x vertical); VDVs add as
--             fourth powers, so N crossings a day reach it when one
--             crossing's VDV exceeds 8.5 / N^(1/4): contours for N = 100
--             and N = 1000 (Directive 2002/44/EC's action value, a VDV of
--             9.1, is in the CSV as crossings a day)
--
-- Change the vehicle, the train or the thresholds at the top; the rest
-- follows.  Every case uses the enveloping tyre and the whole passage.

local MODEL, INPUT, R, N_HUMPS = "full_car_ride", "tandem", tyre(15), 3
local HEIGHTS = range(0.01, 0.12, 0.01)
local GAPS = { 0, 0.5, 1, 2, 4 }
local SPEEDS = range(4, 60, 4)
local COMFORT = { { 0.315, "not uncomfortable below 0.315 m/s^2" }, { 0.8, "uncomfortable above 0.8" },
                  { 2.0, "extremely uncomfortable above 2" } }
local HGCZ = 8.5
local PER_DAY = { 100, 1000 }

local res = cases {
  model = MODEL,
  vary = { { "gap", GAPS }, { "height", HEIGHTS }, { "speed", SPEEDS } },
  road = function(c) return circular { n = N_HUMPS, height = c.height, gap = c.gap, tire_radius = R } end,
  input = INPUT, tire_radius = R, window = "passage", standards = true,
}
for _, r in ipairs(res.rows) do
  r.height_cm = r.height * 100
  -- crossings a day that reach the caution zone: (8.5 / VDV)^4 (the catalogue's hgcz_crossings_)
  r.crossings_to_hgcz = r.hgcz_crossings_driver
end
res.units.height_cm = "cm"
csv("design_map.csv", res, { "gap", "height", "speed_kmh", "vdv_wk_driver", "vdvmax_health_driver", "av_driver",
  "comfort_driver", "mtvv_wk_driver", "amax_body", "amax_driver", "crossings_to_hgcz", "eu_action_crossings_driver",
  "status" })

local vdv_lines = {}
for k, n in ipairs(PER_DAY) do
  vdv_lines[k] = { HGCZ / n ^ 0.25, string.format("%d crossings a day reach the HGCZ (VDV %.2f)", n, HGCZ / n ^ 0.25) }
end

-- the height, at a speed, at which the driver's a_v reaches a limit:
-- linear between the map's heights (a_v grows with height); nil when the
-- lowest height already exceeds it, the highest when none does
local function largest_height(sub, speed, limit)
  local h0, m0
  for _, h in ipairs(HEIGHTS) do
    local m = sub:where { height = h, speed = speed }.rows[1].av_driver
    if m >= limit then
      if not h0 then return nil end
      return h0 + (h - h0) * (limit - m0) / (m - m0)
    end
    h0, m0 = h, m
  end
  return h0
end

local envelope_rows = {}
for _, gap in ipairs(GAPS) do
  local sub = res:where { gap = gap }
  local tag = string.format("gap_%gm", gap):gsub("%.", "_")
  local fv = figure { file = "vdv_" .. tag .. ".svg", map = { rows = sub, x = "speed_kmh", y = "height_cm", z = "vdvmax_health_driver" },
    contours = vdv_lines, title = string.format("Driver's health VDV (highest k-weighted axis), %d circular humps %g m apart", N_HUMPS, gap),
    xlabel = "speed (km/h)", ylabel = "hump height (cm)", zlabel = "VDV (m/s^{1.75})" }
  local fm = figure { file = "av_" .. tag .. ".svg", map = { rows = sub, x = "speed_kmh", y = "height_cm", z = "av_driver" },
    contours = COMFORT, title = string.format("Driver's a_v (Wd x, Wk z), %d humps %g m apart", N_HUMPS, gap),
    xlabel = "speed (km/h)", ylabel = "hump height (cm)", zlabel = "a_v (m/s^2)" }
  local fa = figure { file = "amax_body_" .. tag .. ".svg", map = { rows = sub, x = "speed_kmh", y = "height_cm", z = "amax_body" },
    contours = { { 4.905, "0.5 g" }, { 9.81, "1 g" } }, title = string.format("Body's peak |acceleration|, gap %g m", gap),
    xlabel = "speed (km/h)", ylabel = "hump height (cm)", zlabel = "m/s^2" }
  -- findings: the comfortable heights at 20 and 40 km/h, the worst cell
  local worst = sub.rows[1]
  for _, r in ipairs(sub.rows) do if r.vdvmax_health_driver > worst.vdvmax_health_driver then worst = r end end
  local txt = {}
  for _, v in ipairs({ 20, 40 }) do
    local parts = {}
    for _, c in ipairs(COMFORT) do
      local h = largest_height(sub, v, c[1])
      parts[#parts + 1] = h and string.format("humps up to %.1f cm keep it below %g", h * 100, c[1]) or string.format("no height keeps it below %g", c[1])
    end
    txt[#txt + 1] = string.format("at %d km/h (driver's a_v, m/s^2): %s", v, table.concat(parts, ", "))
  end
  for _, v in ipairs(SPEEDS) do
    envelope_rows[#envelope_rows + 1] = { gap = gap, speed_kmh = v,
      h_comfort_cm = (largest_height(sub, v, COMFORT[1][1]) or 0 / 0) * 100,
      h_uncomfortable_cm = (largest_height(sub, v, COMFORT[2][1]) or 0 / 0) * 100 }
  end
  section { id = "gap" .. tag, thesis = false, title = string.format("%d humps, %g m apart", N_HUMPS, gap),
    claim = "Which heights and speeds are comfortable and which lead towards the health caution zone?",
    verdict = { status = "open", evidence = table.concat(txt, "; ") .. string.format(
      ". The largest health VDV in the map is %.2f m/s^1.75 (%g cm at %g km/h): %s.",
      worst.vdvmax_health_driver, worst.height * 100, worst.speed_kmh, worst.crossings_to_hgcz < 1
        and string.format("one crossing alone is %.0f%% of the HGCZ's lower bound", 100 * worst.vdvmax_health_driver / HGCZ)
        or string.format("%.1f such crossings a day reach the HGCZ", worst.crossings_to_hgcz)) },
    figures = { fv, fm, fa } }
end

-- the design chart: the largest height, against speed, that keeps the
-- driver below each comfort limit, one curve per gap
local chart = results(envelope_rows, { "gap", "speed_kmh", "h_comfort_cm", "h_uncomfortable_cm" },
  { gap = "m", speed_kmh = "km/h", h_comfort_cm = "cm", h_uncomfortable_cm = "cm" })
csv("design_chart.csv", chart)
local charts = {}
for k, col in ipairs({ "h_comfort_cm", "h_uncomfortable_cm" }) do
  local series = {}
  for _, gap in ipairs(GAPS) do
    series[#series + 1] = { rows = chart:where { gap = gap }, x = "speed_kmh", y = col, title = string.format("gap %g m", gap),
                            style = "linespoints" }
  end
  charts[k] = figure { file = "design_chart_" .. k .. ".svg",
    title = string.format("Largest hump height keeping the driver's a_v below %g m/s^2", COMFORT[k][1]),
    xlabel = "speed (km/h)", ylabel = "hump height (cm)", series = series, yrange = { 0, nil } }
end
section { id = "chart", thesis = false, title = "Design chart", claim = "For a target speed, how high may the humps be?",
  verdict = { status = "open", evidence = string.format(
    "Each curve is the height at which the driver's a_v (ISO 2631-1's vibration total value, the scale of Annex C) reaches the limit at that speed (linear between the map's heights) (%g m/s^2: not uncomfortable; %g m/s^2: the onset of 'uncomfortable'); a gap in a curve means even the lowest height of the map exceeds it.",
    COMFORT[1][1], COMFORT[2][1]) },
  figures = charts }
report { file = "report.html", title = "humpdyn: a design map for trains of short circular humps",
  intro = string.format("<p>%s, %d circular humps, 15 in tyres, heights %g-%g cm, gaps %s m, speeds %g-%g km/h; the enveloping tyre (%s) and the whole passage; ISO 2631-1 at the seat: Wd fore-aft, Wk vertical; comfort read on a_v (Annex C), health on the highest k-weighted axis's VDV (Annex B).</p>",
    MODEL, N_HUMPS, HEIGHTS[1] * 100, HEIGHTS[#HEIGHTS] * 100, table.concat(GAPS, ", "), SPEEDS[1], SPEEDS[#SPEEDS], INPUT) }
