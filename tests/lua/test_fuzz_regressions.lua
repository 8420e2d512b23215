-- tests/lua/test_fuzz_regressions.lua: the inputs the fuzz campaigns
-- found (tests/fuzz/TARGET/*), and the seeds, replayed through the same
-- targets (tools/fuzz/targets.lua) in the ordinary binary: each must end
-- (with or without a user-facing error), never crash or hang.
package.path = "tests/lua/?.lua;" .. package.path
local T = require "testlib"
local targets = dofile("tools/fuzz/targets.lua")

local function files(dir)
  local out = {}
  local p = io.popen('ls "' .. dir .. '" 2>/dev/null')
  for name in p:lines() do out[#out + 1] = dir .. "/" .. name end
  p:close()
  return out
end

local function read(path)
  local f = assert(io.open(path, "rb"))
  local s = f:read("a")
  f:close()
  return s
end

-- the inputs of each target: its regression inputs and seeds (for models,
-- as tools/fuzz/run.sh seeds it, the in-tree, test and bad models)
local extra = { model = { "models", "tests/models", "tests/bad" } }
for _, t in ipairs({ "model", "road", "csv", "journal", "manifest", "pattern" }) do
  local list = files("tests/fuzz/" .. t)
  for _, p in ipairs(files("tools/fuzz/seeds/" .. t)) do list[#list + 1] = p end
  for _, dir in ipairs(extra[t] or {}) do
    for _, p in ipairs(files(dir)) do list[#list + 1] = p end
  end
  T.ok(#list > 0, t .. " target: has inputs to replay")
  for _, path in ipairs(list) do
    local ok, err = pcall(targets[t], read(path))
    T.ok(ok, string.format("%s target: %s ends cleanly", t, path), err)
  end
end

-- the measured profile with a 1 m cliff that made the envelope refine
-- without end: the tyre leaves the road there, and the envelope says so
local road = require "hd.road"
local desc = road.parse('measured{file="p.csv"}', { read_file = function() return read("tests/fuzz/csv/cliff-refine-without-end.csv") end })
local ok, err = pcall(road.build, desc, "envelope", { tire_radius = 0.3 })
T.ok(not ok and tostring(err):find("the tyre leaves it", 1, true), "the cliff profile's envelope is refused with a message", err)

-- a gap of 8e45 m between sine bumps: the envelope's step count at R/8
-- overflowed an int (UBSan, fuzz road); now the road is refused as too long
local far = road.parse(read("tests/fuzz/road/long-gap-step-overflow.txt"))
ok, err = pcall(road.build, far, "envelope", { tire_radius = 0.3 })
T.ok(not ok and tostring(err):find("the road is too long for a tyre envelope", 1, true),
     "a road with a gap of 8e45 m is refused for the envelope as too long", err)
local tyre = require("hd.tyre").resolve { radius = 0.3 }
for _, inp in ipairs({ "tandem", "footprint" }) do
  ok, err = pcall(road.build, far, inp, { tyre = tyre })
  T.ok(not ok and tostring(err):find("the road is too long for this input", 1, true),
       "the same road is refused for the " .. inp .. " input as too long", err)
end

os.exit(T.done())
