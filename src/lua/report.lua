-- src/lua/report.lua (hd.report): a study's report as one HTML file.
--
-- report{file=, title=, intro=, closing=} renders the sections a study
-- collected with section{id=, title=, caption= (the thesis's), claim=,
-- claim_label= (whose claim it is; default "Claim of the thesis"),
-- thesis = false (a section about something else than the thesis: its
-- claim is labelled "Claim" and its figures are not called thesis-faithful),
-- verdict = {status = "supported"|"partly"|"not supported"|"open",
-- evidence = "..."}, figures = {"a.svg", ...}, corrected = {"b.svg", ...},
-- text = "..."}.  Figures are embedded as data URIs, so the page is one
-- self-contained file that opens in any browser; a small script reports
-- how many figures rendered (the tests read it with headless Chromium).
--
-- A section may instead test its claim part by part: quotes = { {text =
-- "verbatim", where = "§5.1, ¶1"}, ... }, parts = { {text = "what is
-- tested", held = k, of = n, range = "20-100 km/h", evidence = "..."} or
-- {text =, open = "why it cannot be decided"}, ... }.  Its verdict is then
-- hd.verdict.judge(parts) (the rule is printed once at the top of the
-- report), and the report writes every part to verdicts.csv beside
-- itself.  regime = "extension" | "mixed" and regime_note = "..." label a
-- section whose cases (some or all) run beyond the thesis's code;
-- figure_regimes = { ["a.svg"] = "extension" | "mixed" } label figures.
--
-- Line figures are also interactive charts (uPlot, inlined; see
-- figure_html below), with the SVG as the static and print fallback.

local host = require "hd.host"
local verdict = require "hd.verdict"
local csvmod = require "hd.csv"
local escape = require "hd.escape"

local M = {}

-- the HTML sink (hd.escape): text escaped, a study's markup checked
local esc, markup = escape.html, escape.html_markup

-- The figures are embedded as base64 data URIs, encoded in C (hd.host:
-- the report's SVGs are megabytes).
local base64 = require("hd.host").base64
M.base64 = base64

local STYLE = [[
body { font-family: Georgia, 'DejaVu Serif', serif; max-width: 1100px; margin: 2em auto; padding: 0 1em; color: #222; line-height: 1.45; }
h1 { font-size: 1.7em; } h2 { font-size: 1.25em; border-top: 1px solid #ccc; padding-top: 1em; }
blockquote.caption { margin: 0.5em 0; padding: 0.4em 0.8em; background: #f5f5f0; border-left: 4px solid #bbb; font-style: italic; }
p.claim { margin: 0.4em 0; }
.verdict { display: inline-block; padding: 0.1em 0.6em; border-radius: 0.8em; font-family: sans-serif; font-size: 0.85em; font-weight: bold; }
.supported { background: #d9f2d9; color: #145214; } .partly { background: #fff1cc; color: #6b4f00; }
.not-supported { background: #f8d7d7; color: #7a1010; } .open { background: #e0e6f0; color: #233b66; }
.figs { display: flex; flex-wrap: wrap; gap: 1em; } figure { margin: 0; flex: 1 1 480px; }
figure img { width: 100%; height: auto; border: 1px solid #ddd; } figcaption { font-size: 0.85em; color: #555; }
table.toc { border-collapse: collapse; font-size: 0.9em; } table.toc td { padding: 0.15em 0.6em; border-bottom: 1px solid #eee; }
blockquote.quote { margin: 0.4em 0; padding: 0.3em 0.8em; border-left: 4px solid #7a9cc6; background: #f4f7fb; }
blockquote.quote cite { display: block; font-size: 0.85em; color: #555; font-style: normal; }
table.parts { border-collapse: collapse; font-size: 0.92em; margin: 0.4em 0; } table.parts td { padding: 0.25em 0.5em; border-bottom: 1px solid #eee; vertical-align: top; }
.part-verdict { display: inline-block; padding: 0.05em 0.5em; border-radius: 0.8em; font-family: sans-serif; font-size: 0.8em; white-space: nowrap; }
p.regime { margin: 0.4em 0; padding: 0.3em 0.8em; background: #fdf0e6; border-left: 4px solid #d9822b; }
p.rule { font-size: 0.95em; }
#check, #check-charts { font-family: monospace; font-size: 0.8em; color: #888; margin: 0.2em 0; }
figure.has-chart img.fig { display: none; } figure .chart { font-family: sans-serif; font-size: 0.85em; }
figure .chart.nodata { padding: 1em; border: 1px dashed #c66; color: #933; margin-bottom: 0.3em; }
@media print { figure.has-chart img.fig { display: block; } figure.has-chart .chart { display: none; } }
]]

local function class_of(status)
  return ({ supported = "supported", partly = "partly", ["not supported"] = "not-supported" })[status] or "open"
end

local function img(ctx, name)
  local data = ctx.read_output(name)
  if not data then return string.format('<p class="missing">missing figure %s</p>', esc(name)) end
  return string.format('<img class="fig" alt="%s" src="data:image/svg+xml;base64,%s">', esc(name), base64(data))
end

-- The caption of a figure: what its cases are.
local REGIME_CAPTION = {
  extension = "extension (S &lt; S<sub>cr</sub>, beyond the thesis's code): ",
  mixed = "thesis-faithful, with extension cases (S &lt; S<sub>cr</sub>): ",
}

-- A section's verdict: judged from its parts when it has them (the one
-- rule, hd.verdict), else the one the study gave.
local function judge(s)
  if s.parts then
    local ok, status = pcall(verdict.judge, s.parts)
    if not ok then error(string.format("section %s: %s", tostring(s.id), status), 0) end
    s.verdict = { status = status, evidence = s.verdict and s.verdict.evidence }
  end
  return s.verdict
end

-- The parts of a section, one line each, for verdicts.csv.
local function part_rows(sections)
  local rows = {}
  for _, s in ipairs(sections) do
    for i, p in ipairs(s.parts or {}) do
      rows[#rows + 1] = { s.id, p.id or string.char(96 + i), p.status, p.open and "" or p.held, p.open and "" or p.of,
        p.range or "", s.verdict.status, s.regime or "thesis", p.text or "" }
    end
  end
  return rows
end

local function parts_html(w, s)
  if s.quotes then
    for _, q in ipairs(s.quotes) do
      w('<blockquote class="quote">&ldquo;' .. esc(q.text) .. '&rdquo;<cite>Al-Hindi (2009), ' .. esc(q.where) .. "</cite></blockquote>")
    end
  end
  if s.regime then
    w('<p class="regime"><b>' .. (s.regime == "extension" and "Extension" or "Partly extension") .. ":</b> " .. esc(s.regime_note or "") .. "</p>")
  end
  if s.verdict then
    w(string.format('<p><span class="verdict %s">%s</span> %s</p>', class_of(s.verdict.status),
      esc(s.verdict.status), esc(s.verdict.evidence or "")))
  end
  if s.parts then
    w('<table class="parts">')
    for i, p in ipairs(s.parts) do
      local count = p.open and "" or string.format(" (%s of %s checks)", tostring(p.held), tostring(p.of))
      w(string.format('<tr><td>%s</td><td><span class="part-verdict %s">%s</span></td><td>%s%s%s</td></tr>',
        esc(p.id or string.char(96 + i)), class_of(p.status), esc(p.status), "<b>" .. esc(p.text or "") .. "</b>",
        p.range and (" [" .. esc(p.range) .. "]") or "",
        esc(count) .. ": " .. esc(p.open or p.evidence or "")))
    end
    w("</table>")
  end
end

-- Interactive figures ----------------------------------------------------
-- A figure{} of line series becomes an uPlot chart (src/report/charts.js)
-- over its SVG, which stays as the static and print fallback; its data
-- travel as JSON in the page.  Numbers to 7 digits (the CSV has them
-- all), non-finite ones as null; strings with < > & escaped, so nothing
-- from a study can close the script element.

local jstr = escape.json_in_html

local function jnum(v)
  if type(v) ~= "number" or v ~= v or v == math.huge or v == -math.huge then return "null" end
  return string.format("%.7g", v)
end

-- A list of n numbers as jnum writes each, in C (host.json_numbers).
local function jlist(list, n) return host.json_numbers(list, n) end

-- The chart's JSON; series that share their x values (a sweep's speeds)
-- carry them once, as the figure's "x".
local function chart_json(c)
  local x0 = c.series[1] and c.series[1].x
  local xs = {}
  for i, s in ipairs(c.series) do xs[i] = s.x end
  local shared = host.same_lists(xs) -- (in C: the series' x lists, element by element)
  local series = {}
  for i, s in ipairs(c.series) do
    local n = math.max(#s.x, #s.y)
    series[i] = string.format('{"title":%s,"style":%s,%s"y":%s}', jstr(s.title), jstr(s.style or "lines"),
      shared and "" or ('"x":' .. jlist(s.x, n) .. ","), jlist(s.y, n))
  end
  local function rng(r) return r and ("[" .. jnum(tonumber(r[1])) .. "," .. jnum(tonumber(r[2])) .. "]") or "null" end
  -- shaded ranges of x (figure{bands =}: the speeds where the window cuts
  -- the passage, the gaps below S_cr), as the SVG has them
  local bands = {}
  for i, b in ipairs(c.bands or {}) do
    bands[i] = string.format('{"from":%s,"to":%s,"label":%s}', jnum(b.from), jnum(b.to), jstr(b.label))
  end
  return string.format('{"file":%s,"title":%s,"xlabel":%s,"ylabel":%s,"logx":%s,"logy":%s,"xrange":%s,"yrange":%s,"bands":[%s],%s"series":[%s]}',
    jstr(c.file), jstr(c.title), jstr(c.xlabel), jstr(c.ylabel), c.logx and "true" or "false",
    c.logy and "true" or "false", rng(c.xrange), rng(c.yrange), table.concat(bands, ","),
    shared and x0 and ('"x":' .. jlist(x0, #x0) .. ",") or "", table.concat(series, ","))
end

-- A figure of the report: the chart (where the study drew one) and the
-- SVG; label is the caption's start (HTML: what the figure's cases are).
local function figure_html(ctx, f, label, used)
  local chart = ctx.charts and ctx.charts[f]
  local cap = "<figcaption>" .. label .. esc(f) .. "</figcaption></figure>"
  if not chart then return "<figure>" .. img(ctx, f) .. cap end
  used.charts = true
  return '<figure data-chart><div class="chart"></div><script type="application/json" class="chart-data">' ..
    chart_json(chart) .. "</script>" .. img(ctx, f) .. cap
end

-- The chart library and its licence, inlined once (a page that has charts).
local function chart_scripts()
  local lib = host.embedded("asset:uPlot.iife.min.js")
  local licence = host.embedded("asset:uPlot.LICENSE")
  local glue = host.embedded("asset:charts.js")
  return "<script>\n/* uPlot 1.6.32 (https://github.com/leeoniya/uPlot), inlined unmodified; its licence:\n" ..
    licence:gsub("%*/", "* /") .. "*/\n" .. lib .. "\n</script>\n<script>\n" .. glue .. "</script>"
end

-- Write the report: ctx.sections, ctx.read_output(name) -> text | nil (a
-- figure), write(name, text, what) (an output of the study).
function M.write(ctx, r, write)
  r = r or {}
  if type(r) ~= "table" then error("report{...} takes a table", 0) end
  local file = r.file or "report.html"
  local intro, closing = markup(r.intro, "report{}: intro"), markup(r.closing, "report{}: closing")
  local out, used = {}, {}
  local function w(s) out[#out + 1] = s end
  local any_parts = false
  for _, s in ipairs(ctx.sections) do
    judge(s)
    if s.parts then any_parts = true end
  end
  w("<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">")
  w("<title>" .. esc(r.title or "humpdyn report") .. "</title><style>" .. STYLE .. "</style>")
  local head_at = #out + 1 -- uPlot's style goes here when a chart is used
  w("")
  w("</head><body>")
  w("<h1>" .. esc(r.title or "humpdyn report") .. "</h1>")
  if intro then w("<div class=\"intro\">" .. intro .. "</div>") end
  if any_parts then w('<div class="rule">' .. verdict.RULE .. "</div>") end
  w("<table class=\"toc\">")
  for _, s in ipairs(ctx.sections) do
    local v = s.verdict or {}
    w(string.format('<tr><td><a href="#%s">%s</a></td><td>%s</td><td>%s</td></tr>', esc(s.id),
      esc(s.title or s.id), v.status and string.format('<span class="verdict %s">%s</span>', class_of(v.status), esc(v.status)) or "&mdash;",
      s.regime and (s.regime == "extension" and "extension" or "partly extension") or ""))
  end
  w("</table>")
  for _, s in ipairs(ctx.sections) do
    w(string.format('<section id="%s"><h2>%s</h2>', esc(s.id), esc(s.title or s.id)))
    if s.caption then w('<blockquote class="caption">Thesis: ' .. esc(s.caption) .. "</blockquote>") end
    if s.claim then
      w('<p class="claim"><b>' .. esc(s.claim_label or (s.thesis == false and "Claim" or "Claim of the thesis")) .. ":</b> " ..
        esc(s.claim) .. "</p>")
    end
    parts_html(w, s)
    if s.text then w("<p>" .. markup(s.text, "section " .. tostring(s.id) .. ": text") .. "</p>") end
    w('<div class="figs">')
    for _, f in ipairs(s.figures or {}) do
      local kind = s.figure_regimes and s.figure_regimes[f]
      w(figure_html(ctx, f, REGIME_CAPTION[kind] or (s.thesis == false and "" or "thesis-faithful: "), used))
    end
    for _, f in ipairs(s.corrected or {}) do w(figure_html(ctx, f, "corrected: ", used)) end
    w("</div></section>")
  end
  if closing then w("<section id=\"closing\">" .. closing .. "</section>") end
  w('<p id="check">figures rendered: ?</p>')
  if used.charts then
    w('<p id="check-charts">interactive charts: ?</p>')
    w(chart_scripts())
  end
  w([[<script>
window.addEventListener('load', function () {
  var imgs = document.querySelectorAll('img.fig'), ok = 0;
  for (var i = 0; i < imgs.length; i++) if (imgs[i].complete && imgs[i].naturalWidth > 0) ok++;
  document.getElementById('check').textContent = 'figures rendered: ' + ok + ' of ' + imgs.length;
});
</script>]])
  if used.charts then out[head_at] = "<style>" .. host.embedded("asset:uPlot.min.css") .. "</style>" end
  w("</body></html>\n")
  local path = write(file, table.concat(out, "\n"), "report{}")
  if any_parts then
    -- every part of every claim, for readers and for the independent check
    local name = (file:match("^(.*)/[^/]+$") and (file:match("^(.*)/[^/]+$") .. "/") or "") .. "verdicts.csv"
    write(name, csvmod.format({ "section", "part", "status", "held", "of", "range",
      "claim_status", "regime", "text" }, part_rows(ctx.sections)), "report{}")
  end
  return path
end

return M
