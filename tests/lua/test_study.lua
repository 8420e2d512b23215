-- tests/lua/test_study.lua: the study API (hd.study) on small studies:
-- sweep expansion and its order, explicit lists, where/column/unique,
-- units of the columns, the rows against `sweep`'s single-case path, and
-- rows that do not depend on the number of threads.
package.path = "tests/lua/?.lua;" .. package.path
local T = require "testlib"
local study = require "hd.study"
local road = require "hd.road"
local cases = require "hd.cases"
local runtime = require "hd.runtime"
local models = require "hd.models"
local derive = require "gen.derive"
local sim = require "hd.sim"

local notes = {}
local function ctx(threads)
  return { threads = threads, progress = false, failed = 0, cases_run = 0,
           note = function(s) notes[#notes + 1] = s end }
end
local circular = road.vocabulary.circular
local function one_hump(c) return circular { n = 1, height = c.height or 0.1, gap = 0, tire_radius = 0.381 } end

-- expansion: the first vary entry varies slowest
local c1 = ctx(1)
local res = study.run_cases(c1, { model = "quarter_car", road = one_hump,
  vary = { { "height", { 0.05, 0.10 } }, { "speed", { 10, 20, 30 } } } })
T.eq(res:count(), 6, "2 x 3 cases")
local order = {}
for _, r in ipairs(res.rows) do order[#order + 1] = string.format("%g/%g", r.height, r.speed) end
T.eq(table.concat(order, " "), "0.05/10 0.05/20 0.05/30 0.1/10 0.1/20 0.1/30", "first vary entry varies slowest")
T.eq(res.columns[1] .. "," .. res.columns[2] .. "," .. res.columns[3], "height,speed,speed_kmh", "columns: the varied names, then speed_kmh")
T.eq(res.columns[#res.columns], "status", "status is the last column")
T.eq(res.units.height, "m", "height in metres")
T.eq(res.units.vdv_body, "g s^(1/4)", "thesis window: VDV in g s^(1/4)")
T.eq(res.units.amax_body, "g", "thesis window: peak in g")
T.eq(res.units.jmax_body, "g/s", "thesis window: jerk in g/s")
T.eq(c1.cases_run, 6, "cases counted")
local allok = true
for _, r in ipairs(res.rows) do allok = allok and r.status == "ok" and type(r.vdv_body) == "number" end
T.ok(allok, "every case ran and has metrics")

-- a named vary table expands in sorted name order
local res2 = study.run_cases(ctx(1), { model = "quarter_car", road = one_hump,
  vary = { speed = { 10, 20 }, height = { 0.05, 0.1 } } })
T.eq(res2.columns[1] .. "," .. res2.columns[2], "height,speed", "named vary: names sorted")
T.eq(string.format("%g/%g", res2.rows[2].height, res2.rows[2].speed), "0.05/20", "named vary: last name fastest")

-- where: exact rows, numbers matched to 12 digits
local w = res:where { height = 0.1, speed = 20 }
T.eq(w:count(), 1, "where finds one row")
T.eq(w.rows[1], res.rows[5], "where returns the row itself")
T.eq(res:where { height = 0.1 + 1e-15 }:count(), 3, "where matches numbers to 12 digits")
T.eq(res:where { height = 0.2 }:count(), 0, "where: no match is empty")
T.eq(#res:unique("height"), 2, "unique heights")
T.eq(#res:column("vdv_body"), 6, "a column has a value per row")
T.ok(res.rows[4].vdv_body > res.rows[1].vdv_body, "a 10 cm hump gives more VDV than a 5 cm one at 10 km/h")

-- explicit list of cases, in the order given
local res3 = study.run_cases(ctx(1), { model = "quarter_car", road = one_hump,
  list = { { speed = 30, height = 0.1 }, { speed = 10, height = 0.05 } } })
T.eq(res3:count(), 2, "explicit list")
T.eq(res3.rows[1].speed, 30, "explicit list keeps its order")
T.near(res3.rows[1].vdv_body, res:where { height = 0.1, speed = 30 }.rows[1].vdv_body, 0,
  "the same case gives the same number in a list and in a product")

-- the study path gives exactly what the sweep path (one case at a time) gives
do
  local model = models.load("quarter_car")
  local values = derive.values(model, {})
  local h = cases.handle({ model = model, values = values, engine = "generated" })
  local croad = road.build(one_hump { height = 0.1 }, "thesis", {})
  local T_end, n = cases.window({ window = "thesis", model = model, values = values }, croad, 20 / 3.6)
  local out = sim.run { model = h, threads = 1, cases = { {
    road = croad, params = runtime.param_vector(model, values), speed = 20 / 3.6, t_end = T_end, n_samples = n,
    metrics = { cases.output_index(model, "a_body") }, scale = 1 / cases.GRAVITY } } }
  T.eq(out[1].metrics[1].vdv, res:where { height = 0.1, speed = 20 }.rows[1].vdv_body, "study row equals a direct run")
end

-- rows do not depend on the number of threads
local spec = { model = "full_car_8dof", road = function(c)
    return circular { n = c.n, height = 0.1, gap_ratio = 1.5, tire_radius = 0.381 } end,
  vary = { { "n", { 1, 3 } }, { "speed", { 5, 17, 33, 61, 97 } } }, standards = true, window = "passage" }
local a = study.run_cases(ctx(1), spec)
local b = study.run_cases(ctx(2), spec)
local same, first = true, nil
for i, r in ipairs(a.rows) do
  for _, col in ipairs(a.columns) do
    if r[col] ~= b.rows[i][col] then same = false; first = first or string.format("row %d %s: %s vs %s", i, col, tostring(r[col]), tostring(b.rows[i][col])) end
  end
end
T.ok(same, "-j 1 and -j 2 give bit-identical rows", first)
T.eq(a.units.vdv_wk_driver, "m/s^1.75", "weighted VDV in m/s^1.75")
T.eq(a.units.vdv_driver, "m/s^1.75", "passage window: SI units")
T.ok(a.rows[1].vdv_wk_driver > 0 and a.rows[1].dz2018_driver > 0, "standards columns present")

-- parameter overrides through set, as a function of the case
local soft = study.run_cases(ctx(1), { model = "quarter_car", road = one_hump,
  vary = { { "k", { 10000, 40000 } }, { "speed", { 20 } } }, set = function(c) return { k_s = c.k } end })
T.ok(soft.rows[1].vdv_body ~= soft.rows[2].vdv_body, "set{} reaches the parameters")

-- the matrix engine in a study agrees with the generated code
local gen_r = study.run_cases(ctx(1), { model = "quarter_car", road = one_hump, vary = { { "speed", { 20, 40 } } } })
local mat_r = study.run_cases(ctx(1), { model = "quarter_car", road = one_hump, vary = { { "speed", { 20, 40 } } },
  engine = "matrix", set = function(c) return { k_s = 19.96e3 } end })
T.near(mat_r.rows[2].vdv_body, gen_r.rows[2].vdv_body, 1e-5, "matrix engine in a study: the generated code's VDV")

-- roads that differ only in the tyre radius they carry are different roads
local seq = road.vocabulary.sequence
local function seq_road(c)
  return seq { circular { n = 1, height = 0.1, tire_radius = c.R }, circular { n = 1, height = 0.1, tire_radius = c.R } }
end
local both = study.run_cases(ctx(1), { model = "quarter_car", road = seq_road, input = "envelope", window = "passage",
  vary = { { "R", { 0.3, 0.6 } }, { "speed", { 20 } } } })
local alone = study.run_cases(ctx(1), { model = "quarter_car", road = seq_road, input = "envelope", window = "passage",
  vary = { { "R", { 0.6 } }, { "speed", { 20 } } } })
T.eq(both.rows[2].vdv_body, alone.rows[1].vdv_body, "the road's own tyre radius is part of the road's identity")

-- a failed case: its row says why and has NaN metrics, so the study runs on
local bad = study.run_cases(ctx(1), { model = "quarter_car", road = one_hump, vary = { { "speed", { 20 } } },
  set = { m_s = -1 } })
T.ok(bad.rows[1].status:find("failed", 1, true) and bad.rows[1].vdv_body ~= bad.rows[1].vdv_body,
  "a failed case's row: status failed, metrics NaN", bad.rows[1].status)

-- errors a user can make
T.raises(function() study.run_cases(ctx(1), { model = "quarter_car", vary = { { "speed", { 10 } } } }) end,
  "road is required", "no road")
T.raises(function() study.run_cases(ctx(1), { model = "quarter_car", road = one_hump, vary = { { "speed", {} } } }) end,
  "vary speed has no values", "empty vary")
T.raises(function() study.run_cases(ctx(1), { model = "quarter_car", road = one_hump, vary = { { "height", { 0.1 } } } }) end,
  "has no positive speed", "no speed")
T.raises(function() study.run_cases(ctx(1), { model = "quarter_car", road = one_hump, vary = { { "speed", { 10 } } }, window = -1 }) end,
  "window must be", "bad window")
T.raises(function() study.run_cases(ctx(1), { model = "nosuch", road = one_hump, vary = { { "speed", { 10 } } } }) end,
  "nosuch", "unknown model")

-- sim.start: the same cases in the background, the same results as
-- sim.run; a run's results are taken once; a run collected while in
-- flight finishes first (no crash, no leak under the sanitizers)
do
  local qm = models.load("quarter_car")
  local h = runtime.generated(qm)
  local rd = road.build(road.parse("circular{n=2, height=0.1, gap=0.5, tire_radius=0.381}"), "thesis")
  local function many()
    local list = {}
    for k = 1, 6 do list[k] = { road = rd, speed = 2 * k, t_end = 2, n_samples = 1002, metrics = { 1 } } end
    return { model = h, cases = list, threads = 2 }
  end
  local sync = sim.run(many())
  local run = sim.start(many())
  local other = sim.start(many()) -- two in flight: each its own workspaces
  local async, async2 = run:wait(), other:wait()
  local same = #async == #sync and #async2 == #sync
  for k = 1, #sync do
    same = same and async[k].metrics[1].vdv == sync[k].metrics[1].vdv and async2[k].metrics[1].vdv == sync[k].metrics[1].vdv
  end
  T.ok(same, "sim.start + wait = sim.run, to the bit, with two runs in flight")
  T.raises(function() run:wait() end, "taken already", "a run's results are taken once")
  sim.start(many())
  collectgarbage()
  collectgarbage()
  T.ok(true, "a run collected while in flight finishes first")
end

-- the rows of the cases that succeed are filled in C (run:fill, from a
-- plan per column list): the same rows, field for field and in the same
-- order, as the Lua fill_row makes from the results (which a run of
-- optimize{} still takes: a run without fill); the ride model's
-- channels, contacts (lift-off) and seat columns with its classes, and
-- failed cases beside
do
  local function lua_ctx()
    local c = ctx(2)
    c.pool_start = function(args)
      args.records = nil -- (as optimize{}'s driver: the results as tables)
      local run = sim.start(args)
      return { wait = function() return run:wait() end }
    end
    return c
  end
  local specs = {
    { model = "full_car_ride", road = function(c) return circular { n = c.n, height = 0.1, gap_ratio = 1, tire_radius = 0.381 } end,
      vary = { { "n", { 1, 2 } }, { "speed", { 15, 40, 70 } } }, window = "passage", units = "si", standards = true,
      input = "envelope", tire_radius = 0.381 },
    { model = "full_car_8dof", road = one_hump, vary = { { "speed", { 10, 30 } } }, solver = { max_steps = 20 } },
    { model = "full_car_8dof_liftoff", road = one_hump, vary = { { "speed", { 20, 60 } } }, window = "passage", standards = true },
  }
  -- records = true: each result as the text of its record, written in C
  -- by the worker (src/caserecord.c), is what hd.record.encode writes for
  -- the result table (without counters), byte for byte
  local record = require "hd.record"
  for i, spec in ipairs(specs) do
    local asked = {}
    local c = ctx(2)
    c.pool_start = function(args) asked[#asked + 1] = args; return sim.start(args) end
    study.run_cases(c, spec)
    local same, n, why = true, 0, nil
    for _, args in ipairs(asked) do
      local tables = sim.run { model = args.model, cases = args.cases, solver = args.solver, threads = 2, counters = false }
      local texts = sim.run { model = args.model, cases = args.cases, solver = args.solver, threads = 2, records = true }
      for j, t in ipairs(tables) do
        n = n + 1
        t.cpu_s, texts[j] = 0.0, texts[j]:gsub("cpu_s=[^,}]+", "cpu_s=0.0") -- (measured: differs run to run)
        if record.encode(t) ~= texts[j] then same, why = false, why or (record.encode(t) .. "\n" .. texts[j]) end
      end
    end
    T.ok(same and n > 0, string.format("records written in C = record.encode of the results (spec %d, %d cases)", i, n), why)
  end
  for i, spec in ipairs(specs) do
    local a = study.run_cases(ctx(2), spec)
    local b = study.run_cases(lua_ctx(), spec)
    local same, why, n = #a.rows == #b.rows, nil, 0
    for r, row in ipairs(a.rows) do
      local ka, kb = {}, {}
      for k, v in pairs(row) do ka[#ka + 1] = k; n = n + 1 end
      for k in pairs(b.rows[r]) do kb[#kb + 1] = k end
      if table.concat(ka, ",") ~= table.concat(kb, ",") then same, why = false, why or ("fields of row " .. r) end
      for _, k in ipairs(ka) do
        local x, y = row[k], b.rows[r][k]
        if k == "cpu_s" then x, y = type(x), type(y) end -- (measured: differs run to run)
        if not (x == y or (x ~= x and y ~= y)) or math.type(x) ~= math.type(y) then
          same, why = false, why or string.format("row %d %s: %s vs %s", r, k, tostring(x), tostring(y))
        end
      end
    end
    T.ok(same and table.concat(a.columns, ",") == table.concat(b.columns, ","),
      string.format("rows filled in C = rows filled in Lua, field for field (spec %d, %d fields)", i, n), why)
    if i == 1 then
      T.ok(type(a.rows[1].hgcz_seat_driver) == "string" and type(a.rows[1].vdv_total_driver) == "number" and
           math.type(a.rows[1].liftoffs_tyre_FR) == "integer", "(seat classes, seat values, contact counts among them)",
           tostring(a.rows[1].hgcz_seat_driver))
    elseif i == 2 then
      T.ok(a.rows[1].status:find("^failed") ~= nil, "(failed cases among them)", a.rows[1].status)
    end
  end
end

-- the report's figures are base64 data URIs, encoded in C: RFC 4648's vectors
local b64 = require("hd.report").base64
local vectors = { [""] = "", f = "Zg==", fo = "Zm8=", foo = "Zm9v", foob = "Zm9vYg==", fooba = "Zm9vYmE=",
                  foobar = "Zm9vYmFy", ["\0\255\128"] = "AP+A" }
local all = true
for k, v in pairs(vectors) do all = all and b64(k) == v end
T.ok(all, "base64 of RFC 4648's test vectors (and bytes 0, 255, 128)")
local big = string.rep("<svg>\n", 100000)
T.eq(#b64(big), 4 * math.ceil(#big / 3), "base64 of 700 kB has 4/3 of its length")

os.exit(T.done())
