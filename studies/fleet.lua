-- studies/fleet.lua: a car, a city bus and a truck over the same humps and
-- speed cushions.
--
--   humpdyn run studies/fleet.lua --out out/fleet
--
-- The vehicles (each with the exact envelope of its tyres over the whole
-- passage):
--   car    models/full_car_8dof.lua, the thesis's car: its driver's seat;
--          15 in tyres read as a radius (0.381 m) as in the thesis's own
--          studies, treads 0.195 m
--   bus    models/bus_2axle.lua, a 12 m city bus: its driver (ahead of the
--          front axle on an air-suspended seat) and two passengers on the
--          rear overhang, 2.5 m behind the rear axle; 0.48 m tyres
--          (275/70 R22.5), single front treads of 0.275 m and twin rear
--          tyres spanning 0.6 m
--   truck  models/truck_3axle_cab.lua, a 6x4 rigid with a suspended cab: its
--          driver's seat on the cab; 0.54 m tyres (315/80 R22.5), treads
--          0.315 m in front and twin drive tyres spanning 0.6 m
-- The seats' accelerations are vertical and Wk-weighted (ISO 2631-1): VDV
-- and MTVV; the lumbar dose D_z of ISO 2631-5:2004 (its neural network)
-- for shocks.  (The bus and the truck move their seats vertically only, so
-- the multi-axis a_v of ISO 2631-1 -- the ride model's av_driver, used by
-- design_map.lua and hump_design.lua -- is not defined for them; the car
-- is the thesis car so that all three are judged on the same vertical axis.)
--
-- Sections:
--   fleet     every vehicle over the same designs (full-width humps from
--             the thesis's short circular one to a speed table, and a
--             speed cushion), 10-40 km/h: one table, the doses over speed
--   rear      the published claim that rear bus passengers are most at
--             risk over humps, their health jeopardised even after one
--             pass over a 5 cm rounded hump at 15 km/h (Dedovic and
--             Sekulic 2012, a simulation of a six-DOF bus model with ISO
--             2631-5's method): tested with the bus model here
--   cushions  which wheels climb a 1.7 m cushion (profile{} of every input
--             of every vehicle); cushions 1.6-1.9 m wide against a
--             full-width hump of the same profile; crossings off the
--             cushion's centre, one side on, and the roll they excite
--             (studies/vehicles/*_roll.lua: the same models with their
--             roll angles as outputs)

local SPEEDS = { 10, 15, 20, 25, 30, 40 }
local VEHICLES = {
  { key = "car", title = "car", model = "full_car_8dof", roll_model = "vehicles/car_roll.lua", R = tyre(15),
    treads = 0.195, occupants = { { col = "driver", who = "car driver" } } },
  { key = "bus", title = "bus", model = "bus_2axle", roll_model = "vehicles/bus_roll.lua", R = 0.48,
    treads = { 0.275, 0.275, 0.6, 0.6 },
    occupants = { { col = "driver", who = "bus driver" }, { col = "rear_left", who = "bus rear-left passenger" },
                  { col = "rear_right", who = "bus rear-right passenger" } } },
  { key = "truck", title = "truck", model = "truck_3axle_cab", roll_model = "vehicles/truck_roll.lua", R = 0.54,
    treads = { 0.315, 0.315, 0.6, 0.6, 0.6, 0.6 }, occupants = { { col = "driver", who = "truck driver (cab)" } } },
}
local CUSHION = { height = 0.075, width = 1.7, length = 3.0 } -- 1:8 ramps (0.6 m), a 1.8 m top
local FULL = function() return flattop { n = 1, height = CUSHION.height, ramp = 8 * CUSHION.height,
  top = CUSHION.length - 16 * CUSHION.height } end -- the cushion's profile across the whole lane
local DESIGNS = {
  { key = "thesis", title = "the thesis's circular hump, 10 cm", road = function() return circular { n = 1, height = 0.10 } end },
  { key = "round5a", title = "a rounded hump, 5 cm x 0.5 m", road = function() return arc { n = 1, height = 0.05, length = 0.5 } end },
  { key = "round5b", title = "a rounded hump, 5 cm x 1.0 m", road = function() return arc { n = 1, height = 0.05, length = 1.0 } end },
  { key = "watts", title = "the Watts hump, 10 cm x 3.7 m", road = function() return arc { n = 1, height = 0.10, length = 3.7 } end },
  { key = "flat75", title = "a 7.5 cm flat top, 1:15 ramps, 2.5 m top",
    road = function() return flattop { n = 1, height = 0.075, ramp = 1.125, top = 2.5 } end },
  { key = "table10", title = "a 10 cm speed table, 1:29 ramps, 2.5 m top",
    road = function() return flattop { n = 1, height = 0.10, ramp = 2.9, top = 2.5 } end },
  { key = "full75", title = "the cushion's profile across the lane, 7.5 cm x 3.0 m", road = FULL },
  { key = "cushion", title = "a 1.7 m wide cushion, 7.5 cm x 3.0 m, centred",
    road = function() return cushion(CUSHION) end },
}
local SED_MZ = 0.032    -- ISO 2631-5:2004: S_ed = m_z D_zd, MPa per m/s^2 (docs/weightings-reference.md 4.1)
local SED_LOW = 0.5     -- MPa: the usual reading of the 2004 edition's guidance (unconfirmed, ibid.)
local HGCZ = 8.5        -- ISO 2631-1:1997 Annex B: the caution zone's lower bound, m/s^1.75

local keys, by = {}, {}
for i, d in ipairs(DESIGNS) do keys[i] = d.key; by[d.key] = d end
local function esc(s) return (tostring(s):gsub("&", "&amp;"):gsub("<", "&lt;"):gsub(">", "&gt;")) end

-- A claim's parts judged by the rule of humpdyn's reports (hd.verdict):
-- a part is supported when at least 90 % of its checks hold, partly from
-- 50 %; the claim is supported when every part is, not supported when no
-- part is even partly, else partly.  Returns the status and the parts as
-- text ("(a) what: status, k of n; evidence").
local RULE = verdict_rule()
local function judge(parts)
  local all, any = true, false
  local txt = {}
  for i, p in ipairs(parts) do
    local q = p.held / p.of
    p.status = q >= RULE.supported and "supported" or q >= RULE.partly and "partly" or "not supported"
    all = all and p.status == "supported"
    any = any or p.status ~= "not supported"
    txt[i] = string.format("(%s) %s: %s, %d of %d checks; %s", string.char(96 + i), p.text, p.status, p.held, p.of, p.evidence)
  end
  return all and "supported" or any and "partly" or "not supported", table.concat(txt, " ")
end

-- every vehicle over every design at every speed, one cases{} call each
local dose = {}
for _, v in ipairs(VEHICLES) do
  local outs = {}
  for k, o in ipairs(v.occupants) do outs[k] = "a_" .. o.col end
  dose[v.key] = cases { model = v.model, vary = { { "design", keys }, { "speed", SPEEDS } },
    road = function(c) return by[c.design].road() end, input = "envelope", tire_radius = v.R, tire_width = v.treads,
    window = "passage", standards = true, outputs = outs }
end

-- one row per design, speed and occupant
local rows = {}
for _, v in ipairs(VEHICLES) do
  for _, r in ipairs(dose[v.key].rows) do
    for _, o in ipairs(v.occupants) do
      rows[#rows + 1] = { vehicle = v.key, occupant = o.who, design = r.design, speed_kmh = r.speed_kmh,
        vdv = r["vdv_wk_" .. o.col], mtvv = r["mtvv_wk_" .. o.col], peak = r["amax_" .. o.col], dz2004 = r["dz2004_" .. o.col],
        sed_one = SED_MZ * r["dz2004_" .. o.col], to_hgcz = (HGCZ / r["vdv_wk_" .. o.col]) ^ 4, status = r.status }
    end
  end
end
local FLEET_COLS = { "vehicle", "occupant", "design", "speed_kmh", "vdv", "mtvv", "peak", "dz2004", "sed_one", "to_hgcz", "status" }
local fleet = results(rows, FLEET_COLS, { speed_kmh = "km/h", vdv = "m/s^1.75", mtvv = "m/s^2", peak = "m/s^2", dz2004 = "m/s^2",
  sed_one = "MPa", to_hgcz = "crossings/day" })
csv("fleet.csv", fleet)

local function at(vehicle, who, design, speed)
  return fleet:where { vehicle = vehicle, occupant = who, design = design, speed_kmh = speed }.rows[1]
end
local WHO = {}
for _, v in ipairs(VEHICLES) do for _, o in ipairs(v.occupants) do WHO[#WHO + 1] = { v = v.key, who = o.who } end end

-- the fleet table: VDV at 15 and 30 km/h, MTVV at 30 km/h
local t = { '<table class="parts"><tr><td><b>design</b></td>' }
for _, w in ipairs(WHO) do
  if w.who ~= "bus rear-right passenger" then t[#t + 1] = "<td><b>" .. esc(w.who) .. "</b></td>" end
end
t[#t + 1] = "</tr>"
for _, d in ipairs(DESIGNS) do
  t[#t + 1] = "<tr><td>" .. esc(d.title) .. "</td>"
  for _, w in ipairs(WHO) do
    if w.who ~= "bus rear-right passenger" then
      local a, b = at(w.v, w.who, d.key, 15), at(w.v, w.who, d.key, 30)
      t[#t + 1] = string.format("<td>%.2f / %.2f; %.2f</td>", a.vdv, b.vdv, b.mtvv)
    end
  end
  t[#t + 1] = "</tr>"
end
t[#t + 1] = "</table><p>Each cell: VDV (m/s<sup>1.75</sup>, Wk) of one crossing at 15 / 30 km/h; MTVV (m/s&sup2;) at 30 km/h. " ..
  "The bus's rear-right passenger is the rear-left's mirror image over full-width humps and a centred cushion (fleet.csv has both).</p>"

-- the worst occupant of each vehicle over each design (largest VDV, 10-40 km/h)
local worst_txt = {}
for _, d in ipairs(DESIGNS) do
  local best, bv = nil, -1
  for _, w in ipairs(WHO) do
    for _, s in ipairs(SPEEDS) do
      local r = at(w.v, w.who, d.key, s)
      if r.vdv > bv then best, bv = { who = w.who, speed = s }, r.vdv end
    end
  end
  worst_txt[#worst_txt + 1] = string.format("%s: the %s at %g km/h (VDV %.2f)", d.title, best.who, best.speed, bv)
end

-- a single crossing already in ISO 2631-1's caution zone
local in_zone = {}
for _, d in ipairs(DESIGNS) do
  for _, w in ipairs(WHO) do
    if w.who ~= "bus rear-right passenger" then
      local speeds = {}
      for _, sp in ipairs(SPEEDS) do if at(w.v, w.who, d.key, sp).vdv >= HGCZ then speeds[#speeds + 1] = string.format("%g", sp) end end
      if #speeds > 0 then
        in_zone[#in_zone + 1] = string.format("the %s over %s at %s km/h", w.who, d.title, table.concat(speeds, ", "))
      end
    end
  end
end

local figs = {}
for _, key in ipairs({ "round5a", "watts", "cushion" }) do
  local series = {}
  for _, w in ipairs(WHO) do
    series[#series + 1] = { rows = fleet:where { vehicle = w.v, occupant = w.who, design = key }, x = "speed_kmh", y = "vdv",
                            title = w.who, style = "linespoints" }
  end
  figs[#figs + 1] = figure { file = "fleet_" .. key .. ".svg", series = series, key = "below",
    title = "Every occupant over " .. by[key].title, xlabel = "speed (km/h)", ylabel = "VDV of one crossing (m/s^{1.75}, Wk)" }
end
section { id = "fleet", thesis = false, title = "The fleet over the same designs",
  text = table.concat(t) .. "<p>Who gets the most (VDV, 10&ndash;40 km/h): " .. esc(table.concat(worst_txt, "; ")) ..
    ".</p><p>One crossing alone reaches ISO 2631-1's health guidance caution zone (VDV &ge; 8.5 m/s<sup>1.75</sup>) for: " ..
    esc(#in_zone > 0 and table.concat(in_zone, "; ") or "nobody") .. ".</p>",
  figures = figs }

-- The published claim: rear bus passengers most at risk, even at 15 km/h.
-- (a) the rear-overhang passengers get more than the bus's driver, by VDV
-- and by the lumbar dose D_z, over every full-width design and speed;
-- (b) one pass over a 5 cm rounded hump at 15 km/h: the rear passenger's
-- S_ed against 0.5 MPa, and his VDV against the caution zone.
local held_v, held_d, n_checks, not_d = 0, 0, 0, {}
for _, d in ipairs(DESIGNS) do
  if d.key ~= "cushion" then
    for _, s in ipairs(SPEEDS) do
      local drv = at("bus", "bus driver", d.key, s)
      local rl, rr = at("bus", "bus rear-left passenger", d.key, s), at("bus", "bus rear-right passenger", d.key, s)
      n_checks = n_checks + 1
      if math.max(rl.vdv, rr.vdv) > drv.vdv then held_v = held_v + 1 end
      if math.max(rl.dz2004, rr.dz2004) > drv.dz2004 then held_d = held_d + 1
      else not_d[#not_d + 1] = string.format("%s at %g km/h (%.1f against the driver's %.1f)", d.key, s, rl.dz2004, drv.dz2004) end
    end
  end
end
-- the other vehicles' drivers against the bus's rear passengers
local above_all, n_all = 0, 0
for _, d in ipairs(DESIGNS) do
  if d.key ~= "cushion" then
    for _, s in ipairs(SPEEDS) do
      local rear = at("bus", "bus rear-left passenger", d.key, s).vdv
      local top = 0
      for _, w in ipairs(WHO) do
        if w.v ~= "bus" then top = math.max(top, at(w.v, w.who, d.key, s).vdv) end
      end
      n_all = n_all + 1
      if rear > top then above_all = above_all + 1 end
    end
  end
end
local one = {}
for _, key in ipairs({ "round5a", "round5b" }) do
  local r = at("bus", "bus rear-left passenger", key, 15)
  local drv = at("bus", "bus driver", key, 15)
  one[#one + 1] = { key = key, sed = r.sed_one, vdv = r.vdv, per_day = (SED_LOW / r.sed_one) ^ 6, drv_sed = drv.sed_one,
                    over = r.sed_one >= SED_LOW or r.vdv >= HGCZ }
end
local b_held = 0
for _, o in ipairs(one) do if o.over then b_held = b_held + 1 end end
local one_txt = {}
for _, o in ipairs(one) do
  one_txt[#one_txt + 1] = string.format("%s: S_ed %.2f MPa for the rear passenger (driver %.2f), VDV %.2f m/s^1.75; %.1f " ..
    "such passes a day reach %.1f MPa", by[o.key].title, o.sed, o.drv_sed, o.vdv, o.per_day, SED_LOW)
end
local rear_status, rear_parts = judge {
  { text = "the rear-overhang passengers get more than the bus's driver by VDV (ISO 2631-1, Wk)", held = held_v, of = n_checks,
    evidence = "every full-width design at 10-40 km/h" },
  { text = "and by the lumbar dose D_z of ISO 2631-5:2004, the paper's measure", held = held_d, of = n_checks,
    evidence = #not_d == 0 and "every one" or ("not at " .. table.concat(not_d, ", ")) },
  { text = "one pass at 15 km/h over a 5 cm rounded hump reaches ISO 2631-5:2004's S_ed of 0.5 MPa (or ISO 2631-1's " ..
      "caution zone)", held = b_held, of = #one,
    evidence = "the paper's hump length is not known here, so two are tried: " .. table.concat(one_txt, "; ") },
}
section { id = "rear", thesis = false, title = "Rear bus passengers over humps (Dedovic and Sekulic, 2012)",
  claim_label = "Published claim",
  claim = "\"Passengers' health, particularly of those using seats on rear platform, may be jeopardized even after one pass " ..
    "over the 5 cm high rounded profile hump at speed of 15 km/h\" (V. Dedovic and D. Sekulic, Effect of shock vibrations due " ..
    "to speed control humps to the health of city bus passengers using oscillatory model with six DOF, International " ..
    "Conference on Traffic and Transport Engineering, Belgrade, 2012; a simulation of a six-DOF bus model evaluated with " ..
    "ISO 2631-5, not a measurement).",
  verdict = { status = rear_status,
    evidence = rear_parts .. string.format(". The rear passenger's VDV also exceeds every car and truck driver's in %d of " ..
      "%d design-speed checks. ISO 2631-5:2004 gives S_ed = %.3f MPa per m/s^2 of the daily dose D_zd = D_z N^(1/6) for N " ..
      "passes; the %.1f MPa bound is the usual reading of its guidance, not confirmed from the standard " ..
      "(docs/weightings-reference.md 4.1). By ISO 2631-1's VDV one pass stays far below the caution zone (%.1f m/s^1.75). " ..
      "The claim's parts are judged by the rule of humpdyn's reports (supported from 90 %% of the checks, partly from 50 %%).",
      above_all, n_all, SED_MZ, SED_LOW, HGCZ) },
  figures = { figs[1] } }

-- Cushions: which wheels climb a 1.7 m cushion (every input of every
-- vehicle at 20 km/h; the bus also without its twin tyres' width)
local function max_inputs(p)
  local m = {}
  for _, c in ipairs(p.columns) do
    if c:match("^y_.*_m$") then
      m[#m + 1] = { c:gsub("^y_", ""):gsub("_m$", ""), 0 }
      for _, r in ipairs(p.rows) do m[#m][2] = math.max(m[#m][2], r[c]) end
    end
  end
  return m
end
local straddle, bus_zero, bus_checks, car_up, car_checks = {}, 0, 0, 0, 0
local function describe_inputs(label, m)
  local parts = {}
  for _, e in ipairs(m) do parts[#parts + 1] = string.format("%s %.1f cm", e[1], 100 * e[2]) end
  straddle[#straddle + 1] = label .. ": " .. table.concat(parts, ", ")
end
for _, v in ipairs(VEHICLES) do
  local p = profile { model = v.model, road = cushion(CUSHION), input = "envelope", tire_radius = v.R, speed = 20,
                      tire_width = v.treads }
  local m = max_inputs(p)
  describe_inputs(string.format("%s (treads as listed above)", v.title), m)
  if v.key == "car" then
    for _, e in ipairs(m) do
      car_checks = car_checks + 1
      if e[2] >= 0.9 * CUSHION.height then car_up = car_up + 1 end
    end
  end
  if v.key == "bus" then
    for _, w in ipairs({ 0, 0.275 }) do
      local q = max_inputs(profile { model = v.model, road = cushion(CUSHION), input = "envelope", tire_radius = v.R, speed = 20,
                                     tire_width = w })
      describe_inputs(string.format("bus, every tread %g m", w), q)
      for _, e in ipairs(q) do
        bus_checks = bus_checks + 1
        if e[2] == 0 then bus_zero = bus_zero + 1 end
      end
    end
  end
end
local st_status, st_parts = judge {
  { text = "every road input of the bus stays at zero", held = bus_zero, of = bus_checks,
    evidence = "its four inputs at their wheels' centre lines and with single treads of 0.275 m" },
  { text = "the car's wheels climb it", held = car_up, of = car_checks,
    evidence = "each wheel's input reaches at least 90 % of the cushion's height with its 0.195 m treads" },
}
section { id = "straddle", thesis = false, title = "Who straddles a 1.7 m cushion",
  claim_label = "Claim",
  claim = "Over a 1.7 m wide cushion every road input of the bus stays at zero while the car's wheels climb.",
  verdict = { status = st_status,
    evidence = st_parts .. ". The highest input of each wheel at 20 km/h (profile{} of every input, the exact envelope): " ..
      table.concat(straddle, "; ") .. ". The bus's wheels are 1.0 m either side of its centre line, so a single tyre up to " ..
      "0.3 m wide clears the cushion's edge at 0.85 m; its twin rear tyres, spanning 0.6 m, reach 0.15 m onto it and read a " ..
      "quarter of its height in the mean-over-tread model (the inner tyre carries the load there; the model averages over " ..
      "the pair). The truck's drive axles (duals 0.9 m out) clip it the same way." } }

-- cushions of four widths against the full-width hump of their profile,
-- and crossings off centre
local WIDTHS = { 1.6, 1.7, 1.8, 1.9 }
local LANE = 3.5
local CSPEEDS = { 20, 30 }
local wide = {}
for _, v in ipairs(VEHICLES) do
  local outs = {}
  for k, o in ipairs(v.occupants) do outs[k] = "a_" .. o.col end
  wide[v.key] = cases { model = v.model, vary = { { "width", { 1.6, 1.7, 1.8, 1.9, LANE } }, { "speed", CSPEEDS } },
    road = function(c)
      if c.width == LANE then return FULL() end
      return cushion { height = CUSHION.height, width = c.width, length = CUSHION.length }
    end,
    input = "envelope", tire_radius = v.R, tire_width = v.treads, window = "passage", standards = true, outputs = outs }
end
local wrows, wtxt = {}, {}
local car_same, car_n, strad, strad_n, strad_not = 0, 0, 0, 0, {}
for _, v in ipairs(VEHICLES) do
  for _, o in ipairs(v.occupants) do
    if o.col ~= "rear_right" then
      for _, r in ipairs(wide[v.key].rows) do
        wrows[#wrows + 1] = { who = o.who, width = r.width, speed_kmh = r.speed_kmh, vdv = r["vdv_wk_" .. o.col] }
        if r.width ~= LANE then
          local full = wide[v.key]:where { width = LANE, speed = r.speed_kmh }.rows[1]["vdv_wk_" .. o.col]
          local q = r["vdv_wk_" .. o.col] / full
          if v.key == "car" then
            car_n = car_n + 1
            if q >= 0.9 then car_same = car_same + 1 end
          else
            strad_n = strad_n + 1
            if q <= 0.1 then strad = strad + 1
            else strad_not[#strad_not + 1] = string.format("%s %.0f %% at %g m, %g km/h", o.who, 100 * q, r.width, r.speed_kmh) end
          end
        end
      end
      local full = wide[v.key]:where { width = LANE, speed = 30 }.rows[1]["vdv_wk_" .. o.col]
      local c17 = wide[v.key]:where { width = 1.7, speed = 30 }.rows[1]["vdv_wk_" .. o.col]
      wtxt[#wtxt + 1] = string.format("%s %.2f (%.0f %% of the full-width hump's %.2f)", o.who, c17, 100 * c17 / full, full)
    end
  end
end
local wres = results(wrows, { "who", "width", "speed_kmh", "vdv" }, { width = "m", speed_kmh = "km/h", vdv = "m/s^1.75" })
csv("cushion_widths.csv", wres)
local wseries = {}
for _, w in ipairs(WHO) do
  if w.who ~= "bus rear-right passenger" then
    wseries[#wseries + 1] = { rows = wres:where { who = w.who, speed_kmh = 30 }, x = "width", y = "vdv", title = w.who,
                              style = "linespoints" }
  end
end
local f_width = figure { file = "cushion_widths.svg", series = wseries, key = "below",
  title = "Cushions of four widths and the full-width hump of their profile (at 3.5 m, the lane), 30 km/h",
  xlabel = "width of the obstacle across the lane (m)", ylabel = "VDV of one crossing (m/s^{1.75}, Wk)" }

-- off centre: the cushion's middle OFFSET m left of the vehicle's path
local OFFSETS = { 0, 0.3, 0.6, 0.9 }
local roll, rtxt = {}, {}
local excites = 0
for _, v in ipairs(VEHICLES) do
  local res = cases { model = v.roll_model, vary = { { "offset", OFFSETS }, { "speed", { 25 } } },
    road = function(c) return cushion { height = CUSHION.height, width = CUSHION.width, length = CUSHION.length, offset = c.offset } end,
    input = "envelope", tire_radius = v.R, tire_width = v.treads, window = "passage", outputs = { "roll" } }
  local full = cases { model = v.roll_model, vary = { { "speed", { 25 } } }, road = FULL, input = "envelope", tire_radius = v.R,
    tire_width = v.treads, window = "passage", outputs = { "roll" } }
  local r_full = math.abs(full.rows[1].amax_roll)
  local r0 = math.abs(res:where { offset = 0 }.rows[1].amax_roll)
  local top, top_off = 0, 0
  for _, r in ipairs(res.rows) do
    local deg = math.deg(math.abs(r.amax_roll))
    roll[#roll + 1] = { vehicle = v.title, offset = r.offset, roll_deg = deg }
    if deg > top then top, top_off = deg, r.offset end
  end
  local ratio = math.rad(top) / math.max(r0, r_full, 1e-12)
  if ratio >= 5 then excites = excites + 1 end
  rtxt[#rtxt + 1] = string.format("%s: %.2f deg at offset %.1f m against %.3f deg centred and %.3f deg over the full-width " ..
    "hump", v.title, top, top_off, math.deg(r0), math.deg(r_full))
end
local rres = results(roll, { "vehicle", "offset", "roll_deg" }, { offset = "m", roll_deg = "deg" })
csv("cushion_roll.csv", rres)
local rseries = {}
for _, v in ipairs(VEHICLES) do
  rseries[#rseries + 1] = { rows = rres:where { vehicle = v.title }, x = "offset", y = "roll_deg", title = v.title, style = "linespoints" }
end
local f_roll = figure { file = "cushion_roll.svg", series = rseries, key = "top left",
  title = "Peak body roll over a 1.7 m cushion crossed off centre, 25 km/h",
  xlabel = "the cushion's middle, left of the vehicle's path (m)", ylabel = "peak |roll| (deg)" }
local cu_status, cu_parts = judge {
  { text = "the car's driver gets at least 90 % of the full-width hump's VDV over a cushion", held = car_same, of = car_n,
    evidence = "cushions 1.6-1.9 m wide at 20 and 30 km/h" },
  { text = "the bus's and the truck's occupants get at most 10 % of it (they straddle)", held = strad, of = strad_n,
    evidence = #strad_not == 0 and "every one" or ("not: " .. table.concat(strad_not, ", ")) },
  { text = "a crossing with one side on rolls the vehicle at least 5 times more than the symmetric crossings (centred, " ..
      "or the full-width hump)", held = excites, of = #VEHICLES, evidence = table.concat(rtxt, "; ") },
}
section { id = "cushions", thesis = false, title = "Cushions against full-width humps; crossings off centre",
  claim_label = "Claim",
  claim = "A cushion slows the car as a full-width hump of its profile does while the bus and the truck straddle it; a " ..
    "crossing with one side on (off the cushion's centre) excites roll.",
  verdict = { status = cu_status,
    evidence = cu_parts .. string.format(". At 30 km/h over the 1.7 m cushion: %s. What the twin tyres' treads do: a bus " ..
      "or truck whose twin rear tyres clip the cushion's edge gets a share of the hump's dose at its rear; a narrower " ..
      "cushion, or wider axles, would spare it.", table.concat(wtxt, "; ")) },
  figures = { f_width, f_roll, figs[3] } }

report { file = "report.html", title = "humpdyn: a car, a bus and a truck over humps and cushions" }
