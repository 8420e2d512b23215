-- src/lua/runtime.lua (hd.runtime): a runnable handle for a derived model.
--
-- generated engine: the compiled-in code of an in-tree model when its hash
-- matches (same model source, same generator); otherwise the model is
-- generated and compiled with the system cc into a cache keyed by that
-- hash ($XDG_CACHE_HOME/humpdyn, else ~/.cache/humpdyn) and loaded with
-- dlopen.  A cache entry that does not load or carries another hash is
-- rebuilt, never trusted; compilers write to temporary names and rename,
-- so concurrent runs cannot corrupt each other.
-- matrix engine: built from the numeric M, C, K, Bk, Bc at the case's
-- parameter values (linear laws only), no compiler needed.

local host = require "hd.host"
local sys = require "hd.os"
local sim = require "hd.sim"
local derive = require "gen.derive"

local M = {}

local CFLAGS = { "-std=c11", "-O2", "-fPIC", "-shared", "-Wall", "-Wextra", "-Werror" }

-- Fingerprint of the generator: every gen.* module's source.
local fingerprint
local function generator_fingerprint()
  if fingerprint then return fingerprint end
  local parts = {}
  local dir = host.gen_dir()
  for _, name in ipairs(host.embedded_names("gen.")) do
    local text
    if dir then
      local f = io.open(dir .. "/" .. name:sub(5) .. ".lua", "rb")
      if f then text = f:read("a"); f:close() end
    end
    text = text or host.embedded(name)
    parts[#parts + 1] = name .. "\0" .. text
  end
  table.sort(parts)
  fingerprint = host.hash(table.concat(parts, "\0"))
  return fingerprint
end

-- Hash of a model's generated code: its source, the generator, the ABI.
function M.model_hash(model)
  return host.hash(table.concat({ model.source_text, generator_fingerprint(),
    tostring(host.model_abi), table.concat(CFLAGS, " ") }, "\0"))
end

function M.cache_dir()
  local base = os.getenv("XDG_CACHE_HOME")
  if not base or base == "" then
    local home = os.getenv("HOME")
    if not home or home == "" then error("cannot find a cache directory: set XDG_CACHE_HOME or HOME", 0) end
    base = home .. "/.cache"
  end
  return base .. "/humpdyn"
end

-- A large model's two halves (gen/cgen.lua: HD_PART) compiled at once,
-- then linked: the cc of a 200-DOF model takes half the wall time.
local function compile_parts(cc, src, out)
  local objs, pids = {}, {}
  for part = 1, 2 do
    objs[part] = string.format("%s.%d.o", out, part)
    local argv = { cc, "-c", "-DHD_PART=" .. part }
    for _, f in ipairs(CFLAGS) do if f ~= "-shared" then argv[#argv + 1] = f end end
    for _, a in ipairs({ "-o", objs[part], src }) do argv[#argv + 1] = a end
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
  if status == 0 then
    status = sys.spawn({ cc, "-shared", "-o", out, objs[1], objs[2], "-lm" })
  end
  for _, o in ipairs(objs) do os.remove(o) end
  return status
end

local function compile(model, hash, so)
  local dir = so:match("^(.*)/[^/]+$")
  sys.mkdir_p(dir)
  local tmp = string.format("%s.tmp.%d", so, sys.pid())
  local src = tmp .. ".c"
  local cgen = require "gen.cgen"
  local text = cgen.generate(model, { standalone = true, header = host.embedded("header:model.h"), hash = hash })
  sys.write_atomic(src, text)
  local cc = os.getenv("CC")
  if not cc or cc == "" then cc = "cc" end
  local status, err
  if text:find("\n#define HD_PARTS 2\n", 1, true) then
    status, err = compile_parts(cc, src, tmp)
  else
    local argv = { cc }
    for _, f in ipairs(CFLAGS) do argv[#argv + 1] = f end
    for _, a in ipairs({ "-o", tmp, src, "-lm" }) do argv[#argv + 1] = a end
    status, err = sys.spawn(argv)
  end
  os.remove(src)
  if status ~= 0 then
    os.remove(tmp)
    if status == -1 then
      error(string.format("model %s: compiling it needs a C compiler: %s (apt-get install -y gcc, or set CC)", model.file, err), 0)
    end
    error(string.format("model %s: the C compiler failed (exit %d) on the generated code", model.file, status), 0)
  end
  local ok, rerr = os.rename(tmp, so)
  if not ok then
    os.remove(tmp)
    error("cannot write the model cache: " .. tostring(rerr), 0)
  end
end

-- Load a cached .so if it is what we expect; nil otherwise.
local function try_load(so, hash)
  if not sys.exists(so) then return nil end
  local h = sim.load_shared(so)
  if h and h:info().hash == hash then return h end
  return nil
end

-- The generated-code handle of a model.
function M.generated(model)
  local hash = M.model_hash(model)
  if model.builtin then
    local h = sim.builtin(model.builtin)
    if h and h:info().hash == hash then return h end
  end
  local so = string.format("%s/%s-%s.so", M.cache_dir(), model.name, hash)
  local h = try_load(so, hash)
  if h then return h end
  os.remove(so) -- stale or corrupt: rebuild
  compile(model, hash, so)
  h = try_load(so, hash)
  if not h then error("model " .. model.file .. ": the compiled model in the cache does not load", 0) end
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
  local f = derive.output_form(model, out)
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
