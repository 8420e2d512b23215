-- studies/ride_refinements.lua: what each refinement of the evaluation
-- changes, from the thesis model to the ride model, one at a time.
--
--   humpdyn run studies/ride_refinements.lua --out out/ride_refinements
--
-- Two configurations, R_T2 (15 in as a radius, 0.381 m) and 0.10 m humps:
-- the thesis's main one (10 humps, gap 2 S_cr) and a single hump.  Every
-- case runs the whole passage with the ISO 2631-1 evaluation (Wk at the
-- seat; on the ride model also Wd fore-aft and the vibration total value
-- a_v).  The chain, each step adding one thing to the one before:
--   0 thesis car      full_car_8dof, the rigid tyre envelope (the report's
--                     previous corrected evaluation)
--   1 ride base       the ride model (models/full_car_ride.lua) with
--                     everything below switched off: two-sided tyres and
--                     seat, no stops (K_bump = K_reb = 0), no longitudinal
--                     force (lambda_x = 0), the rigid envelope; what is left
--                     is the structure (tyre damping, fore-aft compliance and
--                     surge, the seat 0.5 m up with its fore-aft motion)
--   2 + enveloping tyre      the tandem cams (--input tandem)
--   3 + one-sided tyres      the tyres push but never pull
--   4 + stops                bump and rebound stops
--   5 + longitudinal force   the effective slope times the tyre load
--   6 + seat contact         the occupant can leave the cushion: the ride model
-- For each step the driver's Wk VDV, a_v (comfort's vibration total value:
-- on the thesis car the z axis alone, the car has no fore-aft seat) and
-- peak |acceleration| against speed; the report says, step by step, how
-- much each moves.

local R, H = tyre(15), 0.10
local SPEEDS = range(5, 100, 5)
local CONFIGS = {
  { id = "train", title = "10 humps of 0.10 m at 2 S_cr, R_T2", n = 10, gap_ratio = 2 },
  { id = "single", title = "a single hump of 0.10 m, R_T2", n = 1 },
}
local OFF = { K_bump = 0, K_reb = 0, lambda_x = 0 }
local function with(t) local s = {} for k, v in pairs(OFF) do s[k] = v end for k, v in pairs(t) do s[k] = v end return s end
local STEPS = {
  { name = "thesis car", model = "full_car_8dof", input = "envelope", set = {} },
  { name = "ride base", model = "ride/ride_base.lua", input = "envelope", set = with {} },
  { name = "+ enveloping tyre", model = "ride/ride_base.lua", input = "tandem", set = with {} },
  { name = "+ one-sided tyres", model = "ride/ride_tyres.lua", input = "tandem", set = with {} },
  { name = "+ stops", model = "ride/ride_tyres.lua", input = "tandem", set = with { K_bump = 100e3, K_reb = 100e3 } },
  { name = "+ longitudinal force", model = "ride/ride_tyres.lua", input = "tandem",
    set = with { K_bump = 100e3, K_reb = 100e3, lambda_x = 1 } },
  { name = "+ seat contact", model = "full_car_ride", input = "tandem", set = {} },
}

local function road(cfg)
  if cfg.n == 1 then return circular { n = 1, height = H, tire_radius = R } end
  return circular { n = cfg.n, height = H, gap_ratio = cfg.gap_ratio, tire_radius = R }
end

-- the three numbers of a row: VDV, a_v (z alone on the thesis car), peak
local function numbers(r)
  return { vdv = r.vdv_wk_driver, av = r.av_driver or r.rms_wk_driver, peak = math.abs(r.amax_driver) }
end
local WHAT = { vdv = "Wk VDV (m/s^{1.75})", av = "a_v (m/s^2)", peak = "peak |a| (m/s^2)" }
local WORD = { vdv = "VDV", av = "a_v", peak = "peak" }

local all_rows = {}
for _, cfg in ipairs(CONFIGS) do
  local res = {}
  for i, st in ipairs(STEPS) do
    res[i] = cases { model = st.model, vary = { { "speed", SPEEDS } }, road = function() return road(cfg) end,
                     input = st.input, tire_radius = R, window = "passage", standards = true, set = st.set }
    for _, r in ipairs(res[i].rows) do
      local x = numbers(r)
      all_rows[#all_rows + 1] = { config = cfg.id, step = i - 1, step_name = st.name, speed_kmh = r.speed_kmh,
                                  vdv = x.vdv, av = x.av, peak = x.peak, status = r.status }
    end
  end
  -- figures: the three numbers against speed, a curve per step
  local figs = {}
  for _, key in ipairs({ "vdv", "av", "peak" }) do
    local series = {}
    for i, st in ipairs(STEPS) do
      local rows = {}
      for _, r in ipairs(res[i].rows) do rows[#rows + 1] = { speed_kmh = r.speed_kmh, y = numbers(r)[key] } end
      series[i] = { rows = results(rows, { "speed_kmh", "y" }), x = "speed_kmh", y = "y", title = st.name }
    end
    figs[#figs + 1] = figure { file = string.format("%s_%s.svg", cfg.id, key),
      title = string.format("%s: driver's %s, one refinement at a time", cfg.title, WORD[key]),
      xlabel = "speed (km/h)", ylabel = WHAT[key], series = series }
  end
  -- the table: each step against the one before, the median and the
  -- largest change over the speeds (relative, %), and where it is largest
  local lines = { "<table><tr><th>step</th><th>VDV: median, largest change</th><th>a_v</th><th>peak</th></tr>" }
  local sentences = {}
  for i = 2, #STEPS do
    local cells = {}
    local biggest = { key = "vdv", worst = 0, med = 0, at = SPEEDS[1] }
    for _, key in ipairs({ "vdv", "av", "peak" }) do
      local ch, worst, at = {}, 0, nil
      for k, r in ipairs(res[i].rows) do
        local a, b = numbers(res[i - 1].rows[k])[key], numbers(r)[key]
        local c = 100 * (b - a) / a
        ch[#ch + 1] = c
        if math.abs(c) > math.abs(worst) then worst, at = c, r.speed_kmh end
      end
      table.sort(ch)
      local med = ch[(#ch + 1) // 2]
      cells[#cells + 1] = string.format("%+.1f %%, %+.1f %% at %g km/h", med, worst, at)
      if math.abs(worst) > math.abs(biggest.worst) then biggest = { key = key, med = med, worst = worst, at = at } end
    end
    lines[#lines + 1] = string.format("<tr><td>%s</td><td>%s</td><td>%s</td><td>%s</td></tr>", STEPS[i].name,
      cells[1], cells[2], cells[3])
    sentences[#sentences + 1] = string.format("%s moves the %s most: by %+.1f %% at %g km/h (median over the speeds %+.1f %%)",
      STEPS[i].name, WORD[biggest.key], biggest.worst, biggest.at, biggest.med)
  end
  lines[#lines + 1] = "</table>"
  -- not a claim of the thesis: no verdict, the findings in the text
  section { id = cfg.id, title = cfg.title, thesis = false,
    text = "<p>Which refinement moves which number, and by how much: " .. table.concat(sentences, "; ") ..
      ".</p><p>Each step against the one before it, over " .. #SPEEDS .. " speeds from " .. SPEEDS[1] .. " to " ..
      SPEEDS[#SPEEDS] .. " km/h: the median change and the largest (with its speed).</p>" .. table.concat(lines, "\n"),
    figures = figs }
end

csv("refinements.csv", results(all_rows, { "config", "step", "step_name", "speed_kmh", "vdv", "av", "peak", "status" },
  { speed_kmh = "km/h", vdv = "m/s^1.75", av = "m/s^2", peak = "m/s^2" }))
report { file = "report.html", title = "humpdyn: what each refinement of the evaluation changes",
  intro = "<p>From the thesis car on the rigid tyre envelope to the ride model (models/full_car_ride.lua) on the " ..
    "enveloping tyre, one refinement at a time (studies/ride_refinements.lua says what each step is). Every case runs " ..
    "the whole passage; VDV is Wk-weighted at the seat, a_v is ISO 2631-1's vibration total value with comfort's " ..
    "k factors (on the thesis car the vertical axis alone), the peak is the unweighted seat acceleration.</p>" }
