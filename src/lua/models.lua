-- src/lua/models.lua (hd.models): find, load and derive models.
--
-- A MODEL argument is either the name of an in-tree model (its source is
-- embedded in the binary, its generated C linked in) or a path to a model
-- file.  Derivations are cached per source text within one run.

local host = require "hd.host"
local dsl = require "gen.dsl"
local derive = require "gen.derive"
local sandbox = require "gen.sandbox"

local M = {}

local cache = {}

-- Names of the in-tree models.
function M.builtin_names()
  local out = {}
  for _, n in ipairs(host.embedded_names("model:")) do out[#out + 1] = n:sub(7) end
  table.sort(out)
  return out
end

-- Resolve a MODEL argument to { source, display, builtin (name or nil) }.
function M.locate(arg)
  if type(arg) ~= "string" or arg == "" then error("a MODEL (an in-tree model name or a model file) is required", 0) end
  if not arg:find("/") and not arg:find("%.lua$") then
    local text, path = host.embedded("model:" .. arg)
    if not text then
      error(string.format("unknown model '%s' (in-tree models: %s; or give a path to a model file)",
        arg, table.concat(M.builtin_names(), ", ")), 0)
    end
    return { source = text, display = path, builtin = arg }
  end
  local f = io.open(arg, "rb")
  if not f then error(string.format("cannot open model file %s", arg), 0) end
  local text = f:read("a")
  f:close()
  return { source = text, display = arg }
end

-- An include resolver: an in-tree model includes in-tree models only
-- (never a stray file in the current directory); a model file includes
-- files next to it, then in-tree models by name.
function M.resolver(embedded_only)
  return function(name, from)
    local dir = from:match("^(.*)/[^/]*$") or "."
    if not embedded_only then
      local path = name
      if not name:find("/") then path = dir .. "/" .. name .. ".lua"
      elseif name:sub(1, 1) ~= "/" then path = dir .. "/" .. name end
      local f = io.open(path, "rb")
      if f then
        local t = f:read("a")
        f:close()
        return t, path
      end
    end
    if not name:find("/") then return host.embedded("model:" .. name) end
    return nil
  end
end

-- Call f(...); an error message that names no place (the generator's own
-- arithmetic: a coefficient that outgrows exact fractions) is given the
-- model file's name, so the user knows which file to change.
local function in_file(display, f, ...)
  local res = table.pack(pcall(f, ...))
  if res[1] then return table.unpack(res, 2, res.n) end
  local err = res[2]
  if type(err) == "string" and not err:find("^[^\n]-:%d+:") then err = display .. ": " .. err end
  error(err, 0)
end

-- Load and derive; returns the derived model (fields of gen.dsl + gen.derive)
-- with .source_text and .builtin.
function M.load(arg, opts)
  local loc = M.locate(arg)
  local key = loc.display .. "\0" .. loc.source
  if cache[key] then return cache[key] end
  opts = opts or {}
  opts.resolve = M.resolver(loc.builtin ~= nil)
  local model = in_file(loc.display, dsl.load_string, loc.source, loc.display, opts)
  in_file(loc.display, derive.derive, model)
  model.builtin = loc.builtin
  cache[key] = model
  return model
end

M.read_file = sandbox.read_file

return M
