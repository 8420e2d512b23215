-- src/lua/study.lua (hd.study): study scripts (`humpdyn run STUDY.lua`).
--
-- A study script is Lua in a sandbox (no os, io, require; files only in
-- its output directory) with this vocabulary:
--
--   res = cases {
--     model = "full_car_8dof",            -- or a function of the case
--     vary = { {"height", {0.075, 0.10}}, {"speed", range(1, 100)} },
--                                          -- cartesian product, in this order
--                                          -- (or a list of explicit cases: list = {{...}, ...})
--     road = function(c) return circular{n=2, height=c.height, gap_ratio=1, tire_radius=0.381} end,
--     speed = function(c) return c.speed end,  -- km/h (default: c.speed)
--     set = function(c) return {beta_k = 2} end, -- parameter overrides (table or function)
--     input = "thesis", window = "thesis", units = "g", standards = false,
--     tyre = "car.tir", cam = {c_e = 2},   -- the tandem/footprint inputs' tyre (hd.tyre)
--     weighting = "Wk", tire_radius = nil, outputs = {"a_driver", "a_body"},
--     tire_width = 0,   -- m: a tyre's tread, on roads varying across the lane (cushion{});
--                       -- or a list, one per road input (twin rear tyres)
--     solver = {stepper = "rkck", rtol = 1e-6},
--   }
--   res.rows: one row per case, in order: the varied values, then the
--   metrics: vdv_driver, amax_driver, jmax_driver (and _body ...), with
--   standards = true also vdv_wk_driver, rms_wk_driver, mtvv_wk_driver,
--   rmq_driver, crest_wk_driver, evdv_wk_driver, jmax_exact_driver,
--   dz2018_driver, dz2004_driver (Wk by default), and status.
--   res:where{height = 0.1}, res:column("vdv_driver"), res:unique("height"),
--   results(rows [, columns, units]) (a table of computed rows, used alike)
--   csv("name.csv", res [, columns]), mat("name.mat", res [, columns])
--   (or mat("name.mat", {NAME = res, ...})), figure{...} (an SVG; png =
--   true also a PNG), section{...},
--   report{file = "report.html", title = ...}, include("other.lua"),
--   range(a, b [, step]), tyre(inches), S_cr(height, tire_radius),
--   verdict_rule() (the tolerances of the report's verdicts; sections
--   with parts = {...} are judged by hd.verdict, src/lua/report.lua),
--   the road words (circular{}, arc{}, ...), note(text) (to stderr).
--
-- Cases run in C on the -j threads; the rows do not depend on -j.

local host = require "hd.host"
local sys = require "hd.os"
local sim = require "hd.sim"
local sandbox = require "gen.sandbox"
local models = require "hd.models"
local cases_mod = require "hd.cases"
local road = require "hd.road"
local runtime = require "hd.runtime"
local csvmod = require "hd.csv"
local plot = require "hd.plot"
local journal = require "hd.journal"
local metrics = require "hd.metrics"
local options = require "hd.options"
local status = require "hd.status"
local results_mod = require "hd.results"
local esc = require "hd.escape"
local guard = require "hd.guard"
local record = require "hd.record"

local M = {}

local die = status.die

-- The most cases one cases{} call makes (checked before they are built).
M.MAX_CASES = 10000000

local Results = results_mod.Results
local results, vkey = results_mod.new, results_mod.key

-- Case expansion -------------------------------------------------------

-- The cartesian product of vary = { {name, values}, ... } (first varies
-- slowest) or of vary = { name = values } (names sorted).
local function expand(spec)
  if spec.list then
    if type(spec.list) ~= "table" then die("cases{}: list must be a list of case tables") end
    return spec.list, {}
  end
  local dims = {}
  local vary = spec.vary or {}
  if type(vary) ~= "table" then die("cases{}: vary must be a table") end
  if #vary > 0 then
    for i, d in ipairs(vary) do
      if type(d) ~= "table" or type(d[1]) ~= "string" or type(d[2]) ~= "table" then
        die("cases{}: vary entry %d must be {name, {values...}}", i)
      end
      dims[i] = { d[1], d[2] }
    end
  else
    local names = {}
    for k in pairs(vary) do names[#names + 1] = k end
    table.sort(names)
    for i, k in ipairs(names) do
      if type(vary[k]) ~= "table" then die("cases{}: vary.%s must be a list of values", k) end
      dims[i] = { k, vary[k] }
    end
  end
  local total = 1
  for _, d in ipairs(dims) do total = total * #d[2] end
  if total > M.MAX_CASES then
    die("cases{}: vary makes %.3g cases, more than the limit of %d for one cases{} call", total, M.MAX_CASES)
  end
  local out = { {} }
  for _, d in ipairs(dims) do
    if #d[2] == 0 then die("cases{}: vary %s has no values", d[1]) end
    local nxt = {}
    for _, base in ipairs(out) do
      for _, v in ipairs(d[2]) do
        local c = {}
        for k, x in pairs(base) do c[k] = x end
        c[d[1]] = v
        nxt[#nxt + 1] = c
      end
    end
    out = nxt
  end
  local names = {}
  for i, d in ipairs(dims) do names[i] = d[1] end
  return out, names
end

-- The overrides of a case without set.
local NO_SET = {}

local function value_of(field, c, default)
  if type(field) == "function" then return field(c) end
  if field == nil then return default end
  return field
end

-- The built roads a study keeps across its cases{} blocks (run_cases).
local ROADS_KEPT = 2048

-- A key for a road description and input (roads are built once per key):
-- a digest of its pieces (numbers by their bits, in C), so a case costs
-- no formatting.
local function side_key(tr)
  local t = tr.thesis
  if t then return tr.pieces, t.n, t.height, t.gap, t.tire_radius or -1, t.offset or 0 end
  return tr.pieces
end
local function road_key(desc, input, R)
  if type(desc) ~= "table" or type(desc.left) ~= "table" or type(desc.right) ~= "table" then
    die("cases{}: road must be a road (circular{...}, arc{...}, ...), or a function of the case returning one")
  end
  local l = table.pack(side_key(desc.left))
  local r = table.pack(side_key(desc.right))
  return record.digest("road/2", input, R, l[1], l[2], l[3], l[4], l[5], l[6], r[1], r[2], r[3], r[4], r[5], r[6])
end

-- A parameter set's key: the overrides, sorted ("" for none).
local function overrides_key(overrides)
  if next(overrides) == nil then return "" end
  local names = {}
  for k in pairs(overrides) do names[#names + 1] = tostring(k) end
  table.sort(names)
  for i, k in ipairs(names) do
    local v = overrides[k]
    names[i] = k .. "=" .. (type(v) == "number" and string.pack("<d", v) or tostring(v))
  end
  return table.concat(names, "\1")
end

-- The rest of a lateral road's key: its bands, the model's inputs'
-- lateral positions and the tyre width (a digest, like road_key's).
local function lanes_key(desc, build)
  local parts = {}
  for i, tr in ipairs(desc.lanes.tracks) do
    parts[#parts + 1] = desc.lanes.cuts[i] or math.huge
    parts[#parts + 1] = tr.pieces
  end
  return record.digest("lanes/2", parts, build.input_y, road.tread_widths(build.tire_width, #build.input_y))
end

-- Shards (`run --shard I/N`).  Every shard runs the whole script and
-- sees the same cases in the same order, so each can compute the same
-- assignment: per cases{} call, the cases by decreasing estimated cost
-- (then by order) each go to the least loaded shard so far (then the
-- lowest number).  A case of another shard gets PLACEHOLDER, whose
-- metrics are all 0 (numbers, so the script's arithmetic, comparisons
-- and formats run on as they would; NaN would stop a `%d` or make an
-- argmax come back empty); only the shard's own cases are
-- computed and journalled, and nothing else is written.  `merge` reruns
-- the study with every shard's journal loaded: every case is found there,
-- and the outputs are exactly those of a single run.
local function constant_metrics(x)
  local one = setmetatable({}, { __index = function() return x end })
  return setmetatable({}, { __index = function() return one end })
end
local PLACEHOLDER = { status = status.OK, message = "in another shard", metrics = constant_metrics(0.0),
                      channels = constant_metrics(0.0) }
-- A failed case's row has every metric, NaN, so a study's arithmetic runs
-- on to the end and the run exits 3 with the failures in their rows.
local FAILED_METRICS = constant_metrics(0 / 0)

-- The cases of `order` (groups of a cases{} call) that belong to other
-- shards: info -> shard number.
local function assign_shards(ctx, order)
  local list = {}
  for _, g in ipairs(order) do
    for _, info in ipairs(g.index) do list[#list + 1] = info end
  end
  local pos = {}
  for i, info in ipairs(list) do pos[info] = i end
  table.sort(list, function(a, b)
    if a.cost ~= b.cost then return a.cost > b.cost end
    return pos[a] < pos[b]
  end)
  local loads, foreign = ctx.shard.loads, {}
  for _, info in ipairs(list) do
    local best = 1
    for k = 2, ctx.shard.n do if loads[k] < loads[best] then best = k end end
    loads[best] = loads[best] + info.cost
    if best ~= ctx.shard.i then foreign[info] = best else ctx.shard.owned = ctx.shard.owned + 1 end
  end
  return foreign
end

-- What cases{} needs of a model once, not per case: the default outputs
-- (the driver and the body), the hash of its source (part of every
-- journal key) and the names of its contact laws (lift-off columns).
local function model_info(model)
  local outs, contacts, labels = {}, {}, {}
  -- the driver's and the body's outputs (role = "driver", or a_driver ...),
  -- in the model's output order; their columns are named driver and body
  local roles = model.roles or {}
  for _, o in ipairs(model.outputs) do
    for _, who in ipairs({ "driver", "body" }) do
      if roles[who] == o.name then outs[#outs + 1] = o.name; labels[o.name] = who end
    end
  end
  for _, el in ipairs(model.elements) do
    if el.law and el.law.kind == "contact" then contacts[#contacts + 1] = el.name end
  end
  return { model = model, default_outputs = outs, labels = labels, source_hash = host.hash(model.source_text or ""),
           contacts = contacts, metric_lists = {} }
end

-- The output indices of the names outs (cases.metric_outputs), kept in
-- the model's info by the list (a list given again, with the same names,
-- is not looked up again).
local function metric_list(mi, outs)
  local e = mi.metric_lists[outs]
  if e and #e.names == #outs then
    local same = true
    for k = 1, #outs do
      if e.names[k] ~= outs[k] then same = false; break end
    end
    if same then return e.list end
  end
  local list = cases_mod.metric_outputs(mi.model, outs)
  mi.metric_lists[outs] = { names = table.move(outs, 1, #outs, 1, {}), list = list }
  return list
end

-- The computed metrics of the catalogue by source (no classes).
local OUTPUT, WEIGHTED, LUMBAR = metrics.of_source("output", true), metrics.of_source("weighted", true),
  metrics.of_source("lumbar", true)
local SEAT = metrics.of_source("seat")
local CONTACT = metrics.of_source("contact", true)


-- The metric columns of a case's outputs: { {col =, key =, q = output,
-- source =, entry =}, ... }, the thesis's metrics and (standards) those
-- of the weighted and lumbar channels.  An output with a role (labels:
-- name -> "driver" | "body") names its columns by the role.
-- seat_label: the driver's label when the multi-axis evaluation runs
-- (standards and a model declaring the seat's x or y): its columns
-- (catalogue source seat, classes too) after the others.
local column_lists = {}
local function metric_columns(outs, labels, weighting, standards, seat_label)
  local subjects = {}
  for q, name in ipairs(outs) do subjects[q] = labels[name] or name end
  local mkey = table.concat(subjects, "\0") .. "\0" .. weighting .. "\0" .. tostring(standards) .. "\0" .. (seat_label or "")
  if column_lists[mkey] then return column_lists[mkey] end
  local cols = {}
  local function add(e, q, subject)
    -- (ch: the channel of a weighted or lumbar metric, in the case's list)
    cols[#cols + 1] = { col = metrics.column(e.key, subject, weighting), key = e.key, q = q, source = e.source, entry = e,
                        ch = e.source ~= "output" and cases_mod.channel_of(q, e.source) or nil }
  end
  for q, name in ipairs(subjects) do
    for _, e in ipairs(OUTPUT) do add(e, q, name) end
    if standards then
      for _, e in ipairs(WEIGHTED) do add(e, q, name) end
      for _, e in ipairs(LUMBAR) do add(e, q, name) end
    end
  end
  if seat_label then
    for _, e in ipairs(SEAT) do
      cols[#cols + 1] = { col = metrics.column(e.key, seat_label), key = e.key, source = "seat", entry = e, from = e.from }
    end
  end
  column_lists[mkey] = cols
  return cols
end

-- The columns of a contact law's statistics: { {col =, key =, entry =}, ... }
-- (by its name, for every study).
local contact_lists = {}
local function contact_columns(name)
  local list = contact_lists[name]
  if not list then
    list = {}
    for i, e in ipairs(CONTACT) do list[i] = { col = metrics.column(e.key, name), key = e.key, entry = e } end
    contact_lists[name] = list
  end
  return list
end

-- The plan of the rows of a group's cases that succeed, filled in C from
-- their results (run:fill, sim.row_plan): for info's columns, with
-- n_ch channels, and the model's contact laws; made once per group,
-- column list and number of channels (the column entries given then).
-- The rows are those fill_row would make (tests/lua/test_study.lua).
local function row_plan(g, info, colentry)
  local byc = g.plans[info.cols]
  if not byc then byc = {}; g.plans[info.cols] = byc end
  local plan = byc[info.n_ch]
  if plan then return plan end
  local n_out, n_ch = info.n_out, info.n_ch
  g.laws = g.laws or g.handle:info().contact_laws
  local laws = g.laws
  local names, from, keys, classes = {}, {}, {}, {}
  for i, c in ipairs(info.cols) do
    names[i], keys[i], classes[i] = c.col, c.key, false
    if c.source == "output" then from[i] = c.q - 1
    elseif c.source == "seat" then
      from[i] = n_out + n_ch + #laws
      if c.from then keys[i], classes[i] = c.from, c.key end
    else from[i] = n_out + c.ch - 1 end
    colentry[c.col] = c.entry
  end
  for k, name in ipairs(laws) do
    for _, x in ipairs(contact_columns(name)) do
      local i = #names + 1
      names[i], from[i], keys[i], classes[i] = x.col, n_out + n_ch + k - 1, x.key, false
      colentry[x.col] = x.entry
    end
  end
  plan = sim.row_plan(names, from, keys, classes)
  byc[info.n_ch] = plan
  return plan
end

-- A case's row from its result: status, metrics (NaN for a failed case, 0
-- for another shard's), contact statistics; colentry[col] gets each
-- metric column's catalogue entry (once per list of columns: entered).
local function fill_row(ctx, info, r, shard, colentry, entered)
  local row = info.row
  row.status = r.status == status.OK and "ok" or ("failed: " .. r.message)
  if r == PLACEHOLDER then row.status = "in shard " .. shard end
  row.cpu_s = r.cpu_s
  local failed = r.status ~= status.OK and r ~= PLACEHOLDER
  if failed then ctx.failed = ctx.failed + 1 end
  local m, ch, st = r.metrics, r.channels, r.seats
  if failed then m, ch, st = FAILED_METRICS, FAILED_METRICS, FAILED_METRICS end
  local cols = info.cols
  if not entered[cols] then
    for _, c in ipairs(cols) do colentry[c.col] = c.entry end
    entered[cols] = true
  end
  local seat
  for j = 1, #cols do
    local c = cols[j]
    local source = c.source
    if source == "output" then
      row[c.col] = m[c.q][c.key]
    elseif source == "seat" then
      seat = seat or (st or {})[1] or {}
      if c.from then row[c.col] = r == PLACEHOLDER and "" or metrics.class(c.key, seat[c.from])
      else row[c.col] = seat[c.key] end
    else
      row[c.col] = ch[c.ch][c.key]
    end
  end
  if r.contact then
    for _, cinfo in ipairs(r.contact) do
      for _, x in ipairs(contact_columns(cinfo.name)) do
        row[x.col], colentry[x.col] = cinfo[x.key], x.entry
      end
    end
  else -- another shard's case (0) or a failed one (NaN)
    local v = r == PLACEHOLDER and 0 or 0 / 0
    for _, name in ipairs(info.contacts) do
      for _, x in ipairs(contact_columns(name)) do
        row[x.col], colentry[x.col] = v, x.entry
      end
    end
  end
end

-- The fields cases{} reads (any of them may be a function of the case);
-- anything else is a mistake, refused rather than ignored.
local CASE_FIELDS = {}
for _, k in ipairs({ "model", "vary", "list", "set", "road", "input", "tire_radius", "tire_width", "tyre", "cam", "speed",
                     "window", "settle", "rate", "units", "weighting", "standards", "outputs", "solver", "engine",
                     "exact_jerk" }) do
  CASE_FIELDS[k] = true
end

-- Run a cases{} specification; returns Results.
--
-- The cases are set up in order (the study's functions of the case are
-- called case by case, as they come) and run on the pool in chunks as soon
-- as a chunk's cases are set up: the workers integrate while the rest are
-- set up, and a chunk's results are read, journalled and put in their rows
-- while the next chunks run.  A case waits for its road only when the
-- road is built in the background (an enveloping tyre's: road.build's
-- background) and is then set up in turn.  A sharded run sets every case
-- up first (the shards are assigned by the cases' costs) and then runs
-- the groups one after the other.

-- The first chunks of a group are small (the workers start early), then
-- they double up to M.CHUNK.
local FIRST_CHUNK = 64
-- Chunks in flight at once: one integrating while the next starts.
local IN_FLIGHT = 2

function M.run_cases(ctx, spec)
  if type(spec) ~= "table" then die("cases{...} takes a table") end
  status.check_fields(spec, CASE_FIELDS, "cases{}")
  -- the figures so far are drawn while these cases run
  if ctx.start_figures then ctx.start_figures() end
  local list, vary_names = expand(spec)
  local colentry, entered = {}, {} -- metric column -> catalogue entry; the column lists entered
  local models_by = {}
  local groups, order = {}, {}
  -- built roads are kept for the study's later cases{} blocks too (the
  -- corrected figures share roads: an enveloping tyre's road takes tens of
  -- ms to build); at most ROADS_KEPT of them, then the cache starts afresh
  if not ctx.roads or ctx.roads.n > ROADS_KEPT then ctx.roads = { n = 0, by = {}, pieces = {} } end
  local roads, road_pieces = ctx.roads.by, ctx.roads.pieces
  local params_by = {}
  ctx.noted = ctx.noted or {}
  local rows = {}
  local solver = cases_mod.solver(spec.solver, "cases{}")
  local solver_text = journal.literal(solver)
  local known = ctx.journal or {}
  ctx.journal = known
  local stream = not ctx.shard
  local t0 = sys.clock()
  local n_todo, started, hits = 0, 0, 0 -- cases to run, sent to the pool, found already
  local set_up = false                  -- every case set up
  local waiting, w_head, w_tail = {}, 1, 0 -- cases waiting for their road, in order
  local runs, r_head, r_tail = {}, 1, 0 -- chunks in flight, in order (runs[r_head .. r_tail])
  local owner = {}                      -- jkey -> the group whose run computes it (this call's)
  local deferred = {}                   -- {g, k}: a case an earlier group of this call computes
  local foreign = {}                    -- info -> shard (another shard's case)

  -- a chunk of group g's cases to run, todo c0 .. c1
  local function start(g, c0, c1)
    local run = (ctx.pool_start or sim.start) {
      model = g.handle, cases = table.move(g.todo, c0, c1, 1, {}), solver = solver, threads = ctx.threads,
      progress = ctx.progress and #list > 1, progress_base = started,
      progress_total = set_up and n_todo or math.max(n_todo, #list - hits), progress_t0 = t0, counters = false,
      records = true }
    started = started + c1 - c0 + 1
    r_tail = r_tail + 1
    runs[r_tail] = { run = run, g = g, c0 = c0 }
  end
  -- start the chunks that are ready (final: the last, short ones too)
  -- while fewer than IN_FLIGHT run
  local function fill_pool(final)
    for _, g in ipairs(order) do
      while r_tail - r_head + 1 < IN_FLIGHT do
        local left = #g.todo - g.next + 1
        if left <= 0 or (left < g.size and not final) then break end
        local c1 = g.next + math.min(left, g.size) - 1
        start(g, g.next, c1)
        g.next, g.size = c1 + 1, math.min(2 * g.size, M.CHUNK)
      end
    end
  end
  -- the results of a run are those of the cases run, in order: a case
  -- that failed is a result too, with its status; only an interruption
  -- leaves cases without one.  A held signal is raised only after the
  -- chunk's results are in the journal (guard.hold): the cases that
  -- finished are kept.  Returns the signal that stopped the run.
  local function collect(e)
    local sig
    guard.hold(true)
    local ok, err = pcall(function()
      local out
      out, sig = e.run:wait()
      local g, fresh = e.g, {}
      -- the results come as their records' texts (sim.start's records,
      -- written in C), the rows of the cases that succeeded filled in C
      -- (run:fill); a run of optimize{}'s gives tables, its rows filled here
      local in_c = e.run.fill ~= nil
      local frows, plans = {}, {}
      for j, r in ipairs(out) do
        local k = g.todo_at[e.c0 + j - 1]
        local info = g.index[k]
        -- the record: the result as it came (asked without the solver's
        -- counters), or the fields a result has
        local rec = r
        if type(r) == "table" and r.n_rhs ~= nil then
          rec = { status = r.status, message = r.message, cpu_s = r.cpu_s, metrics = r.metrics, channels = r.channels,
                  contact = r.contact, seats = r.seats }
        end
        g.res[k] = rec
        known[info.jkey] = rec
        fresh[#fresh + 1] = { info.jkey, rec }
        if in_c then
          frows[j], plans[j] = info.row, row_plan(g, info, colentry)
        else
          fill_row(ctx, info, type(rec) == "string" and record.decode(rec) or rec, nil, colentry, entered)
        end
        g.filled[k] = true
      end
      if in_c then
        for _, j in ipairs(e.run:fill(frows, plans)) do -- (the cases that failed)
          local rec = out[j]
          if type(rec) == "string" then rec = record.decode(rec) end
          fill_row(ctx, g.index[g.todo_at[e.c0 + j - 1]], rec, nil, colentry, entered)
        end
      end
      if ctx.journal_file then ctx.journal_file:append(fresh) end
    end)
    guard.hold(false)
    if not ok then error(err, 0) end
    return sig
  end
  -- the runs in flight collected, in order; the first signal that stopped
  -- one stops the study (the others stop at their next case, and what they
  -- finished is journalled too)
  local function drain(sig)
    if not sig then fill_pool(true) end
    while runs[r_head] do
      local e = runs[r_head]
      runs[r_head], r_head = nil, r_head + 1
      sig = collect(e) or sig
      if not sig then fill_pool(true) end
    end
    if sig then status.interrupted(sig, "interrupted by signal %d: %s", sig, M.kept_message(ctx)) end
  end
  -- the runs at the head that are done, collected (their successors
  -- started first, so the workers go on)
  local function poll()
    while runs[r_head] and runs[r_head].run.done and runs[r_head].run:done() do
      local e = runs[r_head]
      runs[r_head], r_head = nil, r_head + 1
      fill_pool(false)
      local sig = collect(e)
      if sig then drain(sig) end
    end
  end
  -- case k of group g: found already (the journal, an earlier block, or an
  -- earlier group of this call), another shard's, or to run
  local function admit(g, k)
    local info = g.index[k]
    local o = stream and owner[info.jkey]
    if o and o ~= g then
      deferred[#deferred + 1] = { g, k }
      hits = hits + 1
      ctx.cases_resumed = (ctx.cases_resumed or 0) + 1
      return
    end
    local hit = not o and known[info.jkey]
    if not hit and foreign[info] then
      g.res[k] = PLACEHOLDER
    elseif hit then
      g.res[k] = hit
      hits = hits + 1
      ctx.cases_resumed = (ctx.cases_resumed or 0) + 1
    else
      g.todo[#g.todo + 1], g.todo_at[#g.todo_at + 1] = g.cases[k], k
      n_todo = n_todo + 1
      if stream then owner[info.jkey] = g end
    end
  end
  -- a case set up but for what needs its road: its window, journal key and
  -- cost; then admitted (streaming) and the chunks ready started
  local function finish(w)
    local g, croad = w.g, w.road
    local case = cases_mod.case(w)
    table.insert(g.cases, case)
    local T, n = case.t_end, case.n_samples
    -- everything this case's numbers depend on, for the resume journal
    -- (journal.key adds the build; the numbers are digested by their bits)
    local jkey = journal.key("case/2", w.mname, w.mi.source_hash, w.engine, w.key, w.speed_kmh, T, n, w.units,
                             w.standards, w.weighting, w.exact_jerk, solver_text, w.pv, w.outputs)
    local np = road_pieces[croad]
    if not np then np = croad:count(); road_pieces[croad] = np end
    -- the estimated cost, for balancing shards: simulated time times the
    -- state size (with the weighting filters), plus the breakpoints
    local cost = T * (2 * #w.model.coords + (w.standards and 8 * #w.outputs or 0)) + 0.01 * np
    table.insert(g.index, { row = w.row, cols = w.cols, contacts = w.mi.contacts, jkey = jkey, cost = cost,
                            n_out = #w.metrics, n_ch = w.channels and #w.channels or 0 })
    if stream then
      admit(g, #g.cases)
      fill_pool(false)
    end
  end
  -- the waiting cases whose road is ready (all of them: wait), in order
  local function settle(all)
    while waiting[w_head] do
      local w = waiting[w_head]
      local croad = w.road
      if not all and croad.ready and not croad:ready() then break end
      waiting[w_head], w_head = nil, w_head + 1
      finish(w)
    end
  end

  -- what the case before had, to reuse where this case has the same
  -- (the cases of a block come in runs that differ in the speed only)
  local prev = {}
  local fixed_set = type(spec.set) ~= "function"
  local fixed_tyre = type(spec.tyre) ~= "function" and type(spec.cam) ~= "function"
  local tyres_by = {} -- radius -> {tyre, file} (fixed_tyre)
  local function set_up_cases()
    for i, c in ipairs(list) do
      local mname = value_of(spec.model, c, "full_car_8dof")
      local mi = models_by[mname]
      if not mi then
        mi = model_info(models.load(ctx.model_path and ctx.model_path(mname) or mname))
        models_by[mname] = mi
      end
      local model = mi.model
      local overrides = value_of(spec.set, c, NO_SET) or NO_SET
      if type(overrides) ~= "table" then die("cases{}: set must be a table of parameter values (or a function of the case returning one)") end
      -- the parameter values and their vector, once per model and set of
      -- overrides (most cases share them)
      local pset
      if fixed_set and prev.mname == mname then
        pset = prev.pset
      else
        local pkey = mname .. "\0" .. overrides_key(overrides)
        pset = params_by[pkey]
        if not pset then
          local ok, values = pcall(models.gen(model).derive.values, model, overrides, "cases{} set")
          if not ok then die("%s", values) end
          pset = { values = values, pv = runtime.param_vector(model, values), chans = {} }
          params_by[pkey] = pset
        end
        prev.mname, prev.pset = mname, pset
      end
      local values, pv = pset.values, pset.pv
      local desc = value_of(spec.road, c)
      if desc == nil then die("cases{}: road is required (a road, or a function of the case returning one)") end
      local input = value_of(spec.input, c, "thesis")
      local R = value_of(spec.tire_radius, c, nil)
      -- the enveloping tyre: a property file next to the study and/or cam
      -- parameters (hd.tyre), for the tandem and footprint inputs only
      local tyre_name, cam = value_of(spec.tyre, c, nil), value_of(spec.cam, c, nil)
      local tyre, tyre_file
      if road.ENVELOPING[input] then
        if not mi.tyres then
          cases_mod.check_tyres(model, input)
          mi.tyres = true
        end
        local radius = R or desc.tire_radius
        local known_tyre = fixed_tyre and radius and tyres_by[radius]
        if known_tyre then
          tyre, tyre_file = known_tyre[1], known_tyre[2]
        else
          tyre_file = tyre_name and ctx.read_tyre(tyre_name) or nil
          tyre = require("hd.tyre").resolve { file = tyre_file, radius = radius, cam = cam, what = "cases{} cam" }
          if fixed_tyre and radius then tyres_by[radius] = { tyre, tyre_file } end
        end
      elseif tyre_name or cam then
        die("cases{}: tyre and cam apply to the enveloping inputs (input = \"tandem\" or \"footprint\"), not %s", input)
      end
      -- the radius the build uses (the case's, else the road's) is part of
      -- the key (the same tracks, input, radius and tyre: the same key)
      local rk = R or (type(desc) == "table" and desc.tire_radius or nil)
      local key
      if type(desc) == "table" and prev.left ~= nil and desc.left == prev.left and desc.right == prev.right and
         input == prev.input and rk == prev.rk and tyre == prev.tyre then
        key = prev.key
      else
        key = road_key(desc, input, R or desc.tire_radius) .. "," .. require("hd.tyre").key(tyre)
        prev.left, prev.right, prev.input, prev.rk, prev.tyre, prev.key = desc.left, desc.right, input, rk, tyre, key
      end
      -- (an enveloping tyre's road is built in the background)
      local build = { tire_radius = R, tyre = tyre, background = stream and road.ENVELOPING[input] or nil }
      if road.lateral(desc) then
        -- a road varying across the lane is built for this model's inputs
        build.input_y = road.input_lateral(model, values)
        build.tire_width = value_of(spec.tire_width, c, 0)
        key = key .. lanes_key(desc, build)
      end
      local croad = roads[key]
      if not croad then
        croad = road.build(desc, input, build)
        local tn = tyre and require("hd.tyre").note(tyre_file, desc)
        if tn and not ctx.noted[tn] then
          ctx.noted[tn] = true
          ctx.note(tn)
        end
        roads[key] = croad
        ctx.roads.n = ctx.roads.n + 1
        -- once per kind of note in the whole study, not once per gap
        local notes = { road.note(desc, input) or false, road.radius_note(desc, input, R, "cases{} tire_radius") or false }
        for _, n in ipairs(notes) do
          local kind = n and n:gsub("%d+%.?%d*", "#")
          if n and not ctx.noted[kind] then
            ctx.noted[kind] = true
            ctx.note(n .. " (said once: the same holds for the study's other such cases)")
          end
        end
      end
      local kmh = value_of(spec.speed, c, c.speed)
      if type(kmh) ~= "number" or not (kmh > 0 and kmh < math.huge) then die("cases{}: case %d has no positive speed (km/h)", i) end
      local window = value_of(spec.window, c, "thesis")
      local units = value_of(spec.units, c, window == "thesis" and "g" or "si")
      local standards = value_of(spec.standards, c, false)
      local engine = spec.engine or "generated"
      -- a group shares the model handle: generated code (any parameters) or
      -- the matrix engine (one per parameter set)
      local g
      if engine ~= "matrix" and prev.g_mname == mname and prev.g_engine == engine then
        g = prev.g
      else
        local gkey = mname .. "\0" .. engine .. (engine == "matrix" and ("\0" .. journal.literal(pv)) or "")
        g = groups[gkey]
        if not g then
          local s = { model = model, values = values, engine = engine }
          local handle, _ = cases_mod.handle(s)
          g = { model = model, handle = handle, cases = {}, index = {}, res = {}, todo = {}, todo_at = {}, filled = {},
                next = 1, size = math.min(FIRST_CHUNK, M.CHUNK), plans = {} }
          groups[gkey] = g
          order[#order + 1] = g
        end
        prev.g_mname, prev.g_engine, prev.g = mname, engine, g
      end
      local wkind, window_s = window, nil
      if window ~= "thesis" and window ~= "passage" then
        if type(window) ~= "number" or not (window > 0 and window < math.huge) then
          die("cases{}: window must be 'thesis', 'passage' or a positive number of seconds")
        end
        wkind, window_s = "fixed", window
      end
      local rate, settle_s = value_of(spec.rate, c, 1000), value_of(spec.settle, c, 2.0)
      if type(rate) ~= "number" or not (rate > 0 and rate < math.huge) then die("cases{}: rate must be a positive number of samples per second") end
      if type(settle_s) ~= "number" or not (settle_s >= 0 and settle_s < math.huge) then die("cases{}: settle must be a non-negative number of seconds") end
      local outs = value_of(spec.outputs, c, nil) or mi.default_outputs
      local weighting = value_of(spec.weighting, c, "Wk")
      local exact_jerk = value_of(spec.exact_jerk, c, false)
      local chans, seats, seat_label
      if standards then
        local ckey = table.concat(outs, "\0") .. "\0" .. weighting .. "\0" .. tostring(exact_jerk)
        local cached = pset.chans[ckey]
        if not cached then
          chans = cases_mod.channels({ model = model, values = values }, outs, weighting)
          for _, ch in ipairs(chans) do ch.exact_jerk = exact_jerk end
          -- the multi-axis evaluation at the driver's seat, when the model
          -- declares the seat's fore-aft or lateral acceleration
          local driver
          for _, o in ipairs(outs) do if (mi.labels[o] or o) == "driver" or o == "a_driver" then driver = driver or o end end
          local seat = driver and cases_mod.seat_outputs(model, driver)
          if seat then
            local extra, entry = cases_mod.seat_channels({ model = model, values = values }, seat, chans)
            for _, ch in ipairs(extra) do chans[#chans + 1] = ch end
            seats, seat_label = { entry }, mi.labels[driver] or driver
          end
          cached = { chans = chans, seats = seats, seat_label = seat_label }
          pset.chans[ckey] = cached
        end
        chans, seats, seat_label = cached.chans, cached.seats, cached.seat_label
      end
      local row = { case = i }
      for k, v in pairs(c) do row[k] = v end
      row.speed_kmh = kmh
      rows[i] = row
      if wkind == "passage" and not pset.wheelbase then pset.wheelbase = cases_mod.wheelbase(model, values) end
      local metrics_of, cols = metric_list(mi, outs), nil
      if prev.metrics_of == metrics_of and prev.labels == mi.labels and prev.weighting == weighting and
         prev.standards == standards and prev.seat_label == seat_label then
        cols = prev.cols
      else
        cols = metric_columns(outs, mi.labels, weighting, standards, seat_label)
        prev.metrics_of, prev.labels, prev.weighting, prev.standards, prev.seat_label, prev.cols =
          metrics_of, mi.labels, weighting, standards, seat_label, cols
      end
      w_tail = w_tail + 1
      -- the case for cases.case (and the rest finish needs)
      waiting[w_tail] = {
        g = g, row = row, mname = mname, mi = mi, engine = engine, key = key, standards = standards,
        weighting = weighting, exact_jerk = exact_jerk, pv = pv, cols = cols,
        -- the matrix engine's handle holds its parameters already
        model = model, values = values, params = engine ~= "matrix" and pv or nil, road = croad, speed_kmh = kmh,
        window = wkind, window_s = window_s, rate = rate, settle = settle_s,
        units = units, outputs = outs, channels = chans, seats = seats,
        wheelbase = pset.wheelbase, metrics = metrics_of,
      }
      if stream then
        settle(false)
        poll()
      end
    end
    settle(true)
    set_up = true
  end

  if stream then
    -- on an error (a study's, an interruption) the chunks in flight stop
    -- at their next case (an interruption) or finish, and are journalled
    local ok, err = pcall(set_up_cases)
    if not ok then
      guard.hold(true)
      while runs[r_head] do
        local e = runs[r_head]
        runs[r_head], r_head = nil, r_head + 1
        pcall(collect, e)
      end
      guard.hold(false)
      error(err, 0)
    end
    drain()
  else
    set_up_cases()
    foreign = assign_shards(ctx, order)
    for _, g in ipairs(order) do
      for k = 1, #g.cases do admit(g, k) end
      drain()
    end
  end
  for _, d in ipairs(deferred) do
    local g, k = d[1], d[2]
    g.res[k] = known[g.index[k].jkey]
  end
  for _, g in ipairs(order) do
    for k = 1, #g.cases do
      local r = g.res[k]
      if r == nil then error(string.format("internal error: case %d of a cases{} call has no result", k)) end
      if not g.filled[k] then
        -- (a result kept as its record's text is read back: the journal's
        -- own way, numbers to the bit)
        if type(r) == "string" then
          r = record.decode(r)
          known[g.index[k].jkey] = r
        end
        fill_row(ctx, g.index[k], r, foreign[g.index[k]], colentry, entered)
      end
    end
  end
  -- columns: the varied names, speed, then metrics in a stable order
  local cols = {}
  local seen = {}
  local function add(k) if not seen[k] then seen[k] = true; cols[#cols + 1] = k end end
  for _, n in ipairs(vary_names) do add(n) end
  add("speed_kmh")
  local extra = {}
  for _, r in ipairs(rows) do
    for k in pairs(r) do
      if not seen[k] and k ~= "case" and k ~= "status" and k ~= "cpu_s" then extra[k] = true end
    end
  end
  local ex = {}
  for k in pairs(extra) do ex[#ex + 1] = k end
  table.sort(ex)
  for _, k in ipairs(ex) do add(k) end
  add("status")
  ctx.cases_run = ctx.cases_run + #rows
  -- units of the columns: the metrics' from the catalogue (in the units,
  -- g or SI, of the first case), the case's own (the road words' lengths)
  local u0 = value_of(spec.units, list[1] or {}, value_of(spec.window, list[1] or {}, "thesis") == "thesis" and "g" or "si")
  local units = cases_mod.column_units(cols, colentry, u0)
  return results(rows, cols, units)
end

-- Output files ------------------------------------------------------------

-- Where an output NAME goes: the handle of its directory beneath the
-- output directory (made as needed; no link followed, hd.os), its last
-- part and its path for messages.  The name is checked by hd.escape's
-- file-name sink; with --unsafe it is any path (relative to --out).
local function out_place(ctx, name, what)
  if ctx.unsafe then
    if type(name) ~= "string" or name == "" then die("%s: an output file needs a name", what) end
    local path = name:sub(1, 1) == "/" and name or (ctx.out .. "/" .. name)
    local dir, base = path:match("^(.*)/([^/]+)$")
    local d, err = sys.dir(dir == "" and "/" or dir, true)
    if not d then die("%s: cannot create the directory %s", what, err) end
    return d, base, path
  end
  esc.file_name(name, what)
  local sub, base = name:match("^(.*)/([^/]+)$")
  local d = ctx.outdir
  if sub then
    d = ctx.subdirs[sub]
    if not d then
      local err
      d, err = ctx.outdir:open(sub, true)
      if not d then die("%s: cannot write %s", what, err) end
      ctx.subdirs[sub] = d
    end
  end
  return d, base or name, ctx.outdir:path(name)
end

-- Write an output of the study (replaced by rename, hd.os) and list it.
local function write_output(ctx, name, text, what)
  local d, base, path = out_place(ctx, name, what)
  local ok, err = pcall(d.write, d, base, text)
  if not ok then die("%s: %s", what, err) end
  ctx.files[#ctx.files + 1] = name
  return path
end

-- The text of an output written before (a figure, for the report), or nil.
local function read_output(ctx, name)
  local ok, d, base = pcall(out_place, ctx, name, "report{}: figure")
  if not ok then return nil end
  return (d:read(base))
end

local function write_csv(ctx, name, res, columns)
  if getmetatable(res) ~= Results then die("csv(%s, ...): the second argument must be the result of cases{}", tostring(name)) end
  if ctx.shard then return name end -- a shard writes only its journal
  columns = columns or res.columns
  if type(columns) ~= "table" then die("csv(%s, ...): the columns must be a list of names", tostring(name)) end
  -- a column neither the results list nor any row holds is a misspelling:
  -- refused, not written empty
  local known = {}
  for _, c in ipairs(res.columns or {}) do known[c] = true end
  for _, c in ipairs(columns) do
    if not known[c] then
      for _, r in ipairs(res.rows) do if r[c] ~= nil then known[c] = true break end end
      if not known[c] then
        die("csv(%s, ...): no column '%s' in these results (they have: %s)", tostring(name), tostring(c),
          table.concat(res.columns or {}, ", "))
      end
    end
  end
  local header, names = {}, {}
  for k, c in ipairs(columns) do
    local u = res.units and res.units[c]
    header[k], names[k] = u and (c .. " [" .. u .. "]") or c, c
  end
  return write_output(ctx, name, csvmod.format_named(header, res.rows, names), "csv(" .. string.format("%q", tostring(name)) .. ")")
end

-- mat(name, res [, columns]) writes one struct, named after the file;
-- mat(name, {NAME = res, ...}) one struct per result, by name (hd.mat).
local function write_mat(ctx, name, res, columns)
  if type(name) ~= "string" or not name:match("%.mat$") then die("mat(name, ...): the file name must end in .mat") end
  local list = {}
  if getmetatable(res) == Results then
    list[1] = { name:match("([^/]+)%.mat$"), res, columns }
  elseif type(res) == "table" then
    local names = {}
    for k in pairs(res) do names[#names + 1] = k end
    table.sort(names, function(a, b) return tostring(a) < tostring(b) end)
    for _, k in ipairs(names) do
      if type(k) ~= "string" or getmetatable(res[k]) ~= Results then
        die("mat(%s, {NAME = result, ...}): each entry must be a result of cases{} or results()", name)
      end
      list[#list + 1] = { k, res[k] }
    end
  end
  if #list == 0 then die("mat(%s, ...): the second argument must be a result of cases{} (or a table of them by name)", name) end
  if ctx.shard then return name end -- a shard writes only its journal
  local mat = require "hd.mat"
  local vars = {}
  for i, e in ipairs(list) do
    local r = e[2]
    vars[i] = { mat.identifier(e[1]), mat.result(e[3] or r.columns, r.rows, r.units) }
  end
  local d, base, path = out_place(ctx, name, "mat(" .. string.format("%q", name) .. ")")
  local ok, err = pcall(mat.write, { dir = d, name = base }, vars)
  if not ok then die("mat(%q): %s", name, status.message_of(err)) end
  ctx.files[#ctx.files + 1] = name
  return path
end

-- figure{file=, map = {rows = RESULTS, x = col, y = col, z = col},
-- contours = { {level, title}, ... }, zlabel=, ...}: z over the x-y grid
-- of the rows (every x-y pair once; a missing pair is left blank).
local function map_figure(ctx, f)
  local m = f.map
  if type(m) ~= "table" or getmetatable(m.rows) ~= Results or type(m.x) ~= "string" or type(m.y) ~= "string"
    or type(m.z) ~= "string" then
    die("figure %s: map = {rows = a result of cases{}, x = column, y = column, z = column}", f.file)
  end
  local xs, ys, cell = {}, {}, {}
  local sx, sy = {}, {}
  for _, r in ipairs(m.rows.rows) do
    local x, y, z = r[m.x], r[m.y], r[m.z]
    if type(x) ~= "number" or type(y) ~= "number" then die("figure %s: map columns %s and %s must be numbers", f.file, m.x, m.y) end
    if not sx[x] then sx[x] = true; xs[#xs + 1] = x end
    if not sy[y] then sy[y] = true; ys[#ys + 1] = y end
    local key = vkey(x) .. "," .. vkey(y)
    if cell[key] ~= nil then die("figure %s: the map has two rows at %s = %g, %s = %g", f.file, m.x, x, m.y, y) end
    cell[key] = type(z) == "number" and (m.abs and math.abs(z) or z) or 0 / 0
  end
  table.sort(xs)
  table.sort(ys)
  local d, base = out_place(ctx, f.file, "figure{}")
  ctx.scripts[#ctx.scripts + 1] = plot.map {
    dir = d, name = base, what = "figure " .. f.file, x = xs, y = ys, z = function(i, j) return cell[vkey(xs[i]) .. "," .. vkey(ys[j])] end,
    xcol = m.x, ycol = m.y, zcol = m.z, contours = f.contours, title = f.title, xlabel = f.xlabel, ylabel = f.ylabel,
    zlabel = f.zlabel, zrange = f.zrange, key = f.key, width = f.width, height = f.height, png_too = f.png, defer = true,
  }
  ctx.files[#ctx.files + 1] = f.file
  return f.file
end

local function figure(ctx, f)
  if type(f) ~= "table" then die("figure{...} takes a table") end
  if ctx.shard then return f.file end
  local file = f.file
  if type(file) ~= "string" or not file:match("%.svg$") then die("figure{}: file must be NAME.svg (png = true writes a PNG beside it)") end
  if f.png ~= nil and type(f.png) ~= "boolean" then die("figure %s: png must be true or false", file) end
  if f.map then return map_figure(ctx, f) end
  -- each series' points as two columns, x and y (the figure's data
  -- blocks and its chart's data alike)
  local series = {}
  for i, s in ipairs(f.series or {}) do
    if getmetatable(s.rows) ~= Results then die("figure %s: series %d needs rows = a result of cases{}", file, i) end
    local xs, ys, n = {}, {}, 0
    local sx, sy, abs = s.x, s.y, s.abs
    for k, r in ipairs(s.rows.rows) do
      local x, y = r[sx], r[sy]
      if type(y) == "number" and abs then y = math.abs(y) end
      xs[k], ys[k], n = x, y, k
    end
    series[i] = { title = s.title or s.y, x = 1, y = 2, style = s.style,
                  data = { header = { s.x, s.y }, columns = { xs, ys }, n = n } }
  end
  if #series == 0 then die("figure %s: no series", file) end
  for i, b in ipairs(f.bands or {}) do
    if type(b) ~= "table" or type(b.from) ~= "number" or type(b.to) ~= "number" or (b.label ~= nil and type(b.label) ~= "string") then
      die("figure %s: band %d must be {from = number, to = number [, label = text]}", file, i)
    end
  end
  -- raw gnuplot commands never come from a study, --unsafe or not: its
  -- text reaches gnuplot only as quoted strings and checked keywords
  -- (hd.plot); gnuplot's system() and `set output` would run or write
  -- anything
  if f.extra ~= nil then
    die("figure %s: extra (raw gnuplot commands) is refused: use key=, logscale=, xrange=, yrange=, width=, height=, bands=, a series' style=, or restyle the figure's .gp script after the run", file)
  end
  -- the data of the report's interactive chart of this figure (hd.report)
  local chart = { file = file, title = f.title, xlabel = f.xlabel, ylabel = f.ylabel, xrange = f.xrange,
                  yrange = f.yrange, bands = f.bands, series = {} }
  if type(f.logscale) == "string" then
    chart.logx, chart.logy = f.logscale:find("x", 1, true) ~= nil, f.logscale:find("y", 1, true) ~= nil
  end
  for i, s in ipairs(series) do
    chart.series[i] = { title = s.title, style = s.style, x = s.data.columns[1], y = s.data.columns[2] }
  end
  ctx.charts[file] = chart
  local d, base = out_place(ctx, file, "figure{}")
  -- the first series is the figure's own data file; the others get theirs
  local first = series[1]
  local header, columns, n = first.data.header, first.data.columns, first.data.n
  first.data = nil
  ctx.scripts[#ctx.scripts + 1] = plot.figure {
    dir = d, name = base, what = "figure " .. file, header = header, columns = columns, n = n,
    title = f.title, xlabel = f.xlabel, ylabel = f.ylabel, series = series, key = f.key, logscale = f.logscale,
    bands = f.bands, xrange = f.xrange, yrange = f.yrange, width = f.width, height = f.height,
    png_too = f.png, defer = true,
  }
  ctx.files[#ctx.files + 1] = file
  return file
end

-- A study's instruction budget: the whole thesis reproduction needs about
-- 3e8 VM instructions; an endless loop stops after a few seconds.
M.BUDGET = 2 * 1000 * 1000 * 1000

-- Cases run and journalled together: a thread start per chunk is
-- nothing, and a kill loses at most a chunk (about 0.3 s of work here).
M.CHUNK = 512

-- fn with its errors located at the study line that called it: the
-- vocabulary raises plain messages ("road is required"), and a user must
-- be told which line of which file made the call.  The line is that of
-- the innermost frame running a study file (sources: the set of their
-- chunk names), so a road word called from a callback in a tail call
-- still names the study.  Messages that already carry the user's
-- "file:line:" and host error tables pass unchanged; a position in
-- humpdyn's own source (a Lua error inside a word) is replaced by the
-- study's line (hd.guard.strip).
-- (The word's values pass through without a table: pass is tail-called,
-- so the frames above it are those above the wrapper.)
local function located(fn, sources)
  local function pass(ok, ...)
    if ok then return ... end
    local e = ...
    if type(e) == "string" then
      local stripped, had = guard.strip(e)
      if had or not e:match("^[^\n]-:%d+: ") then
        e = stripped
        for level = 2, 60 do
          local info = debug.getinfo(level, "Sl")
          if not info then break end
          if sources[info.source] and info.currentline > 0 then
            e = info.source:sub(2) .. ":" .. info.currentline .. ": " .. e
            break
          end
        end
      end
    elseif not guard.is_error(e) then
      e = guard.normalize(e)
    end
    error(e, 0)
  end
  return function(...) return pass(pcall(fn, ...)) end
end

-- "N finished cases are kept in JOURNAL; ..." for an interruption.
function M.kept_message(ctx)
  local kept = 0
  for _ in pairs(ctx.journal) do kept = kept + 1 end
  return string.format("%d finished cases are kept in %s; run the same command again to resume", kept,
    ctx.journal_file and ctx.journal_file.path or "memory (no journal)")
end

-- Run a study file.  opts: out (directory), threads, progress, budget,
-- unsafe, shard = {i, n}, preload (journal entries), expect_sources.
function M.run(path, opts)
  opts = opts or {}
  local ctx = {
    out = opts.out or "out", threads = opts.threads or sim.cpus(), progress = opts.progress, unsafe = opts.unsafe,
    files = {}, sections = {}, failed = 0, cases_run = 0, scripts = {}, subdirs = {}, charts = {},
    note = opts.note or function(s) io.stderr:write("humpdyn: note: ", s, "\n") end,
    dir = path:match("^(.*)/[^/]+$") or ".",
  }
  -- the output directory (the user's path) and the study's, as handles:
  -- everything beneath them is reached without following a link
  local err
  ctx.outdir, err = sys.dir(ctx.out, true)
  if not ctx.outdir then die("--out %s", err) end
  ctx.studydir, err = sys.dir(ctx.dir)
  if not ctx.studydir then die("run: the study's directory %s", err) end
  ctx.read_output = function(name) return read_output(ctx, name) end
  -- inside optimize{} the pool runs of a batch's objectives are merged
  ctx.pool_start = require("hd.optimize").pool_start
  local jname
  if opts.shard then
    ctx.shard = { i = opts.shard[1], n = opts.shard[2], loads = {}, owned = 0 }
    for k = 1, ctx.shard.n do ctx.shard.loads[k] = 0 end
    jname = string.format("shard-%d-of-%d.journal", ctx.shard.i, ctx.shard.n)
  else
    jname = ".humpdyn-resume"
  end
  ctx.journal_file = journal.open(ctx.outdir, jname)
  ctx.journal_path = ctx.journal_file.path
  local resumed, jnotes
  ctx.journal, resumed, jnotes = ctx.journal_file:load()
  for _, n in ipairs(jnotes) do ctx.note(n) end
  if resumed > 0 then
    ctx.note(string.format("resuming: %d finished cases from %s", resumed, ctx.journal_file.path))
  end
  for k, v in pairs(opts.preload or {}) do ctx.journal[k] = v end
  -- every file the study reads, with its hash: a shard's manifest records
  -- them and a merge insists on the same files
  ctx.sources = {}
  local texts = {} -- name -> text: a file read per case is read and hashed once
  -- files a study may read: next to it (plain relative names, read beneath
  -- the study's directory without following links), unless --unsafe;
  -- model files and measured profiles among them
  local function beside(name, what)
    if ctx.unsafe then
      if type(name) ~= "string" or name == "" then die("%s: a file name", what) end
      return name
    end
    return esc.file_name(name, what)
  end
  local function read_source(name, what)
    if texts[name] then return texts[name] end
    local text, rerr
    if name == true then -- the study itself: the user's path
      text, rerr = sys.read_file(path)
    elseif ctx.unsafe then
      text, rerr = sys.read_file(name:sub(1, 1) == "/" and name or (ctx.dir .. "/" .. name))
    else
      text, rerr = ctx.studydir:read(name)
    end
    if not text then die("%s: cannot read %s", what, rerr) end
    local key = name == true and path:match("([^/]+)$") or name
    local h = host.hash(text)
    local want = opts.expect_sources and opts.expect_sources[key]
    -- (a file no shard read is fine when a shard stopped early)
    if opts.expect_sources and want ~= h and (want or not opts.shards_stopped) then
      die("merge: %s %s since the shards ran (the study must be the one they ran)", name == true and path or ctx.studydir:path(name),
        want and "changed" or "is read now but was not")
    end
    ctx.sources[#ctx.sources + 1] = { name = key, hash = h }
    texts[name] = text
    return text
  end
  local vocab = {}
  for k, v in pairs(road.vocabulary) do vocab[k] = v end
  vocab.cases = function(spec) return M.run_cases(ctx, spec) end
  -- a model named by a file (a path or NAME.lua) is read beside the study
  ctx.model_path = function(mname)
    if type(mname) ~= "string" then die("cases{}: model must be a model name or a model file") end
    if mname:find("/", 1, true) or mname:match("%.lua$") then
      local rel = beside(mname, "model file")
      if ctx.unsafe then return rel:sub(1, 1) == "/" and rel or (ctx.dir .. "/" .. rel) end
      return { dir = ctx.studydir, name = rel, text = read_source(rel, "model file") }
    end
    return mname
  end
  vocab.measured = road.measured(function(name) return read_source(beside(name, "measured{} file"), "measured{}") end)
  -- a tyre property file (cases{tyre = "x.tir"}), read beside the study
  -- and parsed once
  local tyres = {}
  ctx.read_tyre = function(name)
    if not tyres[name] then
      local rel = beside(name, "tyre file")
      tyres[name] = require("hd.tyre").read(rel, function() return read_source(rel, "tyre file") end, false)
    end
    return tyres[name]
  end
  vocab.range = function(a, b, step)
    step = step or 1
    if type(a) ~= "number" or type(b) ~= "number" or type(step) ~= "number" or step <= 0 then
      die("range(a, b [, step]) takes numbers, step > 0")
    end
    return options.arange(a, b, step, "range()")
  end
  -- profile{road=, input=, speed= (km/h), window= (s), rate=, tire_radius=, wheelbase=,
  -- tyre=, cam=}: the wheel inputs against time and position, as rows t_s,
  -- x_m, front_m, rear_m (and front_slope, rear_slope: the effective slopes)
  vocab.profile = function(p)
    if type(p) ~= "table" then die("profile{...} takes a table") end
    local desc = p.road
    local R = p.tire_radius
    local kmh = p.speed or 20
    if type(kmh) ~= "number" or not (kmh > 0 and kmh < math.huge) then die("profile{}: speed must be a positive number (km/h)") end
    local v = kmh / 3.6
    local rate = p.rate or 2000
    -- the samples of a window T, bounded before anything is built
    local function samples(T)
      if type(T) ~= "number" or not (T > 0 and T < math.huge) or type(rate) ~= "number" or not (rate > 0 and rate < math.huge) then
        die("profile{}: window and rate must be positive numbers")
      end
      local n = math.floor(T * rate + 0.5) + 1
      if n > cases_mod.MAX_SAMPLES then
        die("profile{}: %.3g samples (window %g s at %g/s) exceed the limit of %d; lower rate or window", n, T, rate, cases_mod.MAX_SAMPLES)
      end
      return n
    end
    local input = p.input or "thesis"
    local tyre
    if road.ENVELOPING[input] then
      if type(desc) ~= "table" then die("profile{}: road must be a road (road{...} or a road expression)") end
      tyre = require("hd.tyre").resolve { file = p.tyre and ctx.read_tyre(p.tyre) or nil, radius = R or desc.tire_radius,
                                          cam = p.cam, what = "profile{} cam" }
    end
    if p.model ~= nil then
      -- every input of a model: t_s, x_m and a column per input (m; a slope input's is a ratio)
      if type(p.model) ~= "string" then die("profile{}: model must be a model name or file") end
      local model = models.load(ctx.model_path(p.model))
      if tyre then cases_mod.check_tyres(model, input) end
      local fit = road.for_model(desc, input, { tire_radius = R, tire_width = p.tire_width, tyre = tyre }, model,
        models.gen(model).derive.values(model, p.set or {}), "profile{model = " .. p.model .. "}")
      local T = p.window or (fit.road:length() + fit.wheelbase) / v + 0.2
      local header, rows = road.model_profile(fit, v, T, samples(T))
      local list, units = {}, {}
      for k, r in ipairs(rows) do
        local row = {}
        for j, h in ipairs(header) do row[h] = r[j] end
        list[k] = row
      end
      for _, h in ipairs(header) do units[h] = h == "t_s" and "s" or h:match("_m$") and "m" or "m/m" end
      return results(list, header, units)
    end
    local croad, info = road.build(desc, input, { tire_radius = R, tyre = tyre })
    local L = p.wheelbase or sim.thesis.wheelbase
    local T = p.window or (croad:length() + L) / v + 0.2
    local n = samples(T)
    -- t = k T / (n - 1), k = 0 .. n - 1: x_m = origin + v t, the left
    -- track's height and slope at v t and v t - L (in C: road:samples)
    local rows = croad:samples(v, T, n, L, info.origin)
    return results(rows, { "t_s", "x_m", "front_m", "rear_m", "front_slope", "rear_slope" },
                   { t_s = "s", x_m = "m", front_m = "m", rear_m = "m", front_slope = "m/m", rear_slope = "m/m" })
  end
  -- results(rows [, columns [, units]]): a table of rows computed in the
  -- study, usable like a result of cases{} (where, csv, figure)
  vocab.results = function(rows, columns, units)
    if type(rows) ~= "table" then die("results(rows [, columns, units]) takes a list of row tables") end
    if columns == nil then
      local seen = {}
      columns = {}
      for _, r in ipairs(rows) do
        for k in pairs(r) do if not seen[k] then seen[k] = true; columns[#columns + 1] = k end end
      end
      table.sort(columns)
    end
    return results(rows, columns, units or {})
  end
  -- verdict_rule(): the thresholds and tolerances of the report's one
  -- verdict rule (hd.verdict), for a study's checks to use alike
  vocab.verdict_rule = function()
    local v = require "hd.verdict"
    return { supported = v.SUPPORTED, partly = v.PARTLY, same = v.SAME, trend = v.TREND, most = v.MOST }
  end
  vocab.tyre = function(inches)
    if type(inches) ~= "number" then die("tyre(inches) takes a number") end
    return inches * 2.54 / 100
  end
  vocab.S_cr = function(h, R) return road.critical_spacing(h, R) end
  vocab.csv = function(name, res, columns) return write_csv(ctx, name, res, columns) end
  vocab.mat = function(name, res, columns) return write_mat(ctx, name, res, columns) end
  vocab.figure = function(f) return figure(ctx, f) end
  -- optimize{...}: src/lua/optimize.lua
  vocab.optimize = function(spec)
    return require("hd.optimize").run(ctx, spec, { results = results, figure = vocab.figure,
      csv = function(name, res) return write_csv(ctx, name, res) end })
  end
  vocab.section = function(s)
    if type(s) ~= "table" or type(s.id) ~= "string" then die("section{id=, ...} needs an id") end
    ctx.sections[#ctx.sections + 1] = s
  end
  -- Figures are drawn by gnuplot in the background, a batch of scripts
  -- at a time: those defined so far start whenever cases run (the C pool
  -- keeps the cores busy then, but the study's Lua between the runs leaves
  -- one idle), and the report and the study's end wait for all of them.
  ctx.jobs = {}
  ctx.start_figures = function()
    if #ctx.scripts == 0 then return end
    for _, j in ipairs(plot.start(ctx.scripts)) do ctx.jobs[#ctx.jobs + 1] = j end
    ctx.scripts = {}
  end
  local function render()
    ctx.start_figures()
    local jobs = ctx.jobs
    ctx.jobs = {}
    plot.finish(jobs)
  end
  vocab.report = function(r)
    if ctx.shard then return type(r) == "table" and r.file or nil end
    render()
    return require("hd.report").write(ctx, r, function(name, text, what) return write_output(ctx, name, text, what) end)
  end
  vocab.note = function(s) ctx.note(tostring(s)) end
  vocab.os_clock = function() return (sys.clock()) end
  vocab.print = function(...)
    local t = {}
    for i = 1, select("#", ...) do t[i] = tostring(select(i, ...)) end
    io.stderr:write(table.concat(t, "\t"), "\n")
  end
  vocab.read_csv = function(name)
    return csvmod.parse(read_source(beside(name, "read_csv"), "read_csv"))
  end
  local env
  local chunks = {}
  local sources = { ["@" .. path] = true }
  -- include(name): runs a file next to the study once and returns what it
  -- returned (true if nothing), every time it is included
  vocab.include = function(name)
    local rel = beside(name, "include")
    if chunks[rel] == nil then
      local p = ctx.unsafe and rel:sub(1, 1) == "/" and rel or (ctx.dir .. "/" .. rel)
      sources["@" .. p] = true
      local chunk, lerr = load(read_source(rel, "include"), "@" .. p, "t", env)
      if not chunk then error(lerr, 0) end
      local r = chunk()
      chunks[rel] = r == nil and true or r
    end
    return chunks[rel]
  end
  for k, fn in pairs(vocab) do
    if type(fn) == "function" then vocab[k] = located(fn, sources) end
  end
  env = sandbox.env(vocab, nil, ctx.unsafe)
  local w0 = sys.clock()
  -- SIGINT/SIGTERM are held for the whole study: the cases running finish,
  -- the journal keeps them, and the study stops with 128 + the signal (a
  -- script busy in Lua is stopped at once by its guard, hd.guard; a
  -- second signal, or the grace period after the first, ends the process)
  sim.catch_interrupts(true)
  local ok, rerr = pcall(function()
    sandbox.run(read_source(true, "run"), "@" .. path, env, opts.budget or (ctx.unsafe and math.maxinteger) or M.BUDGET)
    if not ctx.shard then render() end
  end)
  local sig = sim.interrupted()
  sim.catch_interrupts(false)
  -- figures still drawing are finished, their outputs dropped (a failed
  -- study leaves no gnuplot writing on after it, and no private
  -- directory behind)
  if not ok then pcall(plot.finish, ctx.jobs, true) end
  if not ok and ctx.shard and not status.is_interrupt(rerr) and not status.is_fatal(rerr) then
    -- the script stopped on another shard's placeholder rows (or a bug):
    -- the shard keeps what it computed and the merge computes the rest
    ctx.shard.stopped = status.message_of(rerr)
    ok = true
  end
  if not ok then
    if status.is_interrupt(rerr) and sig then
      status.interrupted(sig, "interrupted by signal %d: %s", sig, M.kept_message(ctx))
    end
    error(rerr, 0)
  end
  if sig then
    status.interrupted(sig, "interrupted by signal %d after the cases; rerun to write the outputs", sig)
  end
  if ctx.shard then
    require("hd.shard").write_manifest(ctx, path)
  else
    ctx.journal_file:remove()
  end
  ctx.wall_s = sys.clock() - w0
  return ctx
end

M.Results = Results

return M
