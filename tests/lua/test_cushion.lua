-- tests/lua/test_cushion.lua: speed cushions and other roads whose height
-- varies across the lane: cushion{}'s lateral bands and its checks, the
-- wheel inputs of a model over it (straddled by a track wider than the
-- cushion, climbed by a narrower one, one side only when it is off
-- centre), a tyre's tread averaging across the cushion's edge (exact for
-- point and envelope inputs), sequence{} and tracks{} with cushions, the
-- road keys of cases{} (every band, the inputs' positions, the tyre
-- width).  (Roll over an asymmetric crossing: tests/cli/test_cushion.sh.)
package.path = "tests/lua/?.lua;" .. package.path
local T = require "testlib"
local road = require "hd.road"
local models = require "hd.models"
local derive = require "gen.derive"
local study = require "hd.study"
local V = road.vocabulary

local car = models.load("full_car_8dof")
local function values(set) return derive.values(car, set or {}) end
local function inputs_max(desc, opts, set)
  local fit = road.for_model(desc, opts.input or "point", opts, car, values(set), "test")
  local v = 20 / 3.6
  local T_end = (fit.road:length() + fit.wheelbase) / v + 0.2
  local header, rows = road.model_profile(fit, v, T_end, math.floor(T_end * 400 + 0.5) + 1)
  local m = {}
  for j = 3, #header do
    m[header[j]] = 0
    for _, r in ipairs(rows) do m[header[j]] = math.max(m[header[j]], r[j]) end
  end
  return m, header, rows
end

-- bands and checks
local c = V.cushion { height = 0.075, width = 1.7, length = 2.5 }
T.eq(#c.lanes.cuts, 2, "a cushion: two lateral cuts")
T.near(c.lanes.cuts[1], -0.85, 1e-15, "its right edge")
T.near(c.lanes.cuts[2], 0.85, 1e-15, "its left edge")
T.eq(#c.lanes.tracks[2].pieces, 3, "on the cushion: a ramp, the top, a ramp")
T.near(c.lanes.tracks[2].pieces[1][2], 0.6, 1e-15, "the ramp is 8 x the height by default (1:8)")
T.eq(#c.lanes.tracks[1].pieces + #c.lanes.tracks[3].pieces, 0, "beside it: the flat road")
T.ok(road.lateral(c), "a cushion is a lateral road")
T.ok(not road.lateral(V.circular { n = 1, height = 0.1 }), "a hump is not")
T.raises(function() V.cushion { height = 0.075, width = 3.6, length = 2.5 } end, "wider", "a cushion wider than the lane")
T.raises(function() V.cushion { height = 0.075, width = 3.5, length = 2.5 } end, "as wide as the lane", "a cushion as wide as the lane")
T.raises(function() V.cushion { height = 0.075, width = 1.7, length = 2.5, offset = 1.0 } end, "reaches beyond the lane",
  "a cushion reaching beyond the lane")
T.raises(function() V.cushion { height = 0.1, width = 1.7, length = 1.5 } end, "ramps (2 x 0.8 m, 1:8 by default)",
  "ramps longer than the cushion")
T.raises(function() V.cushion { height = -0.1, width = 1.7, length = 2.5 } end, "height must be positive", "a negative height")
T.raises(function() V.cushion { height = 0.1, width = 1.7, length = 2.5, side = 1 } end, "unknown field 'side'", "unknown field")

-- the car (half-track 0.761 m) climbs a 1.7 m cushion with all four wheels;
-- with half-tracks of 1.0 m (a 2 m track, a bus's) it straddles it
local m = inputs_max(c, {})
T.ok(m.y_FR_m == 0.075 and m.y_FL_m == 0.075 and m.y_RR_m == 0.075 and m.y_RL_m == 0.075,
  "a car narrower than the cushion: every wheel climbs to 7.5 cm")
m = inputs_max(c, {}, { a = 1.0, b = 1.0 })
T.ok(m.y_FR_m == 0 and m.y_FL_m == 0 and m.y_RR_m == 0 and m.y_RL_m == 0, "a 2 m track straddles the 1.7 m cushion: every input stays 0")
m = inputs_max(c, { input = "envelope", tire_radius = 0.45 }, { a = 1.0, b = 1.0 })
T.ok(m.y_FR_m == 0 and m.y_FL_m == 0, "... with the tyre envelope too")
-- off centre: the left wheels only
local off = V.cushion { height = 0.075, width = 1.7, length = 2.5, offset = 0.5 }
m = inputs_max(off, {})
T.ok(m.y_FL_m == 0.075 and m.y_RL_m == 0.075 and m.y_FR_m == 0 and m.y_RR_m == 0, "offset 0.5 m: the left wheels climb, the right stay")

-- a tread across the edge: the mean height under it.  Edge at the left
-- wheels' centre (offset 0.761 + 0.85 in a 5 m lane): half the tread on
local edge = V.cushion { height = 0.075, width = 1.7, length = 2.5, offset = 0.761 + 0.85, lane = 5 }
m = inputs_max(edge, { tire_width = 0.2 })
T.near(m.y_FL_m, 0.0375, 1e-12, "a 0.2 m tread half on the cushion: half its height (point input)")
m = inputs_max(edge, { tire_width = 0.2, input = "envelope", tire_radius = 0.3 })
T.near(m.y_FL_m, 0.0375, 1e-9, "... and half the envelope's (envelope input)")
local edge2 = V.cushion { height = 0.075, width = 1.7, length = 2.5, offset = 0.761 + 0.85 - 0.05, lane = 5 }
m = inputs_max(edge2, { tire_width = 0.2 })
T.near(m.y_FL_m, 0.075 * 0.75, 1e-12, "three quarters of the tread on: three quarters of the height")
m = inputs_max(edge2, {})
T.eq(m.y_FL_m, 0.075, "a point contact (tire_width 0) is on or off")

-- sequence and tracks with a cushion
local seq = V.sequence { V.cushion { height = 0.075, width = 1.7, length = 2.5, offset = 0.5 },
  V.circular { n = 1, height = 0.05 }, gap = 3 }
T.ok(road.lateral(seq), "sequence{cushion, hump} is lateral")
local _, header, rows = inputs_max(seq, {})
local fr, fl = {}, {}
for _, r in ipairs(rows) do
  if r[2] > 0 and r[2] < 2.5 then fr[#fr + 1] = r[3]; fl[#fl + 1] = r[4] end
end
local on_right, on_left = 0, 0
for i = 1, #fr do on_right = math.max(on_right, fr[i]); on_left = math.max(on_left, fl[i]) end
T.ok(on_right == 0 and on_left == 0.075, "in a sequence: the cushion under the left wheels only")
local hump_right = 0
for _, r in ipairs(rows) do if r[2] > 5.5 and r[2] < 5.6 then hump_right = math.max(hump_right, r[3]) end end
T.ok(hump_right > 0.04, "... and the full-width hump after it under both (right " .. hump_right .. ")")
local tr = V.tracks { left = V.cushion { height = 0.075, width = 1.0, length = 2.5, offset = 0.6 }, right = V.circular { n = 1, height = 0.05 } }
T.ok(road.lateral(tr), "tracks{left = cushion, ...} is lateral")
m = inputs_max(tr, {})
T.ok(m.y_FL_m == 0.075 and m.y_FR_m > 0.04 and m.y_FR_m <= 0.05, "tracks{}: the cushion on the left, the hump on the right")

-- legacy roads keep their two tracks
local h = V.circular { n = 2, height = 0.1, gap = 1 }
local r1 = road.build(h, "point")
T.eq(r1:inputs(), 0, "a full-width road is built without per-input profiles")

-- cases{}: the road key holds the bands, the inputs and the tread width
local function ctx() return { threads = 2, progress = false, failed = 0, cases_run = 0, note = function() end } end
local res = study.run_cases(ctx(), { model = "full_car_8dof", vary = { { "offset", { 0, 0.5, -0.5 } }, { "speed", { 20 } } },
  road = function(cs) return V.cushion { height = 0.075, width = 1.7, length = 2.5, offset = cs.offset } end,
  input = "envelope", tire_radius = 0.3, window = "passage", outputs = { "a_body" }, standards = true })
local v0, v5, v8 = res.rows[1].vdv_wk_body, res.rows[2].vdv_wk_body, res.rows[3].vdv_wk_body
T.ok(v0 ~= v5 and v5 ~= v8, string.format("cases{}: each offset is its own road (body VDV %.4f, %.4f, %.4f)", v0, v5, v8))
local wide = study.run_cases(ctx(), { model = "full_car_8dof", vary = { { "a", { 0.761, 1.0 } }, { "speed", { 20 } } },
  set = function(cs) return { a = cs.a, b = cs.a } end,
  road = function() return V.cushion { height = 0.075, width = 1.7, length = 2.5 } end,
  input = "point", window = "passage", outputs = { "a_body" }, standards = true })
T.ok(wide.rows[1].vdv_wk_body > 0.1 and wide.rows[2].vdv_wk_body == 0,
  string.format("cases{}: the car climbs (VDV %.3f), the wide track straddles (VDV %g): the inputs' positions are in the key",
    wide.rows[1].vdv_wk_body, wide.rows[2].vdv_wk_body))
local treads = study.run_cases(ctx(), { model = "full_car_8dof", vary = { { "w", { 0, 0.2 } }, { "speed", { 20 } } },
  road = function() return edge2 end, tire_width = function(cs) return cs.w end,
  input = "point", window = "passage", outputs = { "a_body" }, standards = true })
T.ok(treads.rows[1].vdv_wk_body > treads.rows[2].vdv_wk_body,
  "cases{}: tire_width is in the key (a tread three quarters on rides lower)")
T.raises(function()
  study.run_cases(ctx(), { model = "full_car_8dof", vary = { { "speed", { 20 } } }, road = function() return c end,
    tire_width = -1, input = "point" })
end, "tire_width must be a non-negative number", "a negative tyre width")

-- a tread width per input: the twin rear tyres' 0.6 m, single 0.2 m in front
local per = inputs_max(edge2, { tire_width = { 0.2, 0.2, 0.6, 0.6 } })
local front = inputs_max(edge2, { tire_width = 0.2 })
local rear = inputs_max(edge2, { tire_width = 0.6 })
T.ok(per.y_FL_m == front.y_FL_m and per.y_RL_m == rear.y_RL_m and per.y_FL_m ~= per.y_RL_m,
  string.format("tire_width = {...}: each input its own tread (front %.4f m, rear %.4f m)", per.y_FL_m, per.y_RL_m))
local both = study.run_cases(ctx(), { model = "full_car_8dof", vary = { { "w", { 1, 2 } }, { "speed", { 20 } } },
  road = function() return edge2 end, tire_width = function(cs) return cs.w == 1 and { 0.2, 0.2, 0.2, 0.2 } or { 0.2, 0.2, 0.6, 0.6 } end,
  input = "point", window = "passage", outputs = { "a_body" }, standards = true })
T.ok(both.rows[1].vdv_wk_body ~= both.rows[2].vdv_wk_body, "cases{}: a list of treads is in the road's key")
T.raises(function() inputs_max(edge2, { tire_width = { 0.2, 0.2 } }) end,
  "a list of 2 widths for a model with 4 road inputs", "tire_width: a list of the wrong length")
T.raises(function() inputs_max(edge2, { tire_width = { 0.2, 0.2, -0.1, 0.2 } }) end,
  "tire_width must be a non-negative number of metres (input 3)", "tire_width: a negative width in the list names its input")

os.exit(T.done())
