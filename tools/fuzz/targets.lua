-- tools/fuzz/targets.lua: what each fuzz target does with one input (the
-- Lua half of tools/fuzz/fuzz_lua.c, and of the regression test that
-- replays tests/fuzz/ through the ordinary binary).  An input may make any
-- Lua error (that is a message for a user); it must never crash, hang past
-- the instruction budget, or corrupt memory.
local dsl = require "gen.dsl"
local derive = require "gen.derive"
local cgen = require "gen.cgen"
local matrices = require "gen.matrices"
local models = require "hd.models"
local road = require "hd.road"
local csv = require "hd.csv"

local T = {}
local BUDGET = 2 * 1000 * 1000

-- exercise a built road: evaluate both tracks over its length and beyond
local function probe(c)
  local L = c:length()
  for k = -2, 40 do
    local s = k * (L + 1) / 38
    c:eval(1, s)
    c:eval(2, s)
  end
end

-- a model file: load it in the sandbox, derive it, emit its C and matrices
function T.model(text)
  local ok, m = pcall(dsl.load_string, text, "fuzz.lua", { resolve = models.resolver(true), budget = BUDGET })
  if not ok then return end
  if #(m.coords or {}) > 40 then return end -- a huge but valid model only costs time
  if not pcall(derive.derive, m) then return end
  pcall(cgen.generate, m)
  pcall(matrices.json, m, {})
end

-- a road expression: parse it, build it for every input model, probe it
function T.road(text)
  local ok, desc = pcall(road.parse, text)
  if not ok then return end
  for _, input in ipairs(road.INPUTS) do
    local okb, c = pcall(road.build, desc, input, { tire_radius = desc.tire_radius or 0.3 })
    if okb then probe(c) end
  end
end

-- a CSV: parse it, and use it as a measured profile (distance, height)
function T.csv(text)
  pcall(csv.parse, text)
  for _, interp in ipairs({ "linear", "cubic" }) do
    local ok, desc = pcall(road.parse, string.format('measured{file="p.csv", interp="%s"}', interp),
      { read_file = function() return text end })
    if ok then
      for _, input in ipairs({ "point", "envelope" }) do
        local okb, c = pcall(road.build, desc, input, { tire_radius = 0.3 })
        if okb then probe(c) end
      end
    end
  end
end

-- a resume journal: parse it (the C record parser and the shape checks);
-- every entry it keeps must be a valid result, and re-encoding one must
-- read back the same
local journal = require "hd.journal"
local record = require "hd.record"
-- a property of the parsers: its failure is a bug (tools/fuzz/fuzz_lua.c aborts)
local function prop(cond, what) if not cond then error("fuzz property: " .. what, 0) end end
function T.journal(text)
  local entries = journal.parse(text, "fuzz.journal")
  for k, v in pairs(entries) do
    prop(type(k) == "string" and #k == 32, "a key of 32 hex digits")
    local again = record.decode(record.encode(v))
    prop(again ~= nil and record.encode(again) == record.encode(v), "a record re-encodes to itself")
  end
  local v = record.decode(text)
  if v ~= nil then prop(record.encode(record.decode(record.encode(v))) == record.encode(v), "a decoded value re-encodes to itself") end
end

-- a shard manifest: checked field by field (hd.shard); an accepted one has
-- a shard within its shards, both within the limit, and its journal's name
local shard = require "hd.shard"
function T.manifest(text)
  -- as it is, and with its checksum made right (as an attacker who knows
  -- the format would), so the checks behind the checksum are fuzzed too
  local zeroed = text:gsub('"check": "%x*"', '"check": "' .. string.rep("0", 16) .. '"', 1)
  local fixed = zeroed:gsub('"check": "0+"', '"check": "' .. record.check(zeroed) .. '"', 1)
  for _, t in ipairs({ text, fixed }) do
    local ok, m = pcall(shard.parse_manifest, t, "fuzz.json")
    if ok then
    prop(m.shard >= 1 and m.shard <= m.shards and m.shards <= shard.MAX_SHARDS, "an accepted manifest is bounded")
    prop(m.journal == string.format("shard-%d-of-%d.journal", m.shard, m.shards), "an accepted manifest names its own journal")
    end
  end
end

-- a pattern: the first line is the pattern, the rest the subject; the
-- budgeted matcher (src/lpattern.c) and Lua's own agree on find, match,
-- gsub and gmatch, or both fail; a match too costly for a budget of 1e6
-- steps is stopped, not compared (Lua's own would take as long)
local P = require "hd.pattern"
local guard = require "hd.guard"
-- (a call stopped by the budget stops the comparison: the calls before it
-- spent the budget, so "error" here would not be the matcher's answer)
local function stopped(e) return tostring(e):find("stopped after", 1, true) ~= nil end
local function results(f, ...)
  local r = table.pack(pcall(f, ...))
  if not r[1] then
    if stopped(r[2]) then error(r[2], 0) end
    return "error"
  end
  local out = {}
  for i = 2, r.n do out[#out + 1] = type(r[i]) .. ":" .. tostring(r[i]) end
  return table.concat(out, "|")
end
local function all(find, match, gsub, gmatch, s, p)
  local g = {}
  local ok, e = pcall(function()
    local n = 0
    for a, b in gmatch(s, p) do
      n = n + 1
      g[#g + 1] = tostring(a) .. "," .. tostring(b)
      if n > 200 then break end
    end
  end)
  if not ok and stopped(e) then error(e, 0) end
  return table.concat({ results(find, s, p), results(find, s, p, 2), results(find, s, p, -3, true), results(match, s, p),
    results(gsub, s, p, "<%0>"), results(gsub, s, p, "%1"), results(gsub, s, p, { a = "A" }),
    results(gsub, s, p, function(x) return x and (x .. "!") end), ok and table.concat(g, ";") or "error" }, "\n")
end
function T.pattern(text)
  local p, s = text:match("^([^\n]*)\n?(.*)$")
  if #p > 64 or #s > 256 then return end
  local mine
  local co = coroutine.create(function() mine = all(P.find, P.match, P.gsub, P.gmatch, s, p) end)
  guard.limit(co, 1000000, "=fuzz")
  local ok, err = coroutine.resume(co)
  if not ok then
    if tostring(err):find("stopped after", 1, true) then return end
    error(err, 0)
  end
  local theirs = all(P.lua_find, P.lua_match, P.lua_gsub, P.lua_gmatch, s, p)
  if mine ~= theirs then
    error(string.format("fuzz property: the matcher differs from Lua's on pattern %q, subject %q:\nmine:   %s\nLua's:  %s", p, s, mine, theirs), 0)
  end
end

return T
