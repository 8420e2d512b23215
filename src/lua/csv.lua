-- src/lua/csv.lua (hd.csv): CSV text with a header row.  Numbers are
-- written with 10 significant digits (%.10g), so outputs compare across
-- runs; nil becomes an empty field, NaN "nan", a zero "0", an integer its
-- digits, and a text holding a comma, a quote or a newline is quoted.

local M = {}
local host = require "hd.host"

-- rows: list of lists in header order.  The rows' text is made in C
-- (hd.host.rows: the reproduction writes tens of thousands of numbers;
-- tests/lua/test_rows.lua checks it against these rules written in Lua).
function M.format(header, rows)
  return table.concat(header, ",") .. "\n" .. host.rows(rows, #header, "csv")
end

-- The same of rows that are tables by name: each row's fields
-- row[names[1]], ..., row[names[#header]].
function M.format_named(header, rows, names)
  return table.concat(header, ",") .. "\n" .. host.rows(rows, #header, "csv", names)
end

-- Parse CSV text into header and rows of strings (no quoted newlines).
function M.parse(text)
  local rows = {}
  for line in text:gmatch("[^\r\n]+") do
    local f = {}
    for v in (line .. ","):gmatch("([^,]*),") do f[#f + 1] = v end
    rows[#rows + 1] = f
  end
  local header = table.remove(rows, 1)
  return header, rows
end

return M
