-- src/lua/models.lua (hd.models): find, load and derive models.
--
-- A MODEL argument is either the name of an in-tree model (its source is
-- embedded in the binary, its generated C linked in), a path to a model
-- file, or (from a study) {dir = a directory handle, name = a relative
-- name, text =} for a file read beneath the study's directory.
-- Derivations are cached per source text within one run.
--
-- A model file is hostile: it runs in a sandbox (gen.sandbox), and each
-- one is derived by a fresh instance of the generator (M.generator): the
-- gen.* modules loaded again into tables of their own, so nothing a model
-- file can reach -- its symbols, their metatables, the interning tables
-- of gen.expr -- is shared with another model, and what it changes there
-- changes only its own code (which the cache keys by its own source).
-- In-tree models share the one generator of the process.  A derived
-- model carries its generator as model.gen (model.gen.cgen, .derive, ...):
-- code that works on a model's expressions uses that one.
--
-- Includes of a model file resolve next to the file, beneath the
-- directory it was given in, never through a link nor out of it ("../x"
-- and absolute paths are refused), then to in-tree models by name.

local host = require "hd.host"
local sys = require "hd.os"
local guard = require "hd.guard"

local M = {}

-- The largest model derived (coordinates); --max-dof raises it.
M.MAX_DOF = 1000
-- The instruction budget of a model file (nil: gen.sandbox's default);
-- --budget sets it.
M.BUDGET = nil

local cache = {}

-- The generator of the process (in-tree models), as a table of modules.
M.GLOBAL = setmetatable({}, { __index = function(t, k)
  local m = require("gen." .. k)
  rawset(t, k, m)
  return m
end })

-- The source of generator module NAME ("gen.expr"): --gen-dir's, else
-- the embedded one.
local function module_source(name)
  local dir = host.gen_dir()
  if dir then
    local path = dir .. "/" .. name:sub(5) .. ".lua"
    local text = sys.read_file(path)
    if text then return text, path end
  end
  return host.embedded(name)
end

-- A fresh instance of the generator: its modules loaded anew, with a
-- require of their own (other modules come from the process).
function M.generator()
  local loaded = {}
  local env = {}
  for k, v in pairs(_G) do env[k] = v end
  local function req(name)
    if type(name) ~= "string" or name:sub(1, 4) ~= "gen." then return require(name) end
    local m = loaded[name]
    if m ~= nil then return m end
    local text, path = module_source(name)
    if not text then error("no generator module " .. name, 0) end
    local chunk = assert(load(text, "@" .. path, "t", env))
    m = chunk(name, path)
    if m == nil then m = true end
    loaded[name] = m
    return m
  end
  env.require = req
  env._G = env
  return setmetatable({}, { __index = function(t, k)
    local m = req("gen." .. k)
    rawset(t, k, m)
    return m
  end })
end

-- The generator of a model (M.GLOBAL for one built without models.load).
function M.gen(model)
  return model.gen or M.GLOBAL
end

-- Names of the in-tree models.
function M.builtin_names()
  local out = {}
  for _, n in ipairs(host.embedded_names("model:")) do out[#out + 1] = n:sub(7) end
  table.sort(out)
  return out
end

-- Resolve a MODEL argument to { source, display, builtin (name or nil),
-- root (directory handle), rel (its name beneath root) }.
function M.locate(arg)
  if type(arg) == "table" then
    return { source = arg.text or assert(arg.dir:read(arg.name)), display = arg.dir:path(arg.name), root = arg.dir,
             rel = arg.name }
  end
  if type(arg) ~= "string" or arg == "" then error("a MODEL (an in-tree model name or a model file) is required", 0) end
  if not arg:find("/") and not arg:find("%.lua$") then
    local text, path = host.embedded("model:" .. arg)
    if not text then
      error(string.format("unknown model '%s' (in-tree models: %s; or give a path to a model file)",
        arg, table.concat(M.builtin_names(), ", ")), 0)
    end
    return { source = text, display = path, builtin = arg }
  end
  local text, err = sys.read_file(arg)
  if not text then error(string.format("cannot open model file %s", err), 0) end
  local dir, base = arg:match("^(.*)/([^/]+)$")
  local root, derr = sys.dir(dir == nil and "." or (dir == "" and "/" or dir))
  if not root then error(string.format("cannot open model file %s: %s", arg, derr), 0) end
  return { source = text, display = arg, root = root, rel = base or arg }
end

-- An include resolver: an in-tree model includes in-tree models only
-- (never a stray file in the current directory); a model file includes
-- files next to it (beneath its root), then in-tree models by name.
function M.resolver(loc)
  if type(loc) ~= "table" then loc = nil end
  local rels = {}
  if loc and loc.root then rels[loc.display] = loc.rel end
  return function(name, from)
    if loc and loc.root then
      local rel_from = rels[from] or loc.rel
      local dir = rel_from:match("^(.*)/[^/]*$")
      local rel = name
      if not name:find("/") then rel = name .. (name:match("%.lua$") and "" or ".lua") end
      local ok, why = pcall(require("hd.escape").file_name, rel, "include")
      if not ok then
        local where = guard.where()
        error((where and (where .. ": ") or "") .. why .. " (a model file includes files next to it, or in-tree models by name)", 0)
      end
      if dir then rel = dir .. "/" .. rel end
      local text = loc.root:read(rel)
      if text then
        local display = loc.root:path(rel)
        rels[display] = rel
        return text, display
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
-- with .source_text, .builtin and .gen (its generator).
function M.load(arg, opts)
  local loc = M.locate(arg)
  local key = loc.display .. "\0" .. loc.source
  if cache[key] then return cache[key] end
  opts = opts or {}
  opts.budget = opts.budget or M.BUDGET
  opts.resolve = M.resolver(loc.builtin == nil and loc or nil)
  local gen = loc.builtin and M.GLOBAL or M.generator()
  local model = in_file(loc.display, gen.dsl.load_string, loc.source, loc.display, opts)
  if #model.coords > M.MAX_DOF then
    error(string.format("%s: %d coordinates exceed the limit of %d for a model (--max-dof N raises it)", loc.display,
      #model.coords, M.MAX_DOF), 0)
  end
  in_file(loc.display, gen.derive.derive, model)
  model.builtin = loc.builtin
  model.gen = gen
  cache[key] = model
  return model
end

function M.read_file(path)
  return require("gen.sandbox").read_file(path)
end

return M
