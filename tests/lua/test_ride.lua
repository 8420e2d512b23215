-- tests/lua/test_ride.lua: the ride model's contact elements and forces
-- (models/full_car_ride.lua) on a single circular hump:
--   * the longitudinal force at first contact: with the rigid envelope
--     its ratio to the vertical tyre force is the envelope's slope, the
--     closed form sqrt((R + r)^2 - R^2) / R = 0.77 for the thesis hump and
--     tyre, and it pushes the wheel backwards on the way up, forwards on
--     the way down; lambda_x = 0 removes it;
--   * one-sided tyres never pull (their total force, spring and damper,
--     static and dynamic, is never below 0), while the two-sided tyres of
--     the same car do pull at the same speeds;
--   * a one-sided contact's impact conserves momentum: the vehicle's
--     vertical and fore-aft momentum change exactly by the impulse of the
--     external forces (the tyres' vertical loads less their static
--     values; the tyres' and the driveline's fore-aft forces), through
--     the occupant's leaving the cushion and landing on it again;
--   * the seat contact lets the occupant leave the cushion (the cushion
--     force reaches 0, the occupant's acceleration -g) where the
--     two-sided seat pulls;
--   * the stops cut the suspension travel.
local T = require "testlib"
local road = require "hd.road"
local cases = require "hd.cases"
local models = require "hd.models"
local derive = require "gen.derive"

local R, r = 0.381, 0.10
local HUMP = "circular{n=1, height=0.10, tire_radius=0.381}"

local model = models.load("full_car_ride")

-- one case's series: the outputs by name, the state, the time
local function run(m, args, kmh)
  local spec = cases.from_args(args, m)
  local res = cases.run(spec, { kmh }, { series = true })
  local rr = res[1]
  assert(rr.status == 0, rr.message)
  local out = {}
  for k, o in ipairs(m.outputs) do
    out[o.name] = {}
    for i = 1, #rr.series.t do out[o.name][i] = rr.series.out[i][k] end
  end
  return out, rr.series, spec
end

local function min_of(t) local m = math.huge for _, x in ipairs(t) do m = math.min(m, x) end return m end
local function max_of(t) local m = -math.huge for _, x in ipairs(t) do m = math.max(m, x) end return m end

-- the longitudinal force at first contact
do
  local out, s = run(model, { "--road", HUMP, "--input", "envelope", "--window", "0.5", "--rate", "20000", "-j", "1" }, 20)
  local slope = math.sqrt((R + r) ^ 2 - R ^ 2) / R
  local k = 1 -- the first sample: the front tyre meets the hump (t = 0)
  local ratio = out.F_long_FR[k] / out.F_tyre_FR[k]
  T.ok(math.abs(s.u[k][2] - slope) < 1e-6,
    string.format("the rigid envelope's effective slope at first contact is sqrt((R+r)^2-R^2)/R = %.4f (got %.4f)", slope, s.u[k][2]))
  T.ok(math.abs(ratio - s.u[k][2]) < 1e-9 and ratio > 0.75,
    string.format("at first contact the longitudinal force is %.3f of the vertical one (the slope), backwards", ratio))
  -- the sign over the hump: backwards up, forwards down
  local up, down = 0, 0
  for i = 1, #s.t do
    local b = s.u[i][2]
    if b > 0.05 and out.F_tyre_FR[i] > 100 then up = math.max(up, out.F_long_FR[i] <= 0 and 1 or 0) end
    if b < -0.05 and out.F_tyre_FR[i] > 100 then down = math.max(down, out.F_long_FR[i] >= 0 and 1 or 0) end
  end
  T.ok(up == 0 and down == 0, "the longitudinal force pushes backwards climbing and forwards descending")
  local off = run(model, { "--road", HUMP, "--input", "envelope", "--window", "0.5", "--rate", "2000", "--set", "lambda_x=0",
                           "-j", "1" }, 20)
  T.ok(max_of(off.F_long_FR) == 0 and min_of(off.F_long_FR) == 0, "lambda_x = 0 switches it off")
end

-- one-sided tyres never pull; two-sided ones do
do
  local two = models.load("tests/models/ride_two_sided.lua")
  local worst1, worst2 = math.huge, math.huge
  for _, inp in ipairs({ "envelope", "tandem" }) do
    for _, kmh in ipairs({ 10, 20, 40 }) do
      local args = { "--road", "circular{n=10, height=0.10, gap_ratio=2, tire_radius=0.381}", "--input", inp,
                     "--window", "passage", "--rate", "2000", "-j", "1" }
      local o1 = run(model, args, kmh)
      local o2 = run(two, args, kmh)
      for _, w in ipairs({ "FR", "FL", "RR", "RL" }) do
        worst1 = math.min(worst1, min_of(o1["F_tyre_" .. w]))
        worst2 = math.min(worst2, min_of(o2["F_tyre_" .. w]))
      end
    end
  end
  T.ok(worst1 >= -1e-6, string.format("one-sided tyres never pull (least tyre force %.3g N over 12 cases)", worst1))
  T.ok(worst2 < -100, string.format("two-sided tyres of the same car do (least %.0f N)", worst2))
end

-- momentum: the vehicle's vertical and fore-aft momentum change by the
-- impulse of the external forces, through the seat's lift-off and landing
do
  local out, s, spec = run(model, { "--road", "circular{n=2, height=0.10, gap_ratio=2, tire_radius=0.381}", "--input",
                                    "tandem", "--window", "1.5", "--rate", "40000", "-j", "1" }, 20)
  local v = spec.values
  local n = #model.coords
  local idx = {}
  for i, c in ipairs(model.coords) do idx[c.name] = i end
  local mz = { z_FR = v.m_FR, z_FL = v.m_FL, z_RR = v.m_RR, z_RL = v.m_RL, z_D = v.m_D, z_G = v.m_G }
  local mx = { x_FR = v.m_FR, x_FL = v.m_FL, x_RR = v.m_RR, x_RL = v.m_RL, x_D = v.m_D, x_G = v.m_G }
  local function momentum(k, masses)
    local p = 0
    for name, m in pairs(masses) do p = p + m * s.x[k][n + idx[name]] end
    return p
  end
  local wheels = { "FR", "FL", "RR", "RL" }
  local F0 = {}
  for _, w in ipairs(wheels) do F0[w] = out["F_tyre_" .. w][1] end
  local impulse_z, impulse_x = 0, 0
  local lifted = false
  for k = 2, #s.t do
    local dt = s.t[k] - s.t[k - 1]
    local fz0, fz1, fx0, fx1 = 0, 0, 0, 0
    for _, w in ipairs(wheels) do
      fz0 = fz0 + out["F_tyre_" .. w][k - 1] - F0[w]
      fz1 = fz1 + out["F_tyre_" .. w][k] - F0[w]
      fx0 = fx0 - out["F_long_" .. w][k - 1]
      fx1 = fx1 - out["F_long_" .. w][k]
    end
    -- the driveline: spring and damper on the body's surge, to the ground
    local function drive(i) return -v.K_Gx * s.x[i][idx.x_G] - v.C_Gx * s.x[i][n + idx.x_G] end
    fx0, fx1 = fx0 + drive(k - 1), fx1 + drive(k)
    impulse_z = impulse_z + 0.5 * dt * (fz0 + fz1)
    impulse_x = impulse_x + 0.5 * dt * (fx0 + fx1)
    if out.F_seat[k] == 0 then lifted = true end
  end
  local dpz = momentum(#s.t, mz) - momentum(1, mz)
  local dpx = momentum(#s.t, mx) - momentum(1, mx)
  local peak = 0
  for k = 1, #s.t do peak = math.max(peak, math.abs(momentum(k, mz))) end
  T.ok(lifted, "the occupant leaves the cushion on these humps (the seat contact opens and closes again)")
  T.ok(math.abs(dpz - impulse_z) < 1e-3 * peak,
    string.format("vertical momentum: change %.4f N s, external impulse %.4f N s (peak momentum %.1f)", dpz, impulse_z, peak))
  T.ok(math.abs(dpx - impulse_x) < 1e-3 * peak,
    string.format("fore-aft momentum: change %.4f N s, external impulse %.4f N s", dpx, impulse_x))
end

-- the seat contact: the occupant leaves the cushion; a two-sided seat pulls
do
  local args = { "--road", HUMP, "--input", "envelope", "--window", "passage", "--rate", "2000", "-j", "1" }
  local out = run(model, args, 30)
  local two = run(models.load("tests/models/ride_two_sided.lua"), args, 30)
  T.ok(min_of(out.F_seat) == 0 and math.abs(min_of(out.a_driver) + 9.81) < 0.01,
    string.format("one-sided seat: the cushion force reaches 0 and the occupant falls at g (%.3f m/s^2)", min_of(out.a_driver)))
  T.ok(min_of(two.F_seat) < -100, string.format("a two-sided seat pulls the occupant down (%.0f N)", min_of(two.F_seat)))
end

-- the stops cut the travel
do
  local args = { "--road", HUMP, "--input", "tandem", "--window", "passage", "--rate", "2000", "-j", "1" }
  local with = run(model, args, 20)
  local without = run(model, { "--road", HUMP, "--input", "tandem", "--window", "passage", "--rate", "2000",
                               "--set", "K_bump=0", "--set", "K_reb=0", "-j", "1" }, 20)
  local a, b = max_of(with.d_susp_FR), max_of(without.d_susp_FR)
  T.ok(a < b and b > 0.05, string.format("the bump stop cuts the front compression from %.1f to %.1f mm", 1e3 * b, 1e3 * a))
end

-- the weighting on the samples (after integration) across the contacts'
-- switches: where a one-sided tyre or the seat lands, the acceleration
-- jumps, and the samples' cubic would smear it; the simulator takes both
-- one-sided limits at each located switch (sim.c's note_switch).  The
-- weighted metrics at the default tolerance are checked against the
-- filters integrated with the model at a tight one (without the limits
-- they were 1.7e-3 off at 10 km/h; the body's Wk peak at 60 km/h stays
-- 2.8e-5 off even at rtol 1e-10, a residual of the weighting on the
-- samples that this bound admits)
-- The second train: the occupant lands on the cushion at 60 km/h while
-- the seat's contact and its damper switch together; the next step must
-- start from the derivatives after the switch (sim.c), or the Wk peak was
-- 6.4e-3 off.
for _, cfg in ipairs({ { "circular{n=2, height=0.10, tire_radius=0.381, gap=0}", { 10, 30, 60 } },
                       { "circular{n=5, height=0.10, tire_radius=0.381, gap_ratio=1.5}", { 60 } } }) do
  local args = { "--road", cfg[1], "--input", "tandem", "--window", "passage", "--units", "si", "-j", "1" }
  local spec = cases.from_args(args, model)
  local chans = cases.channels(spec, { "a_driver", "a_body" }, "Wk")
  local speeds = cfg[2]
  local post = cases.run(spec, speeds, { metrics = { "a_driver" }, channels = chans })
  spec.solver.channel_states, spec.solver.rtol, spec.solver.atol = 1, 1e-10, 1e-12
  local ref = cases.run(spec, speeds, { metrics = { "a_driver" }, channels = chans })
  local worst, what, lifts = 0, "?", 0
  for i = 1, #speeds do
    for _, c in ipairs(post[i].contact) do lifts = lifts + (c.liftoffs or 0) end
    for q = 1, #chans do
      for k, v in pairs(ref[i].channels[q]) do
        local x = post[i].channels[q][k]
        if k ~= "jerk_exact" and x and math.abs(v) > 1e-9 then
          local d = math.abs(x - v) / math.abs(v)
          if d > worst then worst, what = d, string.format("%s of channel %d at %g km/h", k, q, speeds[i]) end
        end
      end
    end
  end
  T.ok(lifts > 0 and worst < 5e-5, string.format(
    "on %s, over contacts that lift off and land (%d lift-offs), the weighting on the samples is within 5e-5 of the filters integrated with the model at rtol 1e-10 (worst %.1e, %s)",
    cfg[1], lifts, worst, what))
end

-- the contacts' statistics (lift-offs, time off the road) at the default
-- tolerance against rtol 1e-10, on trains where tyres and the seat lift off
-- briefly: the time off is taken from each step's switching function
-- (events.c's sim_event_stats: where a contact switches inside a step, the
-- chord's crossing, not half the step; a step cut at a located switch lay
-- wholly on one side).  Half the step, as it was, left these 5.2e-3 off
-- (tyre_FR at 96 km/h) and the reproduction's seat at 42 km/h 15 % off
-- (8.9 ms of 10.5); the one-sided laws' crossings are located by the
-- Illinois method (events.c); the lift-offs counted are the same
do
  local cfgs = {
    { "circular{n=10, height=0.075, gap_ratio=2, tire_radius=0.381}", { 14, 42, 64 } },
    { "circular{n=5, height=0.075, gap_ratio=2, tire_radius=0.381}", { 42, 96 } },
  }
  local worst, what, lifts = 0, "?", 0
  for _, cfg in ipairs(cfgs) do
    local args = { "--road", cfg[1], "--input", "tandem", "--tire-radius", "0.381", "--window", "passage",
                   "--units", "si", "-j", "1" }
    local spec = cases.from_args(args, model)
    local post = cases.run(spec, cfg[2], {})
    spec.solver.rtol, spec.solver.atol = 1e-10, 1e-13
    local ref = cases.run(spec, cfg[2], {})
    for i = 1, #cfg[2] do
      for k, c in ipairs(ref[i].contact) do
        local p = post[i].contact[k]
        lifts = lifts + c.liftoffs
        T.ok(p.name == c.name and p.liftoffs == c.liftoffs, string.format("%s at %g km/h on %s: %d lift-offs (rtol 1e-10: %d)",
          c.name, cfg[2][i], cfg[1], p.liftoffs, c.liftoffs))
        if c.airborne_s > 1e-4 then
          local d = math.abs(p.airborne_s - c.airborne_s) / c.airborne_s
          if d > worst then
            worst, what = d, string.format("%s at %g km/h: %.4g ms vs %.4g", c.name, cfg[2][i], 1e3 * p.airborne_s, 1e3 * c.airborne_s)
          end
        end
      end
    end
  end
  T.ok(lifts > 20 and worst < 1e-3, string.format(
    "the time each contact spends off (%d lift-offs) is within 1e-3 of rtol 1e-10's (worst %.1e, %s)", lifts, worst, what))
end

-- a step that the last step's chord says would cross a one-sided law's
-- switch ends 5 % short of the crossing (sim.c's predicted_switch), where
-- it used to be tried across it and rejected until short enough.  Against
-- rtol 1e-10, over the driver's and the body's metrics and weighted
-- channels on trains where tyres and the seat lift off, its errors are
-- smaller than those of the steps tried across (the median and the 99th
-- percentile, relative, of 360 numbers), with fewer right-hand sides
-- (measured: the median 8.2e-7 -> 4.9e-7, the 99th percentile 7.1e-5 ->
-- 4.1e-6; 12 % fewer right-hand sides, 44 % fewer rejected steps)
do
  local trains = { "circular{n=10, height=0.10, gap_ratio=1, tire_radius=0.381}",
                   "circular{n=5, height=0.075, gap_ratio=3, tire_radius=0.381}" }
  local speeds = { 6, 14, 30, 50, 74, 98 }
  local errs, rhs, rejected = { on = {}, off = {} }, { on = 0, off = 0 }, { on = 0, off = 0 }
  local function rel(x, v) return math.abs(x - v) / math.max(math.abs(v), 1e-3) end
  for _, tr in ipairs(trains) do
    local args = { "--road", tr, "--input", "tandem", "--tire-radius", "0.381", "--window", "passage", "--units", "si",
                   "-j", "1" }
    local spec = cases.from_args(args, model)
    local chans = cases.channels(spec, { "a_driver", "a_body" }, "Wk")
    local opts = { metrics = { "a_driver", "a_body" }, channels = chans }
    local runs = {}
    runs.on = cases.run(spec, speeds, opts)
    spec.solver.predict_switches = 0
    runs.off = cases.run(spec, speeds, opts)
    spec.solver.predict_switches = nil
    spec.solver.rtol, spec.solver.atol = 1e-10, 1e-13
    local ref = cases.run(spec, speeds, opts)
    -- every number the reference and both runs have (a NaN is left out)
    local function compare(field, skip)
      for i = 1, #speeds do
        local on, off, e = runs.on[i], runs.off[i], ref[i]
        for q, m in ipairs(e[field]) do
          for k, v in pairs(m) do
            local x, y = on[field][q][k], off[field][q][k]
            if k ~= skip and x and y then
              table.insert(errs.on, rel(x, v))
              table.insert(errs.off, rel(y, v))
            end
          end
        end
      end
    end
    for i = 1, #speeds do
      for _, way in ipairs({ "on", "off" }) do
        local r = runs[way][i]
        assert(r.status == 0 and ref[i].status == 0, r.message or ref[i].message)
        rhs[way], rejected[way] = rhs[way] + r.n_rhs, rejected[way] + r.n_rejected
      end
    end
    compare("metrics")
    compare("channels", "jerk_exact")
  end
  local function pct(t, p) table.sort(t) return t[math.max(1, math.floor(p * #t + 0.5))] end
  local m_on, m_off, p_on, p_off = pct(errs.on, 0.5), pct(errs.off, 0.5), pct(errs.on, 0.99), pct(errs.off, 0.99)
  T.ok(#errs.on > 300 and m_on < m_off and p_on < p_off, string.format(
    "steps ended short of a predicted switch are closer to rtol 1e-10 than steps tried across it (%d numbers: median %.2g against %.2g, 99th percentile %.2g against %.2g)",
    #errs.on, m_on, m_off, p_on, p_off))
  T.ok(rhs.on < 0.9 * rhs.off and rejected.on < 0.7 * rejected.off, string.format(
    "with fewer right-hand sides (%d against %d) and rejected steps (%d against %d)", rhs.on, rhs.off, rejected.on, rejected.off))
end

local _ = road
local _d = derive
return T.done()
