-- studies/watts.lua: a standard round-top (Watts) hump against the
-- thesis's short circular humps, for the same car and speeds.
--
--   humpdyn run studies/watts.lua --out out/watts
--
-- The Watts profile (TRL, 1973): a circular arc 3.7 m long and 0.10 m
-- high; its 75 mm variant; a 0.10 m sinusoidal hump 3.7 m long; against
-- one short circular hump of 0.10 m and the thesis's train of 10 at S_cr.
-- Wk-weighted VDV of the driver and peak body acceleration with the exact
-- tyre envelope over the whole passage.

local R = tyre(15)
local ROADS = {
  { "watts", "Watts arc, 3.7 m x 10 cm", function() return arc { n = 1, height = 0.10, length = 3.7 } end },
  { "watts75", "Watts arc, 3.7 m x 7.5 cm", function() return arc { n = 1, height = 0.075, length = 3.7 } end },
  { "sine", "sinusoidal, 3.7 m x 10 cm", function() return sine { n = 1, height = 0.10, length = 3.7 } end },
  { "short1", "one short circular 10 cm hump", function() return circular { n = 1, height = 0.10, tire_radius = R } end },
  { "short10", "10 short circular humps at S_cr", function() return circular { n = 10, height = 0.10, gap_ratio = 1, tire_radius = R } end },
}
local names, by = {}, {}
for i, r in ipairs(ROADS) do names[i] = r[1]; by[r[1]] = r end
local res = cases {
  model = "full_car_8dof", vary = { { "road", names }, { "speed", range(4, 100, 4) } },
  road = function(c) return by[c.road][3]() end,
  input = "envelope", tire_radius = R, window = "passage", standards = true,
}
csv("watts.csv", res, { "road", "speed_kmh", "vdv_wk_driver", "mtvv_wk_driver", "amax_body", "amax_driver", "status" })
local sv, sa = {}, {}
for i, r in ipairs(ROADS) do
  local rows = res:where { road = r[1] }
  sv[i] = { rows = rows, x = "speed_kmh", y = "vdv_wk_driver", title = r[2] }
  sa[i] = { rows = rows, x = "speed_kmh", y = "amax_body", title = r[2], abs = true }
end
local f1 = figure { file = "vdv.svg", title = "Driver's Wk-weighted VDV: Watts hump against short humps",
  xlabel = "speed (km/h)", ylabel = "VDV (m/s^{1.75})", series = sv }
local f2 = figure { file = "amax_body.svg", title = "Body's peak |acceleration|", xlabel = "speed (km/h)", ylabel = "m/s^2", series = sa }

-- does the Watts hump punish speed (VDV rising with speed), which a speed
-- control hump should, where the short humps do not?
local function trend(name, lo, hi)
  local a = res:where { road = name, speed = lo }.rows[1].vdv_wk_driver
  local b = res:where { road = name, speed = hi }.rows[1].vdv_wk_driver
  return a, b
end
local txt = {}
for _, r in ipairs(ROADS) do
  local a, b = trend(r[1], 20, 60)
  txt[#txt + 1] = string.format("%s: %.2f at 20 km/h, %.2f at 60 km/h", r[2], a, b)
end
local wa, wb = trend("watts", 20, 60)
local sa1, sb1 = trend("short10", 20, 60)
section { id = "watts", thesis = false, title = "Watts hump and short humps",
  claim = "A speed control hump should be comfortable at the design speed and punish speeding (thesis section 1.2, after Watts): which profile does?",
  verdict = { status = (wb > wa and sb1 < sa1) and "supported" or "open",
    evidence = "Driver's VDV (m/s^1.75): " .. table.concat(txt, "; ") ..
      string.format(". From 20 to 60 km/h the Watts hump's VDV %s, the short train's %s.",
        wb > wa and "rises" or "falls", sb1 > sa1 and "rises" or "falls") },
  figures = { f1, f2 } }
report { file = "report.html", title = "humpdyn: the Watts hump against short periodic humps" }
