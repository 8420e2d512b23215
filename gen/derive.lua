-- gen/derive.lua: Lagrange's equations from a model description.
--
-- First the constraints are eliminated (gen/constraints.lua): the model's
-- coordinates become the independent ones, and every eliminated coordinate
-- a linear form over them.  Every point's displacement, every element's
-- deflection and every body's translation and rotation is then a linear
-- form over the coordinates q and the road inputs u (gen/kinematics.lua):
-- the deflection of element e is delta_e = J_e q + Ju_e u, with constant
-- J_e, Ju_e.  The energies are
--     T = 1/2 sum_bodies (m v.v + w' I w) + 1/2 sum_masses m v.v
--         + 1/2 sum_lumps m v_P.v_P
--     V = 1/2 sum_springs k delta^2,   D = 1/2 sum_dampers c (d delta/dt)^2
-- and Lagrange's equations  M qddot + C qdot + K q = Bk u + Bc udot  have
--     M = d2T/dqdot2,  C = d2D/dqdot2,  K = d2V/dq2,
--     Bk = -d2V/(dq du),  Bc = -d2D/(dqdot dudot),
-- which, term by term, are sums of outer products of the constant forms:
-- K = sum k J'J, Bk = -sum k J'Ju, M = sum m t't + sum r' I r, ...  They are
-- assembled that way, sparse (a 200-coordinate model costs what its
-- elements cost, not n^2 symbolic derivatives); energies() gives T, V, D
-- themselves (tests take their Hessians as an oracle).  Everything stays
-- symbolic in the parameters; numeric() evaluates it at parameter values.
-- Then it checks what makes a model meaningless, with messages naming the
-- declaration's line.

local E = require "gen.expr"
local K = require "gen.kinematics"
local constraints = require "gen.constraints"

local M = {}

-- Standard gravity (m/s^2), for the static preload of contact laws.
M.GRAVITY = E.num(980665, 100000)

-- Names of the symbols standing for velocities and accelerations.
function M.vel_name(name) return "__v_" .. name end
function M.acc_name(name) return "__a_" .. name end

local function zeros(n, m)
  local A = {}
  for i = 1, n do
    A[i] = {}
    for j = 1, m do A[i][j] = E.ZERO end
  end
  return A
end

-- Parameter values: defaults, then overrides (name -> number).  Unknown
-- names and values that are not finite numbers are errors naming the
-- option (what: "--set" by default, "cases{} set" from a study).
function M.values(model, overrides, what)
  what = what or "--set"
  local v = {}
  for _, p in ipairs(model.params) do v[p.name] = p.default + 0.0 end
  for name, x in pairs(overrides or {}) do
    if not model.param_index[name] then
      local known = {}
      for _, p in ipairs(model.params) do known[#known + 1] = p.name end
      error(string.format("%s %s: model '%s' has no parameter '%s' (it has: %s)",
        what, tostring(name), model.name, tostring(name), table.concat(known, ", ")), 0)
    end
    if type(x) ~= "number" or x ~= x or x == math.huge or x == -math.huge then
      error(string.format("%s %s: the value must be a finite number, got %s", what, name,
        type(x) == "number" and tostring(x) or type(x) == "string" and string.format("%q", x) or "a " .. type(x)), 0)
    end
    v[name] = x
  end
  return v
end

local function fail(line, fmt, ...)
  error(line .. ": " .. string.format(fmt, ...), 0)
end

-- "(m_G = -1)" for an expression in parameters, "(-1)" for a constant.
local function shown(e, v)
  if e:is_const() then return string.format("(%g)", v) end
  return string.format("(%s = %g)", e:tostring(), v)
end

-- The Cholesky factor L (lower, A = L L') of a numeric symmetric matrix,
-- or nil when A is not positive definite.
local function cholesky(A)
  local n = #A
  local L = {}
  for i = 1, n do
    L[i] = {}
    for j = 1, i do
      local s = A[i][j]
      for k = 1, j - 1 do s = s - L[i][k] * L[j][k] end
      if i == j then
        if not (s > 0) then return nil end
        L[i][i] = math.sqrt(s)
      else
        L[i][j] = s / L[j][j]
      end
    end
  end
  return L
end
M.cholesky = cholesky

-- Positive definiteness of a numeric symmetric matrix, by Cholesky.
local function is_positive_definite(A) return cholesky(A) ~= nil end
M.is_positive_definite = is_positive_definite

------------------------------------------------------------------------
-- Forms over the independent coordinates
------------------------------------------------------------------------

-- The form of a motion over the independent coordinates and the inputs.
function M.form(model, motion)
  return K.reduce(K.expand(model, motion), model.dependent)
end

-- The form of coordinate c (an independent one is itself).
local function coord_form(model, c)
  local d = model.dependent[c.name]
  if d then return d end
  local f = K.form()
  K.form_add(f, c.name, E.ONE)
  return f
end
M.coord_form = coord_form

-- Dense coefficient rows of a form: over the coordinates, over the inputs.
local function rows_of(model, f)
  local J, Ju = {}, {}
  for i = 1, #model.coords do J[i] = E.ZERO end
  for j = 1, #model.inputs do Ju[j] = E.ZERO end
  local sparse, usparse = {}, {}
  for _, name in ipairs(K.form_names(f)) do
    local i = model.coord_pos[name]
    if i then J[i] = f.c[name]; sparse[#sparse + 1] = i
    else
      local j = model.input_pos[name]
      Ju[j] = f.c[name]; usparse[#usparse + 1] = j
    end
  end
  table.sort(sparse)
  table.sort(usparse)
  return J, Ju, sparse, usparse
end

-- A form as an expression in the coordinate symbols (or their velocity
-- symbols, vel = true).
function M.form_expr(f, vel)
  local terms = {}
  for _, name in ipairs(K.form_names(f)) do
    terms[#terms + 1] = f.c[name] * E.sym(vel and M.vel_name(name) or name)
  end
  return E.sum(terms)
end

-- The form of a kinematic output (accel, velocity, position).
function M.output_form(model, out)
  return M.form(model, out.motion)
end

------------------------------------------------------------------------
-- Assembly
------------------------------------------------------------------------

-- A += s * a b' for forms a, b (sparse rows) over the coordinates; the
-- entries touched are marked in touched[i][j] (when given).
local function outer(A, s, a, b, pos, touched)
  for _, ni in ipairs(K.form_names(a)) do
    local i = pos[ni]
    if i then
      local si = s * a.c[ni]
      for _, nj in ipairs(K.form_names(b)) do
        local j = pos[nj]
        if j then
          A[i][j] = A[i][j] + si * b.c[nj]
          if touched then touched[i][j] = true end
        end
      end
    end
  end
end

-- The off-diagonal sparsity of a symmetric matrix from the touched
-- entries: pattern[i] = ascending j ~= i with A[i][j] not zero.
local function pattern(A, touched)
  local out = {}
  for i = 1, #A do
    local row = {}
    for j in pairs(touched[i]) do
      if j ~= i and not A[i][j]:is_zero() then row[#row + 1] = j end
    end
    table.sort(row)
    out[i] = row
  end
  return out
end

-- Blocks of coordinates coupled through the off-diagonal pattern of a
-- matrix: a list of ascending index lists, and index -> its block.
function M.blocks(pat)
  local block, blocks = {}, {}
  for i = 1, #pat do
    if not block[i] then
      local b = { i }
      block[i] = b
      local k = 1
      while k <= #b do
        for _, j in ipairs(pat[b[k]]) do
          if not block[j] then
            block[j] = b
            b[#b + 1] = j
          end
        end
        k = k + 1
      end
      table.sort(b)
      blocks[#blocks + 1] = b
    end
  end
  return blocks, block
end

-- The inertia tensor entries of a body: I[a][b] for present rotations.
local function tensor(b)
  local I = { { b.Ixx, b.Ixy and -b.Ixy, b.Ixz and -b.Ixz },
              { b.Ixy and -b.Ixy, b.Iyy, b.Iyz and -b.Iyz },
              { b.Ixz and -b.Ixz, b.Iyz and -b.Iyz, b.Izz } }
  return I
end
M.tensor = tensor

-- The translational and rotational forms of a body: t[a], r[a] (a = 1..3).
local function body_forms(model, b)
  local t, r = {}, {}
  for i, ax in ipairs(K.AXES) do
    local ct, cr = b[K.TRANSLATION[ax]], b[K.ROTATION[ax]]
    t[i] = ct and coord_form(model, ct) or K.form()
    r[i] = cr and coord_form(model, cr) or K.form()
  end
  return t, r
end

-- Every moving mass as { m, forms along x, y, z } (bodies' translations,
-- point masses, lumps), for the kinetic energy and gravity.
local function translating_masses(model)
  local list = {}
  for _, b in ipairs(model.bodies) do
    if b.m then
      local t = body_forms(model, b)
      list[#list + 1] = { m = b.m, f = t }
    end
  end
  for _, ms in ipairs(model.masses) do
    local f = {}
    for i, ax in ipairs(K.AXES) do f[i] = ms.axes[ax] and coord_form(model, ms.axes[ax]) or K.form() end
    list[#list + 1] = { m = ms.m, f = f }
  end
  for _, l in ipairs(model.lumps) do
    local f = {}
    for i, ax in ipairs(K.AXES) do
      f[i] = M.form(model, K.atom_motion({ kind = "point", name = l.point, dir = K.UNIT[ax] }))
    end
    list[#list + 1] = { m = l.m, f = f }
  end
  return list
end

-- Every term of the kinetic energy, T = 1/2 sum coef (a . qdot)(b . qdot),
-- as f(coef, a, b): the translations of every mass, the rotations of
-- every body through its inertia tensor.
local function each_inertia(model, f)
  for _, mv in ipairs(translating_masses(model)) do
    for a = 1, 3 do f(mv.m, mv.f[a], mv.f[a]) end
  end
  for _, b in ipairs(model.bodies) do
    local _, r = body_forms(model, b)
    local I = tensor(b)
    for a = 1, 3 do
      for c = 1, 3 do
        if I[a][c] then f(I[a][c], r[a], r[c]) end
      end
    end
  end
end

-- Derive the equations of motion; returns the model with added fields
-- dependent, q, qd, u, ud (symbols), M, C, K, Bk, Bc, G, and per element
-- form, J (coefficients on coordinates), Ju (on inputs), Jsparse, Jusparse.
function M.derive(model)
  local values = M.values(model)
  model.all_coords = model.all_coords or model.coords
  local dependent, independent, pivots = constraints.eliminate({
    coords = model.all_coords, constraints = model.constraints, points = model.points,
    element_index = model.element_index,
  }, values)
  model.dependent, model.pivots = dependent, pivots
  for _, c in ipairs(model.all_coords) do c.form = dependent[c.name] end
  model.coords = independent
  model.coord_pos, model.input_pos = {}, {}
  for i, c in ipairs(model.coords) do c.index = i; model.coord_pos[c.name] = i end
  for j, r in ipairs(model.inputs) do r.index = j; model.input_pos[r.name] = j end

  local n, m = #model.coords, #model.inputs
  local q, qd, u, ud = {}, {}, {}, {}
  for i, c in ipairs(model.coords) do
    q[i] = E.sym(c.name); qd[i] = E.sym(M.vel_name(c.name))
  end
  for j, r in ipairs(model.inputs) do
    u[j] = E.sym(r.name); ud[j] = E.sym(M.vel_name(r.name))
  end
  model.q, model.qd, model.u, model.ud = q, qd, u, ud
  local pos = model.coord_pos

  -- kinetic energy: translations of every mass, rotations of every body
  local Mm = zeros(n, n)
  local touched = {}
  for i = 1, n do touched[i] = {} end
  each_inertia(model, function(coef, a, b) outer(Mm, coef, a, b, pos, touched) end)
  model.M = Mm
  model.M_pattern = pattern(Mm, touched)

  -- gravity: the generalised forces of the weights, G = -d(V_g)/dq with
  -- V_g = g * sum(m z).  The equations are written about the static
  -- equilibrium K q_s = G, so G enters only where the static preload
  -- matters (contact laws, load outputs).
  model.G = {}
  for i = 1, n do model.G[i] = E.ZERO end
  for _, mv in ipairs(translating_masses(model)) do
    local fz = mv.f[3]
    for _, name in ipairs(K.form_names(fz)) do
      local i = pos[name]
      if i then model.G[i] = model.G[i] - M.GRAVITY * mv.m * fz.c[name] end
    end
  end

  -- elements: the two potentials
  local Kk, Cc, Bk, Bc = zeros(n, n), zeros(n, n), zeros(n, m), zeros(n, m)
  for _, el in ipairs(model.elements) do
    local f = M.form(model, el.motion)
    el.form = f
    el.J, el.Ju, el.Jsparse, el.Jusparse = rows_of(model, f)
    if #el.Jsparse == 0 then
      if #el.Jusparse == 0 then
        fail(el.line, "%s '%s': its deflection is identically zero once the constraints are applied: " ..
          "a constraint holds its ends together; remove the element or the constraint", el.kind, el.name)
      end
      fail(el.line, "%s '%s' acts on no coordinate (once the constraints are applied it joins only road inputs): " ..
        "connect it to a body, mass or point that moves", el.kind, el.name)
    end
    -- the matrices linearise about the static equilibrium, where a
    -- clearance stop is open: an element of stops only adds nothing
    local A, B = el.kind == "spring" and Kk or Cc, el.kind == "spring" and Bk or Bc
    for _, i in ipairs(el.law.base and el.Jsparse or {}) do
      local si = el.coef * el.J[i]
      for _, j in ipairs(el.Jsparse) do A[i][j] = A[i][j] + si * el.J[j] end
      for _, j in ipairs(el.Jusparse) do B[i][j] = B[i][j] - si * el.Ju[j] end
    end
  end
  model.K, model.C, model.Bk, model.Bc = Kk, Cc, Bk, Bc
  M.check(model)
  return model
end

-- The energies T, V, D as expressions in the coordinates, velocities and
-- inputs (an oracle for tests: their Hessians are M, K, C).
function M.energies(model)
  local T, V, D = {}, {}, {}
  each_inertia(model, function(coef, a, b)
    T[#T + 1] = E.num(1, 2) * coef * M.form_expr(a, true) * M.form_expr(b, true)
  end)
  for _, el in ipairs(model.elements) do
    if not el.law.base then
      -- (a clearance stop: open at the equilibrium)
    elseif el.kind == "spring" then
      local d = M.form_expr(el.form, false)
      V[#V + 1] = E.num(1, 2) * el.coef * d * d
    else
      local d = M.form_expr(el.form, true)
      D[#D + 1] = E.num(1, 2) * el.coef * d * d
    end
  end
  return E.sum(T), E.sum(V), E.sum(D)
end

------------------------------------------------------------------------
-- Checks
------------------------------------------------------------------------

local ROTATIONS = { { "roll", "Ixx" }, { "pitch", "Iyy" }, { "yaw", "Izz" } }

-- The inertia tensor of a body restricted to its rotations must be
-- positive definite.
local function check_tensor(b, value)
  local present = {}
  for i, r in ipairs(ROTATIONS) do if b[r[1]] then present[#present + 1] = i end end
  if #present < 2 then return end
  local I = tensor(b)
  local A = {}
  for r, i in ipairs(present) do
    A[r] = {}
    for c, j in ipairs(present) do A[r][c] = I[i][j] and value(I[i][j]) or 0 end
  end
  if not is_positive_definite(A) then
    local parts = {}
    for _, f in ipairs({ "Ixx", "Iyy", "Izz", "Ixy", "Ixz", "Iyz" }) do
      if b[f] then parts[#parts + 1] = string.format("%s = %g", f, value(b[f])) end
    end
    fail(b.line, "body '%s': its inertia tensor is not positive definite at the default parameter values (%s): " ..
      "each product of inertia must satisfy Ixy^2 < Ixx*Iyy (and the whole tensor be positive definite); check their values and signs",
      b.name, table.concat(parts, ", "))
  end
end

-- Checks with messages naming the declaration.
function M.check(model)
  local n = #model.coords
  local values = M.values(model)
  local function value(e) return e:eval(values) end

  local function row_nonzero(A, i)
    if not A[i][i]:is_zero() then return true end
    for j = 1, n do if not A[i][j]:is_zero() then return true end end
    return false
  end
  for i = 1, n do
    -- (M, K and C are sums of squares: a row is zero when its diagonal is)
    local inertia = row_nonzero(model.M, i)
    local acted = row_nonzero(model.K, i) or row_nonzero(model.C, i)
    local c = model.coords[i]
    if not inertia then fail(c.line, "coordinate '%s' has no inertia (no mass or inertia moves with it)", c.name) end
    if not acted then
      fail(c.line, "coordinate '%s' is not connected to anything: no spring or damper acts on it", c.name)
    end
  end
  for _, b in ipairs(model.bodies) do
    for _, f in ipairs({ { "m", "mass" }, { "Ixx", "roll inertia Ixx" }, { "Iyy", "pitch inertia Iyy" }, { "Izz", "yaw inertia Izz" } }) do
      local e = b[f[1]]
      if e and value(e) <= 0 then
        fail(b.line, "body '%s' has a non-positive %s %s", b.name, f[2], shown(e, value(e)))
      end
    end
    check_tensor(b, value)
  end
  for _, ms in ipairs(model.masses) do
    if value(ms.m) <= 0 then fail(ms.line, "mass '%s' is not positive %s", ms.name, shown(ms.m, value(ms.m))) end
  end
  for _, l in ipairs(model.lumps) do
    if value(l.m) <= 0 then fail(l.line, "lump '%s' has a non-positive mass %s", l.name, shown(l.m, value(l.m))) end
  end

  for _, el in ipairs(model.elements) do
    local what = el.kind == "spring" and "stiffness" or (el.kind == "drive" and "scale" or "damping")
    if value(el.coef) < 0 then
      fail(el.line, "%s '%s' has a negative %s %s", el.kind, el.name, what, shown(el.coef, value(el.coef)))
    end
    for _, l in ipairs(el.law.list) do
      if l.kind == "bilinear" and value(l.beta) < 0 then
        fail(el.line, "%s '%s': bilinear beta must not be negative %s", el.kind, el.name, shown(l.beta, value(l.beta)))
      end
      if l.kind == "clearance" then
        if value(l.gap) < 0 then
          fail(el.line, "%s '%s': a clearance gap must not be negative %s (side = \"extension\" makes a rebound stop)",
            el.kind, el.name, shown(l.gap, value(l.gap)))
        end
        if l.coef and value(l.coef) < 0 then
          fail(el.line, "%s '%s': the clearance's %s must not be negative %s", el.kind, el.name, what, shown(l.coef, value(l.coef)))
        end
      end
    end
  end

  -- positive definite block by block (the blocks the mass matrix couples)
  for _, b in ipairs(M.blocks(model.M_pattern or pattern(model.M, {}))) do
    local A = {}
    for r, i in ipairs(b) do
      A[r] = {}
      for cc, j in ipairs(b) do A[r][cc] = value(model.M[i][j]) end
    end
    if not is_positive_definite(A) then
      fail(model.file, "the mass matrix is not positive definite at the default parameter values")
    end
  end
  for j, r in ipairs(model.inputs) do
    local used = false
    for _, el in ipairs(model.elements) do
      if not el.Ju[j]:is_zero() or el.slope == r then used = true end
    end
    if not used then fail(r.line, "road input '%s' acts on nothing: connect a spring or damper to it", r.name) end
  end
  for _, o in ipairs(model.outputs) do
    if o.motion then
      local f = M.output_form(model, o)
      if o.kind == "accel" then
        for _, name in ipairs(K.form_names(f)) do
          if model.input_pos[name] then
            fail(o.line, "output '%s': an acceleration of a motion that includes the road input '%s' needs the road's " ..
              "acceleration, which the model does not have: measure a point or coordinate instead", o.name, name)
          end
        end
      end
    end
  end
end

-- Numeric matrix of a symbolic one.
function M.numeric(A, values)
  local out = {}
  for i, row in ipairs(A) do
    out[i] = {}
    for j, e in ipairs(row) do out[i][j] = e:eval(values) end
  end
  return out
end

-- True when the symbolic matrix is diagonal.
function M.is_diagonal(A)
  for i, row in ipairs(A) do
    for j, e in ipairs(row) do
      if i ~= j and not e:is_zero() then return false end
    end
  end
  return true
end

return M
