-- src/lua/options.lua (hd.options): command-line options.
--
-- Each command is described by one table, which the parser uses and
-- `humpdyn help COMMAND` prints (so the two cannot drift):
--   { name = "sweep", usage = "humpdyn sweep MODEL ...", summary = "one line",
--     args = { min, max }, options = { OPTION, ... } }
-- and each OPTION by
--   { name = "--rtol", kind = KIND, arg = "X" (its value in the usage),
--     default = value (filled in when the option is absent) or
--     default_text = "what happens when it is absent", unit = "m",
--     descr = "one line", choices = {...} (kind choice), min = N (kind count),
--     what = " of instructions" (kinds count, positive: the unit in messages),
--     required = true (the kind's own message when it is missing) or
--     required = "MESSAGE", alias = "-h" (a second name) }
-- Every command also takes M.HELP (--help, -h), which prints its help.
-- Kinds and what the parser makes of the text (every mistake is an
-- error naming the option):
--   flag      no value: true
--   text      the text
--   choice    one of choices
--   set       NAME=VALUE, repeatable: a table {NAME = number}
--   positive  a positive finite number (nonnegative: or zero)
--   tolerance a number between 0 and 1 (exclusive)
--   count     a whole number >= min (default 1)
--   speeds    A:B[:STEP] or A,B,... km/h: a list of positive speeds
--   window    thesis, passage or a positive number of seconds
-- parse(command, args) -> options by name (converted, defaults in), the
-- positional arguments; or {["--help"] = true}, {} when --help is given.
-- help(command) and describe(option) render the same tables as text;
-- hd.manpage renders them as humpdyn.1.

local status = require "hd.status"

local die = status.die

local M = {}

-- The most values a list of speeds or a range() may hold: the count is
-- checked before anything is built.
M.MAX_LIST = 1000000

-- a, a + step, ... up to b (b itself when it is on the grid, to 1e-9
-- steps); what names the caller when there would be too many.
function M.arange(a, b, step, what)
  local n = (b - a) / step + 1e-9
  if n ~= n or n == math.huge or n >= M.MAX_LIST then
    die("%s: %.10g to %.10g in steps of %.10g would be %.3g values, more than the limit of %d", what or "range",
      a, b, step, n == n and math.floor(n) + 1 or 0 / 0, M.MAX_LIST)
  end
  local out = {}
  for k = 0, math.floor(n) do out[#out + 1] = a + k * step end
  return out
end

-- "A:B[:STEP]" or "A,B,..." (km/h) -> list of speeds
function M.speeds(spec, option)
  option = option or "--speeds"
  if type(spec) ~= "string" then die("%s is required (A:B[:STEP] or a list A,B,...) in km/h", option) end
  local list = {}
  if spec:find(":") then
    local a, b, step = spec:match("^([^:]+):([^:]+):?([^:]*)$")
    a, b, step = tonumber(a), tonumber(b), step == "" and 1 or tonumber(step)
    if not a or not b or not step then die("%s %s: expected A:B[:STEP] with numbers", option, spec) end
    if not (step > 0) then die("%s %s: STEP must be positive", option, spec) end
    if b < a then die("%s %s: B must not be below A", option, spec) end
    if a ~= a or b ~= b or math.abs(a) == math.huge or math.abs(b) == math.huge then
      die("%s %s: A and B must be finite numbers", option, spec)
    end
    list = M.arange(a, b, step, option .. " " .. spec)
  else
    for item in spec:gmatch("[^,]+") do
      local v = tonumber(item)
      if not v then die("%s: '%s' is not a number", option, item) end
      if #list >= M.MAX_LIST then die("%s: more than %d speeds", option, M.MAX_LIST) end
      list[#list + 1] = v
    end
  end
  if #list == 0 then die("%s %s: no speeds", option, spec) end
  for _, v in ipairs(list) do
    if not (v > 0) or v ~= v or v == math.huge then die("%s: speed %g km/h must be positive", option, v) end
  end
  return list
end

-- A value as a whole number >= min (0 or 1), or an error naming the option
-- ("-j: 'x' must be a positive whole number" + what).
function M.whole_number(text, option, min, what)
  local v = math.tointeger(tonumber(text))
  if not v or v < min then
    die("%s: '%s' must be a %swhole number%s", option, tostring(text), min >= 1 and "positive " or "", what or "")
  end
  return v
end

-- A value as a positive (or, nonneg, a non-negative) finite number, or an
-- error naming the option ("--rate: 'x' must be a positive number" + what).
function M.positive(text, option, what, nonneg)
  local v = tonumber(text)
  if not v or v ~= v or v == math.huge or not (v > 0 or (nonneg and v == 0)) then
    die("%s: '%s' must be a %s number%s", option, tostring(text), nonneg and "non-negative" or "positive", what or "")
  end
  return v
end

-- NAME=VALUE -> name, number; errors name the option (--set unless given)
local function assignment(s, option)
  option = option or "--set"
  local name, value = s:match("^([%a_][%w_]*)=(.+)$")
  if not name then die("%s: expected NAME=VALUE, got '%s'", option, s) end
  local x = tonumber(value)
  if not x or x ~= x or x == math.huge or x == -math.huge then
    die("%s %s: '%s' is not a finite number", option, name, value)
  end
  return name, x + 0.0
end

-- --set NAME=VALUE list -> { name = number }
function M.overrides(list)
  local out = {}
  for _, s in ipairs(list or {}) do
    local name, x = assignment(s)
    out[name] = x
  end
  return out
end

local function window(text, option)
  if text == "thesis" or text == "passage" then return text end
  local T = tonumber(text)
  if not T or not (T > 0) or T == math.huge then
    die("%s must be thesis, passage or a positive number of seconds, got '%s'", option, tostring(text))
  end
  return T
end

-- kind -> function(option entry, text, value so far, command name) -> value
local convert = {
  text = function(_, v) return v end,
  choice = function(o, v, _, cmd)
    for _, c in ipairs(o.choices) do if c == v then return v end end
    die("%s: option %s must be one of %s, got '%s'", cmd, o.name, table.concat(o.choices, ", "), v)
  end,
  set = function(o, v, t)
    local name, x = assignment(v, o.name)
    t = t or {}
    t[name] = x
    return t
  end,
  positive = function(o, v) return M.positive(v, o.name, o.what) end,
  tolerance = function(o, v)
    local x = M.positive(v, o.name, o.what)
    if not (x < 1) then die("%s: '%s' must be a tolerance between 0 and 1 (exclusive)", o.name, tostring(v)) end
    return x
  end,
  nonnegative = function(o, v) return M.positive(v, o.name, o.what, true) end,
  count = function(o, v) return M.whole_number(v, o.name, o.min or 1, o.what) end,
  speeds = function(o, v) return M.speeds(v, o.name) end,
  window = function(o, v) return window(v, o.name) end,
}
M.KINDS = { "flag", "text", "choice", "set", "positive", "tolerance", "nonnegative", "count", "speeds", "window" }

-- The option every command takes (not listed in the command tables).
M.HELP = { name = "--help", alias = "-h", kind = "flag", descr = "print this command's options and exit" }

-- A command's options as the parser takes them: its table's, then M.HELP
-- (not for a raw command, which hands its arguments on untouched).
function M.list(cmd)
  local list = {}
  for _, o in ipairs(cmd.options or {}) do list[#list + 1] = o end
  if not cmd.raw then list[#list + 1] = M.HELP end
  return list
end

-- The options of a command by name (and alias).
local function index(cmd)
  if not cmd.by_name then
    cmd.by_name = {}
    for _, o in ipairs(M.list(cmd)) do
      cmd.by_name[o.name] = o
      if o.alias then cmd.by_name[o.alias] = o end
    end
  end
  return cmd.by_name
end

-- Parse args for cmd; returns the options (converted, defaults filled in)
-- and the positional arguments.
function M.parse(cmd, args)
  local spec, name = index(cmd), cmd.name
  local opts, pos, seen = {}, {}, {}
  local i = 1
  while i <= #args do
    local a = args[i]
    if a:sub(1, 1) == "-" and #a > 1 and not tonumber(a) then
      local oname, inline = a:match("^(%-%-?[^=]+)=(.*)$")
      oname = oname or a
      local o = spec[oname]
      if o == nil then die("%s: unknown option %s (see 'humpdyn help %s')", name, oname, name) end
      if o == M.HELP then return { ["--help"] = true }, {} end
      if o.kind == "flag" then
        if inline then die("%s: option %s takes no value", name, oname) end
        opts[o.name] = true
      else
        local v = inline
        if not v then
          i = i + 1
          v = args[i]
          if v == nil then die("%s: option %s needs a value", name, oname) end
        end
        if seen[o.name] and o.kind ~= "set" then die("%s: option %s given twice", name, oname) end
        seen[o.name] = true
        opts[o.name] = convert[o.kind](o, v, opts[o.name], name)
      end
    else
      pos[#pos + 1] = a
    end
    i = i + 1
  end
  local lo, hi = cmd.args and cmd.args[1] or 0, cmd.args and cmd.args[2] or 0
  if #pos < lo then die("%s: missing argument (usage: %s)", name, cmd.usage) end
  if #pos > hi then die("%s: unexpected argument '%s' (usage: %s)", name, pos[hi + 1], cmd.usage) end
  for _, o in ipairs(cmd.options or {}) do
    if opts[o.name] == nil then
      if type(o.required) == "string" then die("%s: %s", name, o.required)
      elseif o.required then convert[o.kind](o, nil, nil, name) end -- its message says what is missing
      if o.default ~= nil then opts[o.name] = o.default end
      if o.kind == "set" then opts[o.name] = {} end
    end
  end
  return opts, pos
end

-- The value an option takes, as its help shows it ("HZ", "g|si"); nil
-- for a flag.
function M.arg(o)
  if o.kind == "flag" then return nil end
  return o.arg or (o.kind == "choice" and table.concat(o.choices, "|")) or "X"
end

-- An option's default as text: its default_text, its default, or for a
-- flag "off"; nil when it has none (a required option).
function M.default_text(o)
  if o.default_text then return o.default_text end
  if o.default ~= nil then return tostring(o.default) end
  if o.kind == "flag" then return "off" end
  if o.kind == "set" then return "none" end
  return nil
end

-- An option in words, the one description of help and the manual page:
-- its meaning, then "[unit U; default D; required; repeatable]" as they
-- apply (a count says the smallest value it takes; a flag is off unless
-- given, which needs no saying).
function M.describe(o)
  local parts = {}
  if o.unit and o.unit ~= "" then parts[#parts + 1] = "unit " .. o.unit end
  if o.kind == "count" and (o.min or 1) ~= 1 then parts[#parts + 1] = "at least " .. o.min end
  if o.required then parts[#parts + 1] = "required"
  elseif o.kind ~= "flag" then parts[#parts + 1] = "default " .. (M.default_text(o) or "none") end
  if o.kind == "set" then parts[#parts + 1] = "repeatable" end
  local text = o.descr or ""
  if #parts > 0 then text = text .. " [" .. table.concat(parts, "; ") .. "]" end
  return text
end

-- The options' names as help shows them: "--help, -h".
function M.names(o)
  return o.name .. (o.alias and (", " .. o.alias) or "")
end

-- The help of one command, from its table.
function M.help(cmd)
  local out = { "usage: " .. cmd.usage }
  if cmd.summary then out[#out + 1] = "  " .. cmd.summary end
  local list = M.list(cmd)
  if #list > 0 then
    out[#out + 1] = ""
    out[#out + 1] = "options:"
  end
  for _, o in ipairs(list) do
    local arg = M.arg(o)
    local left = M.names(o) .. (arg and (" " .. arg) or "")
    local right = M.describe(o)
    if #left > 24 then -- a long value: the meaning on a line of its own
      out[#out + 1] = "  " .. left
      out[#out + 1] = string.rep(" ", 27) .. right
    else
      out[#out + 1] = string.format("  %-24s %s", left, right)
    end
  end
  return table.concat(out, "\n") .. "\n"
end

return M
