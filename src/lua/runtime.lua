-- src/lua/runtime.lua (hd.runtime): a runnable handle for a derived model.
--
-- generated engine: the compiled-in code of an in-tree model when its hash
-- matches (same model source, same generator); otherwise the model is
-- generated and compiled with the system cc into the model cache
-- ($XDG_CACHE_HOME/humpdyn, else ~/.cache/humpdyn) and loaded with dlopen.
-- The cache is private: its directory is created with mode 0700 and must
-- belong to this user (a looser mode is tightened; another owner is
-- refused); an entry NAME-KEY.so is named by a key covering everything
-- that produced its code (the model's sources with its includes, every
-- generator module, model.h, the ABI, the compiler's flags), and it
-- is loaded only when it is a regular file of this user's, not writable
-- by others, whose bytes have the digest recorded in NAME-KEY.sum when it
-- was compiled (hd.sim.load_shared checks, then loads by descriptor).
-- Anything else is removed and rebuilt, never trusted.  A compiler runs
-- in a private temporary directory of the cache; its output is renamed
-- into place, so concurrent runs cannot corrupt each other.
-- matrix engine: built from the numeric M, C, K, Bk, Bc at the case's
-- parameter values (linear laws only), no compiler needed.

local host = require "hd.host"
local sys = require "hd.os"
local sim = require "hd.sim"
local record = require "hd.record"
local models = require "hd.models"

local M = {}

local CFLAGS = { "-std=c11", "-ffp-contract=off", "-O2", "-fPIC", "-shared", "-Wall", "-Wextra", "-Werror" }

-- Fingerprint of the generator: every gen.* module's source.
local fingerprint
local function generator_fingerprint()
  if fingerprint then return fingerprint end
  local parts = {}
  local dir = host.gen_dir()
  for _, name in ipairs(host.embedded_names("gen.")) do
    local text
    if dir then text = sys.read_file(dir .. "/" .. name:sub(5) .. ".lua") end
    text = text or host.embedded(name)
    parts[#parts + 1] = name .. "\0" .. text
  end
  table.sort(parts)
  fingerprint = host.hash(table.concat(parts, "\0"))
  return fingerprint
end

-- Hash of a model's generated code: its source, the generator, the ABI
-- (written into the code, and compared with the compiled-in models').
function M.model_hash(model)
  return host.hash(table.concat({ model.source_text, generator_fingerprint(),
    tostring(host.model_abi), table.concat(CFLAGS, " ") }, "\0"))
end

local function compiler()
  local cc = os.getenv("CC")
  if not cc or cc == "" then cc = "cc" end
  return cc
end

-- The cache key of a model's compiled code: the code's hash (its
-- sources, the generator, the ABI), the header it includes and the
-- compiler's flags.  The compiler's name is not in it: the same C under
-- these flags (no fast-math) gives the same numbers, and a cached model
-- then runs where no compiler is installed.
function M.cache_key(model)
  return record.digest("cache/2", M.model_hash(model), host.embedded("header:model.h") or "", CFLAGS):sub(1, 24)
end

function M.cache_path()
  local base = os.getenv("XDG_CACHE_HOME")
  if not base or base == "" then
    local home = os.getenv("HOME")
    if not home or home == "" then error("cannot find a cache directory: set XDG_CACHE_HOME or HOME", 0) end
    base = home .. "/.cache"
  end
  return base, base .. "/humpdyn"
end

-- The cache directory's handle, private (see the header).
local cache_handle
function M.cache_dir()
  if cache_handle then return cache_handle end
  local base, path = M.cache_path()
  local b, err = sys.dir(base, true)
  if not b then error("the model cache: " .. err, 0) end
  local d, derr = b:open("humpdyn", true, tonumber("700", 8))
  if not d then error("the model cache: " .. derr, 0) end
  local info = d:info()
  if not info or info.uid ~= sys.euid() then
    error(string.format("the model cache %s belongs to another user (uid %s): humpdyn loads compiled code only from a directory of its own user's (set XDG_CACHE_HOME)",
      path, info and tostring(info.uid) or "?"), 0)
  end
  if info.mode & tonumber("077", 8) ~= 0 then
    local ok, cerr = d:chmod(tonumber("700", 8))
    if not ok then error("the model cache " .. path .. " is not private and cannot be made so: " .. tostring(cerr), 0) end
    io.stderr:write(string.format("humpdyn: note: the model cache %s was readable or writable by others (mode %o): now 0700\n",
      path, info.mode))
  end
  cache_handle = d
  return d
end

-- A large model's two halves (gen/cgen.lua: HD_PART) compiled at once in
-- the private build directory tmp of the cache, then linked there: the
-- cc of a 200-DOF model takes half the wall time.  Returns the status
-- and the compiler's output (the halves' messages go to standard error).
local function compile_parts(cc, cache, tmp)
  local objs, pids = {}, {}
  for part = 1, 2 do
    objs[part] = cache:path(string.format("%s/model.%d.o", tmp, part))
    local argv = { cc, "-c", "-DHD_PART=" .. part }
    for _, f in ipairs(CFLAGS) do if f ~= "-shared" then argv[#argv + 1] = f end end
    for _, a in ipairs({ "-o", objs[part], cache:path(tmp .. "/model.c") }) do argv[#argv + 1] = a end
    local pid, err = sys.start(argv)
    if not pid then
      for _, p in ipairs(pids) do sys.wait(p) end
      return -1, err
    end
    pids[part] = pid
  end
  local status = 0
  for _, p in ipairs(pids) do
    local st = sys.wait(p)
    if st ~= 0 and status == 0 then status = st end
  end
  if status ~= 0 then return status, "(the compiler's messages are above)" end
  return sys.spawn({ cc, "-shared", "-o", cache:path(tmp .. "/model.so"), objs[1], objs[2], "-lm" }, { capture = true })
end

-- Generate and compile a model in a private build directory of the
-- cache (a fresh name, mode 0700), then record its digest and move the
-- library into place by rename.
local function compile(model, hash, cache, so)
  local tmp, terr = cache:mktemp(".build-")
  if not tmp then error("the model cache: cannot create a private build directory: " .. tostring(terr), 0) end
  local function clean() cache:rmtemp(tmp) end
  local ok, err = pcall(function()
    local text = models.gen(model).cgen.generate(model, { standalone = true, header = host.embedded("header:model.h"), hash = hash })
    cache:write(tmp .. "/model.c", text)
    local status, out
    if text:find("\n#define HD_PARTS 2\n", 1, true) then
      status, out = compile_parts(compiler(), cache, tmp)
    else
      local argv = { compiler() }
      for _, f in ipairs(CFLAGS) do argv[#argv + 1] = f end
      for _, a in ipairs({ "-o", cache:path(tmp .. "/model.so"), cache:path(tmp .. "/model.c"), "-lm" }) do argv[#argv + 1] = a end
      status, out = sys.spawn(argv, { capture = true })
    end
    out = out or ""
    if status == -1 then
      error(string.format("model %s: compiling it needs a C compiler: %s (apt-get install -y gcc, or set CC)", model.file, out), 0)
    end
    if status ~= 0 then
      error(string.format("model %s: the C compiler failed (exit %d) on the generated code%s", model.file, status,
        out ~= "" and (":\n" .. out:sub(1, 2000)) or ""), 0)
    end
    local digest, derr = sim.file_digest(cache, tmp .. "/model.so")
    if not digest then error("the model cache: " .. derr, 0) end
    local moved, merr = cache:rename(tmp .. "/model.so", so)
    if not moved then error("cannot write the model cache: " .. tostring(merr), 0) end
    cache:write((so:gsub("%.so$", ".sum")), digest .. "\n")
  end)
  clean()
  if not ok then error(err, 0) end
end

-- Load a cached .so if it is what was recorded; nil, why otherwise.
local function try_load(cache, so, hash)
  local info = cache:stat(so)
  if not info then return nil end
  local sum = cache:read((so:gsub("%.so$", ".sum")), 100)
  if not sum then return nil, "no recorded digest" end
  local h, err = sim.load_shared(cache, so, (sum:gsub("%s+$", "")))
  if not h then return nil, err end
  if h:info().hash ~= hash then return nil, "another model's code" end
  return h
end

-- The generated-code handle of a model.
function M.generated(model)
  local hash = M.model_hash(model)
  if model.builtin then
    local h = sim.builtin(model.builtin)
    if h and h:info().hash == hash then return h end
  end
  local cache = M.cache_dir()
  local so = string.format("%s-%s.so", (tostring(model.name):gsub("[^%w_]", "_"):sub(1, 64)), M.cache_key(model))
  local h = try_load(cache, so, hash)
  if h then return h end
  -- stale, corrupt, foreign or missing: rebuild
  cache:remove(so)
  cache:remove((so:gsub("%.so$", ".sum")))
  compile(model, hash, cache, so)
  local why
  h, why = try_load(cache, so, hash)
  if not h then error("model " .. model.file .. ": the compiled model in the cache does not load: " .. tostring(why), 0) end
  return h
end

-- True when an element's law is linear at these parameter values.
local function linear_at(el, values)
  if el.law.kind == "linear" then return true end
  if el.law.kind == "bilinear" then return el.law.beta:eval(values) == 1 end
  return false
end

-- The terms of a kinematic output (a point along an axis, a motion, a
-- coordinate; its velocity and acceleration have the same ones) over the
-- coordinates and the road inputs: two lists of {index, coefficient
-- expression}, in the form's order.  The one extraction the output maps
-- and the channels' acceleration coefficients (hd.cases) share.
function M.output_terms(model, out)
  local f = models.gen(model).derive.output_form(model, out)
  local coords, inputs = {}, {}
  for _, name in ipairs(f.order) do
    local i, j = model.coord_pos[name], model.input_pos[name]
    if i then coords[#coords + 1] = { i, f.c[name] }
    elseif j then inputs[#inputs + 1] = { j, f.c[name] } end
  end
  return coords, inputs
end

-- Numeric output maps (o x n and o x m) of the model's outputs.
function M.output_maps(model, values)
  local n, m = #model.coords, #model.inputs
  local maps = { Oq = {}, Ov = {}, Oa = {}, Ou = {}, Oud = {} }
  local function zero(rows, cols) local t = {} for i = 1, rows * cols do t[i] = 0.0 end return t end
  local o = #model.outputs
  for k, v in pairs({ Oq = n, Ov = n, Oa = n, Ou = m, Oud = m }) do maps[k] = zero(o, v) end
  local idx = {}
  for i, c in ipairs(model.coords) do idx[c.name] = i end
  local function put(map, k, i, cols, x) maps[map][(k - 1) * cols + i] = maps[map][(k - 1) * cols + i] + x end
  for k, out in ipairs(model.outputs) do
    if out.elements then
      error("the matrix engine is linear: output " .. out.name .. " is the load of several elements", 0)
    elseif out.kind == "deflection" or out.kind == "force" then
      local el
      for _, e in ipairs(model.elements) do if e.name == out.target then el = e end end
      if out.kind == "force" and not linear_at(el, values) then
        error("the matrix engine is linear: output " .. out.name .. " needs a non-linear force", 0)
      end
      local scale = out.kind == "force" and el.coef:eval(values) or 1.0
      local rate = out.kind == "force" and el.kind == "damper"
      for i = 1, n do put(rate and "Ov" or "Oq", k, i, n, scale * el.J[i]:eval(values)) end
      for j = 1, m do put(rate and "Oud" or "Ou", k, j, m, scale * el.Ju[j]:eval(values)) end
    else
      -- a linear form over the coordinates (and inputs, for positions and
      -- velocities of motions that include them)
      local map = out.kind == "accel" and "Oa" or (out.kind == "velocity" and "Ov" or "Oq")
      local umap = out.kind == "velocity" and "Oud" or "Ou"
      local coords, inputs = M.output_terms(model, out)
      for _, t in ipairs(coords) do put(map, k, t[1], n, t[2]:eval(values)) end
      for _, t in ipairs(inputs) do
        local x = t[2]:eval(values)
        if x ~= 0 then put(umap, k, t[1], m, x) end
      end
    end
  end
  return maps
end

local function flatten(A)
  local out = {}
  for _, row in ipairs(A) do for _, x in ipairs(row) do out[#out + 1] = x end end
  return out
end

M.linear_at = linear_at

-- The matrix-engine handle of a model at parameter values.
function M.matrix(model, values)
  for _, el in ipairs(model.elements) do
    if not linear_at(el, values) then
      if el.kind == "drive" then
        error(string.format("--engine matrix is linear: %s is a longitudinal force (slope times tyre load)", el.name), 0)
      end
      if el.law.kind == "contact" then
        error(string.format("--engine matrix is linear: element %s has a contact law", el.name), 0)
      end
      error(string.format("--engine matrix is linear: element %s has a bilinear law with %s = %g",
        el.name, el.law.beta:tostring(), el.law.beta:eval(values)), 0)
    end
  end
  local maps = M.output_maps(model, values)
  local derive = models.gen(model).derive
  local ix, iy = {}, {}
  for j, r in ipairs(model.inputs) do ix[j] = r.x:eval(values); iy[j] = r.y:eval(values) end
  local names = function(list, f) local t = {} for i, x in ipairs(list) do t[i] = f(x) end return t end
  local spec = {
    name = model.name .. "/matrix", n = #model.coords, m = #model.inputs, o = #model.outputs,
    M = flatten(derive.numeric(model.M, values)), C = flatten(derive.numeric(model.C, values)),
    K = flatten(derive.numeric(model.K, values)), Bk = flatten(derive.numeric(model.Bk, values)),
    Bc = flatten(derive.numeric(model.Bc, values)),
    Oq = maps.Oq, Ov = maps.Ov, Oa = maps.Oa, Ou = maps.Ou, Oud = maps.Oud, input_x = ix, input_y = iy,
    dof_names = names(model.coords, function(c) return c.name end),
    input_names = names(model.inputs, function(r) return r.name end),
    output_names = names(model.outputs, function(o) return o.name end),
    output_units = names(model.outputs, function(o) return o.unit end),
  }
  local h, err = sim.matrix_model(spec)
  if not h then error(err, 0) end
  return h
end

-- Parameter vector of a model in descriptor order.
function M.param_vector(model, values)
  local p = {}
  for i, par in ipairs(model.params) do p[i] = values[par.name] end
  return p
end

return M
