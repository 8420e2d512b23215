-- tests/lua/test_tandem.lua: the enveloping wheel inputs through the road
-- module (--input tandem | footprint): the built profiles against the
-- exact functions (sim.tandem_at, sim.footprint_at) and against a
-- brute-force transcription of the cams in Lua (a dense grid of the road
-- and the cam contour, max taken over it); one elliptical cam of the
-- tyre's radius is the rigid envelope input; the effective slope beside
-- the height; the tyre parameters from a property file and by name, and
-- every refusal naming its parameter.
local T = require "testlib"
local road = require "hd.road"
local sim = require "hd.sim"
local tyre = require "hd.tyre"
local sandbox = require "gen.sandbox"
local record = require "hd.record"

local R = 0.381

-- the surface of a road as a function of x (its point input)
local function surface_of(desc)
  local point, info = road.build(desc, "point")
  return function(x) return (point:eval(2, x - info.origin)) end
end

-- one cam by brute force: lowered onto the road sampled every a/N
local function brute_cam(z, cam, X, N)
  local best = -math.huge
  for k = -N, N do
    local d = cam.a * k / N
    local u = math.abs(d) / cam.a
    local lift = cam.b * (1 - (1 - u ^ cam.c) ^ (1 / cam.c))
    local g = z(X + d) - lift
    if g > best then best = g end
  end
  return best
end

local function brute_tandem(z, cam, s, N)
  local wf, wr = brute_cam(z, cam, s + cam.ls / 2, N), brute_cam(z, cam, s - cam.ls / 2, N)
  return (wf + wr) / 2, (wf - wr) / cam.ls
end

local t = tyre.resolve { radius = R }
local cam = { a = t.a_e, b = t.b_e, c = t.c_e, ls = t.l_s, n = t.cams }
T.ok(math.abs(t.a_e / R - 1.471) < 1e-12 and math.abs(t.b_e / R - 0.9622) < 1e-12 and t.c_e == 1.5174 and t.cams == 2,
  "the default cam is the example file's ratios scaled to the tyre radius")
T.ok(math.abs(t.l_s / t.contact_length - 0.8335) < 1e-12 and math.abs(t.contact_length / R - 0.42029) < 1e-4,
  string.format("the default tandem base is ELLIPS_SHIFT times the contact length (%.4f m of %.4f m)", t.l_s,
    t.contact_length))

for _, expr in ipairs({ "circular{n=3, height=0.10, gap=0.5, tire_radius=0.381}",
                        "haversine{n=2, height=0.08, length=0.5, gap=0.3}",
                        "flattop{n=1, height=0.075, ramp=0.3, top=1.0}" }) do
  local desc = road.parse(expr)
  local z = surface_of(desc)
  local tr, info = road.build(desc, "tandem", { tyre = t })
  local fp, finfo = road.build(desc, "footprint", { tyre = t })
  local pieces = road.build(desc, "point"):pieces(2)
  local worst_h, worst_s, worst_exact, worst_f = 0, 0, 0, 0
  local first = info.origin
  for k = 0, 160 do
    local x = first + (desc.left.length + 2 * cam.a + cam.ls) * k / 160 -- road x of the wheel centre
    local s = x - info.origin
    local h, sl = brute_tandem(z, cam, x, 4000)
    local got, gslope = tr:eval(2, s), tr:slope(2, s)
    worst_h = math.max(worst_h, math.abs(got - h))
    worst_s = math.max(worst_s, math.abs(gslope - sl))
    -- the exact tandem on the surface's own coordinates (point input, origin 0)
    local ex, _, exs = sim.tandem_at(pieces, cam, x - select(2, road.build(desc, "point")).origin)
    worst_exact = math.max(worst_exact, math.abs(got - ex), math.abs(gslope - exs))
    local fx = sim.footprint_at(pieces, t.contact_length, x - select(2, road.build(desc, "point")).origin)
    worst_f = math.max(worst_f, math.abs((fp:eval(2, x - finfo.origin)) - fx))
  end
  -- the brute force's grid spacing a/4000 costs at most lift's slope times it
  T.ok(worst_h < 2e-4 and worst_s < 2e-3,
    string.format("%s: the tandem matches a brute-force cam transcription (%.2g m, slope %.2g)", expr, worst_h, worst_s))
  T.ok(worst_exact < 2e-7,
    string.format("%s: the built profiles are within their tolerance of the exact tandem (%.2g)", expr, worst_exact))
  T.ok(worst_f < 2e-7, string.format("%s: the footprint profile matches the exact average (%.2g m)", expr, worst_f))
end

-- one elliptical cam of the tyre's radius is the rigid envelope
do
  local desc = road.parse("haversine{n=1, height=0.1, length=0.6}")
  local disc = tyre.resolve { radius = R, cam = { a_e = R, b_e = R, c_e = 2, cams = 1, l_s = 0 } }
  local tr, ti = road.build(desc, "tandem", { tyre = disc })
  local env, ei = road.build(desc, "envelope", { tire_radius = R })
  local worst, worst_slope = 0, 0
  for k = 0, 200 do
    local x = ei.origin + 1.4 * k / 200
    worst = math.max(worst, math.abs((tr:eval(2, x - ti.origin)) - (env:eval(2, x - ei.origin))))
    worst_slope = math.max(worst_slope, math.abs((tr:slope(2, x - ti.origin)) - (env:slope(2, x - ei.origin))))
  end
  T.ok(math.abs(ti.origin - ei.origin) < 1e-9 and worst < 3e-7 and worst_slope < 1e-4,
    string.format("one cam with a_e = b_e = R, c_e = 2 is the rigid envelope input (%.2g m, slope %.2g)", worst,
      worst_slope))
end

-- the property file and the refusals
do
  local file = tyre.read("tyres/205_60R15.tir", sandbox.read_file)
  local f = tyre.resolve { file = file }
  T.ok(math.abs(f.a_e - 1.471 * 0.3135) < 1e-12 and math.abs(f.b_e - 0.9622 * 0.3135) < 1e-12 and f.c_e == 1.5174,
    "the property file's ELLIPS_LENGTH and ELLIPS_HEIGHT are ratios to UNLOADED_RADIUS")
  local L = tyre.contact_length(0.3135, 0.671, 0.733, 4000 / 209651)
  T.ok(math.abs(f.contact_length - L) < 1e-15 and math.abs(f.l_s - 0.8335 * L) < 1e-15,
    string.format("the contact length at FNOMIN (%.4f m) and the tandem base ELLIPS_SHIFT x 2a", L))
  local override = tyre.resolve { file = file, cam = { contact_length = 0.2 } }
  T.ok(math.abs(override.l_s - 0.8335 * 0.2) < 1e-15, "a new contact length carries the tandem base's ratio")
  local function refused(opts, want)
    local ok, err = pcall(tyre.resolve, opts)
    T.ok(not ok and tostring(err):find(want, 1, true) ~= nil, "refused: " .. want, tostring(err))
  end
  refused({ radius = R, cam = { b_e = 0 } }, "tyre parameter b_e = 0 is out of range")
  refused({ radius = R, cam = { c_e = 0.5 } }, "tyre parameter c_e = 0.5 is out of range")
  refused({ radius = R, cam = { l_s = 0.5 } }, "tyre parameter l_s = 0.5 is out of range")
  refused({ radius = R, cam = { a_e = -1 } }, "tyre parameter a_e = -1 is out of range")
  refused({ radius = R, cam = { cams = 0 } }, "tyre parameter cams = 0 is out of range")
  refused({ radius = R, cam = { cams = 2.5 } }, "cams = 2.5 must be a whole number")
  refused({ radius = R, cam = { width = 1 } }, "unknown tyre parameter 'width'")
  refused({}, "the enveloping tyre needs its size")
  local ok, err = pcall(tyre.read, "tests/bad/tyres/ellips_length_as_length.tir", sandbox.read_file)
  T.ok(not ok and tostring(err):find("ellips_length_as_length.tir:37: ELLIPS_LENGTH = 115", 1, true) ~= nil,
    "a semi-axis written as a length is refused naming the file, line and key", tostring(err))
end

-- a wall higher than the cam: refused as discontinuous, naming b_e
do
  local ok, err = pcall(road.build, road.parse("bars{n=1, height=0.5, width=0.3}"), "tandem", { tyre = t })
  T.ok(not ok and tostring(err):find("higher than the cam's height b_e", 1, true) ~= nil,
    "a wall higher than b_e is refused", tostring(err))
  -- built in the background (a study's roads): the refusal, the same
  -- words, comes when the road is first used, and every time after (a
  -- study names its own line in either: hd.guard.strip)
  local bg = road.build(road.parse("bars{n=1, height=0.5, width=0.3}"), "tandem", { tyre = t, background = true })
  local ok1, err1 = pcall(bg.length, bg)
  local ok2, err2 = pcall(bg.count, bg)
  local words = tostring(err):gsub("^[^:]*:%d+: ", "")
  T.ok(not ok1 and not ok2 and err1 == words and err2 == words, "a background build's refusal is raised when the road is used",
    tostring(err1))
end

-- a road built in the background (sim.road_start) is the same road,
-- bit for bit, as one built at once: tandem and footprint, one track
-- given twice or two, several builds in flight at a time
do
  local descs = { road.parse("circular{n=3, height=0.1, gap=0.4, tire_radius=0.381}"),
                  road.parse("tracks{left = circular{n=2, height=0.075, gap=0.5, tire_radius=0.381}, right = bars{n=2, height=0.04, width=0.2, gap=0.6}}"),
                  road.parse("haversine{n=2, height=0.06, length=1.2, gap=0.8}") }
  local now, later = {}, {}
  for i, d in ipairs(descs) do
    for _, input in ipairs({ "tandem", "footprint" }) do
      now[#now + 1] = road.build(d, input, { tyre = t })
      later[#later + 1] = road.build(d, input, { tyre = t, background = true })
    end
  end
  local same, ready = true, true
  for i = #later, 1, -1 do
    local a, b = now[i], later[i]
    for tr = 1, 2 do
      same = same and record.encode(a:pieces(tr)) == record.encode(b:pieces(tr)) and
             record.encode(a:slope_pieces(tr)) == record.encode(b:slope_pieces(tr))
    end
    same = same and a:length() == b:length() and a:count() == b:count()
    ready = ready and b:ready() and a:ready()
  end
  T.ok(same, string.format("%d roads built in the background are those built at once, bit for bit", #later))
  T.ok(ready, "a road is ready once used")
end

return T.done()
