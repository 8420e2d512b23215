-- src/lua/results.lua (hd.results): the rows of a study's cases{} (or of
-- results(rows, columns, units)), with their column order and units:
--   res.rows, res.columns, res.units, res:where{name = value, ...} (numbers
--   matched to 12 significant digits), res:column(name), res:unique(name),
--   res:count().

local host = require "hd.host"

local M = {}

local Results = {}
Results.__index = Results

local function results(rows, columns, units)
  return setmetatable({ rows = rows, columns = columns, units = units }, Results)
end

-- A value's key in an index: numbers to 12 significant digits (so 0.1 + 0.2
-- finds 0.3), other values as they print.
-- (Studies look up the same few values very often: a number's key is
-- remembered, the memory kept to 2^16 numbers.)
local vkeys, n_vkeys = {}, 0
local function vkey(v)
  if type(v) == "number" then
    local k = vkeys[v]
    if not k then
      k = string.format("%.12g", v)
      if n_vkeys >= 65536 then vkeys, n_vkeys = {}, 0 end
      vkeys[v], n_vkeys = k, n_vkeys + 1
    end
    return k
  end
  return tostring(v)
end

-- The rows with the value of a field in cond, for every field, in order
-- (in Lua: cond with a metatable, or keys that are not all strings; the
-- same index and keys as hd.host.where's).
local function where_lua(self, cond)
  local names = {}
  for k in pairs(cond) do names[#names + 1] = k end
  table.sort(names)
  local iname = table.concat(names, "\0")
  self.indexes = self.indexes or {}
  local index = self.indexes[iname]
  if not index then
    index = {}
    for _, r in ipairs(self.rows) do
      local parts = {}
      for i, k in ipairs(names) do parts[i] = vkey(r[k]) end
      local key = table.concat(parts, "\0")
      local list = index[key]
      if not list then list = {}; index[key] = list end
      list[#list + 1] = r
    end
    self.indexes[iname] = index
  end
  local parts = {}
  for i, k in ipairs(names) do parts[i] = vkey(cond[k]) end
  return index[table.concat(parts, "\0")]
end

-- Rows matching every field of cond, in order.  An index per set of
-- field names is built on first use, so repeated lookups cost O(1)
-- (in C: hd.host.where).
function Results:where(cond)
  local list = type(cond) == "table" and getmetatable(cond) == nil and host.where(self, cond)
  if list == false then list = where_lua(self, cond) end
  return results(list or {}, self.columns, self.units)
end

function Results:column(name)
  local out = {}
  for i, r in ipairs(self.rows) do out[i] = r[name] end
  return out
end

function Results:unique(name)
  local seen, out = {}, {}
  for _, r in ipairs(self.rows) do
    local v = r[name]
    if v ~= nil and not seen[v] then seen[v] = true; out[#out + 1] = v end
  end
  return out
end

function Results:count() return #self.rows end

M.Results = Results
M.new = results
M.key = vkey

return M
