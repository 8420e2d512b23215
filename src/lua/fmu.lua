-- src/lua/fmu.lua (hd.fmu): FMI 2.0 Model Exchange FMUs of models
-- (`humpdyn fmu MODEL -o NAME.fmu`).
--
-- An FMU is a ZIP archive of
--   modelDescription.xml         the variables and their dependencies (below)
--   binaries/linux64/NAME.so     the model's generated C and the FMI wrapper, compiled
--   sources/                     model.c (generated), model.h, fmu2.c and fmi2.h (the
--                                wrapper, src/fmu/), fmu_model.h (this FMU's layout)
--   documentation/index.html     what the variables are and how to drive them
--
-- The variables, in value-reference order (vr = index - 1), are those of
-- src/fmu/fmu2.c: the coordinates q and their rates der(q) (the
-- continuous states, x = [q; der(q)] as in the generated code), the
-- accelerations der(q,2) (the derivatives of der(q); der(q) is itself the
-- derivative of q), the road inputs u, their rates der(u) where a damper
-- meets the road, the model's outputs, its parameters (tunable; start
-- values with --set applied) and, as calculated parameters, where each
-- road input acts (x_u forward, y_u left of the body reference), so an
-- importer can delay the road for each axle.  layout() computes the
-- value-reference blocks once; fmu_model.h and the XML are both written
-- from it.  Dependencies in ModelStructure are structural (symbolic
-- Jacobians of the derivation), so they hold for any parameter values.

local sys = require "hd.os"
local host = require "hd.host"
local status = require "hd.status"
local derive = require "gen.derive"

local M = {}

local die = status.die

-- Text for XML and HTML: valid UTF-8 (else bytes above 127 become ?),
-- control characters as spaces, & < > " ' escaped.  The one escaper of
-- strings that come from a model file into an FMU.
local ESC = { ["&"] = "&amp;", ["<"] = "&lt;", [">"] = "&gt;", ['"'] = "&quot;", ["'"] = "&apos;" }
local function esc(s)
  s = tostring(s or "")
  if not utf8.len(s) then s = s:gsub("[\128-\255]", "?") end
  return (s:gsub("%c", " "):gsub("[&<>\"']", ESC))
end
M.escape = esc

local function num(x) return string.format("%.17g", x) end

-- Does a damper meet the road (the equations or an output use u')?
local function uses_rates(model)
  for _, el in ipairs(model.elements) do
    if el.kind == "damper" then
      for _, e in ipairs(el.Ju) do if not e:is_zero() then return true end end
    end
  end
  return false
end

-- Value-reference blocks: first vr of each, in order; END is one past.
function M.layout(model, rates)
  local n, m = #model.coords, #model.inputs
  local L = { Q = 0, V = n, ACC = 2 * n, U = 3 * n, UD = 3 * n + m }
  L.Y = L.UD + (rates and m or 0)
  L.P = L.Y + #model.outputs
  L.GX = L.P + #model.params
  L.GY = L.GX + m
  L.END = L.GY + m
  return L
end

-- The independent coordinates a kinematic output (of a point along its
-- axis, or of a motion) involves: its form's non-zero coefficients, after
-- the constraints' elimination (derive.output_form, the generator's own).
local function output_coords(model, o)
  local f = derive.output_form(model, o)
  local out = {}
  for i, c in ipairs(model.coords) do
    local a = f.c[c.name]
    if a and not a:is_zero() then out[#out + 1] = i end
  end
  return out
end

local OUTPUT_WHAT = { accel = "vertical acceleration of", velocity = "vertical velocity of",
                      position = "vertical position of", deflection = "deflection of element",
                      force = "force in element", load = "load in element" }

-- The scalar variables (index order) and their dependencies.
function M.variables(model, values)
  local n, m = #model.coords, #model.inputs
  local rates = uses_rates(model)
  local L = M.layout(model, rates)
  local vars, names = {}, {}
  local function add(v)
    if names[v.name] then die("fmu: two variables would be named %s", v.name) end
    names[v.name] = true
    v.index = #vars + 1
    vars[v.index] = v
    return v
  end
  local q, v, a, u, ud = {}, {}, {}, {}, {}
  for i, c in ipairs(model.coords) do
    q[i] = add { name = c.name, causality = "local", variability = "continuous", initial = "exact", start = 0,
                 unit = c.unit, description = "coordinate " .. c.name .. " (from the static equilibrium)" }
  end
  for i, c in ipairs(model.coords) do
    v[i] = add { name = "der(" .. c.name .. ")", causality = "local", variability = "continuous", initial = "exact",
                 start = 0, unit = c.unit .. "/s", derivative = q[i].index, description = "rate of " .. c.name }
  end
  for i, c in ipairs(model.coords) do
    a[i] = add { name = "der(" .. c.name .. ",2)", causality = "local", variability = "continuous",
                 initial = "calculated", unit = c.unit .. "/s^2", derivative = v[i].index,
                 description = "acceleration of " .. c.name }
  end
  -- an input is a road height (m) or, for a longitudinal tyre force, the
  -- effective slope of the road under a height input (dimensionless)
  for j, r in ipairs(model.inputs) do
    if r.kind == "slope" then
      u[j] = add { name = r.name, causality = "input", variability = "continuous", start = 0, unit = "1",
                   description = "effective road slope dh/ds under input " .. r.of.name ..
                     " (dimensionless, rising ahead positive; tilts its longitudinal tyre force)" }
    else
      u[j] = add { name = r.name, causality = "input", variability = "continuous", start = 0, unit = "m",
                   description = "road height under input " .. r.name .. " (m, up; at x_" .. r.name .. ", y_" .. r.name .. ")" }
    end
  end
  if rates then
    for j, r in ipairs(model.inputs) do
      local slope = r.kind == "slope"
      ud[j] = add { name = "der(" .. r.name .. ")", causality = "input", variability = "continuous", start = 0,
                    unit = slope and "1/s" or "m/s", description = slope and ("rate of the effective slope " .. r.name)
                      or ("rate of the road height " .. r.name .. " (a damper meets the road here)") }
    end
  end
  local y = {}
  for k, o in ipairs(model.outputs) do
    y[k] = add { name = o.name, causality = "output", variability = "continuous", initial = "calculated", unit = o.unit,
                 description = OUTPUT_WHAT[o.kind] .. " " .. tostring(o.target) }
  end
  for _, p in ipairs(model.params) do
    add { name = p.name, causality = "parameter", variability = "tunable", start = values[p.name], unit = p.unit,
          description = p.descr }
  end
  for _, side in ipairs({ { "x_", "forward" }, { "y_", "left" } }) do
    for _, r in ipairs(model.inputs) do
      add { name = side[1] .. r.name, causality = "calculatedParameter", variability = "tunable", initial = "calculated",
            unit = "m", description = "where input " .. r.name .. " acts: " .. side[2] .. " of the body reference" }
    end
  end
  assert(#vars == L.END, "fmu: the variables do not fill the layout")

  -- dependencies: the mass matrix couples coordinates within its blocks
  -- (M^-1 is structurally full within each connected block)
  local block = {}
  for i = 1, n do block[i] = i end
  local function find(i) while block[i] ~= i do i = block[i] end return i end
  for i = 1, n do
    for j = 1, n do
      if not model.M[i][j]:is_zero() then block[find(i)] = find(j) end
    end
  end
  -- an element's force depends on its deflection (springs, and contact
  -- dampers, which act only while in contact) and its rate (dampers)
  local function element_deps(el, set)
    local pos = el.kind == "spring" or el.law.kind == "contact"
    local rate = el.kind == "damper"
    for k = 1, n do
      if not el.J[k]:is_zero() then
        if pos then set[q[k].index] = true end
        if rate then set[v[k].index] = true end
      end
    end
    for j = 1, m do
      if not el.Ju[j]:is_zero() then
        if pos then set[u[j].index] = true end
        if rate then set[ud[j].index] = true end
      end
    end
  end
  local acc = {}
  for i = 1, n do
    local set = {}
    for _, el in ipairs(model.elements) do
      for k = 1, n do
        if not el.J[k]:is_zero() and find(k) == find(i) then element_deps(el, set) break end
      end
    end
    acc[i] = set
  end
  local function union(dst, src) for k in pairs(src) do dst[k] = true end end
  for i = 1, n do
    v[i].deps = { [v[i].index] = true }
    a[i].deps = acc[i]
  end
  for k, o in ipairs(model.outputs) do
    local set = {}
    if o.kind == "deflection" or o.kind == "force" or o.kind == "load" then
      local el
      for _, e in ipairs(model.elements) do if e.name == o.target then el = e end end
      if o.kind == "deflection" then
        element_deps({ kind = "spring", law = { kind = "linear" }, J = el.J, Ju = el.Ju }, set)
      else
        element_deps(el, set)
      end
    else
      local coords = {}
      if o.coord then
        for i, c in ipairs(model.coords) do if c.name == o.coord then coords[1] = i end end
      else
        coords = output_coords(model, o)
      end
      for _, i in ipairs(coords) do
        if o.kind == "accel" then union(set, acc[i])
        elseif o.kind == "velocity" then set[v[i].index] = true
        else set[q[i].index] = true end
      end
    end
    y[k].deps = set
  end
  return vars, { layout = L, rates = rates, q = q, v = v, a = a, u = u, ud = ud, y = y }
end

local function dep_list(set)
  local list = {}
  for k in pairs(set) do list[#list + 1] = k end
  table.sort(list)
  for i, k in ipairs(list) do list[i] = tostring(k) end
  return table.concat(list, " ")
end

-- Unit definitions: each unit string used, with its SI base units where
-- it is a product of kg, m, s, rad and N with integer powers ("N*s/m",
-- "kg*m^2", "m/s^2"); a unit it cannot read is defined by name only.
local BASE = { kg = { kg = 1 }, m = { m = 1 }, s = { s = 1 }, rad = { rad = 1 }, N = { kg = 1, m = 1, s = -2 },
               ["1"] = {} }
local function base_units(unit)
  local exps, sign = {}, 1
  local ok = true
  for op, factor in ("*" .. unit):gmatch("([*/])([^*/]+)") do
    sign = op == "/" and -1 or 1
    local name, pow = factor:match("^([%a%d]+)%^?(%-?%d*)$")
    local b = name and BASE[name]
    if not b then ok = false break end
    pow = (pow == "" and 1 or tonumber(pow)) * sign
    for k, e in pairs(b) do exps[k] = (exps[k] or 0) + e * pow end
  end
  return ok and exps or nil
end

local function unit_definitions(vars)
  local seen, list = {}, {}
  for _, v in ipairs(vars) do
    if v.unit and v.unit ~= "" and not seen[v.unit] then seen[v.unit] = true; list[#list + 1] = v.unit end
  end
  table.sort(list)
  local out = { "  <UnitDefinitions>" }
  for _, unit in ipairs(list) do
    local b = base_units(unit)
    if b then
      local attrs = {}
      for _, k in ipairs({ "kg", "m", "s", "rad" }) do
        if b[k] and b[k] ~= 0 then attrs[#attrs + 1] = string.format('%s="%d"', k, b[k]) end
      end
      out[#out + 1] = string.format('    <Unit name="%s"><BaseUnit %s/></Unit>', esc(unit), table.concat(attrs, " "))
    else
      out[#out + 1] = string.format('    <Unit name="%s"/>', esc(unit))
    end
  end
  out[#out + 1] = "  </UnitDefinitions>"
  return #list > 0 and table.concat(out, "\n") or nil
end

-- modelDescription.xml (GUID placeholder @GUID@); events: the names of
-- the model's switching functions, in the generated code's order.
function M.model_description(model, vars, info, tool, events)
  local w = {}
  local function line(s) w[#w + 1] = s end
  local n_event = #events
  line('<?xml version="1.0" encoding="UTF-8"?>')
  line(string.format('<fmiModelDescription fmiVersion="2.0" modelName="%s" guid="@GUID@" description="%s" ' ..
    'generationTool="%s" variableNamingConvention="structured" numberOfEventIndicators="%d">',
    esc(model.name), esc(model.title or model.name), esc(tool), n_event))
  line(string.format('  <ModelExchange modelIdentifier="%s" canGetAndSetFMUstate="true" canSerializeFMUstate="true" ' ..
    'providesDirectionalDerivative="false">', esc(model.name)))
  line('    <SourceFiles><File name="model.c"/><File name="fmu2.c"/></SourceFiles>')
  line("  </ModelExchange>")
  local units = unit_definitions(vars)
  if units then line(units) end
  line('  <LogCategories><Category name="logStatusError" description="errors"/></LogCategories>')
  line('  <DefaultExperiment startTime="0" stopTime="2" tolerance="1e-06"/>')
  line("  <ModelVariables>")
  for _, v in ipairs(vars) do
    line(string.format('    <!-- index %d --><ScalarVariable name="%s" valueReference="%d" description="%s" causality="%s" ' ..
      'variability="%s"%s>', v.index, esc(v.name), v.index - 1, esc(v.description), v.causality, v.variability,
      v.initial and string.format(' initial="%s"', v.initial) or ""))
    local attrs = {}
    if v.unit and v.unit ~= "" then attrs[#attrs + 1] = string.format('unit="%s"', esc(v.unit)) end
    if v.derivative then attrs[#attrs + 1] = string.format('derivative="%d"', v.derivative) end
    if v.start then attrs[#attrs + 1] = string.format('start="%s"', num(v.start)) end
    line(string.format("      <Real %s/>", table.concat(attrs, " ")))
    line("    </ScalarVariable>")
  end
  line("  </ModelVariables>")
  line("  <ModelStructure>")
  if #info.y > 0 then
    line("    <Outputs>")
    for _, y in ipairs(info.y) do
      line(string.format('      <Unknown index="%d" dependencies="%s"/>', y.index, dep_list(y.deps)))
    end
    line("    </Outputs>")
  end
  line("    <Derivatives>")
  for _, list in ipairs({ info.v, info.a }) do
    for _, d in ipairs(list) do line(string.format('      <Unknown index="%d" dependencies="%s"/>', d.index, dep_list(d.deps))) end
  end
  line("    </Derivatives>")
  -- outputs, the calculated derivatives and the calculated parameters,
  -- by index; dependencies left out (they depend on every known)
  line("    <InitialUnknowns>")
  for _, v in ipairs(vars) do
    if v.causality == "output" or v.causality == "calculatedParameter" or (v.derivative and v.initial == "calculated") then
      line(string.format('      <Unknown index="%d"/>', v.index))
    end
  end
  line("    </InitialUnknowns>")
  line("  </ModelStructure>")
  line("</fmiModelDescription>")
  return table.concat(w, "\n") .. "\n"
end

-- fmu_model.h: the GUID, the sizes, the value-reference blocks and the
-- parameters' start values, for fmu2.c.
function M.layout_header(model, values, L, guid, n_event)
  local w = { "/* fmu_model.h: written by humpdyn fmu for model " .. model.name .. ": do not edit.",
              "   Value references: one block per kind, in this order (see fmu2.c). */",
              "#ifndef HD_FMU_MODEL_H", "#define HD_FMU_MODEL_H", "" }
  w[#w + 1] = string.format('#define HD_FMU_MODEL "%s"', model.name)
  w[#w + 1] = string.format('#define HD_FMU_GUID "%s"', guid)
  w[#w + 1] = string.format("#define HD_FMU_N_DOF %d", #model.coords)
  w[#w + 1] = string.format("#define HD_FMU_N_INPUT %d", #model.inputs)
  w[#w + 1] = string.format("#define HD_FMU_N_OUTPUT %d", #model.outputs)
  w[#w + 1] = string.format("#define HD_FMU_N_PARAM %d", #model.params)
  w[#w + 1] = string.format("#define HD_FMU_N_EVENT %d", n_event)
  for _, k in ipairs({ "Q", "V", "ACC", "U", "UD", "Y", "P", "GX", "GY", "END" }) do
    w[#w + 1] = string.format("#define HD_FMU_VR_%s %du", k, L[k])
  end
  local starts = {}
  for i, p in ipairs(model.params) do starts[i] = num(values[p.name]) end
  w[#w + 1] = ""
  w[#w + 1] = string.format("static const double hd_fmu_param_start[] = {%s};",
    #starts > 0 and table.concat(starts, ", ") or "0.0")
  w[#w + 1] = ""
  w[#w + 1] = "#endif"
  return table.concat(w, "\n") .. "\n"
end

-- documentation/index.html
function M.documentation(model, vars, info, tool, events)
  local w = {}
  local function line(s) w[#w + 1] = s end
  line('<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>' .. esc(model.name) .. " (FMU)</title>")
  line("<style>body{font-family:sans-serif;max-width:60em;margin:2em auto;line-height:1.4}" ..
    "td,th{padding:0.2em 0.6em;border-bottom:1px solid #ddd;text-align:left}code{background:#f4f4f4}</style></head><body>")
  line("<h1>" .. esc(model.name) .. "</h1><p>" .. esc(model.title or "") .. "</p>")
  line("<p>An FMI 2.0 Model Exchange FMU written by " .. esc(tool) .. " from the model file <code>" ..
    esc(model.file) .. "</code>. The importer integrates it; the FMU contains no integrator (and no GSL): " ..
    "<code>sources/</code> holds all its C code, which uses only the C standard library and libm.</p>")
  line("<h2>Conventions</h2><ul>" ..
    "<li>x forward, y left, z up; roll about x and pitch about y right-handed: a body point at (x, y) " ..
    "moves by z + y&middot;&theta;x &minus; x&middot;&theta;y (small angles).</li>" ..
    "<li>The coordinates are measured from the static equilibrium (gravity is balanced by the " ..
    "springs' preload): all states start at 0 on a flat road.</li>" ..
    "<li>The continuous states are x = [q; der(q)]; der(q) is also the derivative of q, der(q,2) " ..
    "that of der(q).</li></ul>")
  line("<h2>Driving it over a road</h2><p>Each road input is the height of the road (m, up) under the " ..
    "point where it acts, <code>x_NAME</code> forward and <code>y_NAME</code> left of the body reference " ..
    "(calculated parameters). For a vehicle at speed v whose front inputs are at x<sub>f</sub>, input j " ..
    "reads the road profile h at s<sub>j</sub>(t) = s<sub>0</sub> + v t &minus; (x<sub>f</sub> &minus; x<sub>j</sub>): " ..
    "the rear axle sees the front's road a wheelbase later.</p>")
  local slopes = {}
  for _, r in ipairs(model.inputs) do
    if r.kind == "slope" then slopes[#slopes + 1] = "<code>" .. esc(r.name) .. "</code> (of <code>" .. esc(r.of.name) .. "</code>)" end
  end
  if #slopes > 0 then
    line("<p>Inputs " .. table.concat(slopes, ", ") .. " are not heights but the effective slope dh/ds of the road under " ..
      "the height input named (dimensionless, rising ahead positive): the profile's slope at s<sub>j</sub>(t) for a point " ..
      "follower, the enveloping tyre's effective slope otherwise. The longitudinal tyre force is that slope times the " ..
      "tyre's vertical load, backwards at the wheel centre.</p>")
  end
  if info.rates then
    line("<p>A damper meets the road in this model, so the equations take the rate of each road input as " ..
      "an input too: set <code>der(NAME)</code> = v &middot; dh/ds at s<sub>j</sub>(t). (Changing the " ..
      "state variables to remove it would make the state jump wherever a damper's law switches, and " ..
      "an acceleration output would still need it.)</p>")
  else
    line("<p>No damper meets the road in this model: the equations need only the road heights.</p>")
  end
  if #events > 0 then
    local names = {}
    for i, e in ipairs(events) do names[i] = esc(e.name) .. " (" .. e.kind .. ")" end
    line("<p>Event indicators, in this order: " .. table.concat(names, ", ") .. ". Each is its law's switching " ..
      "function (a bilinear law's variable minus its threshold; a contact law's compression: negative " ..
      "where a tyre has left the road). The right-hand side is continuous across them (the FMU has no " ..
      "discrete states); the indicators let the importer step exactly onto the kink. A bilinear law " ..
      "whose ratio is 1 is smooth and its indicator stays at 1.</p>")
  end
  line("<p>Parameters are tunable (before initialization and in event mode); their start values are " ..
    "those the FMU was written with (<code>humpdyn fmu --set</code>). The model's own parameter checks " ..
    "(humpdyn's, such as positive masses) apply to new values: a value that fails one makes the next " ..
    "call that needs the model return fmi2Error, with the check's message in the log.</p>")
  line("<h2>Variables</h2><table><tr><th>vr</th><th>name</th><th>causality</th><th>unit</th><th>description</th></tr>")
  for _, v in ipairs(vars) do
    line(string.format("<tr><td>%d</td><td><code>%s</code></td><td>%s</td><td>%s</td><td>%s</td></tr>", v.index - 1,
      esc(v.name), v.causality, esc(v.unit or ""), esc(v.description)))
  end
  line("</table></body></html>")
  return table.concat(w, "\n") .. "\n"
end

-- A GUID from the description (two 64-bit hashes).
local function guid_of(text)
  local h = host.hash(text) .. host.hash(text .. "\0guid")
  return string.format("{%s-%s-%s-%s-%s}", h:sub(1, 8), h:sub(9, 12), h:sub(13, 16), h:sub(17, 20), h:sub(21, 32))
end

-- Compile the sources (name -> text) into a shared library; its bytes.
local function compile(model, sources)
  local runtime = require "hd.runtime"
  local dir = string.format("%s/fmu-build-%d", runtime.cache_dir(), sys.pid())
  sys.mkdir_p(dir)
  local files = {}
  for name, text in pairs(sources) do
    sys.write_atomic(dir .. "/" .. name, text)
    files[#files + 1] = dir .. "/" .. name
  end
  local so = dir .. "/" .. model.name .. ".so"
  local cc = os.getenv("CC")
  if not cc or cc == "" then cc = "cc" end
  local argv = { cc, "-std=c11", "-O2", "-fPIC", "-shared", "-fvisibility=hidden", "-Wall", "-Wextra", "-Werror",
                 "-o", so, dir .. "/model.c", dir .. "/fmu2.c", "-lm" }
  local rc, err = sys.spawn(argv)
  local data
  if rc == 0 then
    local f = io.open(so, "rb")
    if f then data = f:read("a"); f:close() end
  end
  for _, f in ipairs(files) do os.remove(f) end
  os.remove(so)
  os.remove(dir)
  if rc == -1 then
    die("fmu %s: compiling it needs a C compiler: %s (apt-get install -y gcc, or set CC)", model.name, err)
  elseif rc ~= 0 or not data then
    die("fmu %s: the C compiler failed (exit %s) on the FMU's sources", model.name, tostring(rc))
  end
  return data
end

-- The parameters the FMU starts with must pass the model's own checks
-- (its precompute(), as a case's do): refused here, naming the check,
-- rather than in the importer.
local function check_start_values(model, values)
  local runtime, sim = require "hd.runtime", require "hd.sim"
  local h = runtime.generated(model)
  local zeros = function(k) local t = {} for i = 1, k do t[i] = 0.0 end return t end
  local n, m = 2 * #model.coords, #model.inputs
  local ok, err = pcall(sim.eval, h, runtime.param_vector(model, values), zeros(n), zeros(m), zeros(m), zeros(m))
  if not ok then
    local k = tonumber(tostring(err):match("parameter check (%d+) failed"))
    local msgs = h:info().check_messages or {}
    die("fmu %s: the parameters fail the model's check: %s", model.name, k and msgs[k] or tostring(err))
  end
end

-- Write the FMU of a model at parameter values to path.  Returns a summary.
function M.write(model, values, path)
  check_start_values(model, values)
  local version = require("hd.version").info()
  local tool = string.format("humpdyn %s (git %s)", version.humpdyn, version.git)
  local vars, info = M.variables(model, values)
  local cgen = require "gen.cgen"
  local header = host.embedded("header:model.h")
  local model_c, ctx = cgen.generate(model, { standalone = true, header = header,
                                              hash = require("hd.runtime").model_hash(model) })
  local events = {}
  for i, e in ipairs(ctx.events) do events[i] = { name = e.el.name, kind = e.el.law.kind } end
  local xml = M.model_description(model, vars, info, tool, events)
  local guid = guid_of(xml)
  xml = xml:gsub("@GUID@", guid, 1)
  local sources = {
    ["model.c"] = model_c,
    ["model.h"] = header,
    ["fmu2.c"] = host.embedded("fmu:fmu2.c"),
    ["fmi2.h"] = host.embedded("fmu:fmi2.h"),
    ["fmu_model.h"] = M.layout_header(model, values, info.layout, guid, #events),
  }
  local so = compile(model, sources)
  local entries = { { "modelDescription.xml", xml }, { "binaries/linux64/" .. model.name .. ".so", so, 493 } }
  for _, name in ipairs({ "model.c", "model.h", "fmu2.c", "fmi2.h", "fmu_model.h" }) do
    entries[#entries + 1] = { "sources/" .. name, sources[name] }
  end
  entries[#entries + 1] = { "documentation/index.html", M.documentation(model, vars, info, tool, events) }
  require("hd.zip").write(path, entries)
  return { guid = guid, states = 2 * #model.coords, inputs = #model.inputs * (info.rates and 2 or 1),
           outputs = #model.outputs, params = #model.params, events = #events, rates = info.rates }
end

return M
