-- src/lua/plot.lua (hd.plot): figures through gnuplot.
--
-- figure{dir=, name= "NAME.svg"|"NAME.png", header=, rows= (or columns=, n=: the
-- rows given as columns), series=,
-- title=, xlabel=, ylabel=, ...} writes, in the directory handle dir
-- (hd.os), the figure's data (NAME.dat, whitespace-separated with a
-- commented header) and its script (NAME.gp), then runs gnuplot on the
-- script, so a user can restyle a figure and rerun `gnuplot NAME.gp`.
-- The terminal follows the extension: .svg (svg) or .png (pngcairo).
-- series = { {title=, x = column, y = column, style = "lines"|"points"|
-- "linespoints"|..., data = {header=, rows=} (another data block)}, ... }.
-- bands = { {from = x0, to = x1, label = "..."}, ... } shades ranges of x
-- behind the curves (the first band darkest), each labelled at its top.
-- key = "top left box" (words of gnuplot's `set key` from an allow-list),
-- logscale = "x"|"y"|"xy", xrange/yrange = {lo, hi} (numbers or nil).
--
-- This file is the gnuplot sink: text reaches a script only as a string
-- literal (hd.escape.gnuplot: single quotes, in which gnuplot substitutes
-- nothing), numbers only as numbers, keywords only from allow-lists.
-- There are no raw commands: every line of a script is built here from
-- these fields, so what a caller (or a study) passes is data, never
-- gnuplot's language.
--
-- Rendering never writes an output in place: gnuplot runs in the
-- figure's directory (by its handle, no shell) with hd_out set to a
-- private temporary directory inside it, where every `set output` and
-- `set table` of the script points; an output is renamed over the old one
-- only when gnuplot succeeded and the file is complete (an SVG that ends
-- with </svg>, a PNG that ends with its IEND chunk).  A failed or
-- interrupted render leaves the previous figures as they were.

local sys = require "hd.os"
local esc = require "hd.escape"
local status = require "hd.status"

local M = {}

local die = status.die
local quote = esc.gnuplot

-- A data block: its header, then each row's fields (nil and NaN as NaN,
-- numbers %.10g, texts with white space, control characters and # as _),
-- made in C (hd.rows.text); b.rows a list of rows, or b.columns a list of
-- columns of b.n rows each (hd.rows.columns).
local function data_text(b)
  local h = {}
  for i, c in ipairs(b.header) do h[i] = (tostring(c):gsub("[%c%s]", "_")) end
  local rowtext = require "hd.rows"
  local text = b.columns and rowtext.columns(b.columns, b.n, "dat") or rowtext.text(b.rows, #b.header, "dat")
  return "# " .. table.concat(h, " ") .. "\n" .. text
end

-- Field i of row r of a data block (rows or columns).
local function field(b, r, i)
  if b.columns then return b.columns[i][r] end
  return b.rows[r][i]
end

-- The rows of a data block.
local function count(b)
  if b.columns then return b.n end
  return #b.rows
end

-- The words `set key` may get from a figure: positions and switches, and
-- the options that take one number.
local KEY_WORDS = {}
for w in ("top bottom left right center inside outside above below over under box nobox opaque noopaque " ..
  "horizontal vertical reverse noreverse invert noinvert Left Right on off default autotitle noautotitle"):gmatch("%S+") do
  KEY_WORDS[w] = true
end
local KEY_NUMBER = { samplen = true, spacing = true, width = true, height = true, maxcols = true, maxrows = true }

local function key_spec(key, what)
  if key == nil then return nil end
  if type(key) ~= "string" then die("%s: key must be words of gnuplot's set key, e.g. \"top left box\"", what) end
  local out, expect_number = {}, nil
  for w in key:gmatch("%S+") do
    if expect_number then
      local x = tonumber(w)
      if not x or x ~= x or math.abs(x) > 1e6 then die("%s: key: %s needs a number, got '%s'", what, expect_number, w) end
      out[#out + 1] = string.format("%.10g", x)
      expect_number = nil
    elseif KEY_WORDS[w] then
      out[#out + 1] = w
    elseif KEY_NUMBER[w] then
      out[#out + 1] = w
      expect_number = w
    else
      local list = {}
      for k in pairs(KEY_WORDS) do list[#list + 1] = k end
      for k in pairs(KEY_NUMBER) do list[#list + 1] = k .. " N" end
      table.sort(list)
      die("%s: key: '%s' is not one of %s", what, w, table.concat(list, ", "))
    end
  end
  if expect_number then die("%s: key: %s needs a number", what, expect_number) end
  return table.concat(out, " ")
end

local STYLES = { lines = true, points = true, linespoints = true, steps = true, fsteps = true, histeps = true,
                 impulses = true, dots = true }

local function style_of(s, what)
  if s == nil then return "lines" end
  if not STYLES[s] then
    local list = {}
    for k in pairs(STYLES) do list[#list + 1] = k end
    table.sort(list)
    die("%s: style must be one of %s, got %s", what, table.concat(list, ", "), string.format("%q", tostring(s)))
  end
  return s
end

local function size_of(x, default, what)
  if x == nil then return default end
  if type(x) ~= "number" or x ~= math.floor(x) or x < 16 or x > 10000 then
    die("%s must be a whole number of pixels from 16 to 10000, got %s", what, tostring(x))
  end
  return math.tointeger(x)
end

local function color_of(c, what)
  if type(c) ~= "string" or not (c:match("^#%x%x%x%x%x%x$") or c:match("^%a[%a ]*$")) or #c > 40 then
    die("%s: color must be #rrggbb or a colour name, got %s", what, string.format("%q", tostring(c)))
  end
  return c
end

local function range_of(r, what)
  if r == nil then return nil end
  if type(r) ~= "table" then die("%s must be {low, high} (numbers, or nil for automatic)", what) end
  return esc.gnuplot_number(r[1], what .. "[1]"), esc.gnuplot_number(r[2], what .. "[2]")
end

local LOGSCALE = { x = "x", y = "y", xy = "xy", yx = "xy" }

local found
-- The gnuplot program, or nil with an install hint.
function M.gnuplot()
  if found ~= nil then return found or nil end
  for dir in (os.getenv("PATH") or "/usr/bin"):gmatch("[^:]+") do
    if sys.exists(dir .. "/gnuplot") then found = dir .. "/gnuplot" return found end
  end
  found = false
  return nil
end

-- The base name of a figure file NAME.EXT with EXT svg or png.
local function split_name(name, exts, what)
  local base, ext = tostring(name):match("^(.*)%.(%a+)$")
  if not base or base == "" or not exts[ext] then die("%s: the name must end in %s", what, table.concat(exts, " or ")) end
  if base:find("/", 1, true) then error("hd.plot: a figure name has no directory part: " .. tostring(name), 0) end
  return base, ext
end

-- Write a figure's script, BASE.gp: its settings (lines), then the plot on
-- the terminals (an SVG and, with f.png_too, a PNG of the same plot; or a
-- PNG alone), sized f.width x f.height or the sizes given; and run
-- gnuplot on it unless f.defer.  Returns the script's render entry.
local function write_script(f, base, ext, lines, plot_cmd, sizes, tables, what)
  local terms = {}
  local outputs = {}
  local function term(kind, plot)
    local size = sizes[kind]
    local w, h = size_of(f.width, size[1], what .. ": width"), size_of(f.height, size[2], what .. ": height")
    if kind == "svg" then
      terms[#terms + 1] = string.format("set terminal svg size %d,%d dynamic enhanced font 'Helvetica,12'", w, h)
    else
      terms[#terms + 1] = string.format("set terminal pngcairo size %d,%d enhanced font 'Helvetica,11'", w, h)
    end
    terms[#terms + 1] = "set output hd_out." .. quote(base .. "." .. kind)
    terms[#terms + 1] = plot
    outputs[#outputs + 1] = base .. "." .. kind
  end
  if ext == "svg" then
    term("svg", plot_cmd)
    if f.png_too then term("png", "replot") end
  else
    term("png", plot_cmd)
  end
  terms[#terms + 1] = "unset output"
  local title = tostring(f.title or base):gsub("[%c\127]", " ")
  local text = "# " .. title .. ": rerun with `gnuplot " .. base .. ".gp` in this directory\n" ..
    "if (!exists('hd_out')) hd_out = ''\n" ..
    "reset\n" .. table.concat(lines, "\n") .. "\n" .. table.concat(terms, "\n") .. "\n"
  f.dir:write(base .. ".gp", text)
  local entry = { dir = f.dir, script = base .. ".gp", outputs = outputs, tables = tables or {} }
  if not f.defer then M.render({ entry }) end
  return entry
end

-- Write a figure's data and script; with f.defer, leave running gnuplot to
-- M.render (one gnuplot process for many figures).  The script writes the
-- SVG (or PNG) named by f.name and, with f.png_too, a PNG beside an SVG.
-- Returns the render entry.
function M.figure(f)
  local what = f.what or ("figure " .. tostring(f.name))
  if f.extra ~= nil then error(what .. ": extra (raw gnuplot commands) is no field of a figure", 0) end
  local base, ext = split_name(f.name, { "svg", "png", svg = true, png = true }, what)
  local blocks = { { header = f.header, rows = f.rows, columns = f.columns, n = f.n, file = base .. ".dat" } }
  local lines = {}
  lines[#lines + 1] = "set title " .. quote(f.title or "")
  lines[#lines + 1] = "set xlabel " .. quote(f.xlabel or "")
  lines[#lines + 1] = "set ylabel " .. quote(f.ylabel or "")
  lines[#lines + 1] = "set grid"
  lines[#lines + 1] = "set key " .. (key_spec(f.key, what) or "top right")
  if f.logscale ~= nil then
    local l = LOGSCALE[f.logscale]
    if not l then die("%s: logscale must be \"x\", \"y\" or \"xy\"", what) end
    lines[#lines + 1] = "set logscale " .. l
  end
  if f.xrange then lines[#lines + 1] = string.format("set xrange [%s:%s]", range_of(f.xrange, what .. ": xrange")) end
  if f.yrange then lines[#lines + 1] = string.format("set yrange [%s:%s]", range_of(f.yrange, what .. ": yrange")) end
  local shades = { "#d8d8d8", "#ececec", "#f4f4f4" }
  for k, b in ipairs(f.bands or {}) do
    local from = esc.gnuplot_number(b.from, what .. ": band from")
    local to = esc.gnuplot_number(b.to, what .. ": band to")
    lines[#lines + 1] = string.format("set object %d rect from first %s, graph 0 to first %s, graph 1 behind fc rgb %s fs solid 1.0 noborder",
      k, from, to, quote(shades[(k - 1) % #shades + 1]))
    if b.label then
      lines[#lines + 1] = string.format("set label %d %s at first %s, graph %.3f left front font ',9'", k, quote(b.label), from,
        0.97 - 0.05 * (k - 1))
    end
  end
  local plots = {}
  for i, s in ipairs(f.series) do
    local file = base .. ".dat"
    if s.data then
      file = string.format("%s_%d.dat", base, i)
      blocks[#blocks + 1] = { header = s.data.header, rows = s.data.rows, columns = s.data.columns, n = s.data.n,
                              file = file }
    end
    plots[#plots + 1] = string.format("%s using %d:%d with %s lw 1.5 title %s", quote(file), s.x, s.y,
      style_of(s.style, what .. ": series " .. i), quote(s.title or ""))
  end
  local plot_cmd = "plot " .. table.concat(plots, ", \\\n     ")
  -- no finite point in any series (every case failed, say): gnuplot
  -- refuses to autoscale nothing, so the figure is a frame that says so
  local finite = false
  for _, s in ipairs(f.series) do
    local b = s.data or blocks[1]
    for r = 1, count(b) do
      local x, y = field(b, r, s.x), field(b, r, s.y)
      if type(x) == "number" and type(y) == "number" and x == x and y == y and math.abs(y) ~= math.huge then finite = true break end
    end
    if finite then break end
  end
  if not finite then
    lines[#lines + 1] = string.format("set label %d %s at graph 0.5,0.5 center", #(f.bands or {}) + 1,
      quote("no data: no series has a finite value"))
    if not f.xrange then lines[#lines + 1] = "set xrange [0:1]" end
    if not f.yrange then lines[#lines + 1] = "set yrange [0:1]" end
    plot_cmd = "plot NaN notitle"
  end
  for _, b in ipairs(blocks) do f.dir:write(b.file, data_text(b)) end
  return write_script(f, base, ext, lines, plot_cmd, { svg = { 800, 500 }, png = { 900, 560 } }, nil, what)
end

-- A map: z over a regular x-y grid as a colour image, with contour lines
-- at given levels (each its own curve and key entry), for design charts.
-- f.dir, f.name (NAME.svg), f.x, f.y (the grid's values, ascending),
-- f.z(i, j) (the value at x[i], y[j]; NaN where missing), f.contours = {
-- {level, title, color =}, ... }, f.title, f.xlabel, f.ylabel, f.zlabel,
-- f.png_too, f.defer.  Writes NAME.dat (gnuplot's grid layout: x blocks
-- separated by blank lines) and NAME.gp; the script traces the contours
-- into NAME_cK.dat.  Returns the render entry.
function M.map(f)
  local what = f.what or ("map " .. tostring(f.name))
  local base, ext = split_name(f.name, { "svg", svg = true }, what)
  local function col(s, d) return (tostring(s or d):gsub("[%c%s]", "_")) end
  local out = { "# " .. col(f.xcol, "x") .. " " .. col(f.ycol, "y") .. " " .. col(f.zcol, "z") }
  for i, x in ipairs(f.x) do
    for j, y in ipairs(f.y) do
      local z = f.z(i, j)
      out[#out + 1] = string.format("%.10g %.10g %s", x, y,
        (type(z) == "number" and z == z) and string.format("%.10g", z) or "NaN")
    end
    out[#out + 1] = ""
  end
  local lines = {}
  local curves, tables = {}, {}
  for k, c in ipairs(f.contours or {}) do
    if type(c) ~= "table" then die("%s: contour %d must be {level, title}", what, k) end
    local cfile = string.format("%s_c%d.dat", base, k)
    tables[#tables + 1] = cfile
    lines[#lines + 1] = "set contour base; unset surface"
    lines[#lines + 1] = "set cntrparam levels discrete " .. esc.gnuplot_number(c[1], what .. ": contour " .. k .. " level")
    lines[#lines + 1] = "set table hd_out." .. quote(cfile)
    lines[#lines + 1] = "splot " .. quote(base .. ".dat") .. " using 1:2:3 with lines"
    lines[#lines + 1] = "unset table; unset contour"
    local color = c.color and color_of(c.color, what .. ": contour " .. k) or ({ "black", "#b00000", "#004080", "#606060" })[(k - 1) % 4 + 1]
    curves[#curves + 1] = string.format("hd_out.%s using 1:2 with lines lw 2 dt %d lc rgb %s title %s", quote(cfile), k,
      quote(color), quote(c[2] or string.format("%g", c[1])))
  end
  lines[#lines + 1] = "set title " .. quote(f.title or "")
  lines[#lines + 1] = "set xlabel " .. quote(f.xlabel or "")
  lines[#lines + 1] = "set ylabel " .. quote(f.ylabel or "")
  lines[#lines + 1] = "set cblabel " .. quote(f.zlabel or "")
  lines[#lines + 1] = "set key " .. (key_spec(f.key, what) or "top right opaque box")
  lines[#lines + 1] = "set palette defined (0 '#ffffe5', 1 '#fec44f', 2 '#d95f0e', 3 '#662506')"
  lines[#lines + 1] = "set xrange [*:*] noextend; set yrange [*:*] noextend"
  if f.zrange then lines[#lines + 1] = string.format("set cbrange [%s:%s]", range_of(f.zrange, what .. ": zrange")) end
  local plot_cmd = "plot " .. quote(base .. ".dat") .. " using 1:2:3 with image notitle" ..
    (#curves > 0 and (", \\\n     " .. table.concat(curves, ", \\\n     ")) or "")
  f.dir:write(base .. ".dat", table.concat(out, "\n") .. "\n")
  return write_script(f, base, ext, lines, plot_cmd, { svg = { 800, 560 }, png = { 900, 630 } }, tables, what)
end

-- Is text a whole output of its kind (a complete SVG or PNG)?
local PNG_SIG, PNG_END = "\137PNG\r\n\26\n", "\0\0\0\0IEND\174\66\96\130"
local function complete(name, text)
  if name:match("%.svg$") then
    -- text:match("</svg>%s*$"), from the end: the pattern, unanchored,
    -- was tried at every byte of a figure of a few hundred kB
    local e = #text
    while e > 0 and text:find("^%s", e) do e = e - 1 end
    return text:sub(e - 5, e) == "</svg>"
  end
  if name:match("%.png$") then return text:sub(1, 8) == PNG_SIG and text:sub(-12) == PNG_END end
  return true
end

-- Start gnuplot on render entries (from figure and map) in the
-- background: one process per directory, run in that directory by its
-- handle (no shell, no path resolved again), in its own process group (a
-- ^C the study holds does not cut it off), with hd_out a private
-- directory of its own beneath it where every output is drawn.  Returns
-- the jobs for M.finish, which checks and renames the outputs.
function M.start(entries)
  local jobs = {}
  if #entries == 0 then return jobs end
  local g = M.gnuplot()
  if not g then
    error("figures: gnuplot is not installed (apt-get install -y gnuplot-nox); their data and scripts are written", 0)
  end
  local by_dir, dirs = {}, {}
  for _, e in ipairs(entries) do
    if not by_dir[e.dir] then by_dir[e.dir] = {}; dirs[#dirs + 1] = e.dir end
    table.insert(by_dir[e.dir], e)
  end
  for _, dir in ipairs(dirs) do
    local tmp, err = dir:mktemp(".humpdyn-gnuplot-")
    if not tmp then
      M.finish(jobs, true)
      error("figures: cannot create a private directory in " .. tostring(err), 0)
    end
    local argv = { g, "-e", "hd_out = " .. quote(tmp .. "/") }
    for _, e in ipairs(by_dir[dir]) do argv[#argv + 1] = e.script end
    local pid, serr = sys.start(argv, { cwd = dir })
    if not pid then
      dir:rmtemp(tmp)
      M.finish(jobs, true)
      error("figures: " .. tostring(serr), 0)
    end
    jobs[#jobs + 1] = { pid = pid, dir = dir, tmp = tmp, entries = by_dir[dir] }
  end
  return jobs
end

-- Wait for one job; move its outputs into place when gnuplot succeeded,
-- no signal asked to stop and every output is whole; else leave the
-- previous files as they were.  Returns nil or the reason.
local function finish_job(j, sig, discard)
  local dir, tmp = j.dir, j.tmp
  local rc, werr = sys.wait(j.pid)
  local why
  if discard or sig then
    why = nil
  elseif rc ~= 0 then
    why = string.format("figures: gnuplot failed (exit %s) on the scripts in %s%s", tostring(rc), dir:path(),
      rc == -1 and (": " .. tostring(werr)) or " (its messages are above)")
  else
    for _, e in ipairs(j.entries) do
      for _, list in ipairs({ e.outputs, e.tables }) do
        for _, n in ipairs(list) do
          local text = not why and dir:read(tmp .. "/" .. n)
          if not why and (not text or not complete(n, text)) then
            why = string.format("figures: gnuplot wrote an incomplete %s (a full disk?): the previous file is kept", dir:path(n))
          end
        end
      end
    end
    if not why then
      for _, e in ipairs(j.entries) do
        for _, list in ipairs({ e.outputs, e.tables }) do
          for _, n in ipairs(list) do
            local moved, merr = dir:rename(tmp .. "/" .. n, n)
            if not moved and not why then why = "figures: cannot write " .. tostring(merr) end
          end
        end
      end
    end
  end
  dir:rmtemp(tmp)
  return why
end

-- Wait for the jobs of M.start (every one, whatever happens, so none is
-- left running and no private directory stays behind); with discard
-- (the study failed already) nothing is moved.  A signal that asked to
-- stop raises the interruption; else an error names the first failure.
function M.finish(jobs, discard)
  local sim = require "hd.sim"
  local first
  for _, j in ipairs(jobs) do
    local why = finish_job(j, sim.interrupted(), discard)
    first = first or why
  end
  local sig = sim.interrupted()
  if sig and not discard and #jobs > 0 then status.interrupted(sig, "interrupted by signal %d while the figures rendered", sig) end
  if first then error(first, 0) end
end

-- Run gnuplot on render entries and wait for it (M.start, M.finish).
function M.render(scripts)
  M.finish(M.start(scripts))
end

return M
