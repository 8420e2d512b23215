-- src/lua/benchmark.lua (hd.benchmark): `humpdyn bench`.
--
-- Every figure is measured side by side in one run, in CPU time of the
-- thread that does the work (the machine may be shared: wall time would
-- count the neighbours' jobs), repetitions interleaved so that noise hits
-- the things compared alike, and printed as "name value min=... max=..."
-- (value: the median of the repetitions).  Ratios are taken per
-- repetition, then their median.  README.md ("Performance") tabulates what
-- each figure measures.
--
--   rhs_ns_generated, rhs_ns_handwritten, rhs_ns_appendix_b, rhs_ns_matrix
--       ns per right-hand-side call of the thesis 8-DOF model over the same
--       1024 states: generated code (the function a case at these
--       parameters runs: at beta = 1 rhs_bilinear_off), the best right-hand side written by
--       hand (src/handwritten.c: constants precomputed, each force once, no
--       division), Appendix B transcribed as printed (a division per
--       equation), the matrix engine; all with the same compiler flags.
--   rhs_speedup           handwritten / generated (the fair one)
--   rhs_speedup_appendix_b  appendix_b / generated (against the printed code)
--   case_us               CPU of one thesis case (10 humps of 0.10 m at 2 S_cr,
--                         R 0.381 m, 20 km/h, the 2 s window): prepare,
--                         integrate, evaluate, as hd_case_run measures it
--   case_vdv_err          the driver's VDV of that case against rk8pd at 1e-12
--   weighted_us, weighted_ratio
--       the same road and speed with the exact tyre envelope, the whole
--       passage and the standards' metrics (--input envelope --units si,
--       as the corrected reproduction runs it: Wk and ISO 2631-5 on the
--       driver and the body), and its CPU over case_us's
--   weighted_exact_jerk_ratio  the same with the exact jerk sampled too
--       (what `sweep --units si` adds for jmax_exact)
--   sim_us_handwritten, sim_speedup_fair
--       the thesis case with the hand-written model (src/handwritten.c)
--       under the same driver (breakpoints, inputs, dense output): its CPU
--       over case_us isolates the generated code
--   sim_ms_plain_loop, sim_speedup_vs_plain_loop, sim_err_*, sim_rtol_plain_loop
--       Appendix B's right-hand side in a textbook gsl_odeiv2_driver_apply
--       loop over the output times (the road evaluated wherever the driver
--       asks), at the loosest tolerance that matches humpdyn's error: what
--       breakpoints and dense output buy, not what generated code does
--   gen_ms_8dof, gen_ms_chain10/50/200  generating a model: load, derive, emit C
--   gen_ms_3d48, gen_ms_3d200, rhs_flops_per_element_3d48, ..._3d200
--       the same for trains of 3-D units (bodies with six coordinates,
--       point masses with three, two constraints eliminated per unit,
--       directional, rotational and combined elements: units_source()), and
--       the floating-point operations of their right-hand side per element
--       (equal at both sizes: the cost is linear in the elements)
--   model_build_s_3d200, model_build_cpu_s_3d200
--       a 200-DOF model of 3-D units generated, compiled (two halves at
--       once) and loaded, from a fresh cache entry: its wall time (the one
--       figure in wall time: what a user waits for), and the CPU of the
--       generation and of the compilers (what a loaded machine shares)
--   implicit_ms_chain200_msbdf  one second of a 200-DOF chain with msbdf (GSL's
--                         dense LU, through OpenBLAS where it is linked)
--   input_ms_envelope, input_ms_tandem, input_ms_footprint,
--   tandem_cost_ratio, footprint_cost_ratio, tandem_build_ms, footprint_build_ms
--       the enveloping tyre inputs' cost per case against the rigid
--       envelope's: the thesis car over the thesis train (10 humps,
--       0.10 m, 2 S_cr, R = 0.381 m) for the whole passage at 10, 20, 40
--       and 80 km/h, each case's own CPU time (prepare, integrate,
--       evaluate) summed over the speeds, interleaved; the ratios per
--       repetition (the goal: at most 2).  The profiles are built once
--       per road, not per case: their build times are their own figures.
--   sweep_cases_per_s     thesis cases per second of wall time on all cores
--   study_s, study_cpu_s, study_cases_per_s, study_cases_integrated
--       `humpdyn run studies/thesis/all.lua -j 2` as a command, every output
--       written (from the source tree): its wall time, its CPU (with
--       gnuplot's), and the cases it integrated (not those it took from the
--       journal or repeated) per second of wall time
--   threads, vector_kernels  the cores used, and the simulator's vector
--       kernels on this CPU (avx2 or baseline: the same numbers, not the
--       same time)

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
  local s = table.move(list, 1, #list, 1, {})
  table.sort(s)
  local n = #s
  local med = n % 2 == 1 and s[(n + 1) // 2] or 0.5 * (s[n // 2] + s[n // 2 + 1])
  return med, s[1], s[n]
end

local function report(name, list, fmt)
  local med, lo, hi = stats(list)
  fmt = fmt or "%.4g"
  io.write(string.format("%s " .. fmt .. " min=" .. fmt .. " max=" .. fmt .. "\n", name, med, lo, hi))
  io.flush()
  return med
end

local function line(name, fmt, ...)
  io.write(string.format("%s " .. fmt .. "\n", name, ...))
  io.flush()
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

-- The right-hand sides, interleaved.
local function rhs_figures(g, mx, p, reps, calls)
  local tg, th, ta, tm, sp, spa = {}, {}, {}, {}, {}, {}
  bench.rhs_ns(g, p, calls // 10)
  for _ = 1, reps do
    local a = bench.rhs_ns(g, p, calls)
    local b = bench.handwritten_best_rhs_ns(calls)
    local c = bench.handwritten_rhs_ns(calls)
    local d = bench.rhs_ns(mx, nil, calls)
    tg[#tg + 1], th[#th + 1], ta[#ta + 1], tm[#tm + 1] = a, b, c, d
    sp[#sp + 1], spa[#spa + 1] = b / a, c / a
  end
  report("rhs_ns_generated", tg)
  report("rhs_ns_handwritten", th)
  report("rhs_ns_appendix_b", ta)
  report("rhs_ns_matrix", tm)
  report("rhs_speedup", sp, "%.3f")
  report("rhs_speedup_appendix_b", spa, "%.3f")
end

-- The thesis case, the weighted passage case and the hand-written model,
-- interleaved: CPU as hd_case_run measures it.
local function case_figures(m8, g, p, reps)
  local v_kmh = 20
  local function run_one(handle, c, solver)
    return sim.run({ model = handle, threads = 1, cases = { c }, solver = solver })[1]
  end
  local thesis = cases.from_args({ "--road", THESIS_ROAD }, m8)
  local croad = road.build(thesis.road_desc, "thesis")
  local outs = { "a_driver", "a_body" }
  local tc = cases.case { model = m8, values = thesis.values, params = p, road = croad, speed_kmh = v_kmh,
                          window = "thesis", units = "g", outputs = outs }
  local wspec = cases.from_args({ "--road", THESIS_ROAD, "--input", "envelope", "--window", "passage", "--units", "si" }, m8)
  local eroad = road.build(wspec.road_desc, "envelope")
  local chans, chans_j = cases.channels(wspec, outs, "Wk"), cases.channels(wspec, outs, "Wk")
  for _, ch in ipairs(chans) do ch.exact_jerk = false end
  local wc = cases.case { model = m8, values = wspec.values, params = p, road = eroad, speed_kmh = v_kmh,
                          window = "passage", rate = wspec.rate, settle = wspec.settle, units = "si", outputs = outs,
                          channels = chans }
  local wcj = cases.case { model = m8, values = wspec.values, params = p, road = eroad, speed_kmh = v_kmh,
                           window = "passage", rate = wspec.rate, settle = wspec.settle, units = "si", outputs = outs,
                           channels = chans_j }
  local hw = bench.handwritten_model()
  local hc = { road = croad, speed = v_kmh / 3.6, t_end = tc.t_end, n_samples = tc.n_samples, metrics = { 1, 2 },
               scale = tc.scale }

  -- accuracy: the driver's VDV against rk8pd at 1e-12, a step at every sample
  local ref = run_one(g, tc, { stepper = "rk8pd", rtol = 1e-12, atol = 1e-14, dense = 0 })
  local mine = run_one(g, tc)
  local hand = run_one(hw, hc)
  local vdv_ref = ref.metrics[1].vdv

  local ct, cw, cj, ch, rw, rj, rf = {}, {}, {}, {}, {}, {}, {}
  run_one(g, wc) -- warm the workspace
  for _ = 1, reps do
    local a = run_one(g, tc).cpu_s
    local b = run_one(g, wc).cpu_s
    local c = run_one(g, wcj).cpu_s
    local d = run_one(hw, hc).cpu_s
    ct[#ct + 1], cw[#cw + 1], cj[#cj + 1], ch[#ch + 1] = a * 1e6, b * 1e6, c * 1e6, d * 1e6
    rw[#rw + 1], rj[#rj + 1], rf[#rf + 1] = b / a, c / a, d / a
  end
  report("case_us", ct, "%.1f")
  line("case_vdv_err", "%.2e", math.abs(mine.metrics[1].vdv - vdv_ref) / vdv_ref)
  line("case_rhs", "%d", mine.n_rhs)
  report("weighted_us", cw, "%.1f")
  report("weighted_ratio", rw, "%.2f")
  report("weighted_exact_jerk_ratio", rj, "%.2f")
  report("sim_us_handwritten", ch, "%.1f")
  report("sim_speedup_fair", rf, "%.3f")
  line("sim_handwritten_vdv_err", "%.2e", math.abs(hand.metrics[1].vdv - vdv_ref) / vdv_ref)
  return croad, tc
end

-- humpdyn against Appendix B's RHS in a plain driver_apply loop.
local function plain_loop_figures(m8, g, p, croad, tc, reps)
  local v = 20 / 3.6
  local function humpdyn_case(solver)
    local r = sim.run { model = g, threads = 1, solver = solver,
      cases = { { road = croad, params = p, speed = v, t_end = tc.t_end, n_samples = tc.n_samples, series = true } } }
    local s = r[1].series
    local ad, ab = {}, {}
    local iD, iB = cases.output_index(m8, "a_driver"), cases.output_index(m8, "a_body")
    for k = 1, #s.t do ad[k] = s.out[k][iD]; ab[k] = s.out[k][iB] end
    return ad, ab, r[1]
  end
  local refD, refB = humpdyn_case({ stepper = "rk8pd", rtol = 1e-12, atol = 1e-14, dense = 0 })
  local ad, ab = humpdyn_case({})
  local err_hd = math.max(series_error(ad, refD), series_error(ab, refB))
  local chosen, err_hw
  for _, rt in ipairs({ 1e-6, 3e-7, 1e-7, 3e-8, 1e-8, 3e-9, 1e-9, 3e-10, 1e-10 }) do
    local r = bench.handwritten_case(croad, v, tc.t_end, tc.n_samples, "rkf45", rt, rt * 1e-3)
    local e = math.max(series_error(r.a_driver, refD), series_error(r.a_body, refB))
    chosen, err_hw = rt, e
    if e <= err_hd then break end
  end
  local sh, ss = {}, {}
  local timed = { { road = croad, params = p, speed = v, t_end = tc.t_end, n_samples = tc.n_samples,
                    metrics = { cases.output_index(m8, "a_driver"), cases.output_index(m8, "a_body") } } }
  for _ = 1, reps do
    local a = sim.run({ model = g, threads = 1, cases = timed })[1].cpu_s * 1000
    local b = bench.handwritten_case(croad, v, tc.t_end, tc.n_samples, "rkf45", chosen, chosen * 1e-3).cpu_s * 1000
    sh[#sh + 1], ss[#ss + 1] = b, b / a
  end
  report("sim_ms_plain_loop", sh)
  report("sim_speedup_vs_plain_loop", ss, "%.3f")
  line("sim_err_humpdyn", "%.3g", err_hd)
  line("sim_err_plain_loop", "%.3g", err_hw)
  line("sim_rtol_plain_loop", "%.3g", chosen)
end

-- A 200-DOF model generated, compiled and loaded from a fresh cache
-- entry (its C in two halves at once), builds times: their wall time and
-- the CPU of the generation and of the compilers (the entry is removed
-- after each); then one case of a 200-DOF chain with msbdf.
local function large_model_figures(builds)
  local src = M.units_source(25)
  local m = dsl.load_string(src, "units25.lua", { resolve = models.resolver(true) })
  derive.derive(m)
  local walls, cpus = {}, {}
  for k = 1, builds do
    m.source_text = src .. string.format("-- bench %d %.9f %d\n", sys.pid(), sys.clock(), k) -- a new cache entry
    local w0, c0, k0 = sys.clock(), bench.cpu(), bench.children_cpu()
    runtime.generated(m)
    walls[k] = sys.clock() - w0
    cpus[k] = bench.cpu() - c0 + bench.children_cpu() - k0
    local cache, so = runtime.cache_dir(), string.format("%s-%s.so", m.name, runtime.cache_key(m))
    cache:remove(so)
    cache:remove((so:gsub("%.so$", ".sum")))
  end
  report("model_build_s_3d200", walls, "%.2f")
  report("model_build_cpu_s_3d200", cpus, "%.2f")
  local chain = dsl.load_string(M.chain_source(200), "chain200.lua", { resolve = models.resolver(true) })
  derive.derive(chain)
  local hc = runtime.generated(chain)
  local rd = road.build(road.parse("circular{n=2, height=0.1, gap=0.5, tire_radius=0.381}"), "thesis")
  local c = { road = rd, speed = 20 / 3.6, t_end = 1, n_samples = 101, metrics = { 1 } }
  local ex = sim.run({ model = hc, threads = 1, cases = { c } })[1]
  local im = sim.run({ model = hc, threads = 1, solver = { stepper = "msbdf" }, cases = { c } })[1]
  line("implicit_ms_chain200_msbdf", "%.0f (rkck %.1f ms; %d Jacobians, GSL's LU through %s)", im.cpu_s * 1e3,
    ex.cpu_s * 1e3, im.n_jac, bench.blas)
end

-- The whole reproduction as a command: wall time, CPU (its own and
-- gnuplot's), the cases it integrated.
local function study_figures(runs, threads)
  local study_path = "studies/thesis/all.lua"
  local exe = sys.exe_path()
  if runs <= 0 or not sys.exists(study_path) or not exe then
    line("study_s", "%s", "skipped (run from the source tree: studies/thesis/all.lua)")
    return
  end
  -- a fresh private directory (mktemp -d: never a name another user
  -- could have planted a link at)
  local mrc, made = sys.spawn({ "mktemp", "-d", (os.getenv("TMPDIR") or "/tmp") .. "/humpdyn-bench-XXXXXX" }, { capture = true })
  local tmp = mrc == 0 and made:match("^(%S+)")
  if not tmp then
    line("study_s", "%s", "skipped (mktemp -d failed)")
    return
  end
  local walls, cpus, rates, integrated, rows = {}, {}, {}, 0, 0
  for _ = 1, runs do
    sys.spawn({ "rm", "-rf", tmp .. "/out", tmp .. "/run.log" })
    local log = tmp .. "/run.log"
    local c0, w0 = bench.children_cpu(), sys.clock()
    local status = sys.spawn({ "sh", "-c", 'log=$1; shift; exec "$@" 2> "$log"', "sh", log, exe, "run", study_path,
                               "--out", tmp .. "/out", "-j", tostring(threads) })
    local wall, cpu = sys.clock() - w0, bench.children_cpu() - c0
    local text = sys.read_file(log) or ""
    if status ~= 0 then
      line("study_s", "%s", "failed (exit " .. tostring(status) .. "): " .. (text:match("[^\n]*\n?$") or ""))
      sys.spawn({ "rm", "-rf", tmp })
      return
    end
    local n = tonumber(text:match("study %S+: (%d+) cases")) or 0
    local again = tonumber(text:match("(%d+) of them from the journal or repeated")) or 0
    rows, integrated = n, n - again
    walls[#walls + 1], cpus[#cpus + 1], rates[#rates + 1] = wall, cpu, integrated / wall
  end
  sys.spawn({ "rm", "-rf", tmp })
  report("study_s", walls, "%.2f")
  report("study_cpu_s", cpus, "%.2f")
  report("study_cases_per_s", rates, "%.0f")
  line("study_cases_integrated", "%d (of %d rows)", integrated, rows)
end

function M.run(opts)
  local reps = opts.reps or 7
  local m8 = models.load("full_car_8dof")
  local values = derive.values(m8)
  local g = runtime.generated(m8)
  local mx = runtime.matrix(m8, values)
  local p = runtime.param_vector(m8, values)
  local calls = opts.calls or 2000000
  local threads = sim.cpus()

  rhs_figures(g, mx, p, reps, calls // 4)
  local croad, tc = case_figures(m8, g, p, math.max(reps * 15, 31))
  plain_loop_figures(m8, g, p, croad, tc, reps * 3)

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

  large_model_figures(math.min(reps, 3))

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
  study_figures(opts.study_runs or 3, math.min(threads, 2))
  line("threads", "%d", threads)
  line("vector_kernels", "%s", bench.vector_kernels)
  return 0
end

return M
