-- tests/lua/test_cgen.lua: generated C against the matrix engine (1000
-- random states and inputs per model, relative 1e-12), the exact second
-- derivative of the state against the Jacobian, emitter golden fragments,
-- and the user-model cache (generate, compile, dlopen, rebuild when stale).
local T = require "testlib"
local sim = require "hd.sim"
local models = require "hd.models"
local runtime = require "hd.runtime"
local derive = require "gen.derive"
local cgen = require "gen.cgen"
local sys = require "hd.os"

math.randomseed(2024)
local function rnd(a, b) return a + (b - a) * math.random() end

-- use a private cache
local cache = os.tmpname()
os.remove(cache)
assert(sys.dir(cache, true))
local real_getenv = os.getenv
os.getenv = function(k) if k == "XDG_CACHE_HOME" then return cache end return real_getenv(k) end

local function compare_engines(name, overrides, trials)
  local m = type(name) == "table" and name or models.load(name)
  name = m.name
  local values = derive.values(m, overrides)
  -- the matrix engine is linear: compare with bilinear ratios at 1
  local lin = {}
  for k, v in pairs(values) do lin[k] = v end
  for _, el in ipairs(m.elements) do
    if el.law.kind == "bilinear" then
      for s in pairs(el.law.beta:symbols()) do lin[s] = 1 end
    end
  end
  local g = runtime.generated(m)
  local mx = runtime.matrix(m, lin)
  local p = runtime.param_vector(m, lin)
  local n, ni = 2 * #m.coords, #m.inputs
  local worst, worst_out, worst_jac, worst_xdd = 0, 0, 0, 0
  for _ = 1, trials do
    local x, u, ud, udd = {}, {}, {}, {}
    for i = 1, n / 2 do x[i] = rnd(-0.1, 0.1) end
    for i = n / 2 + 1, n do x[i] = rnd(-2, 2) end
    for j = 1, ni do u[j] = rnd(0, 0.1); ud[j] = rnd(-1, 1); udd[j] = rnd(-20, 20) end
    local f1, y1, J1, ft1, a1 = sim.eval(g, p, x, u, ud, udd)
    local f2, y2, J2, ft2, a2 = sim.eval(mx, nil, x, u, ud, udd)
    local function rel(a, b) return math.abs(a - b) / math.max(1, math.abs(b)) end
    for i = 1, n do
      worst = math.max(worst, rel(f1[i], f2[i]))
      worst_xdd = math.max(worst_xdd, rel(a1[i], a2[i]))
      worst_jac = math.max(worst_jac, rel(ft1[i], ft2[i]))
      for j = 1, n do worst_jac = math.max(worst_jac, rel(J1[i][j], J2[i][j])) end
    end
    for k = 1, #m.outputs do worst_out = math.max(worst_out, rel(y1[k], y2[k])) end
  end
  T.ok(worst < 1e-12, string.format("%s: generated RHS = matrix engine at %d random states (%.2g)", name, trials, worst))
  T.ok(worst_out < 1e-12, string.format("%s: generated outputs = matrix engine (%.2g)", name, worst_out))
  T.ok(worst_jac < 1e-12, string.format("%s: generated Jacobian and df/dt = matrix engine (%.2g)", name, worst_jac))
  T.ok(worst_xdd < 1e-10, string.format("%s: exact second derivative of the state = matrix engine (%.2g)", name, worst_xdd))
end

-- (models with contact laws or clearance stops are not linear anywhere the
-- matrix engine could follow them: their generated code is checked against
-- differences below, and tests/lua/test_vocab.lua checks it where the
-- stops are open)
local function has_switch(m)
  for _, el in ipairs(m.elements) do
    if el.law.kind == "contact" or #el.law.stops > 0 then return true end
  end
  return false
end
for _, name in ipairs(models.builtin_names()) do
  if not has_switch(models.load(name)) then compare_engines(name, nil, 1000) end
end
compare_engines("tests/models/lumped_car.lua", nil, 1000)

-- the user model went through the cache: a .so keyed by its hash
local lm = models.load("tests/models/lumped_car.lua")
local so = string.format("%s/humpdyn/%s-%s.so", cache, lm.name, runtime.cache_key(lm))
T.ok(sys.exists(so), "a user model is compiled into the cache under its key")
T.ok(sys.exists((so:gsub("%.so$", ".sum"))), "with the digest recorded when it was compiled")
-- (a corrupt or stale cache entry is rebuilt: tests/cli/test_cache.sh,
-- in separate processes, since a loaded .so must never be rewritten)
local h = runtime.generated(lm)
-- a model whose mass matrix is not diagonal is inverted per case
local text = lm.gen.cgen.generate(lm, { hash = "x" })
T.ok(text:find("spd_inverse", 1, true) ~= nil, "a coupled mass matrix block is inverted by Cholesky in precompute")
local blocks = 0
for _ in text:gmatch("mass matrix block %(") do blocks = blocks + 1 end
T.ok(blocks >= 1, "the coupled block is named in the generated code")

-- non-linear laws: the generated second derivative of the state against
-- J f + df/dt, for the bilinear test model (beta = 2 in rebound) and the
-- thesis car with contact tyres, the car with bump and rebound stops
for _, mm in ipairs({ lm, models.load("full_car_8dof_liftoff"), models.load("full_car_arb_stops") }) do
  local h = runtime.generated(mm)
  local p = runtime.param_vector(mm, models.gen(mm).derive.values(mm))
  local n = 2 * #mm.coords
  local worst = 0
  for _ = 1, 50 do
    local x, u, ud, udd = {}, {}, {}, {}
    for i = 1, n / 2 do x[i] = rnd(-0.05, 0.05) end
    for i = n / 2 + 1, n do x[i] = rnd(-1, 1) end
    for j = 1, #mm.inputs do u[j] = rnd(0, 0.05); ud[j] = rnd(-1, 1); udd[j] = rnd(-10, 10) end
    local f, _, J, ft, a = sim.eval(h, p, x, u, ud, udd)
    -- d/dt f along the trajectory = J f + df/dt
    for i = 1, n do
      local s = ft[i]
      for j = 1, n do s = s + J[i][j] * f[j] end
      worst = math.max(worst, math.abs(s - a[i]) / math.max(1, math.abs(a[i])))
    end
  end
  T.ok(worst < 1e-10, string.format("%s: exact second derivative = J f + df/dt (%.2g)", mm.name, worst))
end

-- golden fragments of the emitter (tests/golden/*.c); with
-- HUMPDYN_UPDATE_GOLDEN=1 (sh tests/run.sh --update-golden lua/test_cgen,
-- or make update-golden) they are written anew: review with git diff
local function golden(name, text)
  local path = "tests/golden/" .. name
  if os.getenv("HUMPDYN_UPDATE_GOLDEN") == "1" then
    require("hd.os").write_file(path, text)
    T.ok(text ~= "", "golden fragment " .. path .. " written anew")
    return
  end
  local g = io.open(path)
  if not g then
    T.ok(false, "golden fragment " .. path .. " exists")
    return
  end
  local want = g:read("a")
  g:close()
  T.ok(text == want, "emitter output matches " .. path, "got:\n" .. text)
end
do
  local q = models.load("quarter_car")
  local code = cgen.generate(q, { hash = "golden" })
  local rhs = code:match("(static void rhs%(.-\n}\n)")
  golden("quarter_car_rhs.c", rhs or "")
  local pre = code:match("(static int precompute%(.-\n}\n)")
  golden("quarter_car_precompute.c", pre or "")
  local m8 = cgen.generate(models.load("full_car_8dof"), { hash = "golden" })
  local acc = m8:match("(  const double a_z_FR = .-\n)  dxdt%[0%]")
  golden("full_car_8dof_accelerations.c", acc or "")
end
-- the writer's indentation helpers
do
  local writer = require "gen.writer"
  local w = writer.new("  ")
  w:push("if (x) {"):line("y = %d;", 1):pop("}")
  T.eq(w:result(), "if (x) {\n  y = 1;\n}\n", "writer: push, line, pop")
end

-- a large model (gen/cgen.lua's LARGE_DOF coordinates or more): its C is
-- compiled in two halves at once, precompute and the Jacobian without
-- optimisation, and writes only the Jacobian's pattern; the same
-- numbers as the matrix engine
do
  local dsl = require "gen.dsl"
  local src = require("hd.benchmark").chain_source(cgen.LARGE_DOF + 5)
  local m = dsl.load_string(src, "chain_large.lua", { resolve = models.resolver(true) })
  derive.derive(m)
  local text, ctx = cgen.generate(m, { hash = "x" })
  T.ok(ctx.large and text:find("#define HD_PARTS 2", 1, true) and text:find('HD_OPTIMIZE("O0") static int precompute', 1, true)
    and not text:find("dfdx[k] = 0.0", 1, true), "a large model's C: two halves, precompute at -O0, no clearing of the Jacobian")
  compare_engines(m, nil, 50)
end

-- a large model's functions in pieces (gen/cgen.lua's PIECE statements
-- each, in the order their roots need them, sharing values through a
-- scratch array) compute the same bits as the plain emission: a chain of
-- LARGE_DOF + 2 masses with bilinear dampers, bump stops and a contact
-- tyre, at random states (right-hand side, outputs, Jacobian, second
-- derivative) and over a hump (the switching functions too)
do
  local dsl = require "gen.dsl"
  local road = require "hd.road"
  local n = cgen.LARGE_DOF + 2
  local L = { string.format('model { name = "chain_nl%d", title = "a chain with non-linear laws" }', n),
    'road { "y", x = 0 }',
    'local p = params { { "m", 20, "kg", "mass" }, { "k", 2e4, "N/m", "stiffness" }, { "c", 300, "N*s/m", "damping" },',
    '  { "beta", 0.5, "1", "rebound ratio" }, { "kb", 1e5, "N/m", "bump stop" } }' }
  for i = 1, n do
    local below = i == 1 and "y" or ("z" .. (i - 1))
    L[#L + 1] = string.format('mass { "z%d", m = p.m }', i)
    L[#L + 1] = string.format('spring { "s%d", "z%d", "%s", k = %s, law = %s }', i, i, below, i == 1 and "10 * p.k" or "p.k",
      i == 1 and "contact()" or "{ linear(), clearance { gap = 0.002, k = p.kb } }")
    L[#L + 1] = string.format('damper { "d%d", "z%d", "%s", c = p.c, law = bilinear { beta = p.beta } }', i, i, below)
  end
  L[#L + 1] = string.format('output { "a_top", accel = "z%d" }', n)
  L[#L + 1] = 'output { "a_1", accel = "z1" }'
  local src = table.concat(L, "\n") .. "\n"
  local saved_large, saved_piece = cgen.LARGE_DOF, cgen.PIECE
  local function build(large_dof, piece, tag)
    cgen.LARGE_DOF, cgen.PIECE = large_dof, piece
    local ok, m, text, h = pcall(function()
      local m = dsl.load_string(src .. "-- " .. tag .. "\n", "chain_nl.lua", { resolve = models.resolver(true) })
      derive.derive(m)
      local text = cgen.generate(m, { hash = "x" })
      return m, text, runtime.generated(m)
    end)
    cgen.LARGE_DOF, cgen.PIECE = saved_large, saved_piece
    if not ok then error(m, 0) end
    return m, text, h
  end
  local m, plain_text, plain = build(math.huge, saved_piece, "plain")
  local _, split_text, split = build(saved_large, 40, "pieces")
  T.ok(not plain_text:find("HD_NOINLINE", 1, true) and select(2, split_text:gsub("HD_NOINLINE void events_", "")) >= 2
    and select(2, split_text:gsub("HD_NOINLINE void rhs_", "")) >= 4,
    "the plain emission is one function each; in pieces, the right-hand side and the switching functions are several")
  local p = runtime.param_vector(m, derive.values(m))
  local N = 2 * n
  local same = true
  for _ = 1, 50 do
    local x, u, ud, udd = {}, {}, {}, {}
    for i = 1, n do x[i] = rnd(-0.01, 0.01) end
    for i = n + 1, N do x[i] = rnd(-1, 1) end
    u[1], ud[1], udd[1] = rnd(0, 0.02), rnd(-1, 1), rnd(-10, 10)
    local a = { sim.eval(plain, p, x, u, ud, udd) }
    local b = { sim.eval(split, p, x, u, ud, udd) }
    for k = 1, 5 do
      local ra, rb = a[k], b[k]
      for i = 1, #ra do
        if type(ra[i]) == "table" then
          for j = 1, #ra[i] do same = same and ra[i][j] == rb[i][j] end
        else
          same = same and ra[i] == rb[i]
        end
      end
    end
  end
  T.ok(same, "pieces = plain emission, bit for bit, at 50 random states (f, outputs, Jacobian, df/dt, second derivative)")
  local rd = road.build(road.parse("circular{n=2, height=0.05, gap=0.5, tire_radius=0.381}"), "thesis")
  local function run(h)
    return sim.run({ model = h, threads = 1, cases = { { road = rd, params = p, speed = 30 / 3.6, t_end = 1.5,
      n_samples = 301, series = true, metrics = { 1, 2 } } } })[1]
  end
  local ra, rb = run(plain), run(split)
  local equal = ra.status == rb.status and #ra.series.t == #rb.series.t
  for k = 1, #ra.series.t do
    equal = equal and ra.series.t[k] == rb.series.t[k]
    for i = 1, #ra.series.out[k] do equal = equal and ra.series.out[k][i] == rb.series.out[k][i] end
  end
  T.ok(equal and ra.n_rhs == rb.n_rhs, string.format("pieces = plain emission over a hump, bit for bit (%d samples, %s right-hand sides)",
    #ra.series.t, tostring(ra.n_rhs)))
end

os.execute("rm -rf '" .. cache .. "'")
return T.done()
