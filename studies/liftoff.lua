-- studies/liftoff.lua: when do the tyres leave the road?  The thesis's
-- tyres are linear springs that pull the wheel down as readily as they
-- push it up; here the tyres push only (models/full_car_8dof_liftoff.lua),
-- and the simulator counts each wheel's lift-offs and time in the air.
--
--   humpdyn run studies/liftoff.lua --out out/liftoff
--
-- Over trains of 1, 2, 5 and 10 circular humps of 7.5 and 10 cm at S_cr,
-- 2-100 km/h: the lowest speed at which a wheel leaves the road, the
-- number of lift-offs, and how the driver's VDV differs from the thesis
-- model's (same car, bilateral tyres) once the wheels can lift.

local R = tyre(15)
local TYRES = { "tyre_FL", "tyre_FR", "tyre_RL", "tyre_RR" }
local HEIGHTS, TRAINS = { 0.075, 0.10 }, { 1, 2, 5, 10 }
local spec = {
  vary = { { "height", HEIGHTS }, { "n", TRAINS }, { "speed", range(2, 100, 2) } },
  road = function(c) return circular { n = c.n, height = c.height, gap_ratio = c.n > 1 and 1 or nil, tire_radius = R } end,
  input = "envelope", tire_radius = R, window = "passage", standards = true,
}
spec.model = "full_car_8dof_liftoff"
local lift = cases(spec)
spec.model = "full_car_8dof"
local bilateral = cases(spec)

for i, r in ipairs(lift.rows) do
  local total, air = 0, 0
  for _, t in ipairs(TYRES) do
    total = total + r["liftoffs_" .. t]
    air = math.max(air, r["airborne_s_" .. t])
  end
  r.liftoffs, r.airborne_max_s = total, air
  r.vdv_wk_driver_bilateral = bilateral.rows[i].vdv_wk_driver
  r.vdv_change = r.vdv_wk_driver / r.vdv_wk_driver_bilateral - 1
end
lift.units.airborne_max_s = "s"
lift.units.vdv_wk_driver_bilateral = "m/s^1.75"
csv("liftoff.csv", lift, { "height", "n", "speed_kmh", "liftoffs", "airborne_max_s", "liftoffs_tyre_FL", "liftoffs_tyre_RL",
  "vdv_wk_driver", "vdv_wk_driver_bilateral", "vdv_change", "status" })

local summary = {}
for _, h in ipairs(HEIGHTS) do
  local series, series_v = {}, {}
  for _, n in ipairs(TRAINS) do
    local sub = lift:where { height = h, n = n }
    series[#series + 1] = { rows = sub, x = "speed_kmh", y = "liftoffs", title = string.format("%d hump%s", n, n > 1 and "s" or ""), style = "linespoints" }
    series_v[#series_v + 1] = { rows = sub, x = "speed_kmh", y = "vdv_change", title = string.format("%d hump%s", n, n > 1 and "s" or "") }
    local first
    for _, r in ipairs(sub.rows) do if r.liftoffs > 0 then first = r.speed_kmh; break end end
    local big = 0
    for _, r in ipairs(sub.rows) do big = math.max(big, math.abs(r.vdv_change)) end
    summary[#summary + 1] = string.format("%g cm, %d hump%s: %s, VDV changes by up to %.0f%%", h * 100, n, n > 1 and "s" or "",
      first and string.format("first lift-off at %g km/h", first) or "no lift-off up to 100 km/h", 100 * big)
  end
  local tag = string.format("%g", h * 100):gsub("%.", "_")
  local f1 = figure { file = "liftoffs_" .. tag .. "cm.svg", title = string.format("Lift-offs of the four wheels, %g cm humps at S_{cr}", h * 100),
    xlabel = "speed (km/h)", ylabel = "lift-offs per passage", series = series }
  local f2 = figure { file = "vdv_change_" .. tag .. "cm.svg", title = string.format("Driver's VDV with lifting tyres relative to the thesis's tyres, %g cm", h * 100),
    xlabel = "speed (km/h)", ylabel = "VDV_{contact} / VDV_{linear} - 1", series = series_v }
  section { id = "h" .. tag, thesis = false, title = string.format("%g cm humps at S_cr", h * 100),
    claim = "The thesis's tyre model never lets a wheel leave the road: does that matter over these humps?",
    verdict = { status = "open", evidence = table.concat(summary, "; ", #summary - 3, #summary) .. string.format(
      ". Why so slow: a circular hump meets the road at a right angle, so the rigid tyre's envelope climbs with a slope step of sqrt((R + r)^2 - R^2) / R = %.2f at first contact; the wheel's input velocity jumps by that times the speed and the wheel bounces off the hump once the jump exceeds roughly the wheel-hop frequency times the static tyre deflection (a real tyre's footprint would round the step off).",
      math.sqrt((R + h) ^ 2 - R ^ 2) / R) },
    figures = { f1, f2 } }
end
report { file = "report.html", title = "humpdyn: tyre lift-off over short periodic humps",
  intro = "<p>full_car_8dof_liftoff (unilateral tyres, static preload) against full_car_8dof (the thesis's bilateral tyres); exact envelope, whole passage, Wk.</p>" }
