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
local models = require "hd.models"
local road = require "hd.road"
local runtime = require "hd.runtime"
local status = require "hd.status"
local catalogue = require "hd.metrics"

local M = {}

M.GRAVITY = 9.81 -- the thesis's grav (Appendix A), for --units g

-- The most output samples of one case (checked before anything is
-- allocated: a window of 100 s at 1e9 samples/s is refused, not tried).
M.MAX_SAMPLES = 10000000

local die = status.die

-- The options of a case on the command line (simulate, sweep): hd.options
-- entries, which from_options reads; OPTION by name.
local defaults = sim.solver_defaults()
M.OPTIONS = {
  { name = "--set", kind = "set", arg = "NAME=VALUE", default_text = "the model's own values", descr = "a parameter of the model" },
  { name = "--road", kind = "text", arg = "EXPR", required = road.NEEDS_EXPRESSION,
    descr = "the road, a road expression: circular{n=2, height=0.1, gap_ratio=1, tire_radius=0.381}, ..." },
  { name = "--input", kind = "choice", choices = road.INPUTS, default = "thesis",
    descr = "wheel input model: Appendix C's, the surface, a rigid tyre's envelope, an enveloping tyre's tandem cams, or the footprint average" },
  { name = "--tire-radius", kind = "positive", arg = "R", unit = "m", what = " of metres",
    default_text = "the road's tire_radius", descr = "tyre radius of the envelope input (and of the tandem's default cams)" },
  { name = "--tyre", kind = "text", arg = "FILE.tir", default_text = "the default ratios (docs/tyres.md)",
    descr = "a TNO / MF-Tyre property file: the cams, tandem base and contact length of --input tandem|footprint" },
  { name = "--cam", kind = "set", arg = "NAME=VALUE",
    descr = "an enveloping tyre parameter: a_e, b_e (m), c_e, l_s (m), cams, contact_length (m)" },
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
  { name = "--rtol", kind = "tolerance", arg = "TOL", unit = "1 (relative)", default_text = string.format("%g", defaults.rtol),
    descr = "relative tolerance of the integrator, between 0 and 1" },
  { name = "--atol", kind = "tolerance", arg = "TOL", unit = "each state's own (m, rad, m/s, rad/s)",
    default_text = string.format("%g", defaults.atol), descr = "absolute tolerance of the integrator, between 0 and 1" },
  { name = "--hmax", kind = "positive", arg = "SECONDS", unit = "s", default_text = "none", descr = "largest step" },
  { name = "--no-breakpoints", kind = "flag", descr = "one plain integration, no restarts at the road's breakpoints" },
  { name = "--csv", kind = "text", arg = "FILE", default_text = "standard output", descr = "write the CSV here" },
  { name = "-j", kind = "count", arg = "N", default_text = "every processor", descr = "threads" },
}
M.OPTION = {}
for _, o in ipairs(M.OPTIONS) do M.OPTION[o.name] = o end

-- A solver table {stepper =, rtol =, atol =, h0 =, hmax =, hfixed =,
-- breakpoints =, dense =, max_steps =, channel_atol =, predict_switches =}
-- checked field by field (a copy with only those fields); what names the
-- caller in messages.  Tolerances lie in (0, 1), steps are positive and finite.
local SOLVER = { stepper = "stepper", rtol = "tolerance", atol = "tolerance", channel_atol = "tolerance", h0 = "step",
                 hmax = "step", hfixed = "step", breakpoints = "switch", dense = "switch", max_steps = "count",
                 predict_switches = "switch" }
function M.solver(t, what)
  if t == nil then return {} end
  if type(t) ~= "table" then die("%s: solver must be a table {stepper =, rtol =, atol =, ...}", what) end
  local out = {}
  for k, v in pairs(t) do
    local kind = SOLVER[k]
    if not kind then
      local names = {}
      for n in pairs(SOLVER) do names[#names + 1] = n end
      table.sort(names)
      die("%s: solver: unknown field '%s' (fields: %s)", what, tostring(k), table.concat(names, ", "))
    end
    if kind == "stepper" then
      local known = false
      for _, n in ipairs(sim.steppers) do if n == v then known = true end end
      if not known then die("%s: solver: unknown stepper %s (steppers: %s)", what, string.format("%q", tostring(v)), table.concat(sim.steppers, ", ")) end
    elseif kind == "tolerance" then
      if type(v) ~= "number" or not (v > 0 and v < 1) then
        die("%s: solver: %s must be a number between 0 and 1 (exclusive), got %s", what, k, tostring(v))
      end
    elseif kind == "step" then
      if type(v) ~= "number" or not (v > 0 and v < math.huge) then die("%s: solver: %s must be a positive number of seconds, got %s", what, k, tostring(v)) end
    elseif kind == "switch" then
      if v == true then v = 1 elseif v == false then v = 0 end
      if v ~= 0 and v ~= 1 then die("%s: solver: %s must be true or false, got %s", what, k, tostring(v)) end
      v = math.tointeger(v)
    else
      if type(v) ~= "number" or v ~= math.floor(v) or v < 1 or v > 1e12 then
        die("%s: solver: %s must be a whole number from 1 to 1e12, got %s", what, k, tostring(v))
      end
    end
    out[k] = v
  end
  return out
end

-- The spec of simulate and sweep from their parsed options (hd.options
-- has filled in the defaults of M.OPTIONS).
function M.from_options(opts, model)
  local spec = { model = model }
  spec.values = models.gen(model).derive.values(model, opts["--set"])
  spec.road_desc = road.parse(opts["--road"])
  spec.input = opts["--input"]
  spec.tire_radius = opts["--tire-radius"]
  local cam = opts["--cam"] or {}
  if not road.ENVELOPING[spec.input] and (opts["--tyre"] or next(cam)) then
    die("%s applies to the enveloping inputs (--input tandem or footprint), not --input %s",
      opts["--tyre"] and "--tyre" or "--cam", spec.input)
  end
  if road.ENVELOPING[spec.input] then
    local tyre = require "hd.tyre"
    M.check_tyres(model, spec.input)
    spec.tyre_file = opts["--tyre"] and tyre.read(opts["--tyre"], require("gen.sandbox").read_file) or nil
    spec.tyre = tyre.resolve { file = spec.tyre_file, radius = spec.tire_radius or spec.road_desc.tire_radius, cam = cam,
                               what = "--cam" }
  end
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

-- An enveloping input needs tyres: elements that reach a road input.
function M.check_tyres(model, input)
  for _, el in ipairs(model.elements) do
    for _, pt in ipairs({ el.top, el.bottom }) do
      local p = pt and model.points and model.points[pt]
      if p and p.kind == "input" then return end
    end
  end
  die("--input %s: model %s has no tyres (no element reaches a road input), so no tyre envelops the road",
    input, model.name)
end

-- The model handle for a spec (generated code or the matrix engine).
function M.handle(spec)
  if spec.engine == "matrix" then return runtime.matrix(spec.model, spec.values), nil end
  if spec.engine ~= "generated" then die("--engine must be generated or matrix, got '%s'", spec.engine) end
  return runtime.generated(spec.model), runtime.param_vector(spec.model, spec.values)
end

-- The distance from the first road input to the last along x (m) at the
-- parameter values (a case's passage ends when the last axle has left).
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

M.wheelbase = wheelbase

-- When the last axle leaves the last obstacle (s, from t = 0) at v m/s
-- (spec.wheelbase, when given, is M.wheelbase(spec.model, spec.values)
-- computed once for many cases).
function M.passage_end(spec, croad, v)
  return (croad:length() + (spec.wheelbase or wheelbase(spec.model, spec.values))) / v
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
  local n = math.max(2, math.floor(T * spec.rate + 0.5) + 1)
  if not (n <= M.MAX_SAMPLES) then
    die("a case at %g km/h: %.3g output samples (a %.4g s window at %g samples per second) exceed the limit of %d per case: lower the rate or the window",
      v * 3.6, n, T, spec.rate, M.MAX_SAMPLES)
  end
  return T, n
end

-- Output index by name, or an error naming the model.
function M.output_index(model, name)
  for i, o in ipairs(model.outputs) do if o.name == name then return i end end
  local names = {}
  for _, o in ipairs(model.outputs) do names[#names + 1] = o.name end
  die("model %s has no output '%s' (outputs: %s)", model.name, name, table.concat(names, ", "))
end

-- The output indices of a list of output names (the thesis's metrics of
-- a case), or an error naming the model.
function M.metric_outputs(model, names)
  local metrics = {}
  for k, name in ipairs(names or {}) do metrics[k] = M.output_index(model, name) end
  return metrics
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

-- The seat of the multi-axis evaluation (ISO 2631-1 x, y, z at the seat
-- surface): the outputs the model gives the roles driver_x and driver_y
-- (the seat's fore-aft and lateral accelerations) and floor (the
-- vertical acceleration of the floor under the seat), with the driver's
-- vertical output z; nil when the model declares neither x nor y.
function M.seat_outputs(model, driver)
  local roles = model.roles or {}
  if not driver or not (roles.driver_x or roles.driver_y) then return nil end
  return { x = roles.driver_x, y = roles.driver_y, z = driver, floor = roles.floor }
end

-- The channels of a seat (x and y through Wd, z and the floor through Wk,
-- each with its quadratures), to follow the channels already in a case's
-- list (`chans`); and the seat entry of sim.run (their 1-based numbers).
-- An axis whose signal and filter a channel of the list weighs already,
-- with its quadratures (the driver's vertical output through Wk), is that
-- channel: the filter runs once.
M.SEAT_AXES = { "x", "y", "z", "floor" }
function M.seat_channels(spec, seat, chans)
  local list, entry = {}, {}
  for _, axis in ipairs(M.SEAT_AXES) do
    local name = seat[axis]
    if name then
      local output, filter = M.output_index(spec.model, name), (axis == "x" or axis == "y") and "Wd" or "Wk"
      for k, ch in ipairs(chans) do
        if not entry[axis] and ch.output == output and ch.filter == filter and ch.quadratures then entry[axis] = k end
      end
      if not entry[axis] then
        list[#list + 1] = { output = output, coef = M.accel_coefficients(spec.model, spec.values, name), filter = filter,
                            quadratures = true, name = name .. "/" .. axis }
        entry[axis] = #chans + #list
      end
    end
  end
  return list, entry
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
-- (M.channels, or nil), series (keep the samples and the state);
-- wheelbase and metrics (M.metric_outputs of the outputs) may be given,
-- computed once for many cases.
function M.case(c)
  local v = c.speed_kmh / 3.6
  local T, n = M.window(c, c.road, v)
  local metrics = c.metrics or M.metric_outputs(c.model, c.outputs)
  return { road = c.road, params = c.params, speed = v, t_end = T, n_samples = n, metrics = metrics,
           scale = c.units == "g" and 1 / M.GRAVITY or 1.0, channels = c.channels, series = c.series,
           keep_state = c.series, seats = c.seats }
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
-- series = bool, channels = (from M.channels), seats = (entries of
-- M.seat_channels).  Returns the C results with .speed_kmh, .t_end (the
-- window), .t_reach and .t_leave (when the last axle reaches the first
-- obstacle and leaves the last), and the road.
function M.run(spec, speeds_kmh, opts)
  opts = opts or {}
  local handle, params = M.handle(spec)
  local build = { tire_radius = spec.tire_radius, tyre = spec.tyre }
  if road.lateral(spec.road_desc) then -- built for this model's inputs
    build.input_y, build.tire_width = road.input_lateral(spec.model, spec.values), spec.tire_width
  end
  local croad = road.build(spec.road_desc, spec.input, build)
  local cases = {}
  for i, kmh in ipairs(speeds_kmh) do
    cases[i] = M.case { model = spec.model, values = spec.values, params = params, road = croad, speed_kmh = kmh,
                        window = spec.window, window_s = spec.window_s, rate = spec.rate, settle = spec.settle,
                        units = spec.units, outputs = opts.metrics, channels = opts.channels, series = opts.series,
                        seats = opts.seats }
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
