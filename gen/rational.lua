-- gen/rational.lua: exact rational numbers on Lua integers.
--
-- The coefficients of the expression algebra.  A rational is an immutable
-- table {n, d} with d > 0 and gcd(n, d) = 1, so equal values have equal
-- fields.  Arithmetic is checked: a result that does not fit in a 63-bit
-- integer raises an error instead of wrapping silently.

local M = {}

local Q = {}
Q.__index = Q

local abs, mtype, tointeger = math.abs, math.type, math.tointeger

local LIMIT = 2.0 ^ 62

local function gcd(a, b)
  if a < 0 then a = -a end
  if b < 0 then b = -b end
  while b ~= 0 do a, b = b, a % b end
  return a
end

-- Multiply two integers, refusing results beyond +-2^62.
local function mul(a, b)
  if abs(a * 1.0 * b) >= LIMIT then
    error("a coefficient of the equations outgrows exact 63-bit fractions (" .. a .. " * " .. b .. "): " ..
      "write the model's numbers with fewer digits, or declare the long ones as parameters (params{})", 0)
  end
  return a * b
end

local function add(a, b)
  if abs(a * 1.0 + b) >= LIMIT then
    error("a coefficient of the equations outgrows exact 63-bit fractions (" .. a .. " + " .. b .. "): " ..
      "write the model's numbers with fewer digits, or declare the long ones as parameters (params{})", 0)
  end
  return a + b
end

-- Build a normalised rational n/d from integers.
local function make(n, d)
  if d == 1 then return setmetatable({ n, 1 }, Q) end
  if d == 0 then error("division by zero in a rational coefficient", 0) end
  if d < 0 then n, d = -n, -d end
  local g = gcd(n, d)
  if g > 1 then n, d = n // g, d // g end
  return setmetatable({ n, d }, Q)
end

M.ZERO = make(0, 1)
M.ONE = make(1, 1)
M.MINUS_ONE = make(-1, 1)

function M.new(n, d)
  n, d = tointeger(n), tointeger(d or 1)
  if not n or not d then error("rational from non-integers", 2) end
  return make(n, d)
end

function M.is(x) return getmetatable(x) == Q end

-- The simplest fraction p/q (continued-fraction convergents, q below
-- 2^24) within tol of x, or nil.
local function simplest(x, tol)
  local h0, h1, k0, k1 = 0, 1, 1, 0
  local r = x
  for _ = 1, 64 do
    local a = math.floor(r)
    local h2, k2 = a * h1 + h0, a * k1 + k0
    if k2 >= 2 ^ 24 or abs(h2) >= 2 ^ 53 then return nil end
    if abs(h2 / k2 - x) <= tol then return tointeger(h2), tointeger(k2) end
    local f = r - a
    if f == 0 then return nil end
    r = 1 / f
    h0, h1, k0, k1 = h1, h2, k1, k2
  end
  return nil
end

-- Convert a Lua number to the rational with the same shortest decimal
-- representation: 0.761 becomes 761/1000 exactly, not the binary double
-- nearest to it.  A number whose shortest decimal needs 16 or 17 digits
-- is the result of arithmetic in the model file (0.1 + 0.2, 1/3,
-- 3.0 - 3.3), not a value someone wrote: it becomes the simplest fraction
-- within 4 units in its last place (3/10, 1/3, -3/10), else its 15-digit
-- decimal, so that products of such numbers stay exact fractions of
-- 63 bits.  Numbers with no representation in 63 bits fail.
function M.from_number(x)
  if mtype(x) == "integer" then return make(x, 1) end
  if x ~= x or x == math.huge or x == -math.huge then
    error("non-finite number " .. tostring(x) .. " in an expression", 0)
  end
  local i = tointeger(x)
  if i then return make(i, 1) end
  local s
  for p = 15, 17 do
    s = string.format("%." .. p .. "g", x)
    if tonumber(s) == x then break end
  end
  if tonumber(s) ~= x or #s:gsub("^-", ""):gsub("[eE].*$", ""):gsub("[.]", ""):gsub("^0+", "") > 15 then
    local n, d = simplest(abs(x), abs(x) * 2 ^ -50)
    if n then return make(x < 0 and -n or n, d) end
    s = string.format("%.15g", x)
  end
  local sign, digits, frac, exp = s:match("^(-?)(%d*)%.?(%d*)[eE]?([-+]?%d*)$")
  if not digits then error("cannot read number " .. s, 0) end
  local mant = digits .. frac
  local e = (tonumber(exp) or 0) - #frac
  mant = mant:gsub("^0+", "")
  if mant == "" then return M.ZERO end
  local n = tointeger(tonumber(mant))
  if not n or #mant > 18 then
    error("number " .. s .. " has too many digits to be an exact coefficient", 0)
  end
  if sign == "-" then n = -n end
  if e + #mant > 18 or e < -18 then
    error("number " .. s .. " is too large or too small to be an exact coefficient of the equations: " ..
      "declare it as a parameter (params{}), whose value stays a number", 0)
  end
  if e >= 0 then
    for _ = 1, e do n = mul(n, 10) end
    return make(n, 1)
  end
  local d = 1
  for _ = 1, -e do d = mul(d, 10) end
  return make(n, d)
end

function M.add(a, b)
  if a[2] == b[2] then return make(add(a[1], b[1]), a[2]) end
  local g = gcd(a[2], b[2])
  local da, db = a[2] // g, b[2] // g
  return make(add(mul(a[1], db), mul(b[1], da)), mul(a[2], db))
end

function M.neg(a) return setmetatable({ -a[1], a[2] }, Q) end

function M.sub(a, b) return M.add(a, M.neg(b)) end

function M.mul(a, b)
  if a[2] == 1 and b[2] == 1 then return make(mul(a[1], b[1]), 1) end
  -- cross-cancel first to keep intermediates small
  local g1, g2 = gcd(a[1], b[2]), gcd(b[1], a[2])
  if g1 == 0 then g1 = 1 end
  if g2 == 0 then g2 = 1 end
  return make(mul(a[1] // g1, b[1] // g2), mul(a[2] // g2, b[2] // g1))
end

function M.inv(a)
  if a[1] == 0 then error("division by zero in a rational coefficient", 0) end
  return make(a[2], a[1])
end

function M.div(a, b) return M.mul(a, M.inv(b)) end

function M.pow(a, k)
  if k < 0 then a, k = M.inv(a), -k end
  local r = M.ONE
  while k > 0 do
    if k % 2 == 1 then r = M.mul(r, a) end
    a = M.mul(a, a)
    k = k // 2
  end
  return r
end

function M.eq(a, b) return a[1] == b[1] and a[2] == b[2] end
function M.is_zero(a) return a[1] == 0 end
function M.is_one(a) return a[1] == 1 and a[2] == 1 end
function M.is_integer(a) return a[2] == 1 end
function M.sign(a) return a[1] > 0 and 1 or (a[1] < 0 and -1 or 0) end
function M.abs(a) return a[1] < 0 and M.neg(a) or a end
function M.tonumber(a) return a[1] / a[2] end

-- "3", "-1/2"
function M.tostring(a)
  if a[2] == 1 then return tostring(a[1]) end
  return a[1] .. "/" .. a[2]
end

-- True when n/d has a finite decimal expansion (d = 2^i 5^j), so that a
-- printed decimal literal is exact.
function M.is_decimal(a)
  local d = a[2]
  while d % 2 == 0 do d = d // 2 end
  while d % 5 == 0 do d = d // 5 end
  return d == 1
end

-- A C double literal whose value is the correctly rounded n/d.
function M.to_c(a)
  if a[2] == 1 then return string.format("%d.0", a[1]) end
  if M.is_decimal(a) then
    local s = string.format("%.17g", a[1] / a[2])
    for p = 1, 17 do
      local t = string.format("%." .. p .. "g", a[1] / a[2])
      if tonumber(t) == a[1] / a[2] then s = t break end
    end
    if not s:find("[.eE]") then s = s .. ".0" end
    return s
  end
  return string.format("(%d.0/%d.0)", a[1], a[2])
end

Q.__tostring = M.tostring

return M
