-- src/lua/statespace.lua (hd.statespace): the first-order state-space
-- form of a linear model at parameter values (`matrices --format mat`).
--
-- From M q'' + C q' + K q = Bk u + Bc u' and the outputs
-- y = Oq q + Ov q' + Oa q'' + Ou u + Oud u' (hd.runtime.output_maps):
--
--   x = [q; q'],  inputs [u; u'],  x' = A x + B [u; u'],  y = C x + D [u; u']
--   A = [0 I; -M^-1 K  -M^-1 C]          B = [0 0; M^-1 Bk  M^-1 Bc]
--   C = [Oq - Oa M^-1 K,  Ov - Oa M^-1 C] D = [Ou + Oa M^-1 Bk,  Oud + Oa M^-1 Bc]
--
-- The input rates u' are inputs of their own, as in the generated code
-- and the FMU: where a damper meets the road (Bc /= 0) an acceleration
-- output has a direct term in u', so no state-space form in u alone
-- exists for it.  Where Bc = 0 and Oud = 0 (the thesis car) the u'
-- columns of B and D are zero and can be dropped.

local models = require "hd.models"
local runtime = require "hd.runtime"

local M = {}

-- Solve S X = R for X, S symmetric positive definite (Cholesky), R n x k.
local function spd_solve(S, R)
  local n = #S
  local L = require("gen.derive").cholesky(S) -- (numbers only: no model state)
  if not L then error("the mass matrix is not positive definite", 0) end
  local k = R[1] and #R[1] or 0
  local X = {}
  for i = 1, n do X[i] = {} end
  for c = 1, k do
    local y = {}
    for i = 1, n do
      local s = R[i][c]
      for j = 1, i - 1 do s = s - L[i][j] * y[j] end
      y[i] = s / L[i][i]
    end
    for i = n, 1, -1 do
      local s = y[i]
      for j = i + 1, n do s = s - L[j][i] * X[j][c] end
      X[i][c] = s / L[i][i]
    end
  end
  return X
end
M.spd_solve = spd_solve

local function zeros(r, c)
  local A = {}
  for i = 1, r do
    A[i] = {}
    for j = 1, c do A[i][j] = 0.0 end
  end
  return A
end

-- The map of output k of a flat o x cols map as a row.
local function map_row(map, k, cols)
  local row = {}
  for j = 1, cols do row[j] = map[(k - 1) * cols + j] end
  return row
end

-- The state space of a model at parameter values: { A, B, C, D (lists of
-- rows), states, inputs, outputs (names), state_units, input_units,
-- output_units }.  Refused (with the element named) where a law is not
-- linear at these values.
function M.build(model, values)
  for _, el in ipairs(model.elements) do
    if not runtime.linear_at(el, values) then
      error(string.format("the state space is linear: element %s has a %s law at these parameters", el.name,
        el.law.kind), 0)
    end
  end
  local n, m, o = #model.coords, #model.inputs, #model.outputs
  local derive = models.gen(model).derive
  local Mn = derive.numeric(model.M, values)
  local rhs = zeros(n, 2 * n + 2 * m)
  local K, C = derive.numeric(model.K, values), derive.numeric(model.C, values)
  local Bk, Bc = derive.numeric(model.Bk, values), derive.numeric(model.Bc, values)
  for i = 1, n do
    for j = 1, n do rhs[i][j], rhs[i][n + j] = -K[i][j], -C[i][j] end
    for j = 1, m do rhs[i][2 * n + j], rhs[i][2 * n + m + j] = Bk[i][j], Bc[i][j] end
  end
  -- q'' = X [q; q'; u; u']
  local X = spd_solve(Mn, rhs)
  local A, B = zeros(2 * n, 2 * n), zeros(2 * n, 2 * m)
  for i = 1, n do
    A[i][n + i] = 1.0
    for j = 1, 2 * n do A[n + i][j] = X[i][j] end
    for j = 1, 2 * m do B[n + i][j] = X[i][2 * n + j] end
  end
  local maps = runtime.output_maps(model, values)
  local Cm, D = zeros(o, 2 * n), zeros(o, 2 * m)
  for k = 1, o do
    local oq, ov, oa = map_row(maps.Oq, k, n), map_row(maps.Ov, k, n), map_row(maps.Oa, k, n)
    local ou, oud = map_row(maps.Ou, k, m), map_row(maps.Oud, k, m)
    for j = 1, n do Cm[k][j], Cm[k][n + j] = oq[j], ov[j] end
    for j = 1, m do D[k][j], D[k][m + j] = ou[j], oud[j] end
    for i = 1, n do
      if oa[i] ~= 0 then
        for j = 1, 2 * n do Cm[k][j] = Cm[k][j] + oa[i] * X[i][j] end
        for j = 1, 2 * m do D[k][j] = D[k][j] + oa[i] * X[i][2 * n + j] end
      end
    end
  end
  local ss = { A = A, B = B, C = Cm, D = D, states = {}, inputs = {}, outputs = {}, state_units = {},
               input_units = {}, output_units = {} }
  for i, c in ipairs(model.coords) do
    ss.states[i], ss.states[n + i] = c.name, "der(" .. c.name .. ")"
    ss.state_units[i], ss.state_units[n + i] = c.unit, c.unit .. "/s"
  end
  for j, r in ipairs(model.inputs) do
    ss.inputs[j], ss.inputs[m + j] = r.name, "der(" .. r.name .. ")"
    ss.input_units[j], ss.input_units[m + j] = "m", "m/s"
  end
  for k, out in ipairs(model.outputs) do ss.outputs[k], ss.output_units[k] = out.name, out.unit end
  return ss
end

return M
