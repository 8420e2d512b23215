-- src/lua/optimize.lua (hd.optimize): optimize{} in studies.
--
--   local r = optimize {
--     params = { {"height", 0.03, 0.12, "m"}, {"gap", 0.2, 3.0, "m"} },  -- name, lo, hi [, unit]
--     objective = function(p) ... return f end,   -- p.height, p.gap
--     seed = 1, name = "hump", ...
--   }
--   r.best (the parameters by name), r.f, r.evaluations, r.converged,
--   r.points (a result: one row per evaluation), r.history (the best so
--   far against the evaluation), r.starts, r.state.
--
-- The method is src/optimize.c's (include/humpdyn/optimize.h): a coarse
-- design of the box, then Nelder-Mead (GSL nmsimplex2, through the sine
-- map onto [lo, hi]) from the best design points, driven by ask and tell.
-- Each batch of points asked (the whole design; then one point per
-- running start) is evaluated together: every objective runs in its own
-- coroutine, and each cases{} it calls yields its pool run here, so the
-- cases of the whole batch run on the pool as one run (threads used
-- whatever the objective does).  The objective sees ordinary results.
--
-- Constraints: `constraints = {function(p) return g end, ...}` (feasible
-- where g <= 0) are checked before the objective, which is not run at an
-- infeasible point; the objective may also return {f = ..., g = {...}}.
-- Explicit handling (the default): an infeasible point ranks after every
-- feasible one, by its violation (sum of the positive g); with `penalty =
-- W`: f + W * sum(max(0, g)^2) and the objective always runs.
--
-- An objective that errors or returns NaN stops the study (exit 2) naming
-- the evaluation and its point, or with on_error = "skip" is recorded as
-- failed (its row says why) and ranks worst; the optimisation goes on.
--
-- Resume: the optimiser is deterministic (for its seed and the values it
-- is told), so a study run again after an interruption asks for the same
-- points in the same order; their cases are read back from the study's
-- resume journal and only the missing ones run.

local optim = require "hd.optim"
local sim = require "hd.sim"
local sys = require "hd.os"
local journal = require "hd.journal"
local status = require "hd.status"
local guard = require "hd.guard"

local M = {}

local die = status.die

local FIELDS = {
  params = true, objective = true, constraints = true, penalty = true, seed = true, grid = true, samples = true,
  starts = true, restarts = true, step = true, xtol = true, ftol = true, max_evaluations = true, on_error = true,
  name = true, figure = true, csv = true,
}

-- The value an infeasible point gets (explicit constraints): above every
-- feasible value, ordered by the violation.
local INFEASIBLE = 1e200

local function finite(x) return type(x) == "number" and x == x and x ~= math.huge and x ~= -math.huge end

local function whole(spec, k, min, what)
  local v = spec[k]
  if v == nil then return nil end
  if math.type(v) ~= "integer" and not (type(v) == "number" and v == math.floor(v)) or v < min then
    die("optimize{}: %s must be a whole number >= %d%s, got %s", k, min, what or "", tostring(v))
  end
  return math.tointeger(v)
end

local function positive(spec, k)
  local v = spec[k]
  if v == nil then return nil end
  if not finite(v) or v <= 0 then die("optimize{}: %s must be a positive number, got %s", k, tostring(v)) end
  return v
end

-- The parameters {name, lo, hi [, unit]}, checked.
local function check_params(list)
  if type(list) ~= "table" or #list == 0 then
    die("optimize{}: params = { {name, lo, hi}, ... } is required (at least one parameter)")
  end
  local out, seen = {}, {}
  for i, p in ipairs(list) do
    if type(p) ~= "table" or type(p[1]) ~= "string" or p[1] == "" then
      die("optimize{}: parameter %d must be {name, lo, hi [, unit]} with a name", i)
    end
    local name, lo, hi = p[1], p[2], p[3]
    if seen[name] then die("optimize{}: parameter '%s' is given twice", name) end
    seen[name] = true
    if not finite(lo) or not finite(hi) then
      die("optimize{}: parameter '%s': lo and hi must be finite numbers, got %s and %s", name, tostring(lo), tostring(hi))
    end
    if not (lo < hi) then die("optimize{}: parameter '%s': lo (%g) must be below hi (%g)", name, lo, hi) end
    if p[4] ~= nil and type(p[4]) ~= "string" then die("optimize{}: parameter '%s': the unit must be a string", name) end
    out[i] = { name = name, lo = lo, hi = hi, unit = p[4] }
  end
  return out
end

-- "height = 0.05, gap = 1.2"
local function describe(params, x)
  local parts = {}
  for i, p in ipairs(params) do parts[i] = string.format("%s = %.6g", p.name, x[i]) end
  return table.concat(parts, ", ")
end

-- Coroutines running objectives: their cases{} calls yield here.
local drivers = setmetatable({}, { __mode = "k" })

-- A pool run of a cases{} call (pool_start's synchronous twin): inside an
-- objective of a batch, handed to the batch's driver; otherwise run now.
function M.pool_run(args)
  if drivers[coroutine.running()] then return coroutine.yield(args) end
  return sim.run(args)
end

-- The same started now (study.lua's ctx.pool_start: a cases{} chunk runs
-- while the previous one is read): a run whose wait() gives the results.
-- Inside an objective the run is the batch driver's, asked for at wait().
function M.pool_start(args)
  if drivers[coroutine.running()] then
    return { wait = function() return coroutine.yield(args) end }
  end
  return sim.start(args)
end

-- Run fns (functions of no arguments) each in its own coroutine; the pool
-- runs their cases{} calls of each round together, grouped by model and
-- solver.  Returns per fn {values = packed results} or {error = e}.  An
-- interruption (hd.status.is_interrupt) is raised after every
-- objective waiting for its cases had them, so each journals what ran.
local function run_batch(ctx, fns)
  local cos, resume, out = {}, {}, {}
  for i, fn in ipairs(fns) do
    local co = coroutine.create(fn)
    -- the study's instruction budget holds inside the objectives too
    guard.share(co)
    drivers[co] = true
    cos[i], resume[i] = co, { n = 0 }
  end
  local interrupt
  while true do
    local requests = {}
    for i, co in ipairs(cos) do
      local args = resume[i]
      if args then
        resume[i] = nil
        local r = table.pack(coroutine.resume(co, table.unpack(args, 1, args.n)))
        if not r[1] then
          local e = r[2]
          -- an interruption, or the budget's end, stops the optimisation
          if status.is_interrupt(e) or guard.pending() then interrupt = interrupt or e
          else out[i] = { error = e } end
        elseif coroutine.status(co) == "dead" then
          out[i] = { values = table.pack(table.unpack(r, 2, r.n)) }
        else
          requests[#requests + 1] = { i = i, args = r[2] }
        end
      end
    end
    if #requests == 0 then break end
    -- one pool run per model and solver for all the objectives' cases
    local groups, order = {}, {}
    for _, q in ipairs(requests) do
      -- generated code of the same hash is one model whatever handle holds
      -- it (the parameters travel with each case); a matrix engine's
      -- handle holds its parameters, so only the handle itself is one
      local info = q.args.model:info()
      local mkey = info.hash ~= "" and (info.name .. "\0" .. info.hash) or tostring(q.args.model)
      local key = mkey .. "\0" .. journal.literal(q.args.solver or {})
      local g = groups[key]
      if not g then
        g = { model = q.args.model, solver = q.args.solver, counters = q.args.counters, cases = {}, parts = {} }
        groups[key] = g
        order[#order + 1] = g
      end
      g.parts[#g.parts + 1] = { i = q.i, from = #g.cases + 1, count = #q.args.cases }
      table.move(q.args.cases, 1, #q.args.cases, #g.cases + 1, g.cases)
    end
    for _, g in ipairs(order) do
      local res, sig = sim.run { model = g.model, cases = g.cases, solver = g.solver, threads = ctx.threads,
                                 progress = ctx.progress and #g.cases >= 64, counters = g.counters }
      for _, part in ipairs(g.parts) do
        resume[part.i] = { table.move(res, part.from, part.from + part.count - 1, 1, {}), sig, n = 2 }
      end
    end
  end
  for _, co in ipairs(cos) do drivers[co] = nil end
  if interrupt then error(interrupt, 0) end
  return out
end

-- The objective's answer: f, the constraint values and extra columns.
local function read_answer(values)
  local v = values[1]
  if type(v) == "table" then
    local extra = {}
    for k, x in pairs(v) do
      if k ~= "f" and k ~= "g" and type(k) == "string" then extra[k] = x end
    end
    return v.f, v.g, extra
  end
  return v, values[2], {}
end

local function violation_of(g, what)
  if g == nil then return 0 end
  if type(g) == "number" then g = { g } end
  if type(g) ~= "table" then die("%s must be a number or a list of numbers (g <= 0 is feasible)", what) end
  local v = 0
  for k, x in ipairs(g) do
    if type(x) ~= "number" or x ~= x then die("%s %d is %s, not a number", what, k, tostring(x)) end
    if x > 0 then v = v + x end
  end
  return v
end

function M.run(ctx, spec, api)
  if type(spec) ~= "table" then die("optimize{...} takes a table") end
  status.check_fields(spec, FIELDS, "optimize{}")
  if ctx.shard then
    -- fatal: a shard must not take this for another shard's placeholder rows
    status.fatal("optimize{}: an optimisation does not run in shards (each point " ..
      "depends on the values before it); run the study on one machine (-j N uses its cores)")
  end
  local params = check_params(spec.params)
  local n = #params
  if type(spec.objective) ~= "function" then die("optimize{}: objective = function(p) ... return f end is required") end
  local constraints = spec.constraints or {}
  if type(constraints) ~= "table" then die("optimize{}: constraints must be a list of functions of the point") end
  for i, c in ipairs(constraints) do
    if type(c) ~= "function" then die("optimize{}: constraint %d must be a function of the point (g <= 0 feasible)", i) end
  end
  local penalty = positive(spec, "penalty")
  local on_error = spec.on_error or "stop"
  if on_error ~= "stop" and on_error ~= "skip" then die("optimize{}: on_error must be 'stop' or 'skip', got '%s'", tostring(on_error)) end
  local name = spec.name or "optimize"
  if type(name) ~= "string" then die("optimize{}: name must be a string") end
  if spec.grid ~= nil and spec.samples ~= nil then die("optimize{}: give grid (points per axis) or samples (a Latin hypercube), not both") end
  local grid, samples = whole(spec, "grid", 1), whole(spec, "samples", 1)
  local design = grid and "grid" or samples and "lhs" or (n <= 2 and "grid" or "lhs")
  grid = grid or 5
  samples = samples or 10 * n
  local design_points = design == "grid" and grid ^ n or samples
  if design_points > 1e6 then die("optimize{}: the design has %.0f points (at most 1e6)", design_points) end
  local starts = whole(spec, "starts", 0) or math.min(3, math.tointeger(design_points))
  local max_evals = whole(spec, "max_evaluations", 1) or math.tointeger(design_points + 400 * n * math.max(starts, 1))
  if max_evals < design_points then
    die("optimize{}: max_evaluations (%d) is below the design's %d points", max_evals, math.tointeger(design_points))
  end
  local seed = whole(spec, "seed", 0) or 1
  local opt = optim.new {
    lo = (function() local t = {} for i, p in ipairs(params) do t[i] = p.lo end return t end)(),
    hi = (function() local t = {} for i, p in ipairs(params) do t[i] = p.hi end return t end)(),
    design = design, grid = grid, samples = samples, starts = starts, seed = seed,
    step = positive(spec, "step"), xtol = positive(spec, "xtol"), ftol = spec.ftol ~= nil and positive(spec, "ftol") or nil,
    restarts = whole(spec, "restarts", 0), max_evals = max_evals,
  }

  -- one evaluation: constraints, then (if feasible or penalised) the objective
  local function evaluate(p)
    local v = 0
    for i, c in ipairs(constraints) do
      v = v + violation_of(c(p), "constraint " .. i .. " returned a value that")
    end
    if v > 0 and not penalty then return { infeasible = true, violation = v } end
    local f, g, extra = read_answer(table.pack(spec.objective(p)))
    if type(f) ~= "number" then die("the objective returned %s, not a number", tostring(f)) end
    if f ~= f then die("the objective returned NaN") end
    v = v + violation_of(g, "the objective's g")
    return { f = f, violation = v, extra = extra }
  end

  local rows, by_id = {}, {}
  local extra_cols, extra_seen = {}, {}
  local failures = 0
  local round = 0
  local best_value, best_id
  local t0 = sys.clock()
  while not opt:done() do
    local batch = opt:ask()
    if #batch == 0 then break end
    round = round + 1
    local fns = {}
    for i, pt in ipairs(batch) do
      local p = {}
      for k, prm in ipairs(params) do p[prm.name] = pt.x[k] end
      pt.p = p
      fns[i] = function() return evaluate(p) end
    end
    local out = run_batch(ctx, fns)
    for i, pt in ipairs(batch) do
      local phase, start, run = opt:info(pt.id)
      local row = { evaluation = pt.id, phase = phase, start = start, run = run }
      for k, prm in ipairs(params) do row[prm.name] = pt.x[k] end
      local o, value = out[i], nil
      if o.error ~= nil then
        local msg = status.message_of(o.error)
        if on_error == "stop" then
          die("optimize{} %s: evaluation %d at %s: %s", name, pt.id, describe(params, pt.x), msg)
        end
        failures = failures + 1
        if failures == 1 then
          ctx.note(string.format("optimize{} %s: evaluation %d at %s failed (%s); on_error = \"skip\": it ranks worst " ..
            "and the optimisation goes on (said once)", name, pt.id, describe(params, pt.x), msg))
        end
        row.f, row.violation, row.status = 0 / 0, 0 / 0, "failed: " .. msg
        value = 0 / 0
      else
        local a = o.values[1]
        row.violation = a.violation
        if a.infeasible then
          row.f, row.status = 0 / 0, "infeasible"
          value = INFEASIBLE * (1 + math.min(a.violation, 1e100))
        else
          row.f = a.f
          if penalty then
            value = a.f + penalty * a.violation * a.violation
            row.status = a.violation > 0 and "penalised" or "ok"
          elseif a.violation > 0 then
            value = INFEASIBLE * (1 + math.min(a.violation, 1e100))
            row.status = "infeasible"
          else
            value = a.f
            row.status = "ok"
          end
          for k, x in pairs(a.extra) do
            if type(x) == "number" or type(x) == "string" or type(x) == "boolean" then
              row[k] = x
              if not extra_seen[k] then extra_seen[k] = true; extra_cols[#extra_cols + 1] = k end
            end
          end
        end
      end
      row.value = value
      opt:tell(pt.id, value)
      rows[#rows + 1] = row
      by_id[pt.id] = row
      if value == value and (best_value == nil or value < best_value) then best_value, best_id = value, pt.id end
    end
    if ctx.progress then
      local b = best_id and by_id[best_id]
      local x = {}
      if b then for k, prm in ipairs(params) do x[k] = b[prm.name] end end
      io.stderr:write(string.format("\r  optimize %s: %d evaluations, best %s%s   ", name, #rows,
        b and string.format("%.6g", b.value) or "-", b and (" at " .. describe(params, x)) or ""))
    end
  end
  if ctx.progress then io.stderr:write("\n") end
  local state, message = opt:state()
  if state == "failed" then die("optimize{} %s: %s", name, message) end
  -- rows in the order of the evaluations
  table.sort(rows, function(a, b) return a.evaluation < b.evaluation end)
  local best_f, hist = nil, {}
  local bv
  for i, r in ipairs(rows) do
    if r.value == r.value and (bv == nil or r.value < bv) then bv, best_f = r.value, r end
    hist[i] = { evaluation = r.evaluation, value = r.value, best_value = bv or 0 / 0, best_f = best_f and best_f.f or 0 / 0 }
  end
  local id = opt:best()
  local brow = by_id[id]
  local best = {}
  for _, prm in ipairs(params) do best[prm.name] = brow[prm.name] end
  local feasible = brow.status == "ok" or brow.status == "penalised"
  local units = { f = nil }
  local cols = { "evaluation", "phase", "start", "run" }
  for _, prm in ipairs(params) do
    cols[#cols + 1] = prm.name
    units[prm.name] = prm.unit
  end
  for _, c in ipairs({ "f", "value", "violation" }) do cols[#cols + 1] = c end
  table.sort(extra_cols)
  for _, c in ipairs(extra_cols) do cols[#cols + 1] = c end
  cols[#cols + 1] = "status"
  local starts_out = {}
  for k, s in ipairs(opt:starts()) do
    local r = by_id[s.best]
    local b = {}
    for _, prm in ipairs(params) do b[prm.name] = r[prm.name] end
    starts_out[k] = { best = b, f = r.f, value = r.value, runs = s.runs, evaluations = s.evaluations, ended = s.ended }
  end
  local result = {
    best = best, f = brow.f, value = brow.value, evaluations = #rows, state = state, feasible = feasible,
    converged = state == "converged", failures = failures, starts = starts_out, best_row = brow,
    points = api.results(rows, cols, units),
    history = api.results(hist, { "evaluation", "value", "best_value", "best_f" }, {}),
    wall_s = sys.clock() - t0,
  }
  ctx.note(string.format("optimize{} %s: %s after %d evaluations; best %s%s = %.9g at %s", name, state, #rows,
    feasible and "" or "(infeasible: no feasible point found) ", "f", brow.f, describe(params,
      (function() local x = {} for k, prm in ipairs(params) do x[k] = brow[prm.name] end return x end)())))
  if spec.csv ~= nil then api.csv(spec.csv, result.points) end
  if spec.figure ~= nil then
    local ok_rows = {}
    for _, h in ipairs(hist) do
      local r = by_id[h.evaluation]
      if r.status == "ok" or r.status == "penalised" then ok_rows[#ok_rows + 1] = h end
    end
    local series_rows = api.results(ok_rows, { "evaluation", "value", "best_value" }, {})
    -- a logarithmic axis when every value plotted is positive
    local positive_values = #ok_rows > 0
    for _, h in ipairs(ok_rows) do if not (h.value > 0) then positive_values = false end end
    api.figure { file = spec.figure, title = "Convergence of " .. name, xlabel = "evaluation",
      logscale = positive_values and "y" or nil,
      ylabel = penalty and "objective (penalised)" or "objective",
      series = { { rows = series_rows, x = "evaluation", y = "value", title = "each feasible evaluation", style = "points" },
                 { rows = series_rows, x = "evaluation", y = "best_value", title = "best so far", style = "lines" } } }
  end
  return result
end

return M
