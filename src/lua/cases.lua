-- src/lua/cases.lua (hd.cases): the one case builder of simulate, sweep
-- and studies, and running cases in C (hd.sim).
--
-- A case is a model at parameter values, a road with a wheel input model,
-- a speed, a window and a solver.  Windows:
--   thesis   the thesis's own evaluation (Appendix A): t in [0, 2] s at
--            1002 samples (hd.sim.thesis)
--   passage  until the rear axle has left the last obstacle, plus a
--            settling time (--settle, default 2 s), at --rate samples/s
--   SECONDS  a fixed duration at --rate samples/s

local sim = require "hd.sim"
local sys = require "hd.os"
local derive = require "gen.derive"
local road = require "hd.road"
local runtime = require "hd.runtime"
local status = require "hd.status"
local catalogue = require "hd.metrics"

local M = {}

M.GRAVITY = 9.81 -- the thesis's grav (Appendix A), for --units g

local die = status.die

-- The options of a case on the command line (simulate, sweep): hd.options
-- entries, which from_options reads; OPTION by name.
local defaults = sim.solver_defaults()
M.OPTIONS = {
  { name = "--set", kind = "set", arg = "NAME=VALUE", default_text = "the model's own values", descr = "a parameter of the model" },
  { name = "--road", kind = "text", arg = "EXPR", required = road.NEEDS_EXPRESSION,
    descr = "the road, a road expression: circular{n=2, height=0.1, gap_ratio=1, tire_radius=0.381}, ..." },
  { name = "--input", kind = "choice", choices = road.INPUTS, default = "thesis",
    descr = "wheel input model: Appendix C's, the surface, or a rigid tyre's envelope" },
  { name = "--tire-radius", kind = "positive", arg = "R", unit = "m", what = " of metres",
    default_text = "the road's tire_radius", descr = "tyre radius of the envelope input" },
  { name = "--tire-width", kind = "nonnegative", arg = "W", unit = "m", what = " of metres",
    default_text = "0 (a line contact)",
    descr = "tyre tread width: on a road varying across the lane (cushion{}) an input reads the mean over it" },
  { name = "--window", kind = "window", arg = "thesis|passage|SECONDS", default = "thesis",
    descr = "the evaluation window: the thesis's 2 s, the whole passage, or a duration" },
  { name = "--units", kind = "choice", choices = { "g", "si" }, default_text = "g with --window thesis, else si",
    descr = "units of the thesis's metrics (si adds the standards' metrics)" },
  { name = "--rate", kind = "positive", arg = "HZ", unit = "1/s", default = 1000,
    descr = "samples per second (windows other than thesis)" },
  { name = "--settle", kind = "positive", arg = "SECONDS", unit = "s", default = 2.0,
    descr = "time after the rear axle leaves the road (--window passage)" },
  { name = "--engine", kind = "choice", choices = { "generated", "matrix" }, default = "generated",
    descr = "the model's generated C, or the matrix engine (linear laws only)" },
  { name = "--stepper", kind = "choice", choices = sim.steppers, arg = "NAME", default = defaults.stepper,
    descr = "GSL odeiv2 stepper: " .. table.concat(sim.steppers, ", ") },
  { name = "--rtol", kind = "positive", arg = "TOL", unit = "1 (relative)", default_text = string.format("%g", defaults.rtol),
    descr = "relative tolerance of the integrator" },
  { name = "--atol", kind = "positive", arg = "TOL", unit = "each state's own (m, rad, m/s, rad/s)",
    default_text = string.format("%g", defaults.atol), descr = "absolute tolerance of the integrator" },
  { name = "--hmax", kind = "positive", arg = "SECONDS", unit = "s", default_text = "none", descr = "largest step" },
  { name = "--no-breakpoints", kind = "flag", descr = "one plain integration, no restarts at the road's breakpoints" },
  { name = "--csv", kind = "text", arg = "FILE", default_text = "standard output", descr = "write the CSV here" },
  { name = "-j", kind = "count", arg = "N", default_text = "every processor", descr = "threads" },
}
M.OPTION = {}
for _, o in ipairs(M.OPTIONS) do M.OPTION[o.name] = o end

-- The spec of simulate and sweep from their parsed options (hd.options
-- has filled in the defaults of M.OPTIONS).
function M.from_options(opts, model)
  local spec = { model = model }
  spec.values = derive.values(model, opts["--set"])
  spec.road_desc = road.parse(opts["--road"])
  spec.input = opts["--input"]
  spec.tire_radius = opts["--tire-radius"]
  spec.tire_width = opts["--tire-width"]
  spec.window = opts["--window"]
  if type(spec.window) == "number" then spec.window, spec.window_s = "fixed", spec.window end
  spec.units = opts["--units"] or (spec.window == "thesis" and "g" or "si")
  spec.rate = opts["--rate"]
  spec.settle = opts["--settle"]
  spec.engine = opts["--engine"]
  spec.solver = { stepper = opts["--stepper"], rtol = opts["--rtol"], atol = opts["--atol"], hmax = opts["--hmax"],
                  breakpoints = opts["--no-breakpoints"] and 0 or nil }
  spec.threads = opts["-j"] or sim.cpus()
  return spec
end

-- The same from command-line arguments ({"--road", EXPR, ...}), parsed as
-- simulate and sweep parse them (benchmarks, tests).
function M.from_args(args, model)
  return M.from_options(require("hd.options").parse({ name = "case", options = M.OPTIONS }, args), model)
end

-- The model handle for a spec (generated code or the matrix engine).
function M.handle(spec)
  if spec.engine == "matrix" then return runtime.matrix(spec.model, spec.values), nil end
  if spec.engine ~= "generated" then die("--engine must be generated or matrix, got '%s'", spec.engine) end
  return runtime.generated(spec.model), runtime.param_vector(spec.model, spec.values)
end

local function wheelbase(model, values)
  local lo, hi = math.huge, -math.huge
  for _, r in ipairs(model.inputs) do
    local x = r.x:eval(values)
    if x < lo then lo = x end
    if x > hi then hi = x end
  end
  if lo == math.huge then return 0 end
  return hi - lo
end

-- When the last axle leaves the last obstacle (s, from t = 0) at v m/s.
function M.passage_end(spec, croad, v)
  return (croad:length() + wheelbase(spec.model, spec.values)) / v
end

-- Window (t_end, n_samples) for a speed in m/s.  spec: window ("thesis",
-- "passage", "fixed" with window_s), rate, settle, model, values.
function M.window(spec, croad, v)
  if spec.window == "thesis" then return sim.thesis.t_end, sim.thesis.n_samples end
  local T
  if spec.window == "passage" then
    T = M.passage_end(spec, croad, v) + spec.settle
  else
    T = spec.window_s
  end
  return T, math.max(2, math.floor(T * spec.rate + 0.5) + 1)
end

-- Output index by name, or an error naming the model.
function M.output_index(model, name)
  for i, o in ipairs(model.outputs) do if o.name == name then return i end end
  local names = {}
  for _, o in ipairs(model.outputs) do names[#names + 1] = o.name end
  die("model %s has no output '%s' (outputs: %s)", model.name, name, table.concat(names, ", "))
end

-- The coefficients, over the coordinates' accelerations, of an
-- acceleration output (numeric at the spec's parameter values).
function M.accel_coefficients(model, values, name)
  local out = model.outputs[M.output_index(model, name)]
  if out.kind ~= "accel" then die("output %s is not an acceleration: the standards' metrics weight accelerations", name) end
  local coef = {}
  for i = 1, #model.coords do coef[i] = 0.0 end
  for _, t in ipairs((runtime.output_terms(model, out))) do coef[t[1]] = coef[t[1]] + t[2]:eval(values) end
  return coef
end

-- Channels for the standards' metrics of the named outputs, a pair per
-- output: the weighted signal with its quadratures and exact jerk, then
-- the ISO 2631-5 lumbar responses (2018 transfer function, 2004 network).
function M.channels(spec, names, weighting)
  local list = {}
  for _, name in ipairs(names) do
    local idx = M.output_index(spec.model, name)
    local coef = M.accel_coefficients(spec.model, spec.values, name)
    list[#list + 1] = { output = idx, coef = coef, filter = weighting or "Wk", quadratures = true,
                        exact_jerk = true, name = name }
    list[#list + 1] = { output = idx, coef = coef, filter = "ISO2631-5", spine2004 = true, name = name .. "/spine" }
  end
  return list
end

-- The index, in a list of M.channels, of output q's channel of a source
-- ("weighted" or "lumbar", as the catalogue names them).
function M.channel_of(q, source)
  if source == "weighted" then return 2 * q - 1 end
  if source == "lumbar" then return 2 * q end
  error("no channel of source " .. tostring(source))
end

-- One case for sim.run.  c: model, values, params (its vector; nil for
-- the matrix engine, whose handle holds them), road (built), speed_kmh,
-- window ("thesis" | "passage" | "fixed" with window_s), rate, settle,
-- units ("g" | "si"), outputs (names: the thesis's metrics), channels
-- (M.channels, or nil), series (keep the samples and the state).
function M.case(c)
  local v = c.speed_kmh / 3.6
  local T, n = M.window(c, c.road, v)
  local metrics = {}
  for k, name in ipairs(c.outputs or {}) do metrics[k] = M.output_index(c.model, name) end
  return { road = c.road, params = c.params, speed = v, t_end = T, n_samples = n, metrics = metrics,
           scale = c.units == "g" and 1 / M.GRAVITY or 1.0, channels = c.channels, series = c.series,
           keep_state = c.series }
end

-- The units of a case's own columns (not metrics): the speed, the road
-- words' lengths a study varies, the solver's CPU time.
M.CASE_UNITS = { speed_kmh = "km/h", height = "m", gap = "m", tire_radius = "m", cpu_s = "s" }

-- The units of a table's columns (sweep's, simulate --metrics', a study's
-- rows): a view of the metrics catalogue.  entries maps each metric column
-- to the catalogue entry it was made from (hd.metrics), units is the
-- case's "g" or "si"; other columns get M.CASE_UNITS' unit or none.
-- Returns column -> unit for the columns that have one.
function M.column_units(cols, entries, units)
  local out = {}
  for _, col in ipairs(cols) do
    local e = entries[col]
    if e then out[col] = catalogue.unit(e, units) else out[col] = M.CASE_UNITS[col] end
  end
  return out
end

-- Run the spec at the given speeds (km/h).  opts: metrics = {output names},
-- series = bool, channels = (from M.channels).  Returns the C results with
-- .speed_kmh, .t_end (the window), .t_reach and .t_leave (when the last
-- axle reaches the first obstacle and leaves the last), and the road.
function M.run(spec, speeds_kmh, opts)
  opts = opts or {}
  local handle, params = M.handle(spec)
  local build = { tire_radius = spec.tire_radius }
  if road.lateral(spec.road_desc) then -- built for this model's inputs
    build.input_y, build.tire_width = road.input_lateral(spec.model, spec.values), spec.tire_width
  end
  local croad = road.build(spec.road_desc, spec.input, build)
  local cases = {}
  for i, kmh in ipairs(speeds_kmh) do
    cases[i] = M.case { model = spec.model, values = spec.values, params = params, road = croad, speed_kmh = kmh,
                        window = spec.window, window_s = spec.window_s, rate = spec.rate, settle = spec.settle,
                        units = spec.units, outputs = opts.metrics, channels = opts.channels, series = opts.series }
  end
  local results, sig = sim.run { model = handle, cases = cases, solver = spec.solver, threads = spec.threads,
                                 progress = #cases > 1 and sys.isatty(2) }
  if sig then status.interrupted(sig, "interrupted: nothing written") end
  for i, r in ipairs(results) do
    r.speed_kmh, r.t_end = speeds_kmh[i], cases[i].t_end
    r.t_leave = M.passage_end(spec, croad, cases[i].speed)
    -- the inputs start where the first obstacle does, under the front axle at t = 0
    r.t_reach = wheelbase(spec.model, spec.values) / cases[i].speed
  end
  return results, croad, handle
end

return M
