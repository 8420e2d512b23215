-- tests/lua/test_road.lua: road shapes and wheel input models: the closed-
-- form tyre envelope against the exact numerical dilation and a brute-force
-- one, continuity and kinks, arc geometry, measured profiles, lift-off with
-- contact tyres, and roll from one-sided humps.
local T = require "testlib"
local road = require "hd.road"
local sim = require "hd.sim"
local cases = require "hd.cases"
local models = require "hd.models"

local R = 0.381

-- brute-force dilation: max over a fine grid of t, then golden refinement
local function brute(surface_eval, s)
  local N = 4000
  local best, bt = -math.huge, s
  for k = 0, N do
    local t = s - R + 2 * R * k / N
    local g = surface_eval(t) + math.sqrt(math.max(0, R * R - (t - s) ^ 2))
    if g > best then best, bt = g, t end
  end
  local lo, hi = math.max(s - R, bt - 2 * R / N), math.min(s + R, bt + 2 * R / N)
  local phi = 0.6180339887498949
  for _ = 1, 100 do
    local a, b = hi - phi * (hi - lo), lo + phi * (hi - lo)
    local ga = surface_eval(a) + math.sqrt(math.max(0, R * R - (a - s) ^ 2))
    local gb = surface_eval(b) + math.sqrt(math.max(0, R * R - (b - s) ^ 2))
    if ga > gb then hi = b else lo = a end
    best = math.max(best, ga, gb)
  end
  return best - R
end

local function check_envelope(expr, label, smooth)
  local desc = road.parse(expr)
  local env, info = road.build(desc, "envelope", { tire_radius = R })
  local point = road.build(desc, "point")
  local origin_pt = select(2, road.build(desc, "point")).origin
  local function surface(x) return (point:eval(2, x - origin_pt)) end
  local worst_brute, worst_exact = 0, 0
  local L = env:length()
  for k = 0, 300 do
    local s = L * k / 300
    local x = s + info.origin
    local e = env:eval(2, s)
    worst_brute = math.max(worst_brute, math.abs(e - brute(surface, x)))
    local exact = sim.dilation_at(desc.left.pieces, R, x)
    worst_exact = math.max(worst_exact, math.abs(e - exact))
  end
  T.ok(worst_brute < 1e-9, string.format("%s: envelope = brute-force dilation within 1e-9 m (%.2g)", label, worst_brute))
  T.ok(worst_exact < 1e-9, string.format("%s: envelope = exact dilation within 1e-9 m (%.2g)", label, worst_exact))
  -- continuity of the value at every piece boundary; of the slope where smooth
  -- each piece's own formula at its ends, against its neighbours' (the
  -- flat road, z = 0, before the first and after the last)
  local pieces = env:pieces(2)
  local function ends(p)
    local one, oi = sim.road { left = { pieces = { p } } } -- (s = 0 where the piece starts)
    local a = { one:eval(2, p[1] - oi.origin) }
    local b = { one:eval(2, p[2] - oi.origin) }
    return a, b
  end
  local jump, slope_jump = 0, 0
  local prev = { 0, 0 }
  for i = 1, #pieces do
    local a, b = ends(pieces[i])
    jump = math.max(jump, math.abs(a[1] - prev[1]))
    slope_jump = math.max(slope_jump, math.abs(a[2] - prev[2]))
    prev = b
  end
  jump = math.max(jump, math.abs(prev[1]))
  slope_jump = math.max(slope_jump, math.abs(prev[2]))
  T.ok(jump < 1e-12, string.format("%s: the envelope is continuous (largest jump %.2g m)", label, jump))
  if smooth then
    T.ok(slope_jump < 1e-6, string.format("%s: its slope is continuous too (%.2g)", label, slope_jump))
  else
    T.ok(slope_jump > 0.05, string.format("%s: the slope kinks where the tyre touches two points (%.3g)", label, slope_jump))
  end
  return desc, env, info
end

check_envelope("circular{n=1, height=0.10, tire_radius=0.381}", "one thesis hump")
check_envelope("circular{n=3, height=0.10, gap=0.2, tire_radius=0.381}", "three humps below S_cr")
check_envelope("circular{n=2, height=0.075, gap_ratio=2, tire_radius=0.381}", "two humps at 2 S_cr")
check_envelope("arc{height=0.10, length=3.7}", "a 3.7 m x 0.10 m round-top hump")
check_envelope("haversine{height=0.05, length=2}", "a smooth haversine", true)
check_envelope("flattop{height=0.08, ramp=0.8, top=2}", "a flat-top table")
check_envelope("bars{n=3, height=0.02, width=0.1, gap=0.3}", "rumble bars")

-- the general numerical dilation against the closed form for arcs
do
  local desc = road.parse("circular{n=3, height=0.10, gap=0.2, tire_radius=0.381}")
  local closed, info = road.build(desc, "envelope", { tire_radius = R })
  local num, ninfo = sim.road { left = { envelope = { pieces = desc.left.pieces, R = R, tol = 1e-9 } } }
  local pieces, err = num:pieces(2), ninfo.envelope_error
  local worst = 0
  local x0, x1 = pieces[1][1] + ninfo.origin, pieces[#pieces][2] + ninfo.origin
  for k = 0, 2000 do
    local x = x0 + (x1 - x0) * k / 2000
    worst = math.max(worst, math.abs(num:eval(2, x - ninfo.origin) - closed:eval(2, x - info.origin)))
  end
  T.ok(worst < 1e-9 and err <= 1e-9, string.format("numerical dilation = closed form for circular humps (%.2g; stated bound %.2g)", worst, err))
end

-- geometry
local d = road.parse("arc{height=0.10, length=3.7}")
T.near(d.arc_radius, 17.1625, 1e-12, "3.7 m x 0.10 m arc hump: radius (L^2/4 + h^2)/(2h) = 17.16 m")
local c = road.parse("circular{n=2, height=0.10, gap_ratio=2, tire_radius=0.381}")
T.near(c.gap, 2 * road.critical_spacing(0.10, 0.381), 1e-15, "gap_ratio is in multiples of S_cr")
T.raises(function() road.build(road.parse("arc{height=0.1, length=3.7}"), "thesis") end,
  "--input thesis is defined for a train of circular{} humps only", "the thesis input needs circular humps")
T.raises(function() road.build(road.parse("haversine{height=0.1, length=2}"), "envelope") end,
  "needs the tyre radius", "the envelope needs a tyre radius")
T.raises(function() road.parse("arc{height=0.1, length=0.1}") end, "exceeds half the length", "an impossible arc")

-- measured profiles
do
  local path = os.tmpname()
  local f = io.open(path, "w")
  f:write("distance_m,height_m\n0,0\n0.5,0.02\n1.0,0.08\n1.5,0.08\n2.0,0.0\n")
  f:close()
  local lin = road.build(road.parse(string.format('measured{file="%s"}', path)), "point")
  T.near(lin:eval(2, 0.75), 0.05, 1e-15, "measured profile, linear interpolation")
  local cub = road.build(road.parse(string.format('measured{file="%s", interp="cubic"}', path)), "point")
  local over = 0
  for k = 0, 400 do over = math.max(over, (cub:eval(2, 2 * k / 400))) end
  T.ok(over <= 0.08 + 1e-15, "monotone cubic interpolation does not overshoot the data")
  f = io.open(path, "w")
  f:write("0,0\n0.5,0.02\n0.4,0.03\n")
  f:close()
  T.raises(function() road.parse(string.format('measured{file="%s"}', path)) end, ":3: distances must increase",
    "a bad measured profile names the file and line")
  os.remove(path)
end

-- lift-off: a quarter car with a contact tyre over a hump at speed
do
  local m = models.load("tests/models/quarter_car_contact.lua")
  local ml = models.load("quarter_car")
  local function run(model)
    local spec = cases.from_args({ "--road", "circular{n=1, height=0.10, tire_radius=0.381}",
      "--input", "envelope", "--window", "passage", "-j", "1" }, model)
    local r = cases.run(spec, { 40 }, { series = true })
    return r[1]
  end
  local r = run(m)
  local lift = r.contact and r.contact[1]
  T.ok(lift and lift.liftoffs >= 1, "the quarter car's wheel leaves the road at 40 km/h over a 10 cm hump")
  local ig = cases.output_index(m, "tyre_force")
  local neg = math.huge
  local qs = -(182.5 + 40) * 9.80665 -- the static tyre load, N
  for k = 1, #r.series.t do neg = math.min(neg, r.series.out[k][ig] - qs) end
  T.ok(neg >= -1e-6, string.format("the contact tyre never pulls (least total force %.3g N)", neg))
  local rl = run(ml)
  local negl = math.huge
  for k = 1, #rl.series.t do negl = math.min(negl, rl.series.out[k][ig] - qs) end
  T.ok(negl < -100, string.format("the linear tyre would pull (least total force %.0f N)", negl))
end

-- roll: a hump under one side excites roll, a symmetric car on a symmetric road does not
do
  local m = models.load("full_car_8dof")
  local function max_roll(expr)
    local spec = cases.from_args({ "--road", expr, "--input", "envelope", "--tire-radius", "0.381",
      "--set", "r_y=0", "-j", "1" }, m)
    local r = cases.run(spec, { 20 }, { series = true })
    local mx = 0
    for k = 1, #r[1].series.t do mx = math.max(mx, math.abs(r[1].series.x[k][7])) end
    return mx
  end
  local sym = max_roll("circular{n=1, height=0.10, tire_radius=0.381}")
  local one = max_roll("tracks{left = circular{n=1, height=0.10, tire_radius=0.381}}")
  T.ok(sym < 1e-12, string.format("a symmetric hump leaves the symmetric car level (roll %.2g rad)", sym))
  T.ok(one > 1e-3, string.format("a hump under the left wheels rolls the car (%.3g rad)", one))
end

-- road:samples (a study's profile{}, in C) against the rule in Lua it
-- replaced: t = k T / (n - 1), x = origin + v t, the left track's height
-- and slope at v t and v t - L, bit for bit (and n = 1: t = 0/0)
do
  local rules = { { "circular{n=3, height=0.1, gap=0.2, tire_radius=0.381}", "thesis" },
                  { "haversine{n=2, height=0.05, length=1, gap=0.5}", "point" },
                  { "circular{n=2, height=0.075, gap=0.4, tire_radius=0.381}", "envelope" } }
  local same = true
  for _, rr in ipairs(rules) do
    local croad, info = road.build(road.parse(rr[1]), rr[2], {})
    for _, n in ipairs({ 0, 1, 2, 777 }) do
      local v, T, L = 20 / 3.6, 1.37, 2.814
      local got = croad:samples(v, T, n, L, info.origin)
      same = same and #got == n
      for k = 0, n - 1 do
        local t = k * T / (n - 1)
        local want = { t_s = t, x_m = info.origin + v * t, front_m = (croad:eval(2, v * t)),
                       rear_m = (croad:eval(2, v * t - L)), front_slope = (croad:slope(2, v * t)),
                       rear_slope = (croad:slope(2, v * t - L)) }
        for key, x in pairs(want) do
          local y = got[k + 1][key]
          same = same and (x == y or (x ~= x and y ~= y)) and math.type(y) == "float"
        end
      end
    end
  end
  T.ok(same, "road:samples gives the rows of profile{}'s rule in Lua, bit for bit")
end

return T.done()
