-- tests/lua/test_rows.lua: hd.host.rows, the C formatter of CSV rows
-- (hd.csv) and gnuplot data blocks (hd.plot), against the rules written
-- in Lua (what both modules did before it): every kind of value, holes,
-- rows shorter and longer than the header, texts to quote or to join.
local T = require "testlib"
local host = require "hd.host"
local csv = require "hd.csv"

local function csv_field(v)
  if v == nil then return "" end
  if type(v) == "number" then
    if v ~= v then return "nan" end
    if v == 0 then return "0" end
    if math.type(v) == "integer" then return tostring(v) end
    return string.format("%.10g", v)
  end
  local s = tostring(v)
  if s:find('[,"\n]') then s = '"' .. s:gsub('"', '""') .. '"' end
  return s
end

local function dat_field(v)
  if v == nil or (type(v) == "number" and v ~= v) then return "NaN" end
  if type(v) == "number" then return string.format("%.10g", v) end
  return (tostring(v):gsub("[%c%s#]", "_"))
end

local function reference(rows, n, field, sep)
  local out = {}
  for _, r in ipairs(rows) do
    local f = {}
    for i = 1, n do f[i] = field(r[i]) end
    out[#out + 1] = table.concat(f, sep) .. "\n"
  end
  return table.concat(out)
end

local shown = setmetatable({}, { __tostring = function() return "a, \"shown\"\tvalue" end })
local values = { 0, -0.0, 0.0, 1, -7, math.maxinteger, math.mininteger, 1.5, -2.25e-300, 1 / 3, 2 ^ 60, 1e21,
                 math.huge, -math.huge, 0 / 0, -(0 / 0), 123456789012, 0.1 + 0.2, "plain", "with,comma",
                 'with "quotes"', "two\nlines", "tab\there", " spaced out ", "", true, false, shown }
local rng = 12345
local function rand(n) rng = (rng * 1103515245 + 12345) % 2147483648 return rng % n + 1 end
local rows = {}
for r = 1, 400 do
  local row = {}
  for i = 1, 7 do
    if rand(6) > 1 then row[i] = values[rand(#values)] end -- holes too
  end
  rows[r] = row
end
rows[#rows + 1] = {} -- an empty row
for _, n in ipairs({ 0, 1, 5, 7, 9 }) do
  T.eq(host.rows(rows, n, "csv"), reference(rows, n, csv_field, ","),
    string.format("CSV rows of %d fields as the Lua rules write them", n))
  T.eq(host.rows(rows, n, "dat"), reference(rows, n, dat_field, " "),
    string.format("data rows of %d fields as the Lua rules write them", n))
end
T.eq(host.rows({}, 3, "csv"), "", "no rows: no text")
-- rows by name (a study's csv()): the fields row[names[i]], as a copy
-- into lists writes them
local keys = { "a", "b", "c", 7, "g" }
local named, lists = {}, {}
for r, row in ipairs(rows) do
  local t, l = {}, {}
  for i, k in ipairs(keys) do t[k] = row[i]; l[i] = row[i] end
  named[r], lists[r] = t, l
end
named[#named + 1] = setmetatable({}, { __index = function(_, k) return k == "b" and "by __index" or nil end })
lists[#lists + 1] = { nil, "by __index" }
for _, kind in ipairs({ "csv", "dat" }) do
  T.eq(host.rows(named, #keys, kind, keys), host.rows(lists, #keys, kind), "rows by name as the same rows by position (" .. kind .. ")")
end
-- rows as columns (a figure's x and y lists, holes too): as the rows
local cols = {}
for i = 1, 7 do
  cols[i] = {}
  for r = 1, #rows do cols[i][r] = rows[r][i] end
end
for _, kind in ipairs({ "csv", "dat" }) do
  T.eq(host.columns(cols, #rows, kind), host.rows(rows, 7, kind), "rows given as columns as the rows (" .. kind .. ")")
end
T.eq(host.columns({ {}, {} }, 0, "dat"), "", "no rows: no text")

-- host.same_lists: report.lua's check that a chart's series share their x
-- values, as it was written in Lua (NaN unequal to itself, lengths by #)
local function ref_same(lists)
  local x0, shared = lists[1], true
  for _, x in ipairs(lists) do
    if #x ~= #x0 then shared = false break end
    for k = 1, #x0 do
      if x[k] ~= x0[k] then shared = false break end
    end
  end
  return shared
end
local a = {}
for k = 1, 100 do a[k] = k / 4 end
local b = table.move(a, 1, #a, 1, {})
local c = table.move(a, 1, #a, 1, {})
c[57] = c[57] + 1e-15
local d = table.move(a, 1, 99, 1, {})
local e = table.move(a, 1, #a, 1, {})
e[3] = 0 / 0
local ints = {}
for k = 1, 100 do ints[k] = k // 4 == k / 4 and k // 4 or k / 4 end
local cases_ = { {}, { a }, { a, b }, { a, b, c }, { a, d }, { d, a }, { e }, { a, ints }, { a, b, b, b } }
local all = true
for _, l in ipairs(cases_) do all = all and host.same_lists(l) == ref_same(l) end
T.ok(all, "same_lists as report.lua's loop: equal lists, a last digit apart, a shorter one, NaN, 1 and 1.0")
T.eq(csv.format({ "a", "b" }, { { 1, "x,y" }, { 0.5 } }), 'a,b\n1,"x,y"\n0.5,\n', "csv.format: the header, then the rows")
T.ok(not pcall(host.rows, rows, 2, "tsv"), "an unknown kind is refused")

-- host.json_numbers: the report's chart data (report.lua's jnum rule,
-- written in Lua before it), on every kind of value, holes and a list
-- read through __index
local function jnum(v)
  if type(v) ~= "number" or v ~= v or v == math.huge or v == -math.huge then return "null" end
  return string.format("%.7g", v)
end
local function jlist(list, n)
  local out = {}
  for i = 1, n do out[i] = jnum(list[i]) end
  return "[" .. table.concat(out, ",") .. "]"
end
local list = {}
for i = 1, 500 do if rand(6) > 1 then list[i] = values[rand(#values)] end end
for i = 1, 200 do list[#list + 1] = (rand(2000) - 1000) * 10 ^ (rand(40) - 20) / 7 end
for _, n in ipairs({ 0, 1, 2, 17, #list, #list + 3 }) do
  T.eq(host.json_numbers(list, n), jlist(list, n), string.format("JSON numbers of %d values as report.lua's rule writes them", n))
end
local proxy = setmetatable({}, { __index = function(_, i) return i % 3 == 0 and "x" or i / 8 end })
T.eq(host.json_numbers(proxy, 9), jlist(proxy, 9), "JSON numbers read through __index as Lua reads them")

-- results:where (hd.host.where: its index and keys in C) against its rule
-- in Lua, as results.lua had it: the rows whose fields give cond's key,
-- each field's value to 12 digits or as tostring says, joined by "\0"
local results = require "hd.results"
local function vkey(v)
  if type(v) == "number" then return string.format("%.12g", v) end
  return tostring(v)
end
local function ref_where(rows, cond)
  local names = {}
  for k in pairs(cond) do names[#names + 1] = k end
  table.sort(names)
  local function key(t)
    local parts = {}
    for i, k in ipairs(names) do parts[i] = vkey(t[k]) end
    return table.concat(parts, "\0")
  end
  local out, want = {}, key(cond)
  for _, r in ipairs(rows) do if key(r) == want then out[#out + 1] = r end end
  return out
end
local fields = { 0, -0.0, 1, 0.1 + 0.2, 0.3, 1 / 3, 2 ^ 60, 1e21, math.huge, -math.huge, 123456789012, 7, "7", "a\0b",
                 "", true, false, shown }
local irows = {}
for r = 1, 600 do
  local row = {}
  for _, k in ipairs({ "a", "b", "c", "d", "e" }) do
    if rand(8) > 1 then row[k] = fields[rand(#fields)] end
  end
  irows[r] = row
end
local res = results.new(irows, {}, {})
local same, asked = true, 0
for rep = 1, 3 do -- (again: from the indexes made the first time)
  for r = 1, 600, 7 do
    for _, names in ipairs({ {}, { "a" }, { "b", "a" }, { "c", "a", "b" }, { "d", "b", "a", "c" }, { "a", "e", "b", "d", "c" } }) do
      local cond = {}
      for _, k in ipairs(names) do cond[k] = irows[r][k] end
      local got, want = res:where(cond).rows, ref_where(irows, cond)
      asked = asked + 1
      same = same and #got == #want
      for i = 1, #want do same = same and got[i] == want[i] end
    end
  end
end
T.ok(same, string.format("where finds the rows results.lua's Lua rule finds, in order (%d conditions, 0 to 5 fields)", asked))
T.eq(#res:where({ a = "no such value" }).rows, 0, "a value no row has: no rows")
local sum = results.new({ { a = 0.3, x = 1 } }, {}, {})
T.eq(#sum:where({ a = 0.1 + 0.2 }).rows, 1, "0.1 + 0.2 finds 0.3")
T.ok(not pcall(sum.where, sum, { a = 0 / 0 }), "a NaN is refused (as results.lua's key memo refused it)")
local mixed = results.new({ { [1] = "x", b = 2 } }, {}, {})
T.eq(#mixed:where({ [1] = "x" }).rows, 1, "a key that is not a string: looked up in Lua alike")
local pairs_mt = setmetatable({}, { __pairs = function() return next, { a = 0.3 }, nil end, __index = { a = 0.3 } })
T.eq(#sum:where(pairs_mt).rows, #ref_where(sum.rows, pairs_mt), "a condition with a metatable (__pairs): looked up in Lua alike")

return T.done()
