-- src/lua/journal.lua (hd.journal): the resume journal of a study.
--
-- Each finished case is appended to OUT/.humpdyn-resume (a shard's to
-- OUT/shard-I-of-N.journal) as one line "KEY<TAB>RECORD<TAB>CHECK"
-- (hd.record): KEY is a 128-bit digest of everything the case's numbers
-- depend on -- this build of humpdyn (its version and the hash of its
-- sources), the model's source, the parameter vector, the road, input,
-- speed, window, metrics and solver -- RECORD the result as a data
-- literal (numbers to the bit), CHECK the FNV-1a checksum of the two.
-- Each writer starts its appends with a header naming its build.
--
-- Reading (load) runs no code: the record parser is data only (C), and
-- each record's shape is checked here.  A record that is damaged (its
-- checksum, a flipped digit, a line cut short by a kill, a wrong shape)
-- is named by its line in a note and its case is recomputed, never used;
-- records of another build never match a key and are counted in the note.
-- The journal is removed when the study completes.
--
--   j = journal.open(dir, name)      dir: an hd.os directory handle
--   entries, n, notes = j:load()     key -> result; notes: what was not used
--   j:append({{key, result}, ...})   one write (O_APPEND), header first
--   j:remove()
--   journal.key(...)                 a case's key from its parts (strings,
--                                    numbers, booleans, arrays of them)
--   journal.literal(v)               a canonical text of a value (hd.record)

local host = require "hd.host"
local record = require "hd.record"
local sim = require "hd.sim"

local M = {}

M.FORMAT = 2
M.MAX_BYTES = 1024 * 1024 * 1024 -- a journal larger than this is not read
local HEADER = "# humpdyn-journal 2 build=" .. host.build .. "\n"

-- The key of a case: the build and its parts, hashed in C (numbers by
-- their bits, so no formatting is needed).
function M.key(...)
  return record.digest(host.build, ...)
end

M.literal = record.encode

local Journal = {}
Journal.__index = Journal

function M.open(dir, name)
  return setmetatable({ dir = dir, name = name, path = dir:path(name), started = false }, Journal)
end

-- Is v a result as sim.run gives it (and the study records)?
local VALID_STATUS = {}
for _, code in pairs(sim.status) do VALID_STATUS[code] = true end

local function numbers_of(t)
  if type(t) ~= "table" then return false end
  for k, v in pairs(t) do
    if type(k) ~= "string" or type(v) ~= "number" then return false end
  end
  return true
end

local function list_of(t, each)
  if type(t) ~= "table" then return false end
  for k, v in pairs(t) do
    if math.type(k) ~= "integer" or not each(v) then return false end
  end
  return true
end

local function valid(r)
  if type(r) ~= "table" or math.type(r.status) ~= "integer" or not VALID_STATUS[r.status] or r.status == sim.status.INTR then
    return false, "not a result (status)"
  end
  if r.message ~= nil and type(r.message) ~= "string" then return false, "not a result (message)" end
  if r.status ~= sim.status.OK and type(r.message) ~= "string" then return false, "a failed case without its message" end
  if r.cpu_s ~= nil and type(r.cpu_s) ~= "number" then return false, "not a result (cpu_s)" end
  if r.status == sim.status.OK then
    if not list_of(r.metrics, numbers_of) then return false, "not a result (metrics)" end
    if r.channels ~= nil and not list_of(r.channels, numbers_of) then return false, "not a result (channels)" end
    if r.seats ~= nil and not list_of(r.seats, numbers_of) then return false, "not a result (seats)" end
  end
  if r.contact ~= nil and not list_of(r.contact, function(c)
      return type(c) == "table" and type(c.name) == "string" and type(c.liftoffs) == "number" and type(c.airborne_s) == "number"
    end) then
    return false, "not a result (contact)"
  end
  for k in pairs(r) do
    if k ~= "status" and k ~= "message" and k ~= "cpu_s" and k ~= "metrics" and k ~= "channels" and k ~= "contact" and k ~= "seats" then
      return false, "not a result (field " .. tostring(k) .. ")"
    end
  end
  return true
end

-- The entries of a journal's text: key -> result, how many, and notes
-- (the lines not used, and why).  Used by load, the shard merge and the
-- fuzz target.
function M.parse(text, path)
  local entries, n, damaged, foreign, lines = record.parse_journal(text, host.build)
  local bad = {}
  for _, d in ipairs(damaged) do bad[#bad + 1] = d end
  for key, r in pairs(entries) do
    local ok, why = valid(r)
    if not ok then
      entries[key] = nil
      n = n - 1
      bad[#bad + 1] = { line = lines[key], why = why }
    end
  end
  table.sort(bad, function(a, b) return a.line < b.line end)
  local notes = {}
  path = path or "journal"
  if #bad > 0 then
    local shown = {}
    for i = 1, math.min(#bad, 5) do shown[i] = string.format("line %d: %s", bad[i].line, bad[i].why) end
    notes[#notes + 1] = string.format("%s: %d damaged record%s not used, recomputed (%s%s)", path, #bad, #bad > 1 and "s" or "",
      table.concat(shown, "; "), #bad > 5 and "; ..." or "")
  end
  if foreign > 0 then
    notes[#notes + 1] = string.format("%s: %d record%s written by another build of humpdyn not used, recomputed (this is %s)",
      path, foreign, foreign > 1 and "s" or "", host.build)
  end
  return entries, n, notes, bad
end

-- The entries of the journal (missing file: none).
function Journal:load()
  local info = self.dir:stat(self.name)
  if info == nil then return {}, 0, {} end
  local text, err = self.dir:read(self.name, M.MAX_BYTES)
  if not text then
    return {}, 0, { string.format("resume journal %s is not read: %s; its cases are recomputed", self.path, err) }
  end
  return M.parse(text, self.path)
end

-- Append entries {{key, result}, ...} in one write (a result given as
-- its record's text: sim.start's records, written as it is).
function Journal:append(list)
  if #list == 0 then return end
  local text = record.journal_lines(list, not self.started and HEADER or nil)
  self.started = true
  local ok, err = pcall(self.dir.append, self.dir, self.name, text)
  if not ok then error("resume journal: " .. tostring(err), 0) end
end

function Journal:remove()
  if self.dir:stat(self.name) then self.dir:remove(self.name) end
end

return M
