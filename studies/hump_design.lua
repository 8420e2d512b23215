-- studies/hump_design.lua: design a hump for a speed limit (inverse design).
--
--   humpdyn run studies/hump_design.lua --out out/hump_design
--
-- For a speed limit V = 30 km/h, find within each profile family the hump
-- that
--   1. is comfortable for the car's driver at V: a_v <= 0.8 m/s^2, the
--      lower end of ISO 2631-1:1997 Annex C's "uncomfortable" (its scale,
--      defined for the vibration total value a_v: below 0.315 not
--      uncomfortable, 0.315-0.63 a little, 0.5-1 fairly, 0.8-1.6
--      uncomfortable, 1.25-2.5 very, above 2 extremely uncomfortable);
--   2. keeps a city bus (models/bus_2axle.lua) at its operating speeds
--      over humps, 15 to 30 km/h, within ISO 2631-1:1997 Annex B's health
--      guidance: the daily VDV of the hump's crossings stays below the
--      caution zone's lower bound, 8.5 m/s^1.75.  VDVs add as fourth
--      powers, so N crossings a day give N^(1/4) times one crossing's VDV;
--      the bus driver crosses N = 150 humps of the design a day (the daily
--      count Granlund and Brandt assumed for a Stockholm line-bus driver in
--      "Bus drivers' exposure to mechanical shocks due to speed bumps"), a
--      rear-overhang passenger N = 20 (two trips of ten humps); only the
--      humps' dose is counted, not the road's own (studies/roughness.lua);
--   3. is as uncomfortable as possible for the car's driver at 1.5 V.
-- a_v is ISO 2631-1's point vibration total value at the seat (Eq. (10),
-- 8.2.3): the r.m.s. over the passage of the seat's Wd-weighted fore-aft
-- and Wk-weighted vertical accelerations with comfort's k = 1 (the
-- catalogue's av_driver); the car is the ride model
-- (models/full_car_ride.lua: one-sided tyres and seat, stops, fore-aft
-- motion, the longitudinal tyre force) on the enveloping tyre's tandem
-- cams, as in studies/design_map.lua.  The bus model moves vertically
-- only, so its health dose is the Wk-weighted vertical VDV (the z axis,
-- k = 1), which is its highest k-weighted axis.
-- optimize{} (a grid, then Nelder-Mead from its best points) per family:
--
--   circular   the thesis's hump (radius = height): height
--   sine       a sinusoidal hump: height and length
--   flattop    a speed table with a 2.5 m plateau: height and ramp length
--   watts      a round-top (circular arc) hump: height and length
--
-- The car: the ride model with 15 in tyres and the tandem input; the bus:
-- 0.48 m tyres (275/70 R22.5) with the exact tyre envelope; both over the
-- whole passage.  The report gives each family's design with what it does to
-- the car and the bus (a design card), the trade-offs (the car's comfort at
-- V against its discomfort at 1.5 V, and the deterrence against the bus's
-- dose: the Pareto fronts of every design evaluated), and design charts a
-- traffic engineer can read: for each two-parameter family a map of the
-- deterrence over its two dimensions, blank where a design breaks a limit;
-- the chosen designs over speed for the car and the bus.

local CAR, CAR_INPUT, R_CAR = "full_car_ride", "tandem", tyre(15)
local BUS, R_BUS = "bus_2axle", 0.48
local V = 30
local V_HIGH = 1.5 * V
local COMFORT_AT_V = 0.8
local DETER = 1.25 -- "markedly uncomfortable": ISO 2631-1 Annex C's "very uncomfortable" begins
local BUS_SPEEDS = { 15, 20, 25, 30 }
local HGCZ = 8.5
local OCCUPANTS = { { out = "driver", who = "bus driver", per_day = 150 },
                    { out = "rear_left", who = "rear-overhang passenger", per_day = 20 } }
local SCALE = { { 0.315, "not uncomfortable" }, { 0.63, "a little uncomfortable" }, { 0.8, "uncomfortable from 0.8" },
                { 1.6, "very uncomfortable from 1.25" }, { 2.0, "extremely uncomfortable from 2" } }

local FAMILIES = {
  { name = "circular", title = "circular (radius = height)",
    params = { { "height", 0.02, 0.12, "m" } },
    road = function(p) return circular { n = 1, height = p.height } end,
    describe = function(p) return string.format("%.1f cm high (a %.1f cm half disc)", 100 * p.height, 200 * p.height) end },
  { name = "sine", title = "sinusoidal",
    params = { { "height", 0.03, 0.12, "m" }, { "length", 1.0, 6.0, "m" } },
    road = function(p) return sine { n = 1, height = p.height, length = p.length } end,
    describe = function(p) return string.format("%.1f cm high, %.2f m long", 100 * p.height, p.length) end },
  { name = "flattop", title = "flat top (2.5 m plateau)",
    params = { { "height", 0.03, 0.12, "m" }, { "ramp", 0.3, 3.0, "m" } },
    road = function(p) return flattop { n = 1, height = p.height, ramp = p.ramp, top = 2.5 } end,
    describe = function(p) return string.format("%.1f cm high, ramps %.2f m (1:%.0f), plateau 2.5 m", 100 * p.height, p.ramp,
      p.ramp / p.height) end },
  { name = "watts", title = "round top (circular arc)",
    params = { { "height", 0.03, 0.12, "m" }, { "length", 2.0, 6.0, "m" } },
    road = function(p) return arc { n = 1, height = p.height, length = p.length } end,
    describe = function(p) return string.format("%.1f cm high, %.2f m long", 100 * p.height, p.length) end },
}

local function scale_word(m)
  local w = "not uncomfortable"
  if m >= 2 then w = "extremely uncomfortable" elseif m >= 1.25 then w = "very uncomfortable"
  elseif m >= 0.8 then w = "uncomfortable" elseif m >= 0.5 then w = "fairly uncomfortable"
  elseif m >= 0.315 then w = "a little uncomfortable" end
  return w
end

-- The bus over a road at its operating speeds: per occupant the worst
-- crossing's VDV and the daily VDV of per_day crossings; the worst
-- occupant's daily VDV.
local function bus_over(road)
  local outs = {}
  for k, o in ipairs(OCCUPANTS) do outs[k] = "a_" .. o.out end
  local res = cases { model = BUS, vary = { { "speed", BUS_SPEEDS } }, road = function() return road end,
    input = "envelope", tire_radius = R_BUS, window = "passage", standards = true, outputs = outs }
  local b = { daily = 0 }
  for _, o in ipairs(OCCUPANTS) do
    local worst, at = 0, nil
    for _, r in ipairs(res.rows) do
      local v = r["vdv_wk_" .. o.out]
      if v > worst then worst, at = v, r.speed_kmh end
    end
    local daily = worst * o.per_day ^ 0.25
    b[o.out] = { vdv = worst, speed = at, daily = daily, to_hgcz = (HGCZ / worst) ^ 4 }
    if daily > b.daily then b.daily, b.who = daily, o.who end
  end
  return b
end

-- One design: the car's driver at V and 1.5 V and the bus.
local function evaluate(fam, p)
  local road = fam.road(p)
  local car = cases { model = CAR, vary = { { "speed", { V, V_HIGH } } }, road = function() return road end,
    input = CAR_INPUT, tire_radius = R_CAR, window = "passage", standards = true }
  local a, b = car.rows[1], car.rows[2]
  local bus = bus_over(road)
  return { f = -b.av_driver, g = { a.av_driver / COMFORT_AT_V - 1, bus.daily / HGCZ - 1 },
           av_v = a.av_driver, av_high = b.av_driver, vdv_v = a.vdv_wk_driver, vdv_high = b.vdv_wk_driver,
           bus_daily = bus.daily, bus_vdv_driver = bus.driver.vdv, bus_vdv_rear = bus.rear_left.vdv,
           bus_to_hgcz_driver = bus.driver.to_hgcz, bus_to_hgcz_rear = bus.rear_left.to_hgcz,
           bus_ok = bus.daily <= HGCZ, car_ok = a.av_driver <= COMFORT_AT_V }
end

-- The designs no other beats on both counts of a trade-off: x lower is
-- better, y higher is better.
local function pareto(rows, x, y)
  local list = {}
  for _, r in ipairs(rows) do if r[x] == r[x] and r[y] == r[y] then list[#list + 1] = r end end
  table.sort(list, function(a, b)
    if a[x] ~= b[x] then return a[x] < b[x] end
    return a[y] > b[y]
  end)
  local front, best = {}, -math.huge
  for _, r in ipairs(list) do
    if r[y] > best then front[#front + 1] = r; best = r[y] end
  end
  return front
end

local function esc(s) return (tostring(s):gsub("&", "&amp;"):gsub("<", "&lt;"):gsub(">", "&gt;")) end

local COLS = { "family", "av_v", "av_high", "bus_daily", "status" }
local chosen, car_ok, all_ok, evaluated = {}, {}, {}, {}
local n_eval, n_car_ok, n_bus_cut = 0, 0, 0
for _, fam in ipairs(FAMILIES) do
  local r = optimize { name = fam.name, params = fam.params, grid = #fam.params == 1 and 8 or 5, starts = 2,
    restarts = 0, xtol = 1e-3, seed = 1, objective = function(p) return evaluate(fam, p) end,
    csv = fam.name .. "_points.csv", figure = fam.name .. "_convergence.svg" }
  chosen[#chosen + 1] = { fam = fam, r = r }
  local ok_car, ok_all, every = {}, {}, {}
  for _, row in ipairs(r.points.rows) do
    if row.av_v == row.av_v then
      local e = { family = fam.name, av_v = row.av_v, av_high = row.av_high, bus_daily = row.bus_daily,
                  status = row.status }
      every[#every + 1] = e
      n_eval = n_eval + 1
      if row.car_ok then
        ok_car[#ok_car + 1] = e
        n_car_ok = n_car_ok + 1
        if row.bus_ok then ok_all[#ok_all + 1] = e else n_bus_cut = n_bus_cut + 1 end
      end
    end
  end
  evaluated[fam.name], car_ok[fam.name], all_ok[fam.name] = every, ok_car, ok_all
  csv(fam.name .. "_pareto.csv", results(pareto(ok_all, "bus_daily", "av_high"), COLS,
    { av_v = "m/s^2", av_high = "m/s^2", bus_daily = "m/s^1.75" }))
end

-- the trade-offs: the car's comfort at V against its discomfort at 1.5 V
-- (every design, the bus's verdict marked), and among the designs
-- comfortable at V the deterrence against the bus's daily dose
local s1, s2 = {}, {}
for _, fam in ipairs(FAMILIES) do
  local bus_fine, bus_not = {}, {}
  for _, e in ipairs(evaluated[fam.name]) do
    if e.bus_daily <= HGCZ then bus_fine[#bus_fine + 1] = e else bus_not[#bus_not + 1] = e end
  end
  local front = pareto(evaluated[fam.name], "av_v", "av_high")
  s1[#s1 + 1] = { rows = results(front, COLS), x = "av_v", y = "av_high", title = fam.title .. ": Pareto front",
                  style = "linespoints" }
  s1[#s1 + 1] = { rows = results(bus_fine, COLS), x = "av_v", y = "av_high", style = "points",
                  title = fam.title .. ": the bus within the guidance" }
  if #bus_not > 0 then
    s1[#s1 + 1] = { rows = results(bus_not, COLS), x = "av_v", y = "av_high", style = "points",
                    title = fam.title .. ": the bus beyond it" }
  end
  if #car_ok[fam.name] > 0 then
    s2[#s2 + 1] = { rows = results(pareto(car_ok[fam.name], "bus_daily", "av_high"), COLS), x = "bus_daily", y = "av_high",
                    title = fam.title .. ": Pareto front", style = "linespoints" }
    s2[#s2 + 1] = { rows = results(car_ok[fam.name], COLS), x = "bus_daily", y = "av_high", style = "points",
                    title = fam.title .. ": designs comfortable at " .. V .. " km/h" }
  end
end
local f_pareto = figure { file = "pareto.svg", series = s1, key = "below",
  title = string.format("The car's driver: a_v at %g km/h against at %g km/h, every design evaluated", V, V_HIGH),
  xlabel = string.format("a_v at %g km/h (m/s^2): lower is kinder", V),
  ylabel = string.format("a_v at %g km/h (m/s^2): higher deters more", V_HIGH),
  bands = { { from = 0, to = COMFORT_AT_V, label = string.format("below %g m/s^2 at %g km/h", COMFORT_AT_V, V) } } }
local f_bus = figure { file = "pareto_bus.svg", series = s2, key = "below",
  title = string.format("Deterrence against the bus's dose, designs comfortable for the car at %g km/h", V),
  xlabel = "the bus's worst occupant: daily VDV of the hump's crossings (m/s^1.75)",
  ylabel = string.format("the car's a_v at %g km/h (m/s^2)", V_HIGH),
  bands = { { from = 0, to = HGCZ, label = string.format("below the health guidance caution zone (%g)", HGCZ) } } }

-- design charts: each two-parameter family's deterrence over its two
-- dimensions, blank where a limit is broken
local map_figs, map_notes = {}, {}
for _, fam in ipairs(FAMILIES) do
  if #fam.params == 2 then
    local pa, pb = fam.params[1], fam.params[2]
    local A, B = {}, {}
    for k = 0, 6 do A[#A + 1] = pa[2] + k * (pa[3] - pa[2]) / 6; B[#B + 1] = pb[2] + k * (pb[3] - pb[2]) / 6 end
    local car = cases { model = CAR, vary = { { "a", A }, { "b", B }, { "speed", { V, V_HIGH } } },
      road = function(c) return fam.road { [pa[1]] = c.a, [pb[1]] = c.b } end,
      input = CAR_INPUT, tire_radius = R_CAR, window = "passage", standards = true }
    local bus = cases { model = BUS, vary = { { "a", A }, { "b", B }, { "speed", BUS_SPEEDS } },
      road = function(c) return fam.road { [pa[1]] = c.a, [pb[1]] = c.b } end,
      input = "envelope", tire_radius = R_BUS, window = "passage", standards = true, outputs = { "a_driver", "a_rear_left" } }
    local cells, allowed = {}, 0
    for _, a in ipairs(A) do
      for _, b in ipairs(B) do
        local at_v = car:where { a = a, b = b, speed = V }.rows[1].av_driver
        local high = car:where { a = a, b = b, speed = V_HIGH }.rows[1].av_driver
        local daily = 0
        for _, r in ipairs(bus:where { a = a, b = b }.rows) do
          daily = math.max(daily, r.vdv_wk_driver * OCCUPANTS[1].per_day ^ 0.25, r.vdv_wk_rear_left * OCCUPANTS[2].per_day ^ 0.25)
        end
        local ok = at_v <= COMFORT_AT_V and daily <= HGCZ
        if ok then allowed = allowed + 1 end
        cells[#cells + 1] = { x = 100 * a, y = b, deter = ok and high or 0 / 0, car_v = at_v, bus_daily = daily }
      end
    end
    local ylabel = pb[1] == "ramp" and "ramp length (m)" or "length (m)"
    local cres = results(cells, { "x", "y", "deter", "car_v", "bus_daily" })
    -- a contour only where the allowed designs straddle its level
    local top, bottom = -math.huge, math.huge
    for _, cl in ipairs(cells) do
      if cl.deter == cl.deter then top, bottom = math.max(top, cl.deter), math.min(bottom, cl.deter) end
    end
    local levels = {}
    for _, l in ipairs({ { 0.8, "0.8: uncomfortable" }, { DETER, "1.25: very uncomfortable" } }) do
      if bottom < l[1] and l[1] < top then levels[#levels + 1] = l end
    end
    map_figs[#map_figs + 1] = figure { file = "chart_" .. fam.name .. ".svg",
      map = { rows = cres, x = "x", y = "y", z = "deter" }, contours = levels,
      title = string.format("%s: the car's a_v at %g km/h where the design is allowed", fam.title, V_HIGH),
      xlabel = "height (cm)", ylabel = ylabel, zlabel = "a_v (m/s^2)" }
    map_notes[#map_notes + 1] = string.format("%s: %d of %d grid designs allowed", fam.name, allowed, #cells)
    if fam.name == "flattop" then
      -- the two limits themselves, for the family that deters most
      map_figs[#map_figs + 1] = figure { file = "limit_car_" .. fam.name .. ".svg",
        map = { rows = cres, x = "x", y = "y", z = "car_v" }, contours = { { COMFORT_AT_V, "0.8 m/s^2: the comfort limit" } },
        title = string.format("%s: the car's a_v at %g km/h", fam.title, V), xlabel = "height (cm)", ylabel = ylabel,
        zlabel = "a_v (m/s^2)" }
      map_figs[#map_figs + 1] = figure { file = "limit_bus_" .. fam.name .. ".svg",
        map = { rows = cres, x = "x", y = "y", z = "bus_daily" }, contours = { { HGCZ, "8.5 m/s^1.75: the caution zone" } },
        title = string.format("%s: the bus's daily VDV (worst occupant, 15-30 km/h)", fam.title), xlabel = "height (cm)",
        ylabel = ylabel, zlabel = "VDV (m/s^1.75)" }
    end
  end
end

-- the chosen designs over speed: the car's driver, and the bus's
local speeds = range(10, 60, 5)
local chart, bus_chart, summary = {}, {}, {}
for _, c in ipairs(chosen) do
  local p = c.r.best
  local road = c.fam.road(p)
  local res = cases { model = CAR, vary = { { "speed", speeds } }, road = function() return road end,
    input = CAR_INPUT, tire_radius = R_CAR, window = "passage", standards = true }
  chart[#chart + 1] = { rows = res, x = "speed_kmh", y = "av_driver", title = c.fam.title .. ": " .. c.fam.describe(p),
                        style = "linespoints" }
  local bres = cases { model = BUS, vary = { { "speed", range(10, 40, 5) } }, road = function() return road end,
    input = "envelope", tire_radius = R_BUS, window = "passage", standards = true, outputs = { "a_driver", "a_rear_left" } }
  bus_chart[#bus_chart + 1] = { rows = bres, x = "speed_kmh", y = "vdv_wk_rear_left", style = "linespoints",
                                title = c.fam.title .. ": rear passenger" }
  bus_chart[#bus_chart + 1] = { rows = bres, x = "speed_kmh", y = "vdv_wk_driver", style = "lines",
                                title = c.fam.title .. ": bus driver" }
  -- the parameters the optimum presses against a bound of the search
  local at_bound = {}
  for _, prm in ipairs(c.fam.params) do
    local x, lo, hi = p[prm[1]], prm[2], prm[3]
    if x - lo < 1e-3 * (hi - lo) then at_bound[#at_bound + 1] = string.format("%s at its lower bound %g m", prm[1], lo)
    elseif hi - x < 1e-3 * (hi - lo) then at_bound[#at_bound + 1] = string.format("%s at its upper bound %g m", prm[1], hi) end
  end
  local b = c.r.best_row
  local row = { family = c.fam.name, design = c.fam.describe(p), av_v = b.av_v, av_high = b.av_high,
                bounds = #at_bound > 0 and table.concat(at_bound, ", ") or "inside the bounds",
                vdv_v = b.vdv_v, vdv_high = b.vdv_high, evaluations = c.r.evaluations,
                bus_vdv_driver = b.bus_vdv_driver, bus_vdv_rear = b.bus_vdv_rear, bus_daily = b.bus_daily,
                bus_to_hgcz_driver = b.bus_to_hgcz_driver, bus_to_hgcz_rear = b.bus_to_hgcz_rear,
                feasible = c.r.feasible and "yes" or "no" }
  for _, prm in ipairs(c.fam.params) do row[prm[1]] = p[prm[1]] end
  summary[#summary + 1] = row
end
local f_chart = figure { file = "design_chart.svg", series = chart, key = "below",
  title = string.format("Design chart: the car driver's a_v over speed for each family's design for %g km/h", V),
  xlabel = "speed (km/h)", ylabel = "a_v (m/s^2), ISO 2631-1 Annex C scale",
  bands = { { from = V - 1, to = V + 1, label = string.format("%g km/h", V) },
            { from = V_HIGH - 1, to = V_HIGH + 1, label = string.format("%g km/h", V_HIGH) } } }
local f_bus_chart = figure { file = "design_chart_bus.svg", series = bus_chart, key = "below",
  title = "The bus over each family's design: one crossing's VDV (Wk)", xlabel = "speed (km/h)",
  ylabel = "VDV of one crossing (m/s^1.75)",
  bands = { { from = BUS_SPEEDS[1], to = BUS_SPEEDS[#BUS_SPEEDS], label = "the bus's operating speeds" } } }
csv("designs.csv", results(summary, { "family", "design", "height", "length", "ramp", "av_v", "av_high", "vdv_v",
  "vdv_high", "bus_vdv_driver", "bus_vdv_rear", "bus_daily", "bus_to_hgcz_driver", "bus_to_hgcz_rear", "evaluations",
  "feasible", "bounds" }, { height = "m", length = "m", ramp = "m", av_v = "m/s^2", av_high = "m/s^2", vdv_v = "m/s^1.75",
  vdv_high = "m/s^1.75", bus_vdv_driver = "m/s^1.75", bus_vdv_rear = "m/s^1.75", bus_daily = "m/s^1.75",
  bus_to_hgcz_driver = "crossings/day", bus_to_hgcz_rear = "crossings/day" }))

-- the design cards: what each design does to whom
local card = { '<table class="parts"><tr><td><b>family</b></td><td><b>design</b></td><td><b>car at ' .. V ..
  ' km/h</b></td><td><b>car at ' .. string.format("%g", V_HIGH) .. ' km/h</b></td><td><b>bus driver</b></td><td><b>rear passenger</b></td></tr>' }
for _, s in ipairs(summary) do
  card[#card + 1] = string.format("<tr><td>%s</td><td>%s</td><td>a_v %.2f m/s&sup2;: %s</td><td>a_v %.2f m/s&sup2;: %s</td>" ..
    "<td>VDV %.2f per crossing; the caution zone after %.0f crossings a day</td>" ..
    "<td>VDV %.2f per crossing; the caution zone after %.0f crossings a day</td></tr>",
    esc(s.family), esc(s.design), s.av_v, scale_word(s.av_v), s.av_high, scale_word(s.av_high), s.bus_vdv_driver,
    s.bus_to_hgcz_driver, s.bus_vdv_rear, s.bus_to_hgcz_rear)
end
card[#card + 1] = "</table>"

-- what the numbers say
local txt, best_family, best_high = {}, nil, -math.huge
local deters, feasible_all = 0, 0
for _, s in ipairs(summary) do
  txt[#txt + 1] = string.format("%s: %s gives a_v %.2f m/s^2 at %g km/h and %.2f at %g km/h, the bus's worst occupant " ..
    "%.1f m/s^1.75 a day (%d evaluations; %s)%s", s.family, s.design, s.av_v, V, s.av_high, V_HIGH, s.bus_daily,
    s.evaluations, s.bounds, s.feasible == "yes" and "" or "; no design met the limits")
  if s.av_high < s.av_v then
    txt[#txt] = txt[#txt] .. string.format(": this family cannot deter, its best design is gentler at %g km/h than at %g", V_HIGH, V)
  end
  if s.feasible == "yes" then
    feasible_all = feasible_all + 1
    if s.av_high >= DETER then deters = deters + 1 end
    if s.av_high > best_high then best_family, best_high = s.family, s.av_high end
  end
end
section { id = "designs", thesis = false, title = string.format("The hump for %g km/h, family by family", V),
  claim_label = "Design goal",
  claim = string.format("Within a profile family a hump can be comfortable for a car's driver at %g km/h (a_v <= %g m/s^2), " ..
    "keep a bus at 15-30 km/h within the health guidance (daily VDV below %g m/s^1.75) and be markedly uncomfortable at %g " ..
    "km/h (a_v >= %g m/s^2, ISO 2631-1's very uncomfortable).", V, COMFORT_AT_V, HGCZ, V_HIGH, DETER),
  verdict = { status = deters == #summary and "supported" or deters > 0 and "partly" or "not supported",
    evidence = string.format("%d of %d families reach it. ", deters, #summary) .. table.concat(txt, "; ") ..
      (best_family and string.format(". The %s design deters most at %g km/h: %.2f m/s^2, %s on ISO 2631-1's scale.",
        best_family, V_HIGH, best_high, scale_word(best_high)) or ". No family met the limits.") },
  text = table.concat(card), figures = { f_chart } }
section { id = "bus", thesis = false, title = "The bus at its operating speeds",
  claim_label = "Design goal",
  claim = string.format("A bus at its operating speeds (%g-%g km/h) stays within ISO 2631-1:1997 Annex B's health guidance over " ..
    "the chosen humps: the daily VDV of %d crossings (its driver) or %d (a rear-overhang passenger) stays below the caution " ..
    "zone's %g m/s^1.75.", BUS_SPEEDS[1], BUS_SPEEDS[#BUS_SPEEDS], OCCUPANTS[1].per_day, OCCUPANTS[2].per_day, HGCZ),
  verdict = { status = feasible_all == #summary and "supported" or feasible_all > 0 and "partly" or "not supported",
    evidence = string.format("%d of %d chosen designs keep the bus within the guidance (each optimisation holds it as a " ..
      "constraint). Of the %d designs evaluated, %d were comfortable for the car at %g km/h, and the bus ruled out %d of those%s. Over the chosen designs the rear-overhang passenger gets %s the " ..
      "bus driver's VDV per crossing (he sits behind the rear axle, where the bus's pitch adds to its heave; the driver sits " ..
      "on an air-suspended seat). The caution zone's crossings a day are (8.5 / VDV)^4 for one crossing's VDV.", feasible_all,
      #summary, n_eval, n_car_ok, V, n_bus_cut, n_bus_cut == 0 and
        (": over these families the car's comfort limit at " .. V .. " km/h is the stricter one, so no design comfortable " ..
         "for the car puts the bus's occupants in the caution zone at these crossing counts; the bus's limit would bind " ..
         "only at more crossings a day (the design cards give how many)") or ": the bus's limit cuts designs the car's comfort allows", (function()
        local lo, hi = math.huge, 0
        for _, s in ipairs(summary) do local q = s.bus_vdv_rear / s.bus_vdv_driver; lo, hi = math.min(lo, q), math.max(hi, q) end
        return string.format("%.1f to %.1f times", lo, hi)
      end)()) },
  figures = { f_bus_chart } }
section { id = "tradeoff", thesis = false, title = "The trade-offs: comfort, deterrence, the bus",
  text = string.format("Every design the optimisations evaluated. First: the car's driver at %g km/h against at %g km/h, " ..
    "each family's Pareto front (the designs no other design of the family beats on both) and its designs split by the " ..
    "bus's verdict. Second: among the designs comfortable for the car at %g km/h, the deterrence at %g km/h against the " ..
    "bus's daily dose (its worst occupant); the front shows what deterring more costs the bus. The fronts of the second " ..
    "figure, within the guidance, are in FAMILY_pareto.csv, every evaluation in FAMILY_points.csv.", V, V_HIGH, V, V_HIGH),
  figures = { f_pareto, f_bus } }
section { id = "charts", thesis = false, title = "Design charts",
  text = string.format("For each two-parameter family, a grid of 7 x 7 designs over the search's bounds: the colour is the " ..
    "car's a_v at %g km/h (darker deters more) where the design is comfortable at %g km/h and keeps the bus within the " ..
    "health guidance, blank where it is not (%s). Pick a height and a length in the coloured region; the contours mark " ..
    "ISO 2631-1's uncomfortable (0.8) and very uncomfortable (1.25). For the flat top, the two limits themselves.", V_HIGH, V,
    table.concat(map_notes, "; ")),
  figures = map_figs }
report { file = "report.html", title = string.format("humpdyn: a hump designed for %g km/h, a car and a bus", V) }
