-- studies/thesis/fig_5_28_31.lua: Figures 5.28-5.31: linear against
-- bilinear suspension stiffness (5.28 driver, 5.29 body) and damping (5.30,
-- 5.31), beta = 2, 3, 4, over 10 humps of 10 cm, tyre R_T2.  The thesis
-- does not give the gap: 2 S_cr here (the spacing section 5.3 recommends).
-- Bilinear: the coefficient in compression, beta times it in rebound
-- (threshold 0), on the four suspension springs or dampers.
local C = include "common.lua"
local betas = { 1, 2, 3, 4 }
local function road() return C.road { n = 10, height = C.h2, R = C.RT2, gap_ratio = 2 } end
local label = function(b) return b == 1 and "linear" or string.format("bilinear, beta = %d", b) end
local out = {}
for _, kind in ipairs({ "k", "c" }) do
  local res = cases(C.spec(C.faithful, { vary = { { "beta", betas }, { "speed", C.speeds } }, road = road,
    set = function(c) return { ["beta_" .. kind] = c.beta } end }))
  C.label(res, function() return 10, C.h2, C.RT2, 2 * S_cr(C.h2, C.RT2) end)
  C.csv(string.format("fig_5_%s.csv", kind == "k" and "28_29" or "30_31"), res)
  local cor = cases(C.spec(C.corrected, { vary = { { "beta", betas }, { "speed", C.speeds_corrected } }, road = road,
    tire_radius = C.RT2, set = function(c) return { ["beta_" .. kind] = c.beta } end }))
  out[kind] = { faithful = res, corrected = cor }
  for w, who in ipairs({ "driver", "body" }) do
    local id = string.format("5.%d", (kind == "k" and 28 or 30) + w - 1)
    local base = "fig_" .. id:gsub("%.", "_")
    local a = figure { file = base .. ".svg",
      title = string.format("Fig %s: %s, 10 humps, bilinear %s", id, who, kind == "k" and "stiffness" or "damping"),
      xlabel = "speed (km/h)", ylabel = C.UNITS.vdv, series = C.series(res, "beta", betas, "vdv_" .. who, label), bands = C.speed_bands(res) }
    local b = figure { file = base .. "_corrected.svg", title = string.format("Fig %s corrected: ride model, tandem tyre, whole passage, Wk", id),
      xlabel = "speed (km/h)", ylabel = C.UNITS.vdv_wk, series = C.series(cor, "beta", betas, "vdv_wk_" .. who, label) }
    -- the change from linear, over speeds
    local held, of, maxdev, maxall, at_all = 0, 0, 0, 0, nil
    for _, r in ipairs(res:where { beta = 1 }.rows) do
      for _, b in ipairs({ 2, 3, 4 }) do
        local x = res:where { beta = b, speed_kmh = r.speed_kmh }.rows[1]
        local d = math.abs(x["vdv_" .. who] - r["vdv_" .. who]) / math.max(x["vdv_" .. who], r["vdv_" .. who])
        if d > maxall then maxall, at_all = d, r.speed_kmh end
        if r.speed_kmh >= C.V0 and r.window == "passage" and x.window == "passage" then
          of = of + 1
          if d <= C.SAME then held = held + 1 end
          maxdev = math.max(maxdev, d)
        end
      end
    end
    local P = "section 5.5, paragraph 1 (Figures 5.28-5.31; the text numbers them 5.42-5.45)"
    local quotes, parts, text
    if kind == "k" then
      quotes = { { where = P, text = "Now back to Figures 5.42, and 5.43, for all ratios of stiffness, all VDV values are comparable to linear behavior due to the fact that the coefficients used in our model are of high values." } }
      parts = { { text = "for all ratios of stiffness (beta = 2, 3, 4) the VDV is comparable to the linear one (within 25 % of the larger), at every speed",
        held = held, of = of, range = "20-100 km/h", evidence = string.format(
          "largest difference %s; over 1-100 km/h it is %s, at %g km/h, below the thesis's range (the fixed 2 s window cuts the passage of this train below %g km/h)",
          C.pct(maxdev), C.pct(maxall), at_all, C.cut_kmh(res) + 1) } }
      text = "The reason the thesis gives (&ldquo;the coefficients used in our model are of high values&rdquo;) explains the observation; it is not an observation of its figures and is not tested."
    else
      quotes = { { where = P, text = "However, Figures 5.44, and 5.45 show relatively increasing in VDV value as the ratios of damping increases." } }
      local rises = 0
      for v = C.V0, 100 do
        local ys = {}
        for k, b in ipairs(betas) do ys[k] = res:where { beta = b, speed_kmh = v }.rows[1]["vdv_" .. who] end
        if C.spearman(betas, ys) >= C.TREND then rises = rises + 1 end
      end
      parts = { { text = "the VDV increases as the ratio of the bilinear damping increases (Spearman's rho of VDV against beta = 1, 2, 3, 4 >= 0.5), at every speed",
        held = rises, of = 81, range = "20-100 km/h", evidence = string.format("largest change from linear %s", C.pct(maxdev)) } }
    end
    section { id = "fig" .. id, title = string.format("Figure %s: bilinear %s (%s)", id, kind == "k" and "stiffness" or "damping", who),
      caption = string.format("VDV vs. Speed for %s for: 10 humps, h_2, tire size R_T2 for %s coefficient for linear and bilinear comparison.",
        who == "driver" and "Driver" or "Main Body", kind == "k" and "Stiffness" or "Damping"),
      quotes = quotes, parts = parts, text = (text and (text .. " ") or "") .. "The thesis does not give the gap: 2 S_cr here (docs/thesis-notes.md section 6).",
      figures = { a }, corrected = { b } }
  end
end
return out
