-- studies/roughness.lua: a hump's dose against the road it lies on.
--
--   humpdyn run studies/roughness.lua --out out/roughness
--
-- Every road is rough.  Here the thesis car (full_car_8dof) drives 100 m
-- of random road of ISO 8608 classes A to D (iso8608{}, two tracks with
-- the isotropic coherence, three realisations each), once as it is and
-- once with a Watts hump (an arc 3.7 m long and 10 cm high) laid in its
-- middle: the same realisation cut at 50 m, the hump between the halves.
-- The driver's Wk-weighted VDV (vertical, ISO 2631-1: the thesis car's
-- seat moves vertically only; the ride model's multi-axis a_v is in
-- design_map.lua) is a fourth-power dose, VDV^4 = integral of a_w^4,
-- so the hump's extra dose is
--     VDV_extra = (VDV_with^4 - VDV_road^4)^(1/4),
-- compared with the VDV of the same hump on a smooth road.  The wheel
-- input is the contact point (input = "point"): the random road's shortest
-- wavelengths (0.35 m) are followed as measured, and a 3.7 m hump needs no
-- tyre envelope (the envelope of 100 m of random road costs seconds a case).

local HALF = 50
local CLASSES = { "A", "B", "C", "D" }
local SEEDS = { 1, 2, 3 }
local SPEEDS = range(10, 50, 10)
local function hump() return arc { n = 1, height = 0.10, length = 3.7 } end
local function rough(c, part)
  local t = { class = c.class, length = 2 * HALF, seed = c.seed }
  if part == 1 then t.to = HALF elseif part == 2 then t.from = HALF end
  return iso8608(t)
end
local common = { model = "full_car_8dof", input = "point", window = "passage", standards = true }
local function spec(t)
  for k, v in pairs(common) do t[k] = v end
  return t
end
local alone = cases(spec { vary = { { "class", CLASSES }, { "seed", SEEDS }, { "speed", SPEEDS } },
  road = function(c) return rough(c) end })
local humped = cases(spec { vary = { { "class", CLASSES }, { "seed", SEEDS }, { "speed", SPEEDS } },
  road = function(c) return sequence { rough(c, 1), hump(), rough(c, 2) } end })
local smooth = cases(spec { vary = { { "speed", SPEEDS } }, road = function(c) return hump() end })

-- per class and speed: the mean over the realisations of each dose
local rows = {}
for _, cls in ipairs(CLASSES) do
  for _, v in ipairs(SPEEDS) do
    local sr, sh, se = 0, 0, 0
    for _, seed in ipairs(SEEDS) do
      local r = alone:where { class = cls, seed = seed, speed = v }.rows[1].vdv_wk_driver
      local h = humped:where { class = cls, seed = seed, speed = v }.rows[1].vdv_wk_driver
      sr, sh = sr + r, sh + h
      se = se + math.max(0, h ^ 4 - r ^ 4) ^ 0.25
    end
    local n = #SEEDS
    rows[#rows + 1] = { class = cls, speed_kmh = v, vdv_road = sr / n, vdv_humped = sh / n, vdv_extra = se / n,
                        vdv_hump_smooth = smooth:where { speed = v }.rows[1].vdv_wk_driver }
  end
end
local tab = results(rows, { "class", "speed_kmh", "vdv_road", "vdv_humped", "vdv_extra", "vdv_hump_smooth" },
  { speed_kmh = "km/h", vdv_road = "m/s^1.75", vdv_humped = "m/s^1.75", vdv_extra = "m/s^1.75", vdv_hump_smooth = "m/s^1.75" })
csv("roughness.csv", tab)
csv("cases.csv", humped, { "class", "seed", "speed_kmh", "vdv_wk_driver", "mtvv_wk_driver", "status" })
csv("cases_road.csv", alone, { "class", "seed", "speed_kmh", "vdv_wk_driver", "mtvv_wk_driver", "status" })

local s1, s2 = {}, {}
for i, cls in ipairs(CLASSES) do
  local r = tab:where { class = cls }
  s1[#s1 + 1] = { rows = r, x = "speed_kmh", y = "vdv_road", title = "class " .. cls .. ", road alone", style = "linespoints" }
  s1[#s1 + 1] = { rows = r, x = "speed_kmh", y = "vdv_humped", title = "class " .. cls .. ", with the hump", style = "lines" }
  s2[i] = { rows = r, x = "speed_kmh", y = "vdv_extra", title = "extra dose on class " .. cls, style = "linespoints" }
end
s2[#s2 + 1] = { rows = tab:where { class = "A" }, x = "speed_kmh", y = "vdv_hump_smooth", title = "the hump on a smooth road",
  style = "lines" }
local f1 = figure { file = "vdv.svg", title = "Driver's VDV over 100 m of road, with and without a Watts hump",
  xlabel = "speed (km/h)", ylabel = "VDV (m/s^{1.75})", series = s1, key = "top left" }
local f2 = figure { file = "extra.svg", title = "The hump's extra dose (VDV_{with}^4 - VDV_{road}^4)^{1/4}",
  xlabel = "speed (km/h)", ylabel = "VDV (m/s^{1.75})", series = s2, key = "top left" }

-- what the numbers say, at 30 km/h
local function at(cls, v) return tab:where { class = cls, speed_kmh = v }.rows[1] end
local txt = {}
for _, cls in ipairs(CLASSES) do
  local r = at(cls, 30)
  txt[#txt + 1] = string.format("class %s: road %.2f, with the hump %.2f (extra %.2f)", cls, r.vdv_road, r.vdv_humped, r.vdv_extra)
end
local a30, d30 = at("A", 30), at("D", 30)
section { id = "baseline", thesis = false, title = "The hump against the road's own dose",
  claim = "On a smooth road a hump's dose is all there is; on a rough road it adds to the road's own.",
  verdict = { status = "supported",
    evidence = string.format("At 30 km/h (m/s^1.75, means of %d realisations of 100 m): %s; the hump alone on a smooth road %.2f. " ..
      "The extra dose (fourth-power difference) is %.2f on class A and %.2f on class D: %s.",
      #SEEDS, table.concat(txt, "; "), a30.vdv_hump_smooth, a30.vdv_extra, d30.vdv_extra,
      math.abs(d30.vdv_extra - a30.vdv_hump_smooth) < 0.15 * a30.vdv_hump_smooth
        and "the hump's dose adds to the road's almost unchanged"
        or "the hump's dose and the road's do not simply add (the response to one changes the response to the other)") ..
      string.format(" With the hump the ride's VDV is %.1f times the road's alone on class A and %.1f times on class D: " ..
        "the rougher the road, the smaller the part of the dose a hump adds.", a30.vdv_humped / a30.vdv_road,
        d30.vdv_humped / d30.vdv_road) },
  figures = { f1, f2 } }
report { file = "report.html", title = "humpdyn: a hump's dose against the road's roughness (ISO 8608)" }
