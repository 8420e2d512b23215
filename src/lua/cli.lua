-- src/lua/cli.lua (hd.cli): the command line.
--
-- Each command is one table (hd.options): its usage, its options (name,
-- kind, default, unit, description) and run(opts, pos).  main() parses
-- the arguments against the command's table, so every mistake gets a
-- message naming the option, and `humpdyn help COMMAND` prints the same
-- table.  A command returns a status (hd.status); errors are raised as
-- strings (bad input) or as {status =, message =}; src/main.c turns
-- either into the exit status.

local host = require "hd.host"
local sys = require "hd.os"
local sim = require "hd.sim"
local models = require "hd.models"
local options = require "hd.options"
local status = require "hd.status"

local M = {}

local die = status.die

local commands = {}

-- Define a command: its table (name, usage, summary, args, options) and
-- what it does (run).
local function command(t)
  commands[t.name] = t
  return t
end

-- Write text to the file an option named (replaced by rename: hd.os),
-- or to standard output when there is none or it is "-".  A path that is
-- a device, a FIFO or a link is refused, naming the option.
function M.emit(text, path, option)
  if path == nil or path == "-" then
    io.write(text)
    return
  end
  local ok, err = pcall(sys.write_file, path, text)
  if not ok then
    if tostring(err):find("not a regular file", 1, true) or tostring(err):find("symbolic link", 1, true) then
      err = err .. " (humpdyn replaces only regular files; '-' writes to standard output)"
    end
    die("%s%s", option and (option .. ": ") or "", err)
  end
end

-- Call writer(path, ...) for the file an option named; its failure
-- names the option.
function M.write_with(option, writer, path, ...)
  local ok, err = pcall(writer, path, ...)
  if not ok then
    if status.is_interrupt(err) then error(err, 0) end
    die("%s: %s", option, status.message_of(err))
  end
end

-- A figure at the path an option named: its directory is the user's,
-- its files are replaced by rename (hd.plot).
function M.figure(path, option, f)
  local dir, name = path:match("^(.*)/([^/]+)$")
  local d, err = sys.dir(dir == nil and "." or (dir == "" and "/" or dir))
  if not d then die("%s: %s", option, err) end
  f.dir, f.name, f.what = d, name or path, option .. " " .. path
  local ok, perr = pcall(require("hd.plot").figure, f)
  if not ok then
    if status.is_interrupt(perr) then error(perr, 0) end
    die("%s: %s", option, status.message_of(perr))
  end
end

-- Seconds from the first SIGINT/SIGTERM to the end, whatever runs then
-- (--grace): the cases running finish in that time or are given up.
M.GRACE = 10

------------------------------------------------------------------------
-- option entries shared by several commands

local function opt(t) return t end
local C = require("hd.cases").OPTION -- the options of a case, by name

-- The weightings a command may choose, from the C list (weighting.c's
-- hd_weighting_names) less those it cannot use: the default first.
-- A case's metrics offer the weightings of whole-body vibration (Wk, Wb,
-- Wc, Wd, We, Wj): not Wf (motion sickness, whose dose MSDV is another
-- measure), Wm (buildings, ISO 2631-2) nor the lumbar network of
-- ISO 2631-5 (a response with its own dz columns); a frequency response
-- may show Wf.
local function weightings(default, except)
  local skip, list = {}, { default }
  for _, w in ipairs(except) do skip[w] = true end
  for _, w in ipairs(sim.weighting_names()) do
    if w ~= default and not skip[w] then list[#list + 1] = w end
  end
  return list
end

local O = {
  weighting = opt { name = "--weighting", kind = "choice", choices = weightings("Wk", { "Wf", "Wm", "ISO2631-5" }), default = "Wk",
                    descr = "frequency weighting of the standards' metrics (ISO 2631-1)" },
  speed = opt { name = "--speed", kind = "speeds", arg = "KMH", unit = "km/h", default_text = "no wheelbase phase",
                descr = "the speed: the rear inputs follow the front by the wheelbase's delay" },
  out = opt { name = "--out", kind = "text", arg = "DIR", default_text = "out/STUDY", descr = "output directory" },
  unsafe = opt { name = "--unsafe", kind = "flag", descr = "lift the study's sandbox on files (trusted studies only)" },
  svg = opt { name = "--svg", kind = "text", arg = "FILE", default_text = "no figure", descr = "also a figure (SVG)" },
  png = opt { name = "--png", kind = "text", arg = "FILE", default_text = "no figure", descr = "also a figure (PNG)" },
  mat = opt { name = "--mat", kind = "text", arg = "FILE.mat", default_text = "no MAT file",
              descr = "also a MAT v5 file: one struct, the CSV's columns, their units in a units sub-struct" },
  max_dof = opt { name = "--max-dof", kind = "count", arg = "N", default_text = "1000",
                  descr = "the most coordinates of a model (a larger one is refused before it is derived)" },
  budget = opt { name = "--budget", kind = "count", arg = "INSTRUCTIONS", what = " of instructions", default_text = "2e8",
                 descr = "the instruction budget of a model file and of the road expression" },
  grace = opt { name = "--grace", kind = "count", arg = "SECONDS", min = 0, unit = "s", default_text = "10",
                descr = "after SIGINT/SIGTERM, the time the running cases get before the process ends (0: no limit)" },
}
-- --driver OUTPUT, --body OUTPUT: the outputs behind the driver's and the
-- body's columns (role_outputs)
for _, who in ipairs({ "driver", "body" }) do
  O[who] = opt { name = "--" .. who, kind = "text", arg = "OUTPUT",
                 default_text = string.format("the model's: the output with role = \"%s\", else a_%s", who, who),
                 descr = string.format("the acceleration output behind the %s columns", who) }
end

-- The options of a case (hd.cases.OPTIONS, which from_options reads),
-- and more.
local function case_options(...)
  local list = {}
  for _, o in ipairs(require("hd.cases").OPTIONS) do list[#list + 1] = o end
  for _, o in ipairs({ ... }) do list[#list + 1] = o end
  return list
end

------------------------------------------------------------------------

command {
  name = "matrices", usage = "humpdyn matrices MODEL [--set NAME=VALUE]... [--format json|text|latex|mat] [-o FILE]",
  summary = "the model's mass, damping, stiffness and road-input matrices", args = { 1, 1 },
  options = { C["--set"], { name = "--format", kind = "choice", choices = { "json", "text", "latex", "mat" }, default = "json",
                       descr = "JSON (numeric and symbolic), the equations as text, LaTeX, or a MAT file (M, C, K, Bk, Bc "
                         .. "and the state space A, B, C, D; needs -o)" },
              { name = "-o", kind = "text", arg = "FILE", default_text = "standard output", descr = "write here ('-': standard output)" },
              O.max_dof, O.budget },
  run = function(opts, pos)
    local model = models.load(pos[1])
    local fmt = opts["--format"]
    local text
    if fmt == "mat" then
      if not opts["-o"] then die("matrices: --format mat writes a file: give -o FILE.mat") end
      local mat = require "hd.mat"
      local vars, why = mat.matrices(model, models.gen(model).derive.values(model, opts["--set"]))
      if why then io.stderr:write("humpdyn: note: no state_space in ", opts["-o"], ": ", why, "\n") end
      M.write_with("-o", mat.write, opts["-o"], vars)
      return status.OK
    elseif fmt == "json" then
      text = models.gen(model).matrices.json(model, opts["--set"])
    elseif fmt == "text" then
      text = models.gen(model).eqprint.text(model)
    else
      text = models.gen(model).eqprint.latex(model)
    end
    M.emit(text, opts["-o"], "-o")
    return status.OK
  end,
}

command {
  name = "compare", usage = "humpdyn compare MODEL REFERENCE.lua",
  summary = "the model's equations against a reference's (exit 1 where they differ)", args = { 2, 2 },
  options = { O.max_dof, O.budget },
  run = function(_, pos)
    local model = models.load(pos[1])
    local cmp = models.gen(model).compare
    local entries, info = cmp.load_reference(pos[2], model)
    local r = cmp.compare(model, entries, info)
    io.write(table.concat(r.lines, "\n"), "\n")
    return r.ok and status.OK or status.FAILED
  end,
}

command {
  name = "models", usage = "humpdyn models", summary = "the in-tree models",
  run = function()
    local linked = {}
    for _, m in ipairs(sim.builtin_models()) do linked[m.name] = true end
    for _, name in ipairs(models.builtin_names()) do
      local m = models.load(name)
      io.write(string.format("%-18s %2d DOF  %s%s\n", name, #m.coords, m.title,
        linked[name] and "" or "  (not compiled in)"))
    end
    return status.OK
  end,
}

command {
  name = "gen", usage = "humpdyn gen MODEL [-o FILE.c] [--standalone]", summary = "the model's generated C",
  args = { 1, 1 },
  options = { { name = "-o", kind = "text", arg = "FILE.c", default_text = "standard output", descr = "write here" },
              { name = "--standalone", kind = "flag", descr = "with the model.h header pasted in (compiles alone)" },
              O.max_dof, O.budget },
  run = function(opts, pos)
    local model = models.load(pos[1])
    local cgen = models.gen(model).cgen
    local text = cgen.generate(model, { standalone = opts["--standalone"],
                                        header = opts["--standalone"] and host.embedded("header:model.h"),
                                        hash = require("hd.runtime").model_hash(model) })
    M.emit(text, opts["-o"], "-o")
    return status.OK
  end,
}

command {
  name = "fmu", usage = "humpdyn fmu MODEL [-o NAME.fmu] [--set NAME=VALUE]...",
  summary = "an FMI 2.0 Model Exchange FMU of the model (tunable parameters, road inputs and their rates)",
  args = { 1, 1 },
  options = { { name = "-o", kind = "text", arg = "NAME.fmu", default_text = "MODEL.fmu", descr = "write here" },
              opt { name = "--set", kind = "set", arg = "NAME=VALUE", default_text = "the model's own values",
                    descr = "a parameter's start value" }, O.max_dof, O.budget },
  run = function(opts, pos)
    local model = models.load(pos[1])
    local values = models.gen(model).derive.values(model, opts["--set"])
    local path = opts["-o"] or (model.name .. ".fmu")
    local s = require("hd.fmu").write(model, values, path)
    io.stderr:write(string.format("humpdyn: %s: FMI 2.0 Model Exchange, %d states, %d inputs%s, %d outputs, " ..
      "%d tunable parameters, %d event indicators\n", path, s.states, s.inputs, s.rates and " (heights and rates)" or "",
      s.outputs, s.params, s.events))
    return status.OK
  end,
}

-- The notes of a case's road on stderr: an input that does not apply to
-- it, and a tyre radius given over the road's own (or unused).
local function note(spec)
  local road = require "hd.road"
  local n = road.note(spec.road_desc, spec.input)
  if n then io.stderr:write("humpdyn: note: ", n, "\n") end
  n = road.radius_note(spec.road_desc, spec.input, spec.tire_radius)
  if n then io.stderr:write("humpdyn: note: ", n, "\n") end
  local t = spec.tyre and require("hd.tyre").note(spec.tyre_file, spec.road_desc)
  if t then io.stderr:write("humpdyn: note: ", t, "\n") end
end

-- A note when a window ends before the last axle has left the last
-- obstacle (the thesis's 2 s at low speed, a long vehicle): the metrics
-- then miss part of the passage.  Once per run, naming the speeds.
local function window_note(results)
  local short = {}
  for _, r in ipairs(results) do
    if r.t_end and r.t_leave and r.t_end < r.t_leave then short[#short + 1] = r end
  end
  if #short == 0 then return end
  local r = short[#short]
  local what = string.format("the window (%g s) ends before the last axle has left the last obstacle", r.t_end)
  if #results == 1 then
    local reach = r.t_end < r.t_reach and string.format("; it does not even reach the first before %.4g s", r.t_reach) or ""
    io.stderr:write(string.format("humpdyn: note: %s (at %.4g s)%s: the metrics miss the rest of the passage; " ..
      "--window passage runs until then plus --settle\n", what, r.t_leave, reach))
  else
    io.stderr:write(string.format("humpdyn: note: at %d of %d speeds (%g to %g km/h) %s: their metrics miss the " ..
      "rest of the passage; --window passage runs until then plus --settle\n", #short, #results, short[1].speed_kmh,
      r.speed_kmh, what))
  end
end

-- The speed of a command that takes one.
local function one_speed(cmd, opts)
  local speeds = opts["--speed"]
  if #speeds ~= 1 then die("%s: --speed takes one speed", cmd) end
  return speeds[1]
end

-- The outputs behind the driver and body columns: --driver OUTPUT and
-- --body OUTPUT, else the model's (an output with role = "driver" or
-- "body", else the outputs named a_driver and a_body: gen/dsl.lua's
-- model.roles).  who ("driver", "body") -> output name, or nil.
local function role_outputs(model, opts)
  local cases = require "hd.cases"
  local out = {}
  for _, who in ipairs({ "driver", "body" }) do
    local name = opts["--" .. who] or model.roles[who]
    if name then
      local o = model.outputs[cases.output_index(model, name)]
      if o.kind ~= "accel" then
        die("--%s %s: output %s is a %s, not an acceleration (the %s columns are acceleration metrics)", who, name, name,
          o.kind, who)
      end
    end
    out[who] = name
  end
  return out
end

-- sweep's columns, in order: the thesis's metrics of the driver and the
-- body, metric by metric, then (--units si) the standards' metrics of the
-- driver (all of the weighted and lumbar channels') and of the body
-- (these three); catalogue keys.
local SWEEP_THESIS = { "vdv", "peak", "jerk" }
local SWEEP_BODY = { vdv_w = true, rms_w = true, mtvv_lin = true }

-- The metric columns of sweep: {col = name, who = "driver" | "body", key =,
-- source =}; present: who -> the output's index (role_outputs).
local function sweep_columns(present, standards, weighting)
  local metrics = require "hd.metrics"
  local cols = {}
  for _, key in ipairs(SWEEP_THESIS) do
    for _, who in ipairs({ "driver", "body" }) do
      cols[#cols + 1] = { col = metrics.column(key, who), who = who, key = key, source = "output" }
    end
  end
  if not standards then return cols end
  for _, who in ipairs({ "driver", "body" }) do
    if present[who] then
      for _, e in ipairs(metrics.list) do
        local mine = (e.source == "weighted" or e.source == "lumbar") and (who == "driver" or SWEEP_BODY[e.key])
        if mine then
          cols[#cols + 1] = { col = metrics.column(e.key, who, weighting), who = who, key = e.key, source = e.source,
                              from = e.from }
        end
      end
    end
  end
  return cols
end

-- The value of a sweep column in a result.
local function sweep_value(r, present, c)
  if c.source == "seat" then
    local v = (r.seats or {})[1] or {}
    if c.from then return require("hd.metrics").class(c.key, v[c.from]) end
    return v[c.key]
  end
  local q = present[c.who]
  if not q then return nil end
  if c.source == "output" then return (r.metrics[q] or {})[c.key] end
  local ch = r.channels[require("hd.cases").channel_of(q, c.source)]
  if c.from then return require("hd.metrics").class(c.key, ch[c.from]) end
  return ch[c.key]
end


-- The metric table of sweep (and of simulate --metrics): the header, one
-- row per result of cases.run(spec, speeds, {metrics = names, channels =
-- cases.channels(spec, names, weighting) with SI units}), the units of
-- the columns (a view of the catalogue: cases.column_units), the number
-- of failed cases and whether one failed on bad input.  present: who
-- ("driver", "body") -> the index of its output (role_outputs) in the
-- run's metrics and channels.
-- The seat of the multi-axis evaluation (standards, and a model that
-- declares the seat's fore-aft or lateral acceleration: roles driver_x,
-- driver_y): its channels appended to chans; returns the seat and the
-- seats of sim.run (nil, nil without).
local function seat_of(model, spec, roles, present, chans)
  local cases = require "hd.cases"
  local seat = spec.units == "si" and present.driver and chans and cases.seat_outputs(model, roles.driver) or nil
  if not seat then return nil, nil end
  local extra, entry = cases.seat_channels(spec, seat, chans)
  for _, c in ipairs(extra) do chans[#chans + 1] = c end
  return seat, { entry }
end

local function metric_table(model, spec, results, present, weighting, stats, seat)
  local cases = require "hd.cases"
  local metrics = require "hd.metrics"
  local standards = spec.units == "si"
  local header = { "speed_kmh" }
  local entries = {} -- metric column -> catalogue entry
  local cols = sweep_columns(present, standards, weighting)
  if seat then -- the multi-axis evaluation at the driver's seat
    for _, e in ipairs(metrics.of_source("seat")) do
      cols[#cols + 1] = { col = metrics.column(e.key, "driver"), who = "driver", key = e.key, source = "seat", from = e.from }
    end
  end
  for _, c in ipairs(cols) do
    header[#header + 1] = c.col
    entries[c.col] = metrics.entry(c.key)
  end
  local stat_cols = {}
  if stats then
    for _, h in ipairs({ "n_rhs", "n_steps", "n_rejected", "cpu_s" }) do
      header[#header + 1] = h
      stat_cols[#stat_cols + 1] = { col = #header, key = h }
    end
  end
  -- a model with contact laws (tyres that can leave the road) reports
  -- lift-offs per wheel
  local contact = {}
  for _, el in ipairs(model.elements) do if el.law.kind == "contact" then contact[#contact + 1] = el.name end end
  local contact_entries = metrics.of_source("contact")
  local contact_col = #header + 1
  for _, name in ipairs(contact) do
    for _, e in ipairs(contact_entries) do
      local col = metrics.column(e.key, name)
      header[#header + 1], entries[col] = col, e
    end
  end
  header[#header + 1] = "status"
  local rows, failed, bad_input = {}, 0, false
  for i, r in ipairs(results) do
    if r.status == status.INPUT then bad_input = true end
    local row = { r.speed_kmh }
    if r.status == status.OK then
      for k, c in ipairs(cols) do row[k + 1] = sweep_value(r, present, c) end
    else
      failed = failed + 1
    end
    for _, sc in ipairs(stat_cols) do row[sc.col] = r[sc.key] end
    if r.contact then
      for k, c in ipairs(r.contact) do
        for j, e in ipairs(contact_entries) do row[contact_col + #contact_entries * (k - 1) + j - 1] = c[e.key] end
      end
    end
    row[#header] = r.status == status.OK and "ok" or ("failed: " .. r.message)
    rows[i] = row
  end
  return header, rows, cases.column_units(header, entries, spec.units), failed, bad_input
end

-- What simulate found, on stderr: the case, its window and its metric
-- row (sweep's columns, with their units), three to a line.
local function metric_summary(model, spec, r, present, header, row, units)
  local err = io.stderr
  err:write(string.format("humpdyn: %s at %g km/h, t = 0 to %g s (%s window, %s units)", model.name, r.speed_kmh,
    r.t_end, spec.window, spec.units == "g" and "g" or "SI"))
  if not next(present) then
    err:write(": the model has no driver or body output (role = \"driver\", \"body\", or named a_driver, a_body; " ..
      "or give --driver, --body), so no metrics (sweep's columns)\n")
    return
  end
  err:write(" (--metrics FILE writes them as CSV):\n")
  local parts = {}
  for k, col in ipairs(header) do
    local v = row[k]
    if col ~= "speed_kmh" and col ~= "status" and v ~= nil then
      local text = type(v) == "number" and string.format("%.5g", v) or tostring(v)
      parts[#parts + 1] = string.format("%s %s%s", col, text, units[col] and (" " .. units[col]) or "")
    end
  end
  for i = 1, #parts, 3 do err:write("  ", table.concat(parts, ", ", i, math.min(i + 2, #parts)), "\n") end
end

command {
  name = "simulate", interruptible = true,
  usage = "humpdyn simulate MODEL --road EXPR --speed KMH [--input thesis] [--window thesis|passage|SECONDS] [--rate HZ] [--driver OUTPUT] [--body OUTPUT] [--set NAME=VALUE]... [--csv FILE] [--mat FILE] [--metrics FILE]",
  summary = "one case's time series: inputs, coordinates, outputs (and with --units si the weighted signals); " ..
    "its metrics on stderr",
  interruptible = true,
  args = { 1, 1 }, options = case_options(O.weighting, opt { name = "--speed", kind = "speeds", arg = "KMH", unit = "km/h",
    required = true, descr = "the speed" }, O.driver, O.body, O.mat, O.max_dof, O.budget, opt { name = "--metrics", kind = "text", arg = "FILE",
    default_text = "only on stderr", descr = "also the case's metrics as CSV (sweep's row at this speed)" }),
  run = function(opts, pos)
    local cases = require "hd.cases"
    local model = models.load(pos[1])
    local spec = cases.from_options(opts, model)
    local kmh = one_speed("simulate", opts)
    note(spec)
    -- the metrics of the driver and body accelerations (sweep's columns);
    -- with SI units, their weighted signals, exact jerks and lumbar
    -- responses too (in the model's order; each named by its role)
    local roles = role_outputs(model, opts)
    local names, labels, present = {}, {}, {}
    for _, o in ipairs(model.outputs) do
      for _, who in ipairs({ "driver", "body" }) do
        if roles[who] == o.name then
          names[#names + 1], labels[#names + 1] = o.name, who
          present[who] = #names
        end
      end
    end
    local wnames = spec.units == "si" and names or {}
    local weighting = opts["--weighting"]
    local chans = #wnames > 0 and cases.channels(spec, wnames, weighting) or nil
    local seat, seats = seat_of(model, spec, roles, present, chans)
    local results = cases.run(spec, { kmh }, { series = true, channels = chans, metrics = names, seats = seats })
    local r = results[1]
    if r.status ~= status.OK then
      status.raise(r.status, "case %s at %g km/h: %s", model.name, kmh, r.message)
    end
    window_note(results)
    local mheader, mrows, munits = metric_table(model, spec, results, present, weighting, nil, seat)
    metric_summary(model, spec, r, present, mheader, mrows[1], munits)
    if opts["--metrics"] then M.emit(require("hd.csv").format(mheader, mrows), opts["--metrics"], "--metrics") end
    local header = { "t_s" }
    local units = { t_s = "s" }
    for _, inp in ipairs(model.inputs) do -- heights in m, effective slopes in m/m
      header[#header + 1] = inp.name .. (inp.kind == "slope" and "" or "_m")
      units[header[#header]] = inp.kind == "slope" and "1" or "m"
    end
    for _, c in ipairs(model.coords) do
      header[#header + 1] = c.name .. "_" .. (c.unit == "rad" and "rad" or "m")
      units[header[#header]] = c.unit
    end
    for _, o in ipairs(model.outputs) do
      header[#header + 1] = o.name
      units[o.name] = o.unit
    end
    for q in ipairs(wnames) do
      local short = labels[q]
      header[#header + 1] = "aw_" .. weighting:lower() .. "_" .. short
      header[#header + 1] = "jerk_" .. short
      header[#header + 1] = "lumbar_" .. short
      units[header[#header - 2]], units[header[#header - 1]], units[header[#header]] = "m/s^2", "m/s^3", "m/s^2"
    end
    local rows = {}
    local s = r.series
    local n = #model.coords
    local CH = sim.CH -- the values per channel and sample (src/sim.c)
    for k = 1, #s.t do
      local row = { s.t[k] }
      for j = 1, #model.inputs do row[#row + 1] = s.u[k][j] end
      for i = 1, n do row[#row + 1] = s.x[k][i] end
      for j = 1, #model.outputs do row[#row + 1] = s.out[k][j] end
      for i = 1, #wnames do
        local wch = (cases.channel_of(i, "weighted") - 1) * CH.COUNT
        local lch = (cases.channel_of(i, "lumbar") - 1) * CH.COUNT
        row[#row + 1] = s.chan[k][wch + CH.AW]
        row[#row + 1] = s.chan[k][wch + CH.JERK]
        row[#row + 1] = s.chan[k][lch + CH.AW]
      end
      rows[k] = row
    end
    M.emit(require("hd.csv").format(header, rows), opts["--csv"], "--csv")
    if opts["--mat"] then
      local mat = require "hd.mat"
      M.write_with("--mat", mat.write, opts["--mat"], { { "simulation", mat.result(header, rows, units) } })
    end
    return status.OK
  end,
}

command {
  name = "sweep", interruptible = true,
  usage = "humpdyn sweep MODEL --road EXPR --speeds A:B[:STEP] [--input thesis] [--window thesis|passage|SECONDS] [--units g|si] [--driver OUTPUT] [--body OUTPUT] [--set NAME=VALUE]... [--csv FILE] [--mat FILE] [-j N]",
  summary = "the metrics of the driver and the body over a range of speeds, a row per speed",
  args = { 1, 1 },
  interruptible = true,
  options = case_options(O.max_dof, O.budget, opt { name = "--speeds", kind = "speeds", arg = "A:B[:STEP]|A,B,...", unit = "km/h",
      required = true, descr = "the speeds" },
    opt { name = "--stats", kind = "flag", descr = "also the solver's counters and CPU time per case" }, O.weighting,
    O.driver, O.body, O.mat),
  run = function(opts, pos)
    local cases = require "hd.cases"
    local model = models.load(pos[1])
    local spec = cases.from_options(opts, model)
    local speeds = opts["--speeds"]
    note(spec)
    -- the driver and body columns come from the model's driver and body
    -- outputs (or --driver, --body); a model without one leaves its
    -- columns empty.  present: who -> the output's index in names
    local names, present = {}, {}
    local roles = role_outputs(model, opts)
    for _, who in ipairs({ "driver", "body" }) do
      if roles[who] then names[#names + 1] = roles[who]; present[who] = #names
      else
        io.stderr:write(string.format("humpdyn: note: model %s has no %s output (an output with role = \"%s\", or named " ..
          "a_%s; or give --%s OUTPUT): its columns are empty\n", model.name, who, who, who, who))
      end
    end
    -- with SI units, the standards' evaluation too (ISO 2631-1 weighted,
    -- ISO 2631-5 spinal doses): channels integrated with the model
    local weighting = opts["--weighting"]
    local chans = spec.units == "si" and cases.channels(spec, names, weighting) or nil
    -- a model that declares the seat's fore-aft or lateral acceleration
    -- gets the multi-axis evaluation at the seat
    local seat, seats = seat_of(model, spec, roles, present, chans)
    local results = cases.run(spec, speeds, { metrics = names, channels = chans, seats = seats })
    local header, rows, units, failed, bad_input = metric_table(model, spec, results, present, weighting, opts["--stats"],
      seat)
    for _, r in ipairs(results) do
      if r.status ~= status.OK then
        io.stderr:write(string.format("humpdyn: case %s at %g km/h failed: %s\n", model.name, r.speed_kmh, r.message))
      end
    end
    window_note(results)
    M.emit(require("hd.csv").format(header, rows), opts["--csv"], "--csv")
    if opts["--mat"] then
      local mat = require "hd.mat"
      M.write_with("--mat", mat.write, opts["--mat"], { { "sweep", mat.result(header, rows, units) } })
    end
    if failed > 0 then
      status.raise(bad_input and status.INPUT or status.NUMERIC, "%d of %d cases failed (marked in the status column)",
        failed, #results)
    end
    return status.OK
  end,
}
command {
  name = "lua", usage = "humpdyn lua FILE [ARGS...]   (developers: run a trusted Lua script with the generator's modules)",
  summary = "run a trusted Lua script with humpdyn's modules (tests, developers)", raw = true,
  run = function(args)
    local file = args[1]
    if not file then die("lua: missing FILE (usage: %s)", commands.lua.usage) end
    local dir = file:match("^(.*)/[^/]*$") or "."
    -- modules next to the script (test helpers)
    table.insert(package.searchers, function(name)
      local path = package.searchpath(name, dir .. "/?.lua")
      if not path then return "\n\tno file in " .. dir end
      return assert(loadfile(path)), path
    end)
    local chunk, err = loadfile(file)
    if not chunk then die("%s", err) end
    _G.arg = { [0] = file, table.unpack(args, 2) }
    local rc = chunk(table.unpack(args, 2))
    return math.tointeger(rc) or status.OK
  end,
}

command {
  name = "profile",
  usage = "humpdyn profile --road EXPR --speed KMH [--model MODEL [--set NAME=VALUE]... [--tire-width W]] [--input thesis|point|envelope|tandem|footprint] [--tire-radius R] [--tyre FILE.tir] [--cam NAME=VALUE]... [--slope] [--window thesis|passage|SECONDS] [--rate HZ] [--wheelbase M] [--csv FILE] [--svg FILE]",
  summary = "the wheel inputs of a road against time and position, front and rear (or every input of a model)",
  options = { C["--road"], C["--input"], opt { name = "--speed", kind = "speeds", arg = "KMH", unit = "km/h", required = true,
      descr = "the speed" }, C["--window"], C["--rate"], C["--settle"],
    { name = "--wheelbase", kind = "nonnegative", arg = "M", unit = "m", what = " of metres",
      default_text = string.format("%g (the thesis car's)", sim.thesis.wheelbase),
      descr = "how far the rear axle follows the front (not with --model)" },
    { name = "--model", kind = "text", arg = "MODEL", default_text = "none: front and rear at --wheelbase",
      descr = "every road input of this model, where its contact point is (on a road varying across the lane: " ..
        "the band under each input)" },
    { name = "--set", kind = "set", arg = "NAME=VALUE", descr = "a parameter of the --model" },
    C["--tire-width"], C["--csv"], C["--tire-radius"], C["--tyre"], C["--cam"],
    { name = "--slope", kind = "flag",
      descr = "also the effective slope of each track's input (the tandem's; else the input's d/ds)" },
    O.svg, O.png, O.budget, O.max_dof },
  run = function(opts)
    local road = require "hd.road"
    local desc = road.parse(opts["--road"])
    local input = opts["--input"]
    local kmh = one_speed("profile", opts)
    local v = kmh / 3.6
    local L = opts["--wheelbase"] or sim.thesis.wheelbase
    -- with --model, every input of the model where its contact point is
    local model, fit
    if opts["--model"] then
      if opts["--wheelbase"] then
        die("profile: --wheelbase and --model: the model's inputs give the wheelbase; drop --wheelbase")
      end
      model = models.load(opts["--model"])
      if #model.inputs == 0 then die("profile --model %s: the model has no road inputs", opts["--model"]) end
    elseif next(opts["--set"]) then
      die("profile: --set needs --model MODEL")
    elseif opts["--tire-width"] then
      die("profile: --tire-width needs --model MODEL (a tyre's tread is a model's input)")
    end
    local n_note = road.note(desc, input)
    if n_note then io.stderr:write("humpdyn: note: ", n_note, "\n") end
    n_note = road.radius_note(desc, input, opts["--tire-radius"])
    if n_note then io.stderr:write("humpdyn: note: ", n_note, "\n") end
    local tyre_spec
    local cam = opts["--cam"] or {}
    if not road.ENVELOPING[input] and (opts["--tyre"] or next(cam)) then
      die("profile: %s applies to --input tandem or footprint", opts["--tyre"] and "--tyre" or "--cam")
    end
    if road.ENVELOPING[input] then
      local tyre = require "hd.tyre"
      if model then require("hd.cases").check_tyres(model, input) end
      local file = opts["--tyre"] and tyre.read(opts["--tyre"], require("gen.sandbox").read_file) or nil
      tyre_spec = tyre.resolve { file = file, radius = opts["--tire-radius"] or desc.tire_radius, cam = cam, what = "--cam" }
      local t_note = tyre.note(file, desc)
      if t_note then io.stderr:write("humpdyn: note: ", t_note, "\n") end
    end
    local croad, info
    if model then
      fit = road.for_model(desc, input, { tire_radius = opts["--tire-radius"], tire_width = opts["--tire-width"],
        tyre = tyre_spec }, model, models.gen(model).derive.values(model, opts["--set"]), "profile --model " .. opts["--model"])
      croad, info, L = fit.road, fit.info, fit.wheelbase
    else
      croad, info = road.build(desc, input, { tire_radius = opts["--tire-radius"], tyre = tyre_spec })
    end
    local T, n
    local win = opts["--window"]
    local rate = opts["--rate"]
    if win == "thesis" then T, n = sim.thesis.t_end, sim.thesis.n_samples
    else
      if win == "passage" then T = (croad:length() + L) / v + opts["--settle"]
      else T = win end
      n = math.floor(T * rate + 0.5) + 1
    end
    local header, rows
    local slope = opts["--slope"]
    if slope and model then die("profile: --slope is for the road's tracks; with --model each input is its own column") end
    if model then
      -- the inputs as the simulator computes them (tracks, bands and delays)
      header, rows = road.model_profile(fit, v, T, n)
    else
      header = { "t_s", "x_m", "front_m", "rear_m" }
      local two = desc.two_tracks
      if two then header = { "t_s", "x_m", "front_m", "rear_m", "front_right_m", "rear_right_m" } end
      if slope then
        for _, h in ipairs(two and { "front_slope", "rear_slope", "front_right_slope", "rear_right_slope" }
                              or { "front_slope", "rear_slope" }) do header[#header + 1] = h end
      end
      rows = {}
      for k = 0, n - 1 do
        local t = k == n - 1 and T or k * (T / (n - 1))
        local row = { t, info.origin + v * t, (croad:eval(2, v * t)), (croad:eval(2, v * t - L)) }
        if two then row[5], row[6] = (croad:eval(1, v * t)), (croad:eval(1, v * t - L)) end
        if slope then
          row[#row + 1] = (croad:slope(2, v * t))
          row[#row + 1] = (croad:slope(2, v * t - L))
          if two then
            row[#row + 1] = (croad:slope(1, v * t))
            row[#row + 1] = (croad:slope(1, v * t - L))
          end
        end
        rows[k + 1] = row
      end
    end
    M.emit(require("hd.csv").format(header, rows), opts["--csv"], "--csv")
    if opts["--svg"] or opts["--png"] then
      local series = { { title = "front", x = 2, y = 3 }, { title = "rear", x = 2, y = 4 } }
      if model then
        series = {}
        for j, r in ipairs(model.inputs) do series[j] = { title = r.name, x = 2, y = 2 + j } end
      end
      M.figure(opts["--svg"] or opts["--png"], opts["--svg"] and "--svg" or "--png", {
        header = header, rows = rows,
        title = string.format("wheel inputs (%s) at %g km/h", input, kmh),
        xlabel = "front wheel position x (m)", ylabel = "wheel input (m)",
        series = series,
      })
    end
    return status.OK
  end,
}

command {
  name = "weighting", usage = "humpdyn weighting NAME --freqs F1,F2,... [--phase]   (NAME: " ..
    table.concat(sim.weighting_names(), " ") .. ")",
  summary = "the gain (and phase) of a frequency weighting, as the metrics integrate it", args = { 1, 1 },
  options = { { name = "--freqs", kind = "text", arg = "F1,F2,...", unit = "Hz", required = "--freqs F1,F2,... is required",
                descr = "the frequencies" },
              { name = "--phase", kind = "flag", descr = "also the phase (degrees)" }, C["--csv"] },
  run = function(opts, pos)
    local name = pos[1]
    local known = sim.weighting_names()
    local ok = false
    for _, k in ipairs(known) do if k == name then ok = true end end
    if not ok then die("weighting: unknown weighting '%s' (known: %s)", name, table.concat(known, ", ")) end
    local header = { "f_hz", "gain" }
    if opts["--phase"] then header[3] = "phase_deg" end
    local rows = {}
    for item in opts["--freqs"]:gmatch("[^,]+") do
      local f = tonumber(item)
      if not f or not (f > 0) or f == math.huge then die("--freqs: '%s' is not a positive frequency", item) end
      local g, ph = sim.weighting(name, f)
      rows[#rows + 1] = { f, g, opts["--phase"] and math.deg(ph) or nil }
    end
    M.emit(require("hd.csv").format(header, rows), opts["--csv"], "--csv")
    return status.OK
  end,
}

command {
  name = "modes", usage = "humpdyn modes MODEL [--set NAME=VALUE]... [--json]",
  summary = "natural frequencies, damping ratios and mode shapes", args = { 1, 1 },
  options = { C["--set"], { name = "--json", kind = "flag", descr = "as JSON" }, O.max_dof, O.budget },
  run = function(opts, pos)
    local model = models.load(pos[1])
    local values = models.gen(model).derive.values(model, opts["--set"])
    local modal = require "hd.modal"
    local undamped, damped = modal.modes(model, values)
    if opts["--json"] then
      local json = require "gen.json"
      local hz, shapes = {}, {}
      for k, u in ipairs(undamped) do
        hz[k] = u.f_hz
        local vec = {}
        for i, c in ipairs(model.coords) do vec[i] = { c.name, u.shape[i] } end
        shapes[k] = { tostring(k), json.object({ { "label", u.label }, { "f_hz", u.f_hz }, { "vector", json.object(vec) } }) }
      end
      local dl = {}
      for k, d in ipairs(damped) do
        dl[k] = json.object({ { "f_hz", d.f_hz }, { "zeta", d.zeta }, { "label", d.label }, { "f_damped_hz", d.f_damped_hz } })
      end
      io.write(json.encode(json.object({ { "model", model.name }, { "undamped_hz", hz }, { "damped", dl },
        { "shapes", json.object(shapes) } }), "  "), "\n")
      return status.OK
    end
    io.write(string.format("modes of %s\n\nundamped (K v = w^2 M v):\n", model.name))
    for k, u in ipairs(undamped) do io.write(string.format("  %2d  %8.4f Hz  %s\n", k, u.f_hz, u.label)) end
    io.write("\ndamped (state matrix):\n")
    for k, d in ipairs(damped) do
      io.write(string.format("  %2d  %8.4f Hz  zeta %6.4f  %s\n", k, d.f_hz, d.zeta, d.label))
    end
    return status.OK
  end,
}

command {
  name = "frf",
  usage = "humpdyn frf MODEL --from INPUT[,INPUT...]|all --to OUTPUT --freqs F1,F2,...|A:B:N [--speed KMH] [--weighting W] [--set NAME=VALUE]... [--csv FILE] [--svg FILE]",
  summary = "frequency responses from road inputs to an output (with the wheelbase phase at a speed)", args = { 1, 1 },
  options = { C["--set"], O.max_dof, O.budget, { name = "--from", kind = "text", arg = "INPUT[,INPUT...]|all",
                       required = "--from INPUT[,INPUT...] (or all) is required", descr = "the road inputs, in phase" },
              { name = "--to", kind = "text", arg = "OUTPUT", required = "--to OUTPUT is required", descr = "the output" },
              { name = "--freqs", kind = "text", arg = "F1,F2,...|A:B:N", unit = "Hz",
                required = "--freqs is required: F1,F2,... or A:B:N (N log-spaced)",
                descr = "the frequencies (A:B:N: N log-spaced)" },
              O.speed, { name = "--weighting", kind = "choice", choices = weightings("Wk", { "Wm", "ISO2631-5" }),
                         default_text = "unweighted", descr = "weight the response" }, C["--csv"], O.svg, O.png },
  run = function(opts, pos)
    local model = models.load(pos[1])
    local values = models.gen(model).derive.values(model, opts["--set"])
    local modal = require "hd.modal"
    local from = {}
    for name in opts["--from"]:gmatch("[^,]+") do from[#from + 1] = name end
    local v
    if opts["--speed"] then v = one_speed("frf", opts) / 3.6 end
    local res = modal.frf(model, values, from, opts["--to"], modal.freqs(opts["--freqs"]), v, opts["--weighting"])
    local header = { "f_hz", "gain", "phase_deg", "re", "im" }
    local rows = {}
    for i, r in ipairs(res) do rows[i] = { r.f, r.gain, r.phase, r.re, r.im } end
    M.emit(require("hd.csv").format(header, rows), opts["--csv"], "--csv")
    if opts["--svg"] or opts["--png"] then
      local unit = ""
      for _, o in ipairs(model.outputs) do if o.name == opts["--to"] then unit = o.unit end end
      M.figure(opts["--svg"] or opts["--png"], opts["--svg"] and "--svg" or "--png", {
        header = header, rows = rows,
        title = string.format("%s: %s from %s%s", model.name, opts["--to"], opts["--from"],
          v and string.format(" at %g km/h", v * 3.6) or ""),
        xlabel = "frequency (Hz)", ylabel = "gain (" .. unit .. " per m of road)",
        logscale = "xy",
        series = { { title = "gain", x = 1, y = 2 } },
      })
    end
    return status.OK
  end,
}

command {
  name = "bench", usage = "humpdyn bench [--reps N] [--calls N] [--study-runs N]",
  summary = "measured performance figures, side by side in one run",
  options = { { name = "--reps", kind = "count", arg = "N", default = 7, descr = "repetitions of each figure" },
              { name = "--calls", kind = "count", arg = "N", default = 2000000, descr = "right-hand-side calls per repetition" },
              { name = "--study-runs", kind = "count", arg = "N", min = 0, default = 3,
                descr = "runs of the thesis reproduction (0: none)" } },
  run = function(opts)
    return require("hd.benchmark").run({ reps = opts["--reps"], calls = opts["--calls"], study_runs = opts["--study-runs"] })
  end,
}

-- The summary line of a study run (run and merge).
local function study_summary(name, ctx, extra)
  io.stderr:write(string.format("humpdyn: study %s: %d cases in %.1f s (%.0f cases/s)%s, %d failed; %s\n",
    name, ctx.cases_run, ctx.wall_s, ctx.cases_run / math.max(ctx.wall_s, 1e-9),
    (ctx.cases_resumed or 0) > 0 and string.format(", %d of them from the journal or repeated", ctx.cases_resumed) or "",
    ctx.failed, extra or string.format("%d files in %s", #ctx.files, ctx.out)))
  if ctx.failed > 0 then
    status.raise(status.NUMERIC, "%d cases failed (their rows say why in the status column)", ctx.failed)
  end
  return status.OK
end

command {
  name = "run", usage = "humpdyn run STUDY.lua [-j N] [--out DIR] [--budget INSTRUCTIONS] [--unsafe] [--shard I/N] [--grace SECONDS]",
  interruptible = true,
  summary = "run a study: its cases, CSV files, figures and report", args = { 1, 1 },
  options = { C["-j"], O.out, { name = "--budget", kind = "count", arg = "INSTRUCTIONS", what = " of instructions",
                               default_text = "2e9", descr = "the study script's instruction budget" },
              O.unsafe, { name = "--shard", kind = "text", arg = "I/N", default_text = "every case",
                          descr = "only shard I of N of the cases" }, O.max_dof, O.grace },
  run = function(opts, pos)
    local path = pos[1]
    if not sys.exists(path) then die("run: cannot open study file %s", path) end
    local shard
    if opts["--shard"] then shard = { require("hd.shard").parse_spec(opts["--shard"]) } end
    local name = path:match("([^/]+)%.lua$") or "study"
    local ctx = require("hd.study").run(path, {
      out = opts["--out"] or ("out/" .. name .. (shard and "/shards" or "")), threads = opts["-j"], progress = sys.isatty(2),
      budget = opts["--budget"], unsafe = opts["--unsafe"] and true or nil, shard = shard,
    })
    if shard then
      return study_summary(name, ctx, string.format("shard %d of %d: %d cases of its own, in %s", shard[1], shard[2],
        ctx.shard.owned, ctx.journal_path))
    end
    return study_summary(name, ctx)
  end,
}

command {
  name = "merge", usage = "humpdyn merge DIR... [--out DIR] [-j N] [--unsafe] [--grace SECONDS]",
  interruptible = true,
  summary = "merge the shards of a study into the outputs of a single run", args = { 1, math.huge },
  options = { C["-j"], O.out, O.unsafe, O.max_dof, O.grace },
  run = function(opts, pos)
    local sh = require "hd.shard"
    local study, entries, sources, info = sh.collect(pos)
    if info.unsafe and not opts["--unsafe"] then
      die("merge: the shards ran the study with --unsafe; merge it with --unsafe too")
    end
    if not sys.exists(study) then die("merge: the shards ran %s, which is not there any more", study) end
    local name = study:match("([^/]+)%.lua$") or "study"
    for _, s in ipairs(info.stopped) do io.stderr:write("humpdyn: note: ", s, "\n") end
    for _, s in ipairs(info.notes) do io.stderr:write("humpdyn: note: ", s, "\n") end
    local ctx = require("hd.study").run(study, {
      out = opts["--out"] or ("out/" .. name), threads = opts["-j"], progress = sys.isatty(2),
      preload = entries, expect_sources = sources, shards_stopped = #info.stopped > 0, unsafe = opts["--unsafe"] and true or nil,
    })
    local computed = ctx.cases_run - (ctx.cases_resumed or 0)
    if computed > 0 then
      io.stderr:write(string.format("humpdyn: note: merge: %d cases were in no shard and were computed here\n", computed))
    end
    return study_summary(name, ctx, string.format("merged %d shards (%d cases); %d files in %s", info.shards, info.cases,
      #ctx.files, ctx.out))
  end,
}

command {
  name = "slurm",
  usage = "humpdyn slurm STUDY.lua --tasks N [--out DIR] [--partition P] [--time T] [--cpus-per-task C] [--unsafe] [--submit]",
  summary = "Slurm job scripts of a sharded study: an array of shards and a merge after it", args = { 1, 1 },
  options = { { name = "--tasks", kind = "count", arg = "N", what = " of array tasks",
                required = "--tasks N is required (the number of array tasks, one shard each)",
                descr = "array tasks, one shard each" }, O.out,
              { name = "--partition", kind = "text", arg = "P", default_text = "the cluster's default",
                descr = "Slurm partition" },
              { name = "--time", kind = "text", arg = "T", default_text = "the partition's limit",
                descr = "Slurm time limit per task" },
              { name = "--cpus-per-task", kind = "count", arg = "C", default = 1, descr = "threads per task" },
              { name = "--submit", kind = "flag", descr = "submit them with sbatch" }, O.unsafe },
  run = function(opts, pos)
    local path = pos[1]
    if not sys.exists(path) then die("slurm: cannot open study file %s", path) end
    local tasks = opts["--tasks"]
    local name = path:match("([^/]+)%.lua$") or "study"
    local sh = require "hd.shard"
    local rp, mp, dir = sh.write_slurm { study = path, tasks = tasks, out = opts["--out"] or ("out/" .. name), name = name,
      partition = opts["--partition"], time = opts["--time"], cpus = opts["--cpus-per-task"], unsafe = opts["--unsafe"] }
    io.write(rp, "\n", mp, "\n")
    if opts["--submit"] then
      local a, b = sh.submit(rp, mp)
      io.write(string.format("submitted: array job %s (%d tasks), merge job %s after it; results in %s\n", a, tasks, b, dir))
    else
      io.write(string.format("submit with: jid=$(sbatch --parsable %s) && sbatch --dependency=afterok:$jid %s\n", rp, mp))
    end
    return status.OK
  end,
}

command {
  name = "metrics", usage = "humpdyn metrics [--markdown]",
  summary = "the metrics catalogue: every metric's key, column, unit, signal and meaning",
  options = { { name = "--markdown", kind = "flag", descr = "as the Markdown table of docs/metrics.md" } },
  run = function(opts)
    local metrics = require "hd.metrics"
    if opts["--markdown"] then
      io.write(metrics.markdown())
      return status.OK
    end
    -- columns as wide as their widest entry, so every row lines up
    local rows, width = {}, { 0, 0, 0, 0 }
    for _, e in ipairs(metrics.list) do
      local unit = e.unit ~= "" and e.unit or "-"
      if e.unit_g then unit = unit .. " (g: " .. e.unit_g .. ")" end
      local r = { e.key, e.column, unit, e.source, e.description }
      for k = 1, 4 do width[k] = math.max(width[k], #r[k]) end
      rows[#rows + 1] = r
    end
    local fmt = string.format("%%-%ds  %%-%ds  %%-%ds  %%-%ds  %%s\n", width[1], width[2], width[3], width[4])
    for _, r in ipairs(rows) do io.write(string.format(fmt, table.unpack(r))) end
    return status.OK
  end,
}

-- The exit statuses (src/main.c decides them from hd.status; this is
-- their one description, for help and the manual page).
M.EXIT = {
  { code = "0", meaning = "success" },
  { code = "1", meaning = "a check or comparison failed (compare, a test script)" },
  { code = "2", meaning = "bad input: the message names the file and line, or the option; a parameter check of the model" },
  { code = "3", meaning = "a case could not be computed (a numerical failure, out of memory): the case is named; " ..
    "in a sweep or study the other cases still run and the failed row says why in its status column" },
  { code = "128+N", meaning = "stopped by signal N (SIGINT, SIGTERM); a study resumes from its journal" },
}

-- The commands in the order help and the manual page list them.
local function command_names()
  local names = {}
  for k in pairs(commands) do names[#names + 1] = k end
  table.sort(names)
  return names
end

command {
  name = "help", usage = "humpdyn help [COMMAND]", summary = "this list, or one command's options (as COMMAND --help)",
  args = { 0, 1 },
  run = function(_, pos)
    if pos[1] then
      local c = commands[pos[1]]
      if not c then die("help: no command '%s' (try 'humpdyn help')", pos[1]) end
      io.write(options.help(c))
      return status.OK
    end
    io.write("humpdyn: vehicle ride models from Lua descriptions, compiled to C, over speed humps\n\n")
    for _, k in ipairs(command_names()) do io.write("  ", commands[k].usage, "\n") end
    io.write("  humpdyn --version\n")
    io.write("\n'humpdyn help COMMAND' or 'humpdyn COMMAND --help': the command's options, their defaults and units;\n")
    io.write("'man humpdyn' after make install (or 'humpdyn man | man -l -') has them all.\n")
    local codes = {}
    for _, e in ipairs(M.EXIT) do codes[#codes + 1] = e.code .. " " .. e.meaning:match("^[^:(;]*"):gsub("%s+$", "") end
    io.write("\nexit status: ", table.concat(codes, ", "), "\n")
    return status.OK
  end,
}

-- `humpdyn --version`: the version, the git description of the build and
-- the libraries it runs with.
function M.version_text()
  local v = require("hd.version").info()
  return string.format("humpdyn %s (git %s)\n%s, GSL %s, libmatio %s\n", v.humpdyn, v.git, v.lua, v.gsl, v.matio)
end

-- The manual page humpdyn.1 from the command tables (hd.manpage).
function M.manpage()
  local v = require("hd.version").info()
  local list = {}
  for _, k in ipairs(command_names()) do list[#list + 1] = commands[k] end
  return require("hd.manpage").render {
    program = "humpdyn", section = 1, version = v.humpdyn, date = v.date,
    summary = "vehicle ride models from Lua descriptions, compiled to C, over speed humps",
    description = {
      "humpdyn turns a vehicle ride model written as a short Lua description into optimised C " ..
        "(M, C, K and the road-input matrices derived from the model's energies by Lagrange's equations), " ..
        "integrates it with GSL's odeiv2 over a road of humps, and evaluates speed-hump studies with " ..
        "whole-body-vibration metrics (VDV, peak acceleration and jerk; ISO 2631-1 and ISO 2631-5).",
      "Results are CSV (a header naming each column's unit), MAT files (--mat), FMI 2.0 FMUs (humpdyn fmu), " ..
        "figures (SVG, PNG, with their gnuplot scripts) and, for studies, one self-contained HTML report.",
      "Every option below is listed with its default and unit, from the same tables the parser reads; " ..
        "'humpdyn help COMMAND' and 'humpdyn COMMAND --help' print them too.",
    },
    commands = list,
    extra_synopsis = { "humpdyn --version" },
    sections = {
      { title = "environment", paragraphs = {
        "XDG_CACHE_HOME: compiled models are cached in $XDG_CACHE_HOME/humpdyn (default ~/.cache/humpdyn).",
        "CC: the C compiler of models that are not compiled in, and of FMUs (default cc).",
        "HUMPDYN_DEBUG: set, an internal error prints a traceback.",
      } },
      { title = "see also", paragraphs = {
        "README.md (install, the thesis reproduction, a new model, a new study), docs/design.md (the design, " ..
          "conventions and formats), docs/metrics.md (the metrics catalogue, as 'humpdyn metrics --markdown'), " ..
          "in humpdyn's source repository.",
      } },
    },
    exit = M.EXIT,
  }
end

command {
  name = "man", usage = "humpdyn man [-o FILE]",
  summary = "the manual page humpdyn.1 (man(7)), from the same option tables (make install installs it)",
  options = { { name = "-o", kind = "text", arg = "FILE", default_text = "standard output", descr = "write here" } },
  run = function(opts)
    M.emit(M.manpage(), opts["-o"], "-o")
    return status.OK
  end,
}

function M.main(args)
  local name = args[1]
  -- main.c catches SIGINT and SIGTERM from the start: a command that
  -- stops on them (interruptible) keeps that through its set-up; any
  -- other gets the signals' default actions back, after a signal that
  -- came already has ended it
  local c0 = type(name) == "string" and commands[name]
  if not (c0 and c0.interruptible) then
    local sig = sim.interrupted()
    if sig then status.interrupted(sig, "interrupted by signal %d before the command started", sig) end
    sim.catch_interrupts(false)
  end
  if name == "--version" then
    if #args > 1 then die("--version takes no arguments") end
    io.write(M.version_text())
    return status.OK
  end
  if name == nil or name == "-h" or name == "--help" then return commands.help.run({}, {}) end
  local c = commands[name]
  if not c then die("unknown command '%s' (try 'humpdyn help')", name) end
  local rest = { table.unpack(args, 2) }
  if c.raw then return c.run(rest) end
  local opts, pos = options.parse(c, rest)
  if opts["--help"] then
    io.write(options.help(c))
    return status.OK
  end
  -- limits of what a model file and a road expression may cost
  if opts["--max-dof"] then models.MAX_DOF = opts["--max-dof"] end
  if opts["--budget"] and c.name ~= "run" then
    models.BUDGET = opts["--budget"]
    require("hd.road").BUDGET = opts["--budget"]
  end
  if not c.interruptible then return c.run(opts, pos) end
  -- SIGINT and SIGTERM are caught from the start of the command, not only
  -- while its cases integrate: one that comes while the model loads or
  -- the cases are built is seen by the run (it then runs none) and the
  -- command ends as interrupted, writing nothing
  sim.catch_interrupts(true, math.tointeger(opts["--grace"] or M.GRACE))
  local r = table.pack(pcall(c.run, opts, pos))
  local sig = sim.interrupted()
  sim.catch_interrupts(false)
  if not r[1] then error(r[2], 0) end
  if sig then status.interrupted(sig, "interrupted by signal %d: nothing written", sig) end
  return table.unpack(r, 2, r.n)
end

M.commands = commands

return M
