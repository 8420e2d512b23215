-- src/lua/road.lua (hd.road): the road expression language and the wheel
-- input models.
--
-- A road expression (--road EXPR, or a study's road) is a Lua expression
-- evaluated in a sandbox whose words build roads.  A road is a surface
-- z(x) on each wheel track (left, right), x = 0 at the leading foot of the
-- first obstacle.  Obstacles (each n of them, `gap` edge to edge, default 1):
--   circular{n=, height=, gap= | gap_ratio=, tire_radius=}
--       the thesis's circular humps: radius = height, centre at road level;
--       gap_ratio in multiples of S_cr (Eq 4.1) of tire_radius
--   arc{n=, height=, length=, gap=}      a circular arc of that height and chord
--   haversine{n=, height=, length=, gap=} z = h (1 - cos(2 pi x/L))/2
--   sine{n=, height=, length=, gap=}     z = h sin(pi x/L), a half sine
--   flattop{n=, height=, ramp=, top=, gap=}  ramps and a plateau (a speed table)
--   bars{n=, height=, width=, gap=}      rectangular bars (rumble strips)
--   measured{file=, interp="linear"|"cubic", scale=1}  a CSV of (distance, height)
--   iso8608{class="A".."H", length=, seed=1, waviness=2, ...}  a random road of
--       an ISO 8608 class on two correlated tracks (src/roughness.c)
--   cushion{n=, height=, width=, length=, ramp=, offset=, lane=, gap=}
--       speed cushions: narrow flat-topped humps, width wide, centred
--       offset m left of the vehicle's centreline; a vehicle whose track is
--       wider than the cushion straddles it
-- Composition:
--   sequence{a, b, ..., gap = 5}         one after the other
--   tracks{left = a, right = b, left_offset = 0, right_offset = 0}
--   flat()                               no obstacle (for one side only)
-- An obstacle alone lies under both tracks.
--
-- Wheel input models (build()):
--   thesis    Appendix C's contact-point profile (circular humps only)
--   point     the surface under the contact point
--   envelope  the centre path of a rigid tyre of radius R, minus R: a
--             concentric arc (closed form) for circular and arc humps,
--             the exact numerical dilation (gen: src/envelope.c) otherwise
--   tandem    the effective road of an enveloping tyre: the tandem of
--             elliptical cams (Schmeitz 2004; src/tandem.c), its effective
--             height as the input and its effective slope beside it
--   footprint the surface averaged over the tyre's contact length
-- (tandem and footprint take the tyre of hd.tyre: opts.tyre)
-- Time origin: t = 0 when the wheel input of the front axle first leaves
-- zero (for the thesis input and circular humps that is when a real tyre
-- first touches the first hump, so thesis and envelope inputs align).

local sim = require "hd.sim"
local sandbox = require "gen.sandbox"
local status = require "hd.status"

local M = {}

local LINE, ARC, SINE, CUBIC = sim.PIECE.LINE, sim.PIECE.ARC, sim.PIECE.SINE, sim.PIECE.CUBIC

local Road = {}
Road.__index = Road

local die = status.die

local function num(t, k, what, opts)
  opts = opts or {}
  local v = t[k]
  if v == nil and opts.default ~= nil then return opts.default end
  if type(v) ~= "number" or v ~= v or v == math.huge or v == -math.huge then
    die("%s: %s must be a number", what, k)
  end
  if opts.positive and not (v > 0) then die("%s: %s must be positive, got %g", what, k, v) end
  if opts.nonneg and v < 0 then die("%s: %s must not be negative, got %g", what, k, v) end
  return v
end

local function check_fields(t, allowed, what)
  if type(t) ~= "table" then die("%s takes a table of fields", what) end
  status.check_fields(t, allowed, what)
end

local function set(...)
  local s = {}
  for _, k in ipairs({ ... }) do s[k] = true end
  return s
end

-- The most obstacles one road word makes.
M.MAX_OBSTACLES = 100000

local function count(t, what)
  local n = t.n or 1
  if type(n) ~= "number" or n ~= math.floor(n) or n < 1 or n > M.MAX_OBSTACLES then
    die("%s: n must be a whole number of obstacles from 1 to %d, got %s", what, M.MAX_OBSTACLES, tostring(n))
  end
  return math.tointeger(n)
end

-- Critical spacing S_cr (thesis Eq 4.1) for hump radius r and tyre radius R.
function M.critical_spacing(r, R) return sim.critical_spacing(r, R) end

-- A track surface: pieces in x, plus the humps (for the closed-form
-- envelope) and the thesis description when it is one circular train.
local function track(pieces, length, humps, thesis)
  return { pieces = pieces, length = length, humps = humps, thesis = thesis }
end

-- A road with the same track on both sides.
local function both(tr, extra)
  local r = setmetatable({ left = tr, right = tr }, Road)
  for k, v in pairs(extra or {}) do r[k] = v end
  return r
end

local function flat_piece(x0, x1) return { x0, x1, LINE, 0, 0, 0, 0 } end

-- n obstacles of width w, gap S, each from its pieces at a start x.
local function train(n, w, S, one)
  local pieces, humps = {}, {}
  local x = 0
  for k = 1, n do
    if k > 1 and S > 0 then
      pieces[#pieces + 1] = flat_piece(x, x + S)
      x = x + S
    end
    local ps, hump = one(x)
    for _, p in ipairs(ps) do pieces[#pieces + 1] = p end
    if hump then humps[#humps + 1] = hump end
    x = x + w
  end
  return pieces, x, humps
end

local vocabulary = {}

-- The tracks of circular{} trains made so far, by their numbers (a study
-- asks for the same few trains for thousands of cases; tracks are never
-- changed after, as iso8608{}'s): at most 4096, then afresh.
local circular_tracks, n_circular_tracks = {}, 0
local CIRCULAR_FIELDS = set("n", "height", "gap", "gap_ratio", "tire_radius")

function vocabulary.circular(t)
  local what = "circular{}"
  check_fields(t, CIRCULAR_FIELDS, what)
  local n = count(t, what)
  local r = num(t, "height", what, { positive = true })
  local R = t.tire_radius ~= nil and num(t, "tire_radius", what, { positive = true }) or nil
  if t.gap ~= nil and t.gap_ratio ~= nil then die("circular{}: give gap or gap_ratio, not both") end
  local S
  if t.gap_ratio ~= nil then
    if not R then die("circular{}: gap_ratio (multiples of S_cr) needs tire_radius") end
    local q = num(t, "gap_ratio", what, { nonneg = true })
    S = q * M.critical_spacing(r, R)
  elseif t.gap ~= nil then
    S = num(t, "gap", what, { nonneg = true })
  else
    if n > 1 then die("circular{}: a train of humps needs gap (m) or gap_ratio (multiples of S_cr)") end
    S = 0
  end
  -- (by their bits and their subtypes: the track's description keeps them)
  local key = string.pack("<jddd", n, r, S, R or -1) .. math.type(r) .. math.type(S) .. (R and math.type(R) or "")
  local tr = circular_tracks[key]
  if not tr then
    local pieces, len, humps = train(n, 2 * r, S, function(x)
      return { { x, x + 2 * r, ARC, x + r, 0, r, 1 } }, { c = x + r, rho = r, zc = 0 }
    end)
    local desc = { n = n, height = r, gap = S, tire_radius = R }
    if R then desc.S_cr = M.critical_spacing(r, R); desc.gap_ratio = S / desc.S_cr end
    tr = track(pieces, len, humps, desc)
    if n_circular_tracks >= 4096 then circular_tracks, n_circular_tracks = {}, 0 end
    circular_tracks[key], n_circular_tracks = tr, n_circular_tracks + 1
  end
  local desc = tr.thesis
  return both(tr, { kind = "circular", tire_radius = R, n = n, height = r, gap = S,
    S_cr = desc.S_cr, gap_ratio = desc.gap_ratio })
end

function vocabulary.arc(t)
  local what = "arc{}"
  check_fields(t, set("n", "height", "length", "gap"), what)
  local n = count(t, what)
  local h = num(t, "height", what, { positive = true })
  local L = num(t, "length", what, { positive = true })
  if h > L / 2 then die("arc{}: height %g exceeds half the length %g (use circular{} for a half circle)", h, L / 2) end
  local S = num(t, "gap", what, { nonneg = true, default = 1.0 })
  local rho = (L * L / 4 + h * h) / (2 * h)
  local pieces, len, humps = train(n, L, S, function(x)
    return { { x, x + L, ARC, x + L / 2, h - rho, rho, 1 } }, { c = x + L / 2, rho = rho, zc = h - rho }
  end)
  return both(track(pieces, len, humps), { kind = "arc", arc_radius = rho })
end

local function sine_like(t, what, haver)
  check_fields(t, set("n", "height", "length", "gap"), what)
  local n = count(t, what)
  local h = num(t, "height", what, { positive = true })
  local L = num(t, "length", what, { positive = true })
  local S = num(t, "gap", what, { nonneg = true, default = 1.0 })
  local pieces, len = train(n, L, S, function(x)
    if haver then return { { x, x + L, SINE, h / 2, 2 * math.pi / L, h / 2, -math.pi / 2 } } end
    return { { x, x + L, SINE, h, math.pi / L, 0, 0 } }
  end)
  return both(track(pieces, len))
end

function vocabulary.haversine(t) return sine_like(t, "haversine{}", true) end
function vocabulary.sine(t) return sine_like(t, "sine{}", false) end

function vocabulary.flattop(t)
  local what = "flattop{}"
  check_fields(t, set("n", "height", "ramp", "top", "gap"), what)
  local n = count(t, what)
  local h = num(t, "height", what, { positive = true })
  local a = num(t, "ramp", what, { positive = true })
  local b = num(t, "top", what, { nonneg = true })
  local S = num(t, "gap", what, { nonneg = true, default = 1.0 })
  local pieces, len = train(n, 2 * a + b, S, function(x)
    local ps = { { x, x + a, LINE, 0, h / a, 0, 0 } }
    if b > 0 then ps[#ps + 1] = { x + a, x + a + b, LINE, h, 0, 0, 0 } end
    ps[#ps + 1] = { x + a + b, x + 2 * a + b, LINE, h, -h / a, 0, 0 }
    return ps
  end)
  return both(track(pieces, len))
end

function vocabulary.bars(t)
  local what = "bars{}"
  check_fields(t, set("n", "height", "width", "gap"), what)
  local n = count(t, what)
  local h = num(t, "height", what, { positive = true })
  local w = num(t, "width", what, { positive = true })
  local S = num(t, "gap", what, { nonneg = true, default = 0.1 })
  local pieces, len = train(n, w, S, function(x) return { { x, x + w, LINE, h, 0, 0, 0 } } end)
  return both(track(pieces, len))
end

function vocabulary.flat()
  return both(track({}, 0))
end

-- Fritsch-Carlson monotone slopes for a cubic through (x, z).
local function monotone_slopes(x, z)
  local n = #x
  local d, m = {}, {}
  for i = 1, n - 1 do d[i] = (z[i + 1] - z[i]) / (x[i + 1] - x[i]) end
  m[1], m[n] = d[1], d[n - 1]
  for i = 2, n - 1 do
    if d[i - 1] * d[i] <= 0 then m[i] = 0 else m[i] = (d[i - 1] + d[i]) / 2 end
  end
  for i = 1, n - 1 do
    if d[i] == 0 then m[i], m[i + 1] = 0, 0
    else
      local a, b = m[i] / d[i], m[i + 1] / d[i]
      local s = a * a + b * b
      if s > 9 then
        local tau = 3 / math.sqrt(s)
        m[i], m[i + 1] = tau * a * d[i], tau * b * d[i]
      end
    end
  end
  return m
end

-- measured{file=, interp=, scale=}: reads the one named file (the only file
-- a road expression may read), a CSV of distance (m), height (m); a header
-- line is allowed.
local function measured(read_file)
  return function(t)
    local what = "measured{}"
    check_fields(t, set("file", "interp", "scale"), what)
    if type(t.file) ~= "string" then die("measured{}: file must be the path of a CSV of distance, height") end
    local interp = t.interp or "linear"
    if interp ~= "linear" and interp ~= "cubic" then die("measured{}: interp must be 'linear' or 'cubic'") end
    local scale = num(t, "scale", what, { positive = true, default = 1.0 })
    local text = read_file(t.file)
    local x, z = {}, {}
    local lineno = 0
    for line in text:gmatch("[^\r\n]+") do
      lineno = lineno + 1
      local a, b = line:match("^%s*([^,;%s]+)%s*[,;%s]%s*([^,;%s]+)")
      local xa, zb = tonumber(a), tonumber(b)
      if xa and zb then
        if #x > 0 and not (xa > x[#x]) then die("%s:%d: distances must increase (%g after %g)", t.file, lineno, xa, x[#x]) end
        if xa ~= xa or zb ~= zb or math.abs(xa) == math.huge or math.abs(zb) == math.huge then
          die("%s:%d: not a finite number", t.file, lineno)
        end
        x[#x + 1], z[#z + 1] = xa, zb * scale
      elseif not (lineno == 1 and line:match("%a")) and line:match("%S") then
        die("%s:%d: expected 'distance, height', got '%s'", t.file, lineno, line)
      end
    end
    if #x < 2 then die("%s: a measured profile needs at least two points", t.file) end
    local x0 = x[1]
    local pieces = {}
    local m = interp == "cubic" and monotone_slopes(x, z) or nil
    for i = 1, #x - 1 do
      local a, b = x[i] - x0, x[i + 1] - x0
      if m then pieces[i] = { a, b, CUBIC, z[i], m[i], z[i + 1], m[i + 1] }
      else pieces[i] = { a, b, LINE, z[i], (z[i + 1] - z[i]) / (b - a), 0, 0 } end
    end
    return both(track(pieces, x[#x] - x0))
  end
end

-- iso8608{class = "A".."H" | gd0 =, length =, seed = 1, waviness = 2,
-- band = {lo, hi} (cycles/m; default ISO 8608's 0.011 (or 1/length) to
-- 2.83), dx = (node spacing; default 1/(8 hi)), track = 1.5 (m between the
-- two wheel paths the coherence is for), coherence = "isotropic" |
-- "independent" | "identical", from = 0, to = length}: the profile of
-- include/humpdyn/roughness.h on [from, to] of a realisation of the given
-- length, as cubic Hermite pieces through exact heights and slopes at the
-- nodes, less the straight line through its end values so that it starts
-- and ends at road level (a humped road and the same road without its
-- humps: sequence{iso8608{..., to = a}, humps, iso8608{..., from = a}}).
local roughness_cache, roughness_order = {}, {}

local function roughness_nodes(spec)
  local key = string.format("%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%.17g|%s|%d", spec.gd0, spec.waviness, spec.length,
    spec.n_lo, spec.n_hi, spec.dx, spec.track, spec.coherence, spec.seed)
  local r = roughness_cache[key]
  if r then return r end
  r = require("hd.roughness").generate(spec)
  roughness_cache[key] = r
  roughness_order[#roughness_order + 1] = key
  if #roughness_order > 8 then roughness_cache[table.remove(roughness_order, 1)] = nil end
  return r
end

-- Value and slope of the cubic Hermite cell (z0, d0) - (z1, d1) of width h
-- at t in [0, 1].
local function hermite(z0, d0, z1, d1, h, t)
  local t2, t3 = t * t, t * t * t
  local z = (2 * t3 - 3 * t2 + 1) * z0 + (t3 - 2 * t2 + t) * h * d0 + (-2 * t3 + 3 * t2) * z1 + (t3 - t2) * h * d1
  local dz = ((6 * t2 - 6 * t) * z0 + (3 * t2 - 4 * t + 1) * h * d0 + (-6 * t2 + 6 * t) * z1 + (3 * t2 - 2 * t) * h * d1) / h
  return z, dz
end

-- The pieces of one track's nodes on [a, b], shifted to start at 0 and
-- less the line through the end values.
local function roughness_track(nodes, n, L, a, b)
  local h = L / n
  local pts = {}
  local function at(x)
    local j = math.min(n - 1, math.floor(x / h))
    local z, dz = hermite(nodes.z[j + 1], nodes.dz[j + 1], nodes.z[j + 2], nodes.dz[j + 2], h, (x - j * h) / h)
    return z, dz
  end
  local za, da = at(a)
  pts[1] = { 0, za, da }
  local j0 = math.floor(a / h) + 1
  for j = j0, n do
    local x = j * h
    if x >= b - 1e-9 * h then break end
    if x > a + 1e-9 * h then pts[#pts + 1] = { x - a, nodes.z[j + 1], nodes.dz[j + 1] } end
  end
  local zb, db = at(b)
  pts[#pts + 1] = { b - a, zb, db }
  local tilt = (zb - za) / (b - a)
  local pieces = {}
  for i = 1, #pts - 1 do
    local p, q = pts[i], pts[i + 1]
    pieces[i] = { p[1], q[1], CUBIC, p[2] - za - tilt * p[1], p[3] - tilt, q[2] - za - tilt * q[1], q[3] - tilt }
  end
  return pieces
end

function vocabulary.iso8608(t)
  local what = "iso8608{}"
  check_fields(t, set("class", "gd0", "length", "seed", "waviness", "band", "dx", "track", "coherence", "from", "to"), what)
  local rough = require "hd.roughness"
  local gd0
  if t.class ~= nil and t.gd0 ~= nil then die("iso8608{}: give class or gd0, not both") end
  if t.class ~= nil then
    gd0 = type(t.class) == "string" and rough.class_gd0(t.class) or nil
    if not gd0 then die("iso8608{}: unknown ISO 8608 class '%s' (A, B, C, D, E, F, G or H)", tostring(t.class)) end
  elseif t.gd0 ~= nil then
    gd0 = num(t, "gd0", what, { positive = true })
  else
    die("iso8608{}: class = \"A\"..\"H\" (or gd0 = G_d(0.1 cycles/m) in m^3) is required")
  end
  local L = num(t, "length", what, { positive = true })
  local seed = t.seed == nil and 1 or t.seed
  if math.type(seed) ~= "integer" and not (type(seed) == "number" and seed == math.floor(seed)) or seed < 0 or seed > 4294967295 then
    die("iso8608{}: seed must be a whole number from 0 to 4294967295, got %s", tostring(seed))
  end
  local w = num(t, "waviness", what, { positive = true, default = 2.0 })
  local band = t.band or { math.max(0.011, 1 / L), 2.83 }
  if type(band) ~= "table" or type(band[1]) ~= "number" or type(band[2]) ~= "number" or not (band[1] > 0) or not (band[2] > band[1]) then
    die("iso8608{}: band must be {lo, hi} in cycles/m with 0 < lo < hi")
  end
  local dx = num(t, "dx", what, { positive = true, default = 1 / (8 * band[2]) })
  local B = num(t, "track", what, { nonneg = true, default = 1.5 })
  local coh = t.coherence or "isotropic"
  if coh ~= "isotropic" and coh ~= "independent" and coh ~= "identical" then
    die("iso8608{}: coherence must be 'isotropic', 'independent' or 'identical', got '%s'", tostring(coh))
  end
  local a = num(t, "from", what, { nonneg = true, default = 0 })
  local b = num(t, "to", what, { positive = true, default = L })
  if not (a < b) or b > L then die("iso8608{}: from (%g) and to (%g) must satisfy 0 <= from < to <= length (%g)", a, b, L) end
  local ok, nodes = pcall(roughness_nodes, { gd0 = gd0, waviness = w, length = L, n_lo = band[1], n_hi = band[2], dx = dx,
    track = B, coherence = coh, seed = math.tointeger(seed) })
  if not ok then die("iso8608{}: %s", tostring(nodes)) end
  -- the tracks of a part are built once (tracks are never changed after)
  local pkey = string.format("%.17g|%.17g", a, b)
  nodes.parts = nodes.parts or {}
  local part = nodes.parts[pkey]
  if not part then
    part = { right = track(roughness_track(nodes.right, nodes.n, L, a, b), b - a),
             left = track(roughness_track(nodes.left, nodes.n, L, a, b), b - a) }
    nodes.parts[pkey] = part
  end
  return setmetatable({ left = part.left, right = part.right, two_tracks = true, kind = "iso8608" }, Road)
end

local function shift_pieces(pieces, d)
  local out = {}
  for i, p in ipairs(pieces) do
    local q = { p[1] + d, p[2] + d, p[3], p[4], p[5], p[6], p[7] }
    if p[3] == ARC then q[4] = p[4] + d end
    out[i] = q
  end
  return out
end

local function shift_track(tr, d)
  if d == 0 then return tr end
  local humps
  if tr.humps then
    humps = {}
    for i, h in ipairs(tr.humps) do humps[i] = { c = h.c + d, rho = h.rho, zc = h.zc } end
  end
  local thesis = tr.thesis and setmetatable({ offset = (tr.thesis.offset or 0) + d }, { __index = tr.thesis })
  return track(shift_pieces(tr.pieces, d), tr.length + d, humps, thesis)
end

-- Concatenate tracks along x with gaps between them.
local function concat_tracks(list, gaps)
  local pieces, humps = {}, {}
  local x = 0
  local closed = true
  for i, tr in ipairs(list) do
    if i > 1 then
      local g = gaps[i - 1]
      if g > 0 then pieces[#pieces + 1] = flat_piece(x, x + g) end
      x = x + g
    end
    local s = shift_track(tr, x)
    if #s.pieces > 0 and #pieces > 0 and pieces[#pieces][2] < s.pieces[1][1] then
      pieces[#pieces + 1] = flat_piece(pieces[#pieces][2], s.pieces[1][1])
    end
    for _, p in ipairs(s.pieces) do pieces[#pieces + 1] = p end
    if s.humps then for _, h in ipairs(s.humps) do humps[#humps + 1] = h end
    elseif #s.pieces > 0 then closed = false end
    x = x + tr.length
  end
  return track(pieces, x, closed and humps or nil, #list == 1 and list[1].thesis or nil)
end

-- Lateral bands.  A road whose height varies across the lane has
-- lanes = {cuts = {y1 < y2 < ...}, tracks = {t0, t1, ...}}: band i covers
-- [cuts[i-1], cuts[i]) (from -inf, to +inf) and has track tracks[i].  Any
-- other road is the two bands of its tracks: right below y = 0, left from it.
local function lanes_of(r)
  return r.lanes or { cuts = { 0 }, tracks = { r.right, r.left } }
end

-- The band holding y (just below y with below = true: y = -0 is right).
local function band_index(lanes, y, below)
  local i = 1
  for k, c in ipairs(lanes.cuts) do
    if (below and y > c) or (not below and y >= c) then i = k + 1 end
  end
  return i
end

local function track_at(r, y)
  local l = lanes_of(r)
  return l.tracks[band_index(l, y)]
end

-- Bands for sorted cuts, each band's track made by fn(a y inside it).
local function lanes_from_cuts(cuts, fn)
  local dedup = {}
  for _, c in ipairs(cuts) do
    if #dedup == 0 or c > dedup[#dedup] then dedup[#dedup + 1] = c end
  end
  local tracks = {}
  for i = 1, #dedup + 1 do
    local y
    if i == 1 then y = dedup[1] - 1
    elseif i == #dedup + 1 then y = dedup[#dedup] + 1
    else y = 0.5 * (dedup[i - 1] + dedup[i]) end
    tracks[i] = fn(y)
  end
  return { cuts = dedup, tracks = tracks }
end

-- The bands of roads laid one after another: every cut of any of them.
local function combine_lanes(roads, fn)
  local cuts = {}
  for _, r in ipairs(roads) do
    for _, c in ipairs(lanes_of(r).cuts) do cuts[#cuts + 1] = c end
  end
  table.sort(cuts)
  return lanes_from_cuts(cuts, fn)
end

function vocabulary.sequence(t)
  if type(t) ~= "table" or #t == 0 then die("sequence{a, b, ...} takes a list of roads") end
  for k in pairs(t) do
    if type(k) ~= "number" and k ~= "gap" then die("sequence{}: unknown field '%s' (the list, and gap)", tostring(k)) end
  end
  local gaps = {}
  for i = 1, #t - 1 do
    local g = t.gap
    if type(g) == "table" then g = g[i] end
    g = g or 0
    if type(g) ~= "number" or g < 0 then die("sequence{}: gap %d must be a non-negative number", i) end
    gaps[i] = g
  end
  local left, right = {}, {}
  local two, lateral = nil, false
  for i, r in ipairs(t) do
    if getmetatable(r) ~= Road then die("sequence{}: item %d is not a road", i) end
    left[i], right[i] = r.left, r.right
    two = two or r.two_tracks
    lateral = lateral or r.lanes ~= nil
  end
  local out = setmetatable({ left = concat_tracks(left, gaps), right = concat_tracks(right, gaps),
                             tire_radius = t[1].tire_radius, two_tracks = two }, Road)
  if lateral then
    -- every lateral band of every item, each band the items' tracks there in turn
    out.lanes = combine_lanes(t, function(y)
      local list = {}
      for i, r in ipairs(t) do list[i] = track_at(r, y) end
      return concat_tracks(list, gaps)
    end)
    out.left, out.right = out.lanes.tracks[band_index(out.lanes, 0)], out.lanes.tracks[band_index(out.lanes, -0.0, true)]
  end
  return out
end

function vocabulary.tracks(t)
  check_fields(t, set("left", "right", "left_offset", "right_offset"), "tracks{}")
  local l, r = t.left or vocabulary.flat(), t.right or vocabulary.flat()
  if getmetatable(l) ~= Road or getmetatable(r) ~= Road then die("tracks{}: left and right must be roads") end
  local lo = num(t, "left_offset", "tracks{}", { default = 0 })
  local ro = num(t, "right_offset", "tracks{}", { default = 0 })
  local out = setmetatable({ left = shift_track(l.left, lo), right = shift_track(r.right, ro),
                             tire_radius = l.tire_radius or r.tire_radius, two_tracks = true }, Road)
  if l.lanes or r.lanes then
    -- y >= 0 from the left road's bands, y < 0 from the right road's
    local cuts = { 0 }
    for _, c in ipairs(lanes_of(r).cuts) do if c < 0 then cuts[#cuts + 1] = c end end
    for _, c in ipairs(lanes_of(l).cuts) do if c > 0 then cuts[#cuts + 1] = c end end
    table.sort(cuts)
    out.lanes = lanes_from_cuts(cuts, function(y)
      if y < 0 then return shift_track(track_at(r, y), ro) end
      return shift_track(track_at(l, y), lo)
    end)
    out.left, out.right = out.lanes.tracks[band_index(out.lanes, 0)], out.lanes.tracks[band_index(out.lanes, -0.0, true)]
  end
  return out
end

-- cushion{n =, height =, width =, length =, ramp = 8 height, offset = 0,
-- lane = 3.5, gap = 1}: n speed cushions one after the other (gap edge to
-- edge along the road), each `length` long (its ramps included) with on
-- and off ramps `ramp` long (1:8 by default) and a flat top between, and
-- `width` wide across the road with vertical sides, its middle `offset` m
-- left of the vehicle's centreline (y = 0 of the model; negative: right).
-- The lane is `lane` wide, centred on the vehicle's path; a cushion must
-- lie within it.  A wheel reads the cushion's profile where it is on the
-- cushion and the flat road where it is not (a tyre of width w, cases{}'s
-- tire_width, reads the mean over its tread: the fraction of the tread on
-- the cushion).
function vocabulary.cushion(t)
  local what = "cushion{}"
  check_fields(t, set("n", "height", "width", "length", "ramp", "offset", "lane", "gap"), what)
  local n = count(t, what)
  local h = num(t, "height", what, { positive = true })
  local w = num(t, "width", what, { positive = true })
  local L = num(t, "length", what, { positive = true })
  local a = num(t, "ramp", what, { positive = true, default = 8 * h })
  local off = num(t, "offset", what, { default = 0 })
  local lane = num(t, "lane", what, { positive = true, default = 3.5 })
  local S = num(t, "gap", what, { nonneg = true, default = 1.0 })
  if 2 * a > L then
    die("cushion{}: its ramps (2 x %g m%s) are longer than the cushion (%g m): give a longer length or a shorter ramp",
      a, t.ramp == nil and ", 1:8 by default" or "", L)
  end
  if w >= lane then die("cushion{}: a cushion %g m wide is as wide as the lane (%g m) or wider: that is a hump, or a wider lane", w, lane) end
  if math.abs(off) + w / 2 > lane / 2 + 1e-12 then
    die("cushion{}: the cushion (%g m wide at offset %g m) reaches beyond the lane (%g m wide, centred on the vehicle)", w, off, lane)
  end
  local b = L - 2 * a
  local pieces = train(n, L, S, function(x)
    local ps = { { x, x + a, LINE, 0, h / a, 0, 0 } }
    if b > 0 then ps[#ps + 1] = { x + a, x + a + b, LINE, h, 0, 0, 0 } end
    ps[#ps + 1] = { x + a + b, x + L, LINE, h, -h / a, 0, 0 }
    return ps
  end)
  local on = track(pieces, n * L + (n - 1) * S)
  local flat = track({}, on.length)
  local lanes = { cuts = { off - w / 2, off + w / 2 }, tracks = { flat, on, flat } }
  local r = setmetatable({ lanes = lanes, kind = "cushion", two_tracks = true }, Road)
  r.left, r.right = lanes.tracks[band_index(lanes, 0)], lanes.tracks[band_index(lanes, -0.0, true)]
  return r
end

-- Evaluate a road expression; errors name the expression.  read_file is
-- the one file reader measured{} may use (default: io, restricted to the
-- file named).
M.NEEDS_EXPRESSION = "--road needs an expression, e.g. circular{n=10, height=0.10, gap_ratio=2, tire_radius=0.381}"
function M.parse(expr, opts)
  opts = opts or {}
  if type(expr) ~= "string" or expr == "" then
    die("%s", M.NEEDS_EXPRESSION)
  end
  local vocab = {}
  for k, v in pairs(vocabulary) do vocab[k] = v end
  vocab.measured = measured(opts.read_file or sandbox.read_file)
  local env = sandbox.env(vocab)
  local ok, v = pcall(sandbox.run, "return " .. expr, "=--road", env, M.BUDGET or sandbox.DEFAULT_BUDGET)
  if not ok then
    if status.is_interrupt(v) then error(v, 0) end
    local msg = status.message_of(v)
    error("--road " .. expr .. ": " .. msg:gsub("^%-%-road:%d+: ", ""), 0)
  end
  if getmetatable(v) ~= Road then die("--road %s: not a road (use circular{...}, arc{...}, ...)", expr) end
  return v
end

M.INPUTS = { "thesis", "point", "envelope", "tandem", "footprint" }

-- The inputs that need an enveloping tyre's parameters (hd.tyre).
M.ENVELOPING = { tandem = true, footprint = true }

-- The enveloping inputs' profiles are within this of the exact functions
-- (m, and the slope's in m/m): 0.1 um moves the thesis case's VDV by 2e-8
-- of itself against 1e-9 m, at a third of the pieces (each a breakpoint
-- the integrator restarts at).
M.ENVELOPING_TOL = 1e-7

-- measured{} with a given file reader (a study's: files next to it).
M.measured = measured

-- A note when the thesis input is used outside Appendix C's range.
function M.note(desc, input)
  if input ~= "thesis" then return nil end
  for _, side in ipairs({ "left", "right" }) do
    local d = desc[side].thesis
    if d and d.n > 1 and d.gap < d.S_cr then
      return string.format("gap %.4g m is below S_cr = %.4g m: Appendix C covers S >= S_cr only; the thesis " ..
        "input is extended with Appendix A's contact angle theta_2 at the inner edges and no flats " ..
        "(docs/thesis-notes.md)", d.gap, d.S_cr)
    end
  end
  return nil
end

-- A note when a tyre radius given for the case (--tire-radius R, or a
-- study's tire_radius) is not the one the road carries, or is not used:
-- the envelope input takes the case's radius over the road's own (the
-- road's spacing, a gap_ratio of S_cr, was already fixed with its own);
-- the thesis input always uses the road's; a point contact has none.
function M.radius_note(desc, input, R, what)
  if R == nil then return nil end
  what = what or "--tire-radius"
  local own = desc.tire_radius
  if input == "point" then
    return string.format("%s %g m is not used: --input point has no tyre radius", what, R)
  elseif input == "thesis" then
    if own and own ~= R then
      return string.format("%s %g m is not used: the thesis input (Appendix C) takes the road's own tire_radius = %g m",
        what, R, own)
    end
  elseif own and own ~= R then
    return string.format("%s %g m overrides the road's own tire_radius = %g m for the envelope input " ..
      "(the road's spacing, e.g. a gap_ratio of S_cr, was set with %g m)", what, R, own, own)
  end
  return nil
end

-- The closed-form envelope of a train of circular arcs (hump list) on a
-- flat road: a concentric arc of radius rho + R over each hump, the flat
-- road between, and the crossing of neighbouring arcs where the tyre rests
-- on two humps at once.
local function arc_envelope(humps, R)
  local function E(h, s)
    local q = (h.rho + R) ^ 2 - (s - h.c) ^ 2
    if q < 0 then return -math.huge end
    return h.zc - R + math.sqrt(q)
  end
  local spans = {}
  for i, h in ipairs(humps) do
    local w = math.sqrt((h.rho + R) ^ 2 - (R - h.zc) ^ 2)
    spans[i] = { lo = h.c - w, hi = h.c + w }
  end
  for i = 1, #humps - 1 do
    local a, b = humps[i], humps[i + 1]
    if spans[i].hi > spans[i + 1].lo then
      -- the two arcs cross above the road: bisection for E_a = E_b
      local lo, hi = a.c, b.c
      for _ = 1, 200 do
        local mid = 0.5 * (lo + hi)
        if E(a, mid) > E(b, mid) then lo = mid else hi = mid end
        if hi - lo < 1e-15 * (1 + math.abs(lo)) then break end
      end
      spans[i].hi, spans[i + 1].lo = 0.5 * (lo + hi), 0.5 * (lo + hi)
    end
  end
  local pieces = {}
  for i, h in ipairs(humps) do
    if i > 1 and spans[i - 1].hi < spans[i].lo then pieces[#pieces + 1] = flat_piece(spans[i - 1].hi, spans[i].lo) end
    pieces[#pieces + 1] = { spans[i].lo, spans[i].hi, ARC, h.c, h.zc - R, h.rho + R, 1 }
  end
  return pieces
end

-- The description of a track's wheel input for sim.road (nil: none),
-- which builds its profile in C: Appendix C's input moved to where a real
-- tyre first touches the first hump, the surface itself, or the tyre's
-- envelope (in closed form for circular arcs, else the numerical dilation).
local function input_track(tr, input, R, tyre)
  if #tr.pieces == 0 then return nil end
  if input == "thesis" then
    local d = tr.thesis
    if not d then die("--input thesis is defined for a train of circular{} humps only (Appendix C)") end
    if not d.tire_radius then die("--input thesis needs the tyre radius: circular{..., tire_radius=R}") end
    local th = math.asin(d.tire_radius / (d.tire_radius + d.height))
    local onset = (d.offset or 0) + d.height - (d.tire_radius + d.height) * math.cos(th)
    return { thesis = { n = d.n, r = d.height, R = d.tire_radius, S = d.gap }, shift = onset }
  elseif input == "point" then
    return { pieces = tr.pieces }
  elseif input == "envelope" then
    if not R then die("--input envelope needs the tyre radius (--tire-radius R, or circular{tire_radius=R})") end
    if tr.humps then return { pieces = arc_envelope(tr.humps, R) } end
    return { envelope = { pieces = tr.pieces, R = R, tol = 1e-9 } }
  elseif input == "tandem" or input == "footprint" then
    if not tyre then die("--input %s needs the tyre's parameters (hd.tyre)", input) end
    if input == "footprint" then return { footprint = { pieces = tr.pieces, L = tyre.contact_length, tol = M.ENVELOPING_TOL } } end
    return { tandem = { a = tyre.a_e, b = tyre.b_e, c = tyre.c_e, ls = tyre.l_s, n = tyre.cams, pieces = tr.pieces,
                        tol = M.ENVELOPING_TOL } }
  end
  die("--input must be %s, got '%s'", table.concat(M.INPUTS, ", "), tostring(input))
end

-- Value and slope of a piece at s (src/road.c's formulas).
local function piece_eval(p, s)
  local k, c0, c1, c2, c3 = p[3], p[4], p[5], p[6], p[7]
  if k == LINE then return c0 + c1 * (s - p[1]), c1
  elseif k == ARC then
    local x = s - c0
    local q = c2 * c2 - x * x
    local r = q > 0 and math.sqrt(q) or 0
    if r > 0 then return c1 + c3 * r, -c3 * x / r end
    return c1, (x > 0 and -c3 or c3) * math.huge
  elseif k == SINE then
    local a = c1 * (s - p[1]) + c3
    return c0 * math.sin(a) + c2, c0 * c1 * math.cos(a)
  end
  return hermite(c0, c1, c2, c3, p[2] - p[1], (s - p[1]) / (p[2] - p[1]))
end

-- Piece p on [a, b] inside it, times f: the same function (exactly).
local function restrict(p, a, b, f)
  local k = p[3]
  if k == LINE then return { a, b, LINE, f * (p[4] + p[5] * (a - p[1])), f * p[5], 0, 0 }
  elseif k == ARC then return { a, b, ARC, p[4], f * p[5], p[6], f * p[7] }
  elseif k == SINE then return { a, b, SINE, f * p[4], p[5], f * p[6], p[7] + p[5] * (a - p[1]) }
  end
  local za, da = piece_eval(p, a)
  local zb, db = piece_eval(p, b)
  return { a, b, CUBIC, f * za, f * da, f * zb, f * db }
end

local function is_zero(p) return p[3] == LINE and p[4] == 0 and p[5] == 0 end

local function same_function(p, q)
  for i = 3, 7 do if p[i] ~= q[i] then return false end end
  return true
end

-- The piece of a contiguous list holding s (inside its span), or nil.
local function piece_holding(pieces, s)
  local lo, hi = 1, #pieces
  if hi == 0 or s < pieces[1][1] or s > pieces[hi][2] then return nil end
  while lo < hi do
    local mid = (lo + hi) // 2
    if s <= pieces[mid][2] then hi = mid else lo = mid + 1 end
  end
  return pieces[lo]
end

-- sum_k w_k z_k(s) on [a, b] as cubic Hermite pieces through its exact
-- values and slopes, split until within 1e-9 m at three inner points.
local function approximate_sum(parts, a, b, out)
  local function f(s)
    local z, dz = 0, 0
    for _, q in ipairs(parts) do
      local v, d = piece_eval(q[1], s)
      z, dz = z + q[2] * v, dz + q[2] * d
    end
    return z, dz
  end
  local function cell(x0, x1, depth)
    local z0, d0 = f(x0)
    local z1, d1 = f(x1)
    if d0 ~= d0 or d1 ~= d1 or math.abs(d0) == math.huge or math.abs(d1) == math.huge then
      die("a tyre's tread spans two roads of different shape where one has a vertical tangent (x = %g m): " ..
        "give tire_width = 0 or an envelope input", x0)
    end
    local fine = true
    for _, t in ipairs({ 0.25, 0.5, 0.75 }) do
      local want = f(x0 + t * (x1 - x0))
      if math.abs(hermite(z0, d0, z1, d1, x1 - x0, t) - want) > 1e-9 then fine = false end
    end
    if fine or depth >= 30 then out[#out + 1] = { x0, x1, CUBIC, z0, d0, z1, d1 }
    else
      local m = 0.5 * (x0 + x1)
      cell(x0, m, depth + 1)
      cell(m, x1, depth + 1)
    end
  end
  cell(a, b, 0)
end

-- The weighted sum of wheel-input pieces parts = {{pieces, weight}, ...}
-- (the mean height under a tyre's tread over the bands it spans): exact
-- where the pieces allow (one piece, the same function, lines and cubics),
-- else cubic Hermite within 1e-9 m.  Returns the pieces and where they
-- start (math.huge: none).
local function mix_pieces(parts)
  local cuts = {}
  for _, q in ipairs(parts) do
    for _, p in ipairs(q[1]) do cuts[#cuts + 1] = p[1]; cuts[#cuts + 1] = p[2] end
  end
  table.sort(cuts)
  local out = {}
  local prev
  for _, c in ipairs(cuts) do
    if prev ~= nil and c > prev then
      local a, b, m = prev, c, 0.5 * (prev + c)
      local terms, tw = {}, 0
      for _, q in ipairs(parts) do
        local p = piece_holding(q[1], m)
        if p and not is_zero(p) then terms[#terms + 1] = { restrict(p, a, b, 1), q[2] }; tw = tw + q[2] end
      end
      if #terms == 0 then out[#out + 1] = flat_piece(a, b)
      else
        local all_same, linear = true, true
        for _, t in ipairs(terms) do
          if not same_function(t[1], terms[1][1]) then all_same = false end
          if t[1][3] ~= LINE and t[1][3] ~= CUBIC then linear = false end
        end
        if all_same then out[#out + 1] = restrict(terms[1][1], a, b, tw)
        elseif linear then
          local h = { 0, 0, 0, 0 }
          for _, t in ipairs(terms) do
            local za, da = piece_eval(t[1], a)
            local zb, db = piece_eval(t[1], b)
            h[1], h[2], h[3], h[4] = h[1] + t[2] * za, h[2] + t[2] * da, h[3] + t[2] * zb, h[4] + t[2] * db
          end
          out[#out + 1] = { a, b, CUBIC, h[1], h[2], h[3], h[4] }
        else
          approximate_sum(terms, a, b, out)
        end
      end
    end
    prev = c
  end
  while #out > 0 and is_zero(out[#out]) do out[#out] = nil end
  local first = 1
  while first <= #out and is_zero(out[first]) do first = first + 1 end
  if first > 1 then out = table.move(out, first, #out, 1, {}) end
  return out, #out > 0 and out[1][1] or math.huge
end

-- The lateral position y of each road input of a model at parameter values.
function M.input_lateral(model, values)
  local ys = {}
  for j, r in ipairs(model.inputs) do ys[j] = r.y:eval(values) end
  return ys
end

-- Whether the road's height varies across the lane beyond its two
-- tracks (then a case's road is built for its model's inputs).
function M.lateral(desc) return desc.lanes ~= nil end

-- The tread width of each of n inputs from tire_width: nil (0, a line
-- contact), one width for every input, or a list of one per input (a
-- bus's single front tyres and twin rear ones), each a non-negative
-- number of metres.
function M.tread_widths(w, n)
  local list = {}
  if type(w) == "table" then
    if #w ~= n then die("tire_width: a list of %d widths for a model with %d road inputs (give one per input, or one number)", #w, n) end
    for j = 1, n do list[j] = w[j] end
  else
    for j = 1, n do list[j] = w or 0 end
  end
  for j, x in ipairs(list) do
    if type(x) ~= "number" or not (x >= 0) or x == math.huge then
      die("tire_width must be a non-negative number of metres%s, got %s", type(w) == "table" and (" (input " .. j .. ")") or "",
        tostring(x))
    end
  end
  return list
end

-- A road built for each of a model's inputs (lateral positions input_y,
-- tyre widths tire_width: M.tread_widths): each input reads the band under it, or the mean
-- over its tread of the bands the tread spans.  The road's own two tracks
-- (road:eval, the legacy `profile` columns) are the bands at y = +-0, and
-- they take part in the time origin, so a vehicle straddling a centred
-- cushion keeps the origin of one that climbs it.
local function build_for_inputs(desc, input, R, opts)
  local lanes = desc.lanes
  local widths = M.tread_widths(opts.tire_width, #opts.input_y)
  local cache = {}
  -- each band's wheel input built once, in C, where its description puts it
  local function band(i)
    local b = cache[i]
    if not b then
      local d = input_track(lanes.tracks[i], input, R, opts.tyre)
      local pieces, err, slopes, soft = {}, 0, {}, false
      if d then pieces, err, slopes, soft = sim.profile(d) end
      b = { pieces = pieces, err = err, slopes = slopes, soft = soft }
      cache[i] = b
    end
    return b
  end
  local nb = #lanes.cuts + 1
  local inputs, err = {}, 0
  for j, y in ipairs(opts.input_y) do
    local parts = {}
    local w = widths[j]
    if w > 0 then
      local lo, hi = y - w / 2, y + w / 2
      for i = 1, nb do
        local a = i == 1 and -math.huge or lanes.cuts[i - 1]
        local b = i == nb and math.huge or lanes.cuts[i]
        local overlap = math.min(hi, b) - math.max(lo, a)
        if overlap > 0 then parts[#parts + 1] = { band(i), overlap / w } end
      end
    else
      parts[1] = { band(band_index(lanes, y)), 1 }
    end
    -- the height, and an enveloping tyre's effective slope, mixed alike
    -- (soft where every band's profile is: the smooth joins stay smooth)
    local pieces, slopes, soft
    if #parts == 1 then pieces, slopes, soft = parts[1][1].pieces, parts[1][1].slopes, parts[1][1].soft
    else
      local list, slist = {}, {}
      soft = true
      for k, q in ipairs(parts) do
        list[k], slist[k] = { q[1].pieces, q[2] }, { q[1].slopes, q[2] }
        soft = soft and q[1].soft
      end
      pieces = mix_pieces(list)
      slopes = input == "tandem" and mix_pieces(slist) or {}
    end
    for _, q in ipairs(parts) do err = math.max(err, q[1].err) end
    inputs[j] = { pieces = pieces, slope_pieces = slopes, soft = soft }
  end
  local lb, rb = band(band_index(lanes, 0)), band(band_index(lanes, -0.0, true))
  -- C aligns all of them together (the tracks take part in the origin)
  local road, info = sim.road { left = { pieces = lb.pieces, slope_pieces = lb.slopes, soft = lb.soft },
                                right = { pieces = rb.pieces, slope_pieces = rb.slopes, soft = rb.soft }, inputs = inputs }
  info.envelope_error = math.max(info.envelope_error, err, lb.err, rb.err)
  return road, info
end

-- Build the C road for an input model.  opts.tire_radius overrides the
-- road's; opts.tyre is the enveloping tyre (hd.tyre.resolve) of the
-- tandem and footprint inputs; for a road whose height varies across the
-- lane, opts.input_y (the model's inputs' lateral positions,
-- M.input_lateral) and opts.tire_width build it for those inputs.
-- Returns the road (s = 0 where the first wheel input leaves 0) and info
-- {origin (the front wheel's x then), length, envelope_error};
-- opts.background: the road alone, built on a thread of its own (a road
-- across lanes is built here all the same).
function M.build(desc, input, opts)
  opts = opts or {}
  input = input or "thesis"
  local R = opts.tire_radius or desc.tire_radius
  if desc.lanes and opts.input_y then return build_for_inputs(desc, input, R, opts) end
  local left = input_track(desc.left, input, R, opts.tyre)
  -- the same track on both sides: one description, which sim.road builds once
  local right = desc.right == desc.left and left or input_track(desc.right, input, R, opts.tyre)
  -- opts.background: built on a thread of its own, the road only
  -- (sim.road_start: waited for when first used)
  if opts.background then return sim.road_start { left = left, right = right } end
  return sim.road { left = left, right = right }
end

-- The largest height of a road's surface above or below the flat road
-- (for the property file's ELLIPS_MAX_STEP note): of every lateral band.
function M.max_height(desc)
  local worst = 0
  for _, tr in ipairs(desc.lanes and desc.lanes.tracks or { desc.left, desc.right }) do
    worst = math.max(worst, sim.surface_height(tr.pieces))
  end
  return worst
end

-- The road of a model: desc built for the model's inputs at parameter
-- values `values` (for a road varying across the lane, at their lateral
-- positions and opts.tire_width; opts.tire_radius as in M.build), with the
-- model's handle and parameter vector; the model's parameter checks are run
-- once here, so a failure gives the model's own message ("WHAT: parameter
-- check failed: ...").  Returns {road, info, handle, params, wheelbase,
-- model}.
function M.for_model(desc, input, opts, model, values, what)
  local runtime = require "hd.runtime"
  local handle, pv = runtime.generated(model), runtime.param_vector(model, values)
  local build = { tire_radius = opts.tire_radius, tyre = opts.tyre }
  if desc.lanes then
    build.input_y = M.input_lateral(model, values)
    build.tire_width = opts.tire_width or 0
  end
  local croad, info = M.build(desc, input, build)
  local ok, err = pcall(sim.inputs, handle, pv, croad, 1, 0)
  if not ok then
    local k = math.tointeger(tonumber(tostring(err):match("parameter check (%d+) failed")))
    local why = k and (handle:info().check_messages or {})[k]
    die("%s: %s", what, why and ("parameter check failed: " .. why) or (tostring(err):gsub("^[^:]*:%d+: ", "")))
  end
  local lo, hi = math.huge, -math.huge
  for _, r in ipairs(model.inputs) do
    local x = r.x:eval(values)
    lo, hi = math.min(lo, x), math.max(hi, x)
  end
  return { road = croad, info = info, handle = handle, params = pv, model = model,
           wheelbase = hi > lo and hi - lo or 0 }
end

-- Every wheel input of a model (fit: M.for_model) over its road against
-- time, as the simulator computes them: the header {"t_s", "x_m",
-- "<input>_m" (a slope input "<input>"), ...} and n rows over [0, T] s at speed v m/s.
function M.model_profile(fit, v, T, n)
  local header = { "t_s", "x_m" }
  -- (an effective slope is a ratio: no unit)
  for j, r in ipairs(fit.model.inputs) do header[j + 2] = r.name .. (r.kind == "slope" and "" or "_m") end
  local rows = {}
  for k = 0, n - 1 do
    local t = k == n - 1 and T or k * (T / (n - 1))
    local u = sim.inputs(fit.handle, fit.params, fit.road, v, t)
    local row = { t, fit.info.origin + v * t }
    for j = 1, #fit.model.inputs do row[j + 2] = u[j] end
    rows[k + 1] = row
  end
  return header, rows
end

M.vocabulary = vocabulary

return M
