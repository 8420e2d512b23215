-- studies/passengers.lua: the driver against the other occupants, which
-- the thesis's 8-DOF model cannot see.
--
--   humpdyn run studies/passengers.lua --out out/passengers
--
-- The 11-DOF car (models/full_car_4seats.lua: the thesis car with a front
-- passenger and two rear passengers on seats like the driver's) over
-- three roads: the thesis's 10 humps of 10 cm at S_cr (Figure 5.3(b)), a
-- single 10 cm hump, and the same single hump under the left wheels only
-- (the car rolls).  Wk-weighted VDV of each seat against speed, with the
-- exact tyre envelope and the whole passage.

local MODEL, R = "full_car_4seats", tyre(15)
local SEATS = { { "driver", "driver (front left)" }, { "passenger", "front passenger" },
                { "rear_left", "rear left" }, { "rear_right", "rear right" } }
local ROADS = {
  { "train", "10 humps of 10 cm at S_cr", function() return circular { n = 10, height = 0.10, gap_ratio = 1, tire_radius = R } end },
  { "single", "one 10 cm hump", function() return circular { n = 1, height = 0.10, tire_radius = R } end },
  { "left", "one 10 cm hump under the left wheels", function()
      return tracks { left = circular { n = 1, height = 0.10, tire_radius = R }, right = flat() } end },
}
local outputs = {}
for i, s in ipairs(SEATS) do outputs[i] = "a_" .. s[1] end

local names = {}
for i, r in ipairs(ROADS) do names[i] = r[1] end
local by = {}
for _, r in ipairs(ROADS) do by[r[1]] = r end
local res = cases {
  model = MODEL, vary = { { "road", names }, { "speed", range(4, 100, 4) } },
  road = function(c) return by[c.road][3]() end,
  input = "envelope", tire_radius = R, window = "passage", standards = true, outputs = outputs,
}
local cols = { "road", "speed_kmh" }
for _, s in ipairs(SEATS) do cols[#cols + 1] = "vdv_wk_" .. s[1] end
for _, s in ipairs(SEATS) do cols[#cols + 1] = "mtvv_wk_" .. s[1] end
cols[#cols + 1] = "status"
csv("passengers.csv", res, cols)

for _, rd in ipairs(ROADS) do
  local sub = res:where { road = rd[1] }
  local series = {}
  for i, s in ipairs(SEATS) do series[i] = { rows = sub, x = "speed_kmh", y = "vdv_wk_" .. s[1], title = s[2] } end
  local f = figure { file = "vdv_" .. rd[1] .. ".svg", title = "Wk-weighted VDV of each seat: " .. rd[2],
    xlabel = "speed (km/h)", ylabel = "VDV (m/s^{1.75})", series = series }
  -- who is worst, and by how much, over the speeds
  local worst_count, ratio_lo, ratio_hi = {}, math.huge, 0
  for _, r in ipairs(sub.rows) do
    local w, wv = nil, -1
    for _, s in ipairs(SEATS) do
      local v = r["vdv_wk_" .. s[1]]
      if v > wv then w, wv = s[1], v end
    end
    worst_count[w] = (worst_count[w] or 0) + 1
    local rear = math.max(r.vdv_wk_rear_left, r.vdv_wk_rear_right) / r.vdv_wk_driver
    ratio_lo, ratio_hi = math.min(ratio_lo, rear), math.max(ratio_hi, rear)
  end
  local parts = {}
  for _, s in ipairs(SEATS) do
    if worst_count[s[1]] then parts[#parts + 1] = string.format("%s at %d speeds", s[2], worst_count[s[1]]) end
  end
  local n = sub:count()
  local rear_worse = (worst_count.rear_left or 0) + (worst_count.rear_right or 0)
  section { id = rd[1], thesis = false, title = "Seats over " .. rd[2],
    claim = "The thesis judges the humps by the driver alone: is the driver the occupant who suffers most?",
    verdict = { status = rear_worse > n / 2 and "not supported" or (rear_worse > 0 and "partly" or "supported"),
      evidence = string.format("The largest VDV is the %s of %d speeds. The worse rear passenger's VDV is %.2f to %.2f times the driver's.",
        table.concat(parts, ", "), n, ratio_lo, ratio_hi) },
    figures = { f } }
end
report { file = "report.html", title = "humpdyn: the driver against the passengers (11-DOF car)",
  intro = "<p>models/full_car_4seats.lua: the thesis car with three more seats like the driver's. Exact tyre envelope, whole passage, ISO 2631-1 Wk.</p>" }
