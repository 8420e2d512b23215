-- src/lua/tyre.lua (hd.tyre): the tyre of the enveloping wheel inputs
-- (--input tandem | footprint): the cam shape, the tandem base and the
-- contact length, from a TNO / MF-Tyre property file (.tir, parsed in C:
-- src/tir.c), from --cam NAME=VALUE, or from the default ratios.
--
-- The parameters (metres unless said):
--   a_e             the cam's semi-axis along the road
--   b_e             its vertical semi-axis
--   c_e             its exponent (>= 1; 2 is an ellipse)
--   l_s             the tandem base: from the first cam to the last
--   cams            how many cams (2: Schmeitz's tandem)
--   contact_length  2a, the footprint's length (and l_s's upper bound)
--
-- MF-Swift's conventions (docs/tyres.md says where each comes from):
-- ELLIPS_LENGTH and ELLIPS_HEIGHT are a_e and b_e as multiples of
-- UNLOADED_RADIUS R0; ELLIPS_ORDER is c_e; the contact half length is
-- a = R0 (Q_RA2 rho/R0 + Q_RA1 sqrt(rho/R0)) at the tyre's deflection
-- rho; humpdyn takes rho at the nominal load, FNOMIN / VERTICAL_STIFFNESS,
-- and reads ELLIPS_SHIFT as l_s over the contact length 2a.
--
-- Without a file the ratios are those of the example property file of a
-- 205/60R15 car tyre (R0 = 0.3135 m) in EXAMPLE, scaled to the case's tyre
-- radius: a_e = 1.471 R, b_e = 0.9622 R, c_e = 1.5174, 2a = 0.4203 R,
-- l_s = 0.8335 (2a) (an assumption: the ratios carry over between sizes).

local sim = require "hd.sim"
local status = require "hd.status"

local die = status.die

local M = {}

-- The example file's values (docs/tyres.md names it).
M.EXAMPLE = {
  name = "the MF-Tyre/MF-Swift 6.1 example file of a 205/60R15 car tyre (docs/tyres.md)",
  UNLOADED_RADIUS = 0.3135, FNOMIN = 4000, VERTICAL_STIFFNESS = 209651, VERTICAL_DAMPING = 50,
  Q_RA1 = 0.671, Q_RA2 = 0.733, ELLIPS_SHIFT = 0.8335, ELLIPS_LENGTH = 1.471, ELLIPS_HEIGHT = 0.9622,
  ELLIPS_ORDER = 1.5174,
}

-- The names --cam (and a study's cam = {...}) takes, in help order.
M.PARAMS = { "a_e", "b_e", "c_e", "l_s", "cams", "contact_length" }
local KNOWN = {}
for _, k in ipairs(M.PARAMS) do KNOWN[k] = true end

-- The contact length 2a of MF-Swift's formula at deflection rho (m).
function M.contact_length(R0, q_ra1, q_ra2, rho)
  local r = rho / R0
  return 2 * R0 * (q_ra2 * r + q_ra1 * math.sqrt(r))
end

-- The parameters of a property file's values t (keys as in the file,
-- SI), at its nominal load.
local function from_file(t)
  local R0 = t.UNLOADED_RADIUS
  local L = M.contact_length(R0, t.Q_RA1, t.Q_RA2, t.FNOMIN / t.VERTICAL_STIFFNESS)
  return { a_e = t.ELLIPS_LENGTH * R0, b_e = t.ELLIPS_HEIGHT * R0, c_e = t.ELLIPS_ORDER, contact_length = L,
           l_s = t.ELLIPS_SHIFT * L, cams = 2, radius = R0 }
end

-- The default ratios scaled to radius R.
local function from_ratios(R)
  local e = M.EXAMPLE
  local t = from_file(e)
  local k = R / e.UNLOADED_RADIUS
  return { a_e = t.a_e * k, b_e = t.b_e * k, c_e = t.c_e, contact_length = t.contact_length * k,
           l_s = t.l_s * k, cams = 2, radius = R }
end

-- The tyre of a case: opts.file (a parsed property file: hd.tir's table,
-- or nil), opts.radius (the case's tyre radius, used without a file),
-- opts.cam (overrides by name), opts.what (the option or field, for
-- messages).  Every parameter is checked; a bad one is named.
function M.resolve(opts)
  local what = opts.what or "--cam"
  local t
  if opts.file then
    t = from_file(opts.file.values)
    t.source = opts.file.name
  else
    if not opts.radius then
      die("the enveloping tyre needs its size: --tyre FILE.tir, --tire-radius R, or circular{..., tire_radius=R}")
    end
    t = from_ratios(opts.radius)
    t.source = "default ratios of " .. M.EXAMPLE.name
  end
  local given = {}
  for k, v in pairs(opts.cam or {}) do
    if not KNOWN[k] then
      die("%s: unknown tyre parameter '%s' (parameters: %s)", what, tostring(k), table.concat(M.PARAMS, ", "))
    end
    if type(v) ~= "number" or v ~= v or math.abs(v) == math.huge then
      die("%s: tyre parameter %s must be a finite number", what, k)
    end
    t[k], given[k] = v, true
  end
  -- a new contact length moves the tandem base with it (same ratio)
  if given.contact_length and not given.l_s then
    local base = opts.file and from_file(opts.file.values) or from_ratios(opts.radius)
    t.l_s = base.l_s / base.contact_length * t.contact_length
  end
  if t.cams ~= math.floor(t.cams) then die("%s: tyre parameter cams = %g must be a whole number", what, t.cams) end
  local bad = sim.cam_check({ a = t.a_e, b = t.b_e, c = t.c_e, ls = t.l_s, n = math.tointeger(t.cams) or 0 },
                            t.contact_length)
  if bad then
    local why = {
      a_e = "the cam's semi-axis along the road must be positive",
      b_e = "the cam's vertical semi-axis must be positive",
      c_e = "the cam's exponent must be at least 1 (2 is an ellipse)",
      l_s = string.format("the tandem base must be positive and at most the contact length %.4g m", t.contact_length),
      cams = string.format("the number of cams must be 1 to %d", sim.CAM_MAX),
      contact_length = "the contact length must be positive",
    }
    local v = bad == "cams" and t.cams or t[bad]
    die("%s: tyre parameter %s = %.6g is out of range: %s", what, bad, v, why[bad])
  end
  t.cams = math.tointeger(t.cams)
  return t
end

-- A property file read with read_file (the caller's safe reader) and
-- parsed (src/tir.c): {name=, values=, lines=}; a bad file is refused
-- naming the key and its line.  what names the file in a reader's
-- refusal ("--tyre" unless given; false: the reader's message names it).
function M.read(path, read_file, what)
  local ok, text = pcall(read_file, path)
  if not ok then
    -- a message already said (what == false: the reader's own refusal,
    -- a study's) passes as it is
    if what == false or type(text) ~= "string" then error(text, 0) end
    die("%s %s: %s", what or "--tyre", path, tostring(text))
  end
  local ok2, t = pcall(sim.tir, text, path)
  if not ok2 then die("%s", tostring(t)) end
  return t
end

-- A note when the road's obstacles are higher than the property file's
-- ELLIPS_MAX_STEP (the largest step its cams were fitted for), or nil.
function M.note(file, desc)
  if not (file and file.values.ELLIPS_MAX_STEP) then return nil end
  local h = require("hd.road").max_height(desc)
  local limit = file.values.ELLIPS_MAX_STEP
  if h <= limit then return nil end
  return string.format("the road's obstacles reach %.3g m, above ELLIPS_MAX_STEP = %.3g m of %s (line %d), the largest " ..
    "step its enveloping parameters are meant for", h, limit, file.name, file.lines.ELLIPS_MAX_STEP)
end

-- A key of the parameters (roads are built once per key).
function M.key(t)
  if not t then return "" end
  return string.format("%.17g,%.17g,%.17g,%.17g,%d,%.17g", t.a_e, t.b_e, t.c_e, t.l_s, t.cams, t.contact_length)
end

return M
