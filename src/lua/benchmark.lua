-- src/lua/benchmark.lua (hd.benchmark): `humpdyn bench`.
--
-- Every figure is measured side by side in one run and printed as
-- "name value min=... max=..." (value: the median of the repetitions).
--   rhs_ns_generated, rhs_ns_matrix, rhs_ns_handwritten, rhs_speedup
--       ns per right-hand-side call of the thesis 8-DOF model over the same
--       1024 states: generated code, the matrix engine, and Appendix B
--       transcribed by hand (src/handwritten.c, same compiler flags);
--       speedup = handwritten / generated.
--   sim_ms_generated, sim_ms_handwritten, sim_speedup, sim_err_*
--       one thesis case (10 humps, h = 0.10 m, gap 2 S_cr, R = 0.381 m,
--       20 km/h, 2 s): humpdyn (generated model, breakpoint restarts, dense
--       output) against the hand-written RHS in a plain
--       gsl_odeiv2_driver_apply loop over the 1002 output times, each at the
--       loosest tolerance whose error against a tight reference (rk8pd, rtol
--       1e-12, a step at every sample) is at most humpdyn's at its defaults.
--   gen_ms_8dof, gen_ms_chain10, gen_ms_chain50, gen_ms_chain200
--       generating a model: load, derive, emit C.
--   gen_ms_3d48, gen_ms_3d200, rhs_flops_per_element_3d48, ..._3d200
--       the same for trains of 3-D units (bodies with six coordinates,
--       point masses with three, two constraints eliminated per unit,
--       directional, rotational and combined elements: units_source()), and
--       the floating-point operations of their right-hand side per element
--       (equal at both sizes: the cost is linear in the elements).
--   input_ms_envelope, input_ms_tandem, input_ms_footprint,
--   tandem_cost_ratio, footprint_cost_ratio, tandem_build_ms, footprint_build_ms
--       the enveloping tyre inputs' cost per case against the rigid
--       envelope's: the thesis car over the thesis train (10 humps,
--       0.10 m, 2 S_cr, R = 0.381 m) for the whole passage at 10, 20, 40
--       and 80 km/h, each case's own CPU time (prepare, integrate,
--       evaluate) summed over the speeds, interleaved; the ratios per
--       repetition (the goal: at most 2).  The profiles are built once
--       per road, not per case: their build times are their own figures.
--   sweep_cases_per_s
--       thesis cases per second of wall time on all cores (100 speeds).

local bench = require "hd.bench"
local sim = require "hd.sim"
local host = require "hd.host"
local sys = require "hd.os"
local models = require "hd.models"
local cases = require "hd.cases"
local runtime = require "hd.runtime"
local road = require "hd.road"
local dsl = require "gen.dsl"
local derive = require "gen.derive"
local cgen = require "gen.cgen"

local M = {}

local function stats(list)
  table.sort(list)
  return list[(#list + 1) // 2], list[1], list[#list]
end

local function report(name, list, fmt)
  local med, lo, hi = stats(list)
  fmt = fmt or "%.4g"
  io.write(string.format("%s " .. fmt .. " min=" .. fmt .. " max=" .. fmt .. "\n", name, med, lo, hi))
  io.flush()
  return med
end

-- Source text of a chain of n masses: mass 1 on the road, each next one on
-- the previous, every spring, damper and mass with its own parameter.
function M.chain_source(n)
  local lines = { string.format('model { name = "chain%d", title = "a chain of %d masses" }', n, n),
                  'road { "y", x = 0 }', "local m, k, c = {}, {}, {}" }
  for i = 1, n do
    lines[#lines + 1] = string.format('m[%d] = param("m%d", %g, "kg", "mass %d")', i, i, 10 + i % 7, i)
    lines[#lines + 1] = string.format('k[%d] = param("k%d", %g, "N/m", "spring %d")', i, i, 1e4 * (1 + i % 3), i)
    lines[#lines + 1] = string.format('c[%d] = param("c%d", %g, "N*s/m", "damper %d")', i, i, 50 + i % 5, i)
    lines[#lines + 1] = string.format('mass { "z%d", m = m[%d] }', i, i)
    local below = i == 1 and "y" or ("z" .. (i - 1))
    lines[#lines + 1] = string.format('spring { "s%d", "z%d", "%s", k = k[%d] }', i, i, below, i)
    lines[#lines + 1] = string.format('damper { "d%d", "z%d", "%s", c = c[%d] }', i, i, below, i)
  end
  lines[#lines + 1] = string.format('output { "a_top", accel = "z%d" }', n)
  return table.concat(lines, "\n") .. "\n"
end

-- Source text of a train of n 3-D units, 8 coordinates each: a body with
-- all six small-motion coordinates (and a product of inertia Ixz), a point
-- mass with three translations joined to it by a joint along x and y (so
-- two constraints per unit are eliminated), a wheel mass under it on the
-- road; corner springs and dampers in x, y and z, an anti-roll element on
-- two corner deflections, and springs (along x and z, and about x) to the
-- next unit.  The constraints are local, so the right-hand side stays
-- sparse: its cost grows with the elements.
function M.units_source(n)
  local L = { string.format('model { name = "units%d", title = "a train of %d 3-D units (%d DOF)" }', n, n, 8 * n),
              'local p = params { { "m", 300, "kg", "body" }, { "I", 60, "kg*m^2", "inertia" }, { "k", 2e4, "N/m", "k" },',
              '  { "c", 500, "N*s/m", "c" }, { "kt", 2e5, "N/m", "tyre" }, { "ms", 20, "kg", "mass" }, { "kr", 1e4, "N*m/rad", "kr" } }' }
  for i = 1, n do
    local u = "U" .. i
    L[#L + 1] = string.format('local b%d = body { "%s", surge = "x_%s", sway = "y_%s", heave = "z_%s", roll = "r_%s", pitch = "p_%s", yaw = "w_%s",', i, u, u, u, u, u, u, u)
    L[#L + 1] = string.format('  m = p.m, Ixx = p.I, Iyy = 2 * p.I, Izz = 2 * p.I, Ixz = 5, at = { %d, 0, 0 } }', -3 * (i - 1))
    for _, cn in ipairs({ { "FL", 1, 0.5 }, { "FR", 1, -0.5 }, { "RL", -1, 0.5 }, { "RR", -1, -0.5 } }) do
      local pt = u .. cn[1]
      L[#L + 1] = string.format('b%d:point("%s", %g, %g, 0.2)', i, pt, cn[2], cn[3])
      for _, ax in ipairs({ "x", "y", "z" }) do
        L[#L + 1] = string.format('spring { "k%s_%s", "%s", "ground", k = p.k, along = "%s" }', ax, pt, pt, ax)
      end
      L[#L + 1] = string.format('damper { "c_%s", "%s", "ground", c = p.c }', pt, pt)
    end
    L[#L + 1] = string.format('spring { "arb_%s", on = deflection "kz_%sFL" - deflection "kz_%sFR", k = p.kr, unit = "m" }', u, u, u)
    L[#L + 1] = string.format('mass { "S%s", x = "sx_%s", y = "sy_%s", z = "sz_%s", m = p.ms }', u, u, u, u)
    L[#L + 1] = string.format('b%d:point("%sS", 0.3, 0, 0.5)', i, u)
    L[#L + 1] = string.format('spring { "seat_%s", "%sS", "S%s", k = p.k }', u, u, u)
    L[#L + 1] = string.format('damper { "seat_c_%s", "%sS", "S%s", c = p.c }', u, u, u)
    L[#L + 1] = string.format('joint { "j_%s", "%sS", "S%s", along = "xy" }', u, u, u)
    L[#L + 1] = string.format('wheel { "%sW", on = b%d, x = 0, m = p.ms, k = p.k, c = p.c, kt = p.kt }', u, i)
    if i > 1 then
      local v = "U" .. (i - 1)
      L[#L + 1] = string.format('b%d:point("%sH", 1.5, 0, 0)', i, u)
      L[#L + 1] = string.format('b%d:point("%sT", -1.5, 0, 0)', i - 1, v)
      L[#L + 1] = string.format('spring { "cx_%s", "%sT", "%sH", k = p.k, along = "x" }', u, v, u)
      L[#L + 1] = string.format('spring { "cz_%s", "%sT", "%sH", k = p.k }', u, v, u)
      L[#L + 1] = string.format('spring { "cr_%s", b%d, b%d, k = p.kr, about = "x" }', u, i - 1, i)
    end
  end
  L[#L + 1] = string.format('output { "a_driver", accel = "SU1", role = "driver" }')
  return table.concat(L, "\n") .. "\n"
end

local function gen_ms(source, display, reps)
  local times, m, ctx = {}, nil, nil
  for _ = 1, reps do
    local t0 = bench.cpu()
    m = dsl.load_string(source, display, { resolve = models.resolver(true) })
    derive.derive(m)
    ctx = select(2, cgen.generate(m, { hash = "bench" }))
    times[#times + 1] = (bench.cpu() - t0) * 1000
  end
  return times, m, ctx
end

local THESIS_ROAD = "circular{n=10, height=0.10, gap_ratio=2, tire_radius=0.381}"

-- relative max-norm error of two series against a reference
local function series_error(a, ref)
  local emax, rmax = 0, 0
  for k = 1, #ref do
    emax = math.max(emax, math.abs(a[k] - ref[k]))
    rmax = math.max(rmax, math.abs(ref[k]))
  end
  return emax / rmax
end

function M.run(opts)
  local reps = opts.reps or 7
  local m8 = models.load("full_car_8dof")
  local values = derive.values(m8)
  local g = runtime.generated(m8)
  local mx = runtime.matrix(m8, values)
  local p = runtime.param_vector(m8, values)
  local calls = opts.calls or 2000000

  -- right-hand side, interleaved so that noise hits all three alike
  local tg, tm, th, sp = {}, {}, {}, {}
  bench.rhs_ns(g, p, calls // 10)
  for _ = 1, reps do
    local a = bench.rhs_ns(g, p, calls)
    local b = bench.rhs_ns(mx, nil, calls)
    local c = bench.handwritten_rhs_ns(calls)
    tg[#tg + 1], tm[#tm + 1], th[#th + 1], sp[#sp + 1] = a, b, c, c / a
  end
  report("rhs_ns_generated", tg)
  report("rhs_ns_matrix", tm)
  report("rhs_ns_handwritten", th)
  report("rhs_speedup", sp, "%.3f")

  -- one thesis case
  local desc = road.parse(THESIS_ROAD)
  local croad = road.build(desc, "thesis")
  local v = 20 / 3.6
  local TH = sim.thesis -- the thesis's window: t_end, n_samples
  local function humpdyn_case(solver)
    local r = sim.run { model = g, threads = 1, solver = solver,
      cases = { { road = croad, params = p, speed = v, t_end = TH.t_end, n_samples = TH.n_samples, series = true } } }
    local s = r[1].series
    local ad, ab = {}, {}
    local iD, iB = cases.output_index(m8, "a_driver"), cases.output_index(m8, "a_body")
    for k = 1, #s.t do ad[k] = s.out[k][iD]; ab[k] = s.out[k][iB] end
    return ad, ab, r[1]
  end
  local refD, refB = humpdyn_case({ stepper = "rk8pd", rtol = 1e-12, atol = 1e-14, dense = 0 })
  local ad, ab, res = humpdyn_case({})
  local err_hd = math.max(series_error(ad, refD), series_error(ab, refB))
  local chosen, err_hw
  for _, rt in ipairs({ 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 3e-10, 1e-10 }) do
    local r = bench.handwritten_case(croad, v, TH.t_end, TH.n_samples, "rkf45", rt, rt * 1e-3)
    local e = math.max(series_error(r.a_driver, refD), series_error(r.a_body, refB))
    chosen, err_hw = rt, e
    if e <= err_hd then break end
  end
  local sg, sh, ss = {}, {}, {}
  local hw_rhs
  local timed = { { road = croad, params = p, speed = v, t_end = TH.t_end, n_samples = TH.n_samples,
                    metrics = { cases.output_index(m8, "a_driver"), cases.output_index(m8, "a_body") } } }
  for _ = 1, reps * 3 do
    -- the case's own CPU time, measured in C: prepare, integrate, evaluate
    local a = sim.run({ model = g, threads = 1, cases = timed })[1].cpu_s * 1000
    local r = bench.handwritten_case(croad, v, TH.t_end, TH.n_samples, "rkf45", chosen, chosen * 1e-3)
    hw_rhs = r.n_rhs
    local b = r.cpu_s * 1000
    sg[#sg + 1], sh[#sh + 1], ss[#ss + 1] = a, b, b / a
  end
  report("sim_ms_generated", sg)
  report("sim_ms_handwritten", sh)
  report("sim_speedup", ss, "%.3f")
  io.write(string.format("sim_err_generated %.3g\n", err_hd))
  io.write(string.format("sim_err_handwritten %.3g\n", err_hw))
  io.write(string.format("sim_rhs_generated %d\n", res.n_rhs + res.n_accel))
  io.write(string.format("sim_rhs_handwritten %d\n", hw_rhs))
  io.write(string.format("sim_rtol_handwritten %.3g\n", chosen))

  -- generator
  report("gen_ms_8dof", (gen_ms(host.embedded("model:full_car_8dof"), "models/full_car_8dof.lua", reps)))
  for _, n in ipairs({ 10, 50, 200 }) do
    report("gen_ms_chain" .. n, (gen_ms(M.chain_source(n), "chain" .. n .. ".lua", n >= 200 and 3 or reps)))
  end
  for _, units in ipairs({ 6, 25 }) do
    local times, m, ctx = gen_ms(M.units_source(units), "units" .. units .. ".lua", units >= 25 and 3 or reps)
    local dof = #m.coords
    report("gen_ms_3d" .. dof, times)
    io.write(string.format("rhs_flops_per_element_3d%d %.3g (%d flops, %d elements, %d constraints eliminated)\n", dof,
      ctx.flops_rhs / #m.elements, ctx.flops_rhs, #m.elements, #m.all_coords - dof))
  end

  -- the enveloping inputs per case against the rigid envelope
  do
    local tyre = require("hd.tyre").resolve { radius = 0.381 }
    local d = road.parse(THESIS_ROAD)
    local built, build_ms = {}, {}
    for _, inp in ipairs({ "envelope", "tandem", "footprint" }) do
      local t0 = bench.cpu()
      built[inp] = road.build(d, inp, { tyre = tyre })
      build_ms[inp] = (bench.cpu() - t0) * 1000
    end
    local list = {}
    for _, kmh in ipairs({ 10, 20, 40, 80 }) do
      list[#list + 1] = cases.case { model = m8, values = values, params = p, road = built.envelope, speed_kmh = kmh,
                                     window = "passage", rate = 1000, settle = 2.0, units = "si", outputs = { "a_driver" } }
    end
    local function per_case(croad)
      local cs = {}
      for i, c in ipairs(list) do
        local v2 = c.speed
        local T, n = cases.window({ window = "passage", settle = 2.0, rate = 1000, model = m8, values = values }, croad, v2)
        cs[i] = { road = croad, params = p, speed = v2, t_end = T, n_samples = n, metrics = c.metrics }
      end
      return cs
    end
    local runs = { envelope = per_case(built.envelope), tandem = per_case(built.tandem), footprint = per_case(built.footprint) }
    local te, tt, tf, rt, rf = {}, {}, {}, {}, {}
    for _ = 1, reps do
      local function total(cs)
        local sum = 0
        for _, r in ipairs(sim.run { model = g, threads = 1, cases = cs }) do sum = sum + r.cpu_s end
        return sum * 1000
      end
      local a, b, c = total(runs.envelope), total(runs.tandem), total(runs.footprint)
      te[#te + 1], tt[#tt + 1], tf[#tf + 1], rt[#rt + 1], rf[#rf + 1] = a, b, c, b / a, c / a
    end
    report("input_ms_envelope", te)
    report("input_ms_tandem", tt)
    report("input_ms_footprint", tf)
    report("tandem_cost_ratio", rt, "%.3f")
    report("footprint_cost_ratio", rf, "%.3f")
    io.write(string.format("tandem_build_ms %.4g (%d pieces; the rigid envelope's closed form %.3g ms, %d pieces)\n",
      build_ms.tandem, built.tandem:count(), build_ms.envelope, built.envelope:count()))
    io.write(string.format("footprint_build_ms %.4g (%d pieces)\n", build_ms.footprint, built.footprint:count()))
  end

  -- throughput
  local spec = cases.from_args({ "--road", THESIS_ROAD }, m8)
  local speeds = {}
  for k = 1, 100 do speeds[k] = k end
  local tp = {}
  for _ = 1, 3 do
    local w0 = sys.clock()
    cases.run(spec, speeds, { metrics = { "a_driver", "a_body" } })
    tp[#tp + 1] = #speeds / (sys.clock() - w0)
  end
  report("sweep_cases_per_s", tp, "%.0f")
  -- the whole thesis reproduction (every case, CSV, figure and the
  -- report), when run from the source tree; opts.study_runs times
  local study_path = "studies/thesis/all.lua"
  if opts.study_runs > 0 and sys.exists(study_path) then
    local out = string.format("%s/humpdyn-bench-%d", os.getenv("TMPDIR") or "/tmp", sys.pid())
    local rates, n = {}, 0
    for _ = 1, opts.study_runs do
      local ctx = require("hd.study").run(study_path, { out = out, note = function() end })
      n = ctx.cases_run
      rates[#rates + 1] = ctx.cases_run / ctx.wall_s
      sys.spawn({ "rm", "-rf", out })
    end
    report("study_cases_per_s", rates, "%.0f")
    io.write(string.format("study_cases %d\n", n))
  else
    io.write("study_cases_per_s skipped (run from the source tree: studies/thesis/all.lua)\n")
  end
  io.write(string.format("threads %d\n", spec.threads))
  return 0
end

return M
