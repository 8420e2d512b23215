-- tests/lua/test_optimize.lua: optimize{} runs a batch's objectives
-- together: every cases{} call of the objectives of one batch (the whole
-- design, then one point per running start) goes to the pool as a single
-- run, so the pool's threads are used whatever the objective does; the
-- hd.optim binding's ask/tell contract; the study's instruction budget
-- holds inside objectives.
package.path = "tests/lua/?.lua;" .. package.path
local T = require "testlib"
local study = require "hd.study"
local sim = require "hd.sim"
local optim = require "hd.optim"

local dir = os.tmpname()
os.remove(dir)
os.execute("mkdir -p " .. dir)
local function write(name, text)
  local f = assert(io.open(dir .. "/" .. name, "w"))
  f:write(text)
  f:close()
  return dir .. "/" .. name
end

-- count the pool runs and their sizes
local real_run = sim.run
local runs = {}
sim.run = function(args)
  runs[#runs + 1] = #args.cases
  return real_run(args)
end

local path = write("batch.lua", [[
local r = optimize { name = "b", params = { { "height", 0.04, 0.12 } }, grid = 6, starts = 3, restarts = 0, xtol = 1e-3,
  objective = function(p)
    -- two cases{} calls per evaluation: two speeds, then one more
    local a = cases { model = "quarter_car", vary = { { "speed", { 20, 30 } } },
      road = function(c) return sine { n = 1, height = p.height, length = 1.5 } end, input = "point" }
    local b = cases { model = "quarter_car", vary = { { "speed", { 40 } } },
      road = function(c) return sine { n = 1, height = p.height, length = 1.5 } end, input = "point" }
    return (a.rows[1].vdv_body + a.rows[2].vdv_body + b.rows[1].vdv_body - 0.5) ^ 2
  end }
]])
local notes = {}
study.run(path, { out = dir .. "/out", threads = 2, progress = false, note = function(s) notes[#notes + 1] = s end })
local total = 0
for _, k in ipairs(runs) do total = total + k end
T.ok(#runs > 0, "the objective's cases ran on the pool")
-- 6 design evaluations x 2 cases{} calls: 2 pool runs of 6 x 2 and 6 x 1
-- cases (the first call of every objective together, then the second)
T.eq(runs[1], 12, "the design's first cases{} calls: one pool run of 6 evaluations x 2 cases")
T.eq(runs[2], 6, "the design's second cases{} calls: one pool run of 6 x 1")
local max_simplex = 0
for i = 3, #runs do max_simplex = math.max(max_simplex, runs[i]) end
-- the three starts' first simplices (1 new corner each) run together
T.eq(max_simplex, 6, "the simplex batches: one point per start, 3 x 2 cases in one run")
-- every evaluation's cases ran, each in some batch (a repeated height is
-- read back, not run again)
local evaluations
for _, s in ipairs(notes) do evaluations = evaluations or tonumber(s:match("optimize{} b: %a+ after (%d+) evaluations")) end
T.ok(evaluations and total <= 3 * evaluations and total >= 3 * 6, string.format("%d cases in %d pool runs for %s evaluations",
  total, #runs, tostring(evaluations)))
sim.run = real_run

-- the binding: ask, tell, state
local o = optim.new { lo = { 0 }, hi = { 1 }, grid = 4, starts = 1, restarts = 0 }
local b = o:ask()
T.eq(#b, 4, "binding: the design is one ask")
T.eq(b[1].id, 1, "binding: ids count from 1")
T.near(b[1].x[1], 0.125, 1e-15, "binding: the design at the cells' centres")
T.raises(function() o:tell(99, 1) end, "was not asked", "binding: telling an unknown id is an error")
for _, p in ipairs(b) do o:tell(p.id, (p.x[1] - 0.7) ^ 2) end
T.raises(function() o:tell(1, 1) end, "told already", "binding: telling twice is an error")
while not o:done() do
  local batch = o:ask()
  if #batch == 0 then break end
  for _, p in ipairs(batch) do o:tell(p.id, (p.x[1] - 0.7) ^ 2) end
end
local id, f = o:best()
T.ok(math.abs(f) < 1e-12, "binding: the minimum found (f = " .. f .. ")")
T.eq((o:state()), "converged", "binding: state converged")
local phase, start = o:info(id)
T.eq(phase, "simplex", "binding: the best came from the simplex")
T.eq(start, 1, "binding: of start 1")
T.raises(function() optim.new { lo = { 1 }, hi = { 0 } } end, "lo < hi", "binding: lo >= hi is an error")

-- the instruction budget holds inside an objective
local loop = write("loop.lua", [[
optimize { params = { { "x", 0, 1 } }, objective = function(p) while true do end end }
]])
T.raises(function() study.run(loop, { out = dir .. "/loop", threads = 1, progress = false, budget = 1e7,
  note = function() end }) end, "instruction budget", "an endless objective is stopped by the study's budget")

os.execute("rm -rf " .. dir)
os.exit(T.done())
