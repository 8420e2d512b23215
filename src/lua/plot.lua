-- src/lua/plot.lua (hd.plot): figures through gnuplot.
--
-- figure{output=, header=, rows=, series=, title=, xlabel=, ylabel=, ...}
-- writes, beside the figure, its data (NAME.dat, whitespace-separated with
-- a commented header) and its script (NAME.gp), then runs gnuplot on the
-- script, so a user can restyle a figure and rerun `gnuplot NAME.gp`.
-- The terminal follows the extension: .svg (svg) or .png (pngcairo).
-- series = { {title=, x = column, y = column, style = "lines"|"points"|
-- "linespoints", data = {header=, rows=} (another data block)}, ... }.
-- bands = { {from = x0, to = x1, label = "..."}, ... } shades ranges of x
-- behind the curves (the first band darkest), each labelled at its top.

local sys = require "hd.os"

local M = {}

-- A gnuplot string literal: backslashes and quotes escaped, line breaks
-- made spaces, so no text from a study can end the literal early.
local function quote(s)
  return '"' .. tostring(s):gsub("[\r\n]", " "):gsub("\\", "\\\\"):gsub('"', '\\"') .. '"'
end

-- A data block: its header, then each row's fields (nil and NaN as NaN,
-- numbers %.10g, texts with white space as _), made in C (hd.host.rows).
local function data_text(header, rows)
  return "# " .. table.concat(header, " ") .. "\n" .. require("hd.host").rows(rows, #header, "dat")
end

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

-- Write a figure's script, BASE.gp: its settings (lines), then the plot on
-- the terminals (an SVG and, with f.png_too, a PNG of the same plot; or a
-- PNG alone), sized f.width x f.height or the sizes given; and run
-- gnuplot on it unless f.defer.  Returns the script's path.
local function write_script(f, base, ext, lines, plot_cmd, sizes)
  local name = base:match("([^/]+)$")
  local terms = {}
  local function term(kind, plot)
    local size = sizes[kind]
    if kind == "svg" then
      terms[#terms + 1] = string.format("set terminal svg size %d,%d dynamic enhanced font 'Helvetica,12'",
        f.width or size[1], f.height or size[2])
    else
      terms[#terms + 1] = string.format("set terminal pngcairo size %d,%d enhanced font 'Helvetica,11'",
        f.width or size[1], f.height or size[2])
    end
    terms[#terms + 1] = "set output " .. quote(name .. "." .. kind)
    terms[#terms + 1] = plot
  end
  if ext == "svg" then
    term("svg", plot_cmd)
    if f.png_too then term("png", "replot") end
  else
    term("png", plot_cmd)
  end
  terms[#terms + 1] = "unset output"
  local gp = base .. ".gp"
  sys.write_atomic(gp, "# " .. (f.title or name) .. ": rerun with `gnuplot " .. name .. ".gp` in this directory\n" ..
    "reset\n" .. table.concat(lines, "\n") .. "\n" .. table.concat(terms, "\n") .. "\n")
  if not f.defer then M.render({ gp }) end
  return gp
end

-- Write a figure's data and script; with f.defer, leave running gnuplot to
-- M.render (one gnuplot process for many figures).  The script writes the
-- SVG (or PNG) named by f.output and, with f.png_too, a PNG beside an SVG.
function M.figure(f)
  local out = f.output
  local base, ext = out:match("^(.*)%.(%a+)$")
  if not base or (ext ~= "svg" and ext ~= "png") then
    error("figure " .. tostring(out) .. ": the name must end in .svg or .png", 0)
  end
  local name = base:match("([^/]+)$")
  local blocks = { { header = f.header, rows = f.rows, file = base .. ".dat" } }
  local lines = {}
  lines[#lines + 1] = "set title " .. quote(f.title or "")
  lines[#lines + 1] = "set xlabel " .. quote(f.xlabel or "")
  lines[#lines + 1] = "set ylabel " .. quote(f.ylabel or "")
  lines[#lines + 1] = "set grid"
  lines[#lines + 1] = "set key " .. (f.key or "top right")
  if f.xrange then lines[#lines + 1] = string.format("set xrange [%s:%s]", f.xrange[1] or "*", f.xrange[2] or "*") end
  if f.yrange then lines[#lines + 1] = string.format("set yrange [%s:%s]", f.yrange[1] or "*", f.yrange[2] or "*") end
  local shades = { "#d8d8d8", "#ececec", "#f4f4f4" }
  for k, b in ipairs(f.bands or {}) do
    lines[#lines + 1] = string.format("set object %d rect from first %.10g, graph 0 to first %.10g, graph 1 behind fc rgb %s fs solid 1.0 noborder",
      k, b.from, b.to, quote(shades[(k - 1) % #shades + 1]))
    if b.label then
      lines[#lines + 1] = string.format("set label %d %s at first %.10g, graph %.3f left front font ',9'", k, quote(b.label), b.from,
        0.97 - 0.05 * (k - 1))
    end
  end
  for _, extra in ipairs(f.extra or {}) do lines[#lines + 1] = extra end
  local plots = {}
  for i, s in ipairs(f.series) do
    local file = name .. ".dat"
    if s.data then
      local extra = string.format("%s_%d.dat", base, i)
      blocks[#blocks + 1] = { header = s.data.header, rows = s.data.rows, file = extra }
      file = extra:match("([^/]+)$")
    end
    plots[#plots + 1] = string.format("%s using %d:%d with %s lw 1.5 title %s", quote(file), s.x, s.y,
      s.style or "lines", quote(s.title or ""))
  end
  local plot_cmd = "plot " .. table.concat(plots, ", \\\n     ")
  -- no finite point in any series (every case failed, say): gnuplot
  -- refuses to autoscale nothing, so the figure is a frame that says so
  local finite = false
  for _, s in ipairs(f.series) do
    local b = s.data or { rows = f.rows }
    for _, r in ipairs(b.rows) do
      local x, y = r[s.x], r[s.y]
      if type(x) == "number" and type(y) == "number" and x == x and y == y and math.abs(y) ~= math.huge then finite = true break end
    end
    if finite then break end
  end
  if not finite then
    lines[#lines + 1] = string.format('set label %d "no data: no series has a finite value" at graph 0.5,0.5 center',
      #(f.bands or {}) + 1)
    if not f.xrange then lines[#lines + 1] = "set xrange [0:1]" end
    if not f.yrange then lines[#lines + 1] = "set yrange [0:1]" end
    plot_cmd = "plot NaN notitle"
  end
  for _, b in ipairs(blocks) do sys.write_atomic(b.file, data_text(b.header, b.rows)) end
  write_script(f, base, ext, lines, plot_cmd, { svg = { 800, 500 }, png = { 900, 560 } })
  return out
end

-- A map: z over a regular x-y grid as a colour image, with contour lines
-- at given levels (each its own curve and key entry), for design charts.
-- f.output (NAME.svg), f.x, f.y (the grid's values, ascending), f.z(i, j)
-- (the value at x[i], y[j]; NaN where missing), f.contours = { {level,
-- title}, ... }, f.title, f.xlabel, f.ylabel, f.zlabel, f.png_too, f.defer.
-- Writes NAME.dat (gnuplot's grid layout: x blocks separated by blank
-- lines) and NAME.gp; the script traces the contours into NAME_cK.dat.
function M.map(f)
  local base, ext = f.output:match("^(.*)%.(svg)$")
  if not base then error("map " .. tostring(f.output) .. ": the name must end in .svg", 0) end
  local name = base:match("([^/]+)$")
  local out = { "# " .. (f.xcol or "x") .. " " .. (f.ycol or "y") .. " " .. (f.zcol or "z") }
  for i, x in ipairs(f.x) do
    for j, y in ipairs(f.y) do
      local z = f.z(i, j)
      out[#out + 1] = string.format("%.10g %.10g %s", x, y,
        (type(z) == "number" and z == z) and string.format("%.10g", z) or "NaN")
    end
    out[#out + 1] = ""
  end
  local lines = {}
  local curves = {}
  for k, c in ipairs(f.contours or {}) do
    local cfile = string.format("%s_c%d.dat", name, k)
    lines[#lines + 1] = "set contour base; unset surface"
    lines[#lines + 1] = string.format("set cntrparam levels discrete %.10g", c[1])
    lines[#lines + 1] = "set table " .. quote(cfile)
    lines[#lines + 1] = "splot " .. quote(name .. ".dat") .. " using 1:2:3 with lines"
    lines[#lines + 1] = "unset table; unset contour"
    curves[#curves + 1] = string.format("%s using 1:2 with lines lw 2 dt %d lc rgb %s title %s", quote(cfile), k,
      quote(c.color or ({ "black", "#b00000", "#004080", "#606060" })[(k - 1) % 4 + 1]), quote(c[2] or string.format("%g", c[1])))
  end
  lines[#lines + 1] = "set title " .. quote(f.title or "")
  lines[#lines + 1] = "set xlabel " .. quote(f.xlabel or "")
  lines[#lines + 1] = "set ylabel " .. quote(f.ylabel or "")
  lines[#lines + 1] = "set cblabel " .. quote(f.zlabel or "")
  lines[#lines + 1] = "set key " .. (f.key or "top right opaque box")
  lines[#lines + 1] = "set palette defined (0 '#ffffe5', 1 '#fec44f', 2 '#d95f0e', 3 '#662506')"
  lines[#lines + 1] = "set xrange [*:*] noextend; set yrange [*:*] noextend"
  if f.zrange then lines[#lines + 1] = string.format("set cbrange [%s:%s]", f.zrange[1] or "*", f.zrange[2] or "*") end
  local plot_cmd = "plot " .. quote(name .. ".dat") .. " using 1:2:3 with image notitle" ..
    (#curves > 0 and (", \\\n     " .. table.concat(curves, ", \\\n     ")) or "")
  sys.write_atomic(base .. ".dat", table.concat(out, "\n") .. "\n")
  write_script(f, base, ext, lines, plot_cmd, { svg = { 800, 560 }, png = { 900, 630 } })
  return f.output
end

-- Start gnuplot on scripts in the background (one process per directory
-- for all of them: each runs in its own directory, since a script names
-- its files relatively); returns the jobs for M.finish.
function M.start(scripts)
  local jobs = {}
  if #scripts == 0 then return jobs end
  local g = M.gnuplot()
  if not g then
    error("figures: gnuplot is not installed (apt-get install -y gnuplot-nox); their data and scripts are written", 0)
  end
  local by_dir, dirs = {}, {}
  for _, s in ipairs(scripts) do
    local dir = s:match("^(.*)/[^/]+$") or "."
    if not by_dir[dir] then by_dir[dir] = {}; dirs[#dirs + 1] = dir end
    table.insert(by_dir[dir], s:match("([^/]+)$"))
  end
  for _, dir in ipairs(dirs) do
    local argv = { "sh", "-c", 'cd "$1" && shift && exec "$@"', "sh", dir, g }
    for _, s in ipairs(by_dir[dir]) do argv[#argv + 1] = s end
    local pid, err = sys.start(argv)
    if not pid then error("figures: " .. tostring(err), 0) end
    jobs[#jobs + 1] = { pid = pid, dir = dir }
  end
  return jobs
end

-- Wait for jobs of M.start; an error names the first that failed.
function M.finish(jobs)
  local failed
  for _, j in ipairs(jobs) do
    local status = sys.wait(j.pid)
    if status ~= 0 and not failed then failed = { status, j.dir } end
  end
  if failed then
    error(string.format("figures: gnuplot failed (exit %s) on the scripts in %s", tostring(failed[1]), failed[2]), 0)
  end
end

-- Run gnuplot on scripts and wait for it.
function M.render(scripts)
  M.finish(M.start(scripts))
end

return M
