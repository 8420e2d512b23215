-- gen/lower.lua: a derived model lowered to a computation graph.
--
-- The right-hand side is in element-force form: each point's displacement
-- and velocity once, each element's deflection (or rate) once, its force
-- by its law (linear, bilinear branches, clearance stops, a contact gate),
-- the forces of elements with the same Jacobian row summed, and the
-- accelerations scattered through the elements' constant Jacobians,
-- multiplied by the inverse mass matrix.  Every coefficient that depends on
-- parameters only (reciprocal masses, geometry over inertia, products of
-- stiffness and geometry in the Jacobian) is a slot of the work vector w
-- filled once per case by precompute(); coefficients +-1 and 0 cost
-- nothing.  Terms that share a coefficient (up to sign) share one
-- multiplication.  A diagonal mass matrix becomes reciprocals; otherwise
-- precompute() inverts each coupled block once per case (Cholesky) and the
-- right-hand side multiplies by it.  Eliminated coordinates are linear
-- combinations of the independent ones, computed where a point needs them.
-- gen/dag.lua removes every repeated subexpression.  Everything is built
-- from the elements' sparse rows, so the cost grows with the number of
-- elements, not with the square of the coordinates.
--
-- lower(model) returns the context the emitters of gen/cgen.lua print:
-- ctx.g (the graph), ctx.slots (work vector), ctx.blocks (mass blocks),
-- ctx.static_order (elements needing the static preload), ctx.events, and
-- the roots ctx.rhs, ctx.jac, ctx.state_accel, ctx.event_roots, ctx.out.

local E = require "gen.expr"
local Q = require "gen.rational"
local K = require "gen.kinematics"
local dag = require "gen.dag"
local derive = require "gen.derive"

local M = {}

------------------------------------------------------------------------
-- Hoisting of parameter-only expressions into the work vector
------------------------------------------------------------------------

-- Split a non-zero expression into sign and canonical magnitude (leading
-- coefficient positive), so that c and -c share one slot.
local function sign_split(e)
  if e:lead_sign() < 0 then return -1, -e end
  return 1, e
end

local function new_context(model)
  return { model = model, g = dag.new(), slots = {}, slot_of = {}, memo = {},
           split = {}, coefs = {} }
end

-- Node for the work slot holding expression e (e non-constant).
local function slot(ctx, e)
  local k = e:key()
  local idx = ctx.slot_of[k]
  if not idx then
    idx = #ctx.slots
    ctx.slots[idx + 1] = e
    ctx.slot_of[k] = idx
  end
  return ctx.g:leaf("w[" .. idx .. "]")
end

-- Node for a coefficient expression, with its sign: returns sign, node of
-- the magnitude.  Rational constants become literals.
local function coef_node(ctx, e)
  local known = ctx.coefs and ctx.coefs[e]
  if known then return known[1], known[2] end
  local s, node
  local c = e:constant()
  if c then
    if Q.sign(c) < 0 then s, node = -1, ctx.g:const(Q.neg(c))
    else s, node = 1, ctx.g:const(c) end
  else
    local mag
    s, mag = sign_split(e)
    node = slot(ctx, mag)
  end
  if ctx.coefs then ctx.coefs[e] = { s, node } end
  return s, node
end

-- A coefficient's sign, magnitude and the magnitude's key, once per
-- expression object (the scatter coefficients and the elements'
-- coefficients are met again and again).
local function split_coef(ctx, e)
  local known = ctx.split[e]
  if known then return known[1], known[2], known[3] end
  local s, mag
  local c = e:constant()
  if c then
    s = Q.sign(c)
    mag = E.lift(Q.abs(c))
  else
    s, mag = sign_split(e)
  end
  local key = mag:key()
  ctx.split[e] = { s, mag, key }
  return s, mag, key
end

-- sum_k coef_k * node_k, with coef_k expressions in parameters.  Terms
-- whose coefficients are equal up to sign share one multiplication.
local function lincomb(ctx, list)
  local g = ctx.g
  local groups, order = {}, {}
  for _, t in ipairs(list) do
    local e, node = t[1], t[2]
    if not e:is_zero() and not g:is_zero(node) then
      local s, mag, key = split_coef(ctx, e)
      local grp = groups[key]
      if not grp then
        grp = { mag = mag, terms = {} }
        groups[key] = grp
        order[#order + 1] = key
      end
      grp.terms[#grp.terms + 1] = { s, node }
    end
  end
  local outer = {}
  for _, key in ipairs(order) do
    local grp = groups[key]
    local inner = g:sum(grp.terms)
    local _, magnode = coef_node(ctx, grp.mag)
    outer[#outer + 1] = { 1, g:mul(magnode, inner) }
  end
  return g:sum(outer)
end

local function memo(ctx, kind)
  local t = ctx.memo[kind]
  if not t then t = {}; ctx.memo[kind] = t end
  return t
end

------------------------------------------------------------------------
-- Kinematics
------------------------------------------------------------------------

local function leaves(ctx)
  local g, model = ctx.g, ctx.model
  local n = #model.coords
  ctx.q, ctx.v, ctx.u, ctx.ud, ctx.udd = {}, {}, {}, {}, {}
  for i, c in ipairs(model.coords) do
    ctx.q[i] = g:leaf("q_" .. c.name, string.format("const double q_%s = x[%d];", c.name, i - 1))
    ctx.v[i] = g:leaf("v_" .. c.name, string.format("const double v_%s = x[%d];", c.name, n + i - 1))
  end
  ctx.fa = {}
  for i, c in ipairs(model.coords) do
    ctx.fa[i] = g:leaf("fa_" .. c.name, string.format("const double fa_%s = f[%d];", c.name, n + i - 1))
  end
  for j, r in ipairs(model.inputs) do
    ctx.u[j] = g:leaf("u_" .. r.name, string.format("const double u_%s = u[%d];", r.name, j - 1))
    ctx.ud[j] = g:leaf("ud_" .. r.name, string.format("const double ud_%s = ud[%d];", r.name, j - 1))
    ctx.udd[j] = g:leaf("udd_" .. r.name, string.format("const double udd_%s = udd[%d];", r.name, j - 1))
  end
end

-- Orders of kinematic quantities: 0 position (from x), 1 velocity (from
-- x), 2 acceleration from the derivative f (for the state's second
-- derivative), "acc" acceleration as computed by the right-hand side.
local ORDER = {
  [0] = { coord = "q", input = "u", tag = "", prefix = { x = "xp_", y = "yp_", z = "zp_" }, other = "dp_" },
  [1] = { coord = "v", input = "ud", tag = "v", prefix = { x = "vxp_", y = "vyp_", z = "vp_" }, other = "vdp_" },
  [2] = { coord = "fa", input = "udd", tag = "fa", prefix = { x = "axp_", y = "ayp_", z = "ap_" }, other = "adp_" },
  acc = { tag = "acc" },
}

local accelerations

-- Node of a coordinate (independent or eliminated) at an order.
local function coord_node(ctx, c, order)
  local model = ctx.model
  local i = model.coord_pos[c.name]
  if i then
    if order == "acc" then return accelerations(ctx)[i] end
    return ctx[ORDER[order].coord][i]
  end
  local t = memo(ctx, "coord" .. ORDER[order].tag)
  if t[c.name] then return t[c.name] end
  local form = model.dependent[c.name]
  local list = {}
  for _, name in ipairs(K.form_names(form)) do
    list[#list + 1] = { form.c[name], coord_node(ctx, model.coords[model.coord_pos[name]], order) }
  end
  local node = lincomb(ctx, list)
  if order ~= "acc" then ctx.g:name(node, (order == 0 and "q_" or (order == 1 and "v_" or "fa_")) .. c.name) end
  t[c.name] = node
  return node
end

-- Node of a point's displacement along unit direction d at an order.
local function point_node(ctx, name, d, order)
  local key = name .. "|" .. K.dir_key(d)
  local t = memo(ctx, "point" .. ORDER[order].tag)
  if t[key] then return t[key] end
  local pt = ctx.model.points[name]
  local node
  if pt.kind == "input" then
    if order == "acc" then error("lower: the acceleration of a road input is not available", 0) end
    node = lincomb(ctx, { { d[3], ctx[ORDER[order].input][pt.input.index] } })
  else
    -- (the point's terms are the same at every order: computed once)
    local terms = memo(ctx, "pterms")
    terms[key] = terms[key] or K.point_terms(pt, d)
    local list = {}
    for _, term in ipairs(terms[key]) do list[#list + 1] = { term[1], coord_node(ctx, term[2], order) } end
    node = lincomb(ctx, list)
    if order ~= "acc" then
      local ax = K.axis_letter(d)
      ctx.g:name(node, (ax and ORDER[order].prefix[ax] or ORDER[order].other) .. name)
    end
  end
  t[key] = node
  return node
end

-- Node of a body's rotation about d at an order.
local function rot_node(ctx, body, d, order)
  local list = {}
  for _, term in ipairs(K.rotation_terms(body, d)) do list[#list + 1] = { term[1], coord_node(ctx, term[2], order) } end
  return lincomb(ctx, list)
end

local deflection

-- Node of a motion at an order.
local function motion_node(ctx, motion, order)
  local list = {}
  for _, term in ipairs(motion.terms) do
    local a = term[2]
    local node
    if a.kind == "point" then node = point_node(ctx, a.name, a.dir, order)
    elseif a.kind == "rot" then node = rot_node(ctx, a.body, a.dir, order)
    elseif a.kind == "coord" then
      local c = ctx.model.coord_pos[a.name] and ctx.model.coords[ctx.model.coord_pos[a.name]] or ctx.model.coord_index[a.name]
      node = coord_node(ctx, c, order)
    elseif a.kind == "defl" then
      local el = ctx.model.element_index[a.name]
      if order == 0 or order == 1 then node = deflection(ctx, el, order == 1)
      else node = motion_node(ctx, el.motion, order) end
    end
    list[#list + 1] = { term[1], node }
  end
  return lincomb(ctx, list)
end
M.motion_node = motion_node

-- Deflection (compression positive) or its rate for element el.
deflection = function(ctx, el, rate)
  local t = memo(ctx, rate and "rates" or "defls")
  if t[el.name] then return t[el.name] end
  local d = motion_node(ctx, el.motion, rate and 1 or 0)
  ctx.g:name(d, (rate and "r_" or "d_") .. el.name)
  t[el.name] = d
  return d
end

------------------------------------------------------------------------
-- Laws
------------------------------------------------------------------------

-- The static compression of an element under gravity (a placeholder that
-- precompute() computes from the static equilibrium K q_s = G).
local function static_compression(ctx, el)
  ctx.static_used = ctx.static_used or {}
  if not ctx.static_used[el.name] then
    ctx.static_used[el.name] = el
    ctx.static_order = ctx.static_order or {}
    table.insert(ctx.static_order, el)
  end
  return E.sym("__delta0_" .. el.name)
end

-- The branch variable of an element's characteristic: the deflection of a
-- spring, the rate of a damper.
local function branch(ctx, el) return deflection(ctx, el, el.kind == "damper") end

-- Where a law switches: the node compared and its threshold (the law
-- applies "above" when node >= threshold).  Bilinear laws switch on their
-- branch variable; contact laws (a tyre that pushes but never pulls) on
-- the element's total compression, static plus dynamic, for dampers too;
-- clearance stops on the deflection passing the gap (its negative for a
-- rebound stop).
local function bilinear_switch(ctx, el, law)
  local x = branch(ctx, el)
  if law.threshold:is_zero() then return x, ctx.g:const(0) end
  local _, thr = coef_node(ctx, law.threshold)
  return x, thr
end

local function contact_switch(ctx, el)
  local g = ctx.g
  local _, d0 = coef_node(ctx, static_compression(ctx, el))
  return g:sum({ { 1, deflection(ctx, el, false) }, { 1, d0 } }), g:const(0)
end

local function stop_switch(ctx, el, stop)
  local g = ctx.g
  local d = deflection(ctx, el, false)
  local c = stop.side == "compression" and d or g:neg(d)
  if stop.gap:is_zero() then return c, g:const(0) end
  local _, thr = coef_node(ctx, stop.gap)
  return c, thr
end

-- The force of the element's characteristic (linear or bilinear).
local function base_force(ctx, el, law)
  local g = ctx.g
  local x = branch(ctx, el)
  local f = lincomb(ctx, { { el.coef, x } })
  if law.kind == "bilinear" then
    local kb = el.coef * law.beta
    local off = el.coef * (1 - law.beta) * law.threshold
    local below = lincomb(ctx, { { kb, x } })
    if not off:is_zero() then
      local s, offnode = coef_node(ctx, off)
      below = g:sum({ { 1, below }, { s, offnode } })
    end
    local c, thr = bilinear_switch(ctx, el, law)
    f = g:select(c, thr, f, below)
    memo(ctx, "bilinear_selects")[f] = true -- (cgen.lua's variant at ratio 1)
  end
  return f
end

-- The force of a clearance stop: k (deflection -+ gap) beyond the gap (a
-- damper: c times its rate), 0 before.
local function stop_force(ctx, el, stop)
  local g = ctx.g
  local k = stop.coef or el.coef
  local f
  if el.kind == "spring" then
    f = lincomb(ctx, { { k, deflection(ctx, el, false) } })
    local kg = k * stop.gap
    if not kg:is_zero() then
      local s, node = coef_node(ctx, kg)
      f = g:sum({ { 1, f }, { stop.side == "compression" and -s or s, node } })
    end
  else
    f = lincomb(ctx, { { k, deflection(ctx, el, true) } })
  end
  local c, thr = stop_switch(ctx, el, stop)
  return g:select(c, thr, f, g:const(0))
end

local force

-- The vertical load of a longitudinal force's elements: each spring's
-- static preload plus its force, each damper's force (a contact law's
-- force off the road is minus the preload: the load is 0 there).
local function drive_load(ctx, el)
  local t = memo(ctx, "drive_loads")
  if t[el.name] then return t[el.name] end
  local g = ctx.g
  local list = {}
  for _, src in ipairs(el.sources) do
    list[#list + 1] = { 1, force(ctx, src) }
    if src.kind == "spring" then
      local s, f0 = coef_node(ctx, src.coef * static_compression(ctx, src))
      list[#list + 1] = { s, f0 }
    end
  end
  local node = g:name(g:sum(list), "Fz_" .. el.name)
  t[el.name] = node
  return node
end

-- A longitudinal force (dsl.lua's longitudinal{}) along its motion, the
-- point's x displacement: scale times the effective slope times the
-- vertical load; as an element force (along its compression) it pushes
-- the point backwards when the road rises ahead.
local function drive_force(ctx, el)
  local beta = ctx.u[el.slope.index]
  return lincomb(ctx, { { el.coef, ctx.g:mul(beta, drive_load(ctx, el)) } })
end

-- The spring a one-sided damper works with: a spring with a contact
-- law between the same points along the same direction (a tyre's, a
-- seat's).  Together they never pull: where the damper would make their
-- total force (the spring's preload, its force and the damper's) tensile,
-- it gives just enough to make it zero (force of the pair max(0, total)).
local function contact_partner(ctx, el)
  if el.kind ~= "damper" or not el.law.contact or not el.top then return nil end
  local t = memo(ctx, "partners")
  if t[el.name] ~= nil then return t[el.name] or nil end
  local found = false
  for _, sp in ipairs(ctx.model.elements) do
    if sp.kind == "spring" and sp.law.contact and sp.top == el.top and sp.bottom == el.bottom
        and K.dir_key(sp.dir) == K.dir_key(el.dir) then
      found = sp
      break
    end
  end
  t[el.name] = found
  return found or nil
end

-- The total force of a damper's partner spring: preload plus force.
local function partner_total(ctx, sp)
  local s, f0 = coef_node(ctx, sp.coef * static_compression(ctx, sp))
  return ctx.g:sum({ { 1, force(ctx, sp) }, { s, f0 } })
end

-- The pair's total force (the switching function of the clipping).
local function pair_total(ctx, el, f_damper)
  return ctx.g:sum({ { 1, partner_total(ctx, contact_partner(ctx, el)) }, { 1, f_damper } })
end

-- Element force along its compression, by its law.
force = function(ctx, el)
  local t = memo(ctx, "forces")
  if t[el.name] then return t[el.name] end
  if el.kind == "drive" then
    local f = ctx.g:name(drive_force(ctx, el), "f_" .. el.name)
    t[el.name] = f
    return f
  end
  local g, law = ctx.g, el.law
  local f
  if law.base then f = base_force(ctx, el, law.base) end
  for _, stop in ipairs(law.stops) do
    local sf = stop_force(ctx, el, stop)
    f = f and g:sum({ { 1, f }, { 1, sf } }) or sf
  end
  f = f or g:const(0)
  local sp = contact_partner(ctx, el)
  if sp then
    -- the pair never pulls: the damper's force is clipped at minus the spring's total
    local tot = pair_total(ctx, el, f)
    ctx.g:name(tot, "tot_" .. el.name)
    f = g:select(tot, g:const(0), f, g:neg(partner_total(ctx, sp)))
  end
  if law.contact then
    -- off the road the total force is 0: the dynamic force is minus the preload
    local c, thr = contact_switch(ctx, el)
    local off = g:const(0)
    if el.kind == "spring" then
      local s, f0 = coef_node(ctx, el.coef * static_compression(ctx, el))
      off = s > 0 and g:neg(f0) or f0
    end
    f = g:select(c, thr, f, off)
  end
  g:name(f, "f_" .. el.name)
  t[el.name] = f
  return f
end

-- Derivative of an element's force with respect to its branch variable:
-- a symbolic expression for linear laws, else a node.
local function force_slope(ctx, el)
  local law = el.law
  if law.kind == "linear" then return el.coef, nil end
  local t = memo(ctx, "slopes")
  if t[el.name] then return nil, t[el.name] end
  local g = ctx.g
  local node
  if law.base then
    local _, knode = coef_node(ctx, el.coef)
    node = knode
    if law.base.kind == "bilinear" then
      local _, kb = coef_node(ctx, el.coef * law.base.beta)
      local c, thr = bilinear_switch(ctx, el, law.base)
      node = g:select(c, thr, knode, kb)
      memo(ctx, "bilinear_selects")[node] = true
    end
  end
  for _, stop in ipairs(law.stops) do
    local _, knode = coef_node(ctx, stop.coef or el.coef)
    local c, thr = stop_switch(ctx, el, stop)
    local s = g:select(c, thr, knode, g:const(0))
    node = node and g:sum({ { 1, node }, { 1, s } }) or s
  end
  node = node or g:const(0)
  if contact_partner(ctx, el) then
    -- clipped: the force follows the spring's deflection, not the rate
    node = g:select(pair_total(ctx, el, base_force(ctx, el, law.base)), g:const(0), node, g:const(0))
  end
  if law.contact then
    local c, thr = contact_switch(ctx, el)
    node = g:select(c, thr, node, g:const(0))
  end
  node = g:name(node, "k_" .. el.name)
  t[el.name] = node
  return nil, node
end

-- The slope of a one-sided damper's force on the deflection of its
-- partner (nil when it has none): minus the spring's where clipped, in
-- contact.
local function clip_slope(ctx, el)
  local sp = contact_partner(ctx, el)
  if not sp then return nil end
  local t = memo(ctx, "clip_slopes")
  if t[el.name] then return t[el.name] end
  local g = ctx.g
  local sym, knode = force_slope(ctx, sp)
  if sym then local _, kn = coef_node(ctx, sym); knode = kn end
  local node = g:select(pair_total(ctx, el, base_force(ctx, el, el.law.base)), g:const(0), g:const(0), g:neg(knode))
  local c, thr = contact_switch(ctx, el)
  node = g:name(g:select(c, thr, node, g:const(0)), "kc_" .. el.name)
  t[el.name] = node
  return node
end

-- The switching functions of the non-linear laws, g = node - threshold:
-- where one changes sign the right-hand side is not smooth, and the
-- simulator locates the crossing and restarts there.  Each is { el, node,
-- kind (0 a bilinear law's kink, 1 a contact, 2 a one-sided law's kink: a
-- stop's clearance, a contact damper's pull limit), name, flag (nil:
-- always a kink; else the bilinear ratio, a kink unless it is 1) }.
local function event_nodes(ctx)
  local out = {}
  local g = ctx.g
  for _, el in ipairs(ctx.model.elements) do
    local law = el.law
    if law.base and law.base.kind == "bilinear" then
      local c, thr = bilinear_switch(ctx, el, law.base)
      out[#out + 1] = { el = el, node = g:sum({ { 1, c }, { -1, thr } }), kind = 0, name = el.name, beta = law.base.beta }
    end
    local seen = {}
    for _, stop in ipairs(law.stops) do
      local c, thr = stop_switch(ctx, el, stop)
      local base = el.name .. (stop.side == "compression" and "/bump" or "/rebound")
      seen[base] = (seen[base] or 0) + 1
      out[#out + 1] = { el = el, node = g:sum({ { 1, c }, { -1, thr } }), kind = 2,
                        name = seen[base] > 1 and (base .. seen[base]) or base, stop = true }
    end
    if law.contact then
      local c, thr = contact_switch(ctx, el)
      out[#out + 1] = { el = el, node = g:sum({ { 1, c }, { -1, thr } }), kind = 1, name = el.name }
    end
    if contact_partner(ctx, el) then
      out[#out + 1] = { el = el, node = pair_total(ctx, el, base_force(ctx, el, law.base)), kind = 2,
                        name = el.name .. "/pull" }
    end
  end
  return out
end

------------------------------------------------------------------------
-- Mass matrix and scatter
------------------------------------------------------------------------

-- Elements grouped by their Jacobian rows (same coefficients): forces are
-- summed before they are scattered.
local function jacobian_groups(model)
  local groups, order = {}, {}
  for _, el in ipairs(model.elements) do
    local parts = {}
    for _, i in ipairs(el.Jsparse) do parts[#parts + 1] = i .. "=" .. el.J[i]:key() end
    local key = table.concat(parts, "|")
    if not groups[key] then
      groups[key] = { J = el.J, cols = el.Jsparse, elements = {},
                      name = el.top and (el.top .. "_" .. el.bottom) or el.name }
      order[#order + 1] = groups[key]
    end
    table.insert(groups[key].elements, el)
  end
  return order
end

-- Blocks of coordinates coupled through the mass matrix (its sparsity
-- pattern from the derivation).
local function mass_blocks(model)
  return derive.blocks(model.M_pattern)
end

-- Symbolic entries of the inverse mass matrix: exact reciprocals for 1x1
-- blocks, placeholders filled numerically by precompute() otherwise.
local function inverse_mass(ctx)
  local model = ctx.model
  local blocks, block_of = mass_blocks(model)
  ctx.blocks = blocks
  local inv = {}
  for i = 1, #model.coords do inv[i] = {} end
  for bi, b in ipairs(blocks) do
    if #b == 1 then
      inv[b[1]][b[1]] = 1 / model.M[b[1]][b[1]]
    else
      for _, i in ipairs(b) do
        for _, j in ipairs(b) do
          inv[i][j] = E.sym(string.format("__minv_%d_%d", i, j))
        end
      end
      b.index = bi
    end
  end
  ctx.inv, ctx.block_of = inv, block_of
end

-- Scatter coefficient of group grp into the acceleration of coordinate i:
-- -(Minv J^T)_i.
local function scatter_coef(ctx, grp, i)
  local list = {}
  for _, j in ipairs(ctx.block_of[i]) do
    if not grp.J[j]:is_zero() then list[#list + 1] = { ctx.inv[i][j], grp.J[j] } end
  end
  return -E.sum_products(list)
end

-- Scatter coefficients of every group, sparse: sc[k] = { {i, coef}, ... }
-- for the coordinates i whose acceleration group k reaches.
local function scatter_table(ctx)
  if ctx.scatter then return ctx.scatter end
  ctx.groups = ctx.groups or jacobian_groups(ctx.model)
  local sc = {}
  for k, grp in ipairs(ctx.groups) do
    local touched, rows = {}, {}
    for _, j in ipairs(grp.cols) do
      for _, i in ipairs(ctx.block_of[j]) do
        if not touched[i] then touched[i] = true; rows[#rows + 1] = i end
      end
    end
    table.sort(rows)
    local list = {}
    for _, i in ipairs(rows) do
      local c = scatter_coef(ctx, grp, i)
      if not c:is_zero() then list[#list + 1] = { i, c } end
    end
    sc[k] = list
  end
  ctx.scatter = sc
  return sc
end

-- Each coordinate's list { -(Minv J')_i, value of group k } over the
-- groups that reach it: the rows of the accelerations (forces) and of
-- the jerks (their rates).
local function scattered(ctx, per_group)
  local sc = scatter_table(ctx)
  local lists = {}
  for i = 1, #ctx.model.coords do lists[i] = {} end
  for k in ipairs(ctx.groups) do
    for _, ic in ipairs(sc[k]) do table.insert(lists[ic[1]], { ic[2], per_group[k] }) end
  end
  return lists
end

-- Acceleration nodes of every coordinate.
accelerations = function(ctx)
  if ctx.acc then return ctx.acc end
  local model, g = ctx.model, ctx.g
  ctx.groups = ctx.groups or jacobian_groups(model)
  local gforce = {}
  for k, grp in ipairs(ctx.groups) do
    local list = {}
    for _, el in ipairs(grp.elements) do list[#list + 1] = { 1, force(ctx, el) } end
    gforce[k] = g:sum(list)
    if #list > 1 then g:name(gforce[k], "F_" .. grp.name) end
  end
  local lists = scattered(ctx, gforce)
  local acc = {}
  for i, c in ipairs(model.coords) do acc[i] = g:name(lincomb(ctx, lists[i]), "a_" .. c.name) end
  ctx.acc = acc
  return acc
end

------------------------------------------------------------------------
-- Outputs, Jacobian, jerks
------------------------------------------------------------------------

local function output_node(ctx, out)
  local kind = out.kind
  if kind == "accel" or kind == "position" or kind == "velocity" then
    local order = kind == "accel" and "acc" or (kind == "velocity" and 1 or 0)
    return motion_node(ctx, out.motion, order)
  end
  if kind == "load" and out.elements then
    local list = {}
    for _, el in ipairs(out.elements) do
      list[#list + 1] = { 1, force(ctx, el) }
      if el.kind == "spring" then
        local s, f0 = coef_node(ctx, el.coef * static_compression(ctx, el))
        list[#list + 1] = { s, f0 }
      end
    end
    return ctx.g:sum(list)
  end
  local el = out.element
  if kind == "deflection" then return deflection(ctx, el, false) end
  if kind == "load" and el.kind == "spring" then
    local s, f0 = coef_node(ctx, el.coef * static_compression(ctx, el))
    return ctx.g:sum({ { 1, force(ctx, el) }, { s, f0 } })
  end
  return force(ctx, el)
end

-- The nonzero Jacobian entries d(acc_i)/dq_j and d(acc_i)/dqdot_j, built
-- group by group (sparse: a chain of 200 coordinates has a band, not 80 000
-- entries): returns a list of { i, j, rate, node }.
local function jacobian_entries(ctx)
  local n = #ctx.model.coords
  local sc = scatter_table(ctx)
  local acc = {}    -- key -> { sym = expr, list = { {coef, node} } }
  local order = {}
  local function entry(i, j, rate)
    local key = (rate and n * n or 0) + (i - 1) * n + j
    local e = acc[key]
    if not e then
      e = { syms = {}, list = {}, i = i, j = j, rate = rate }
      acc[key] = e
      order[#order + 1] = key
    end
    return e
  end
  for k, grp in ipairs(ctx.groups) do
    local cols = grp.cols
    for _, el in ipairs(grp.elements) do
      if el.kind == "drive" then
        -- d(scale beta load)/dx: beta times each tyre element's slope on
        -- its own rows (the preload is constant)
        local beta = ctx.u[el.slope.index]
        for _, src in ipairs(el.sources) do
          local sym, node = force_slope(ctx, src)
          local fac = sym and beta or ctx.g:mul(beta, node)
          for _, ic in ipairs(sc[k]) do
            for _, j in ipairs(src.Jsparse) do
              local e = entry(ic[1], j, src.kind == "damper")
              e.list[#e.list + 1] = { ic[2] * el.coef * (sym or E.ONE) * src.J[j], fac }
            end
          end
        end
      else
        local rate = el.kind == "damper"
        local sym, node = force_slope(ctx, el)
        local clip = clip_slope(ctx, el)
        for _, ic in ipairs(sc[k]) do
          local row = sym and ic[2] * sym
          for _, j in ipairs(cols) do
            local e = entry(ic[1], j, rate)
            if sym then e.syms[#e.syms + 1] = { row, grp.J[j] }
            else e.list[#e.list + 1] = { ic[2] * grp.J[j], node } end
            if clip then
              local ed = entry(ic[1], j, false)
              ed.list[#ed.list + 1] = { ic[2] * grp.J[j], clip }
            end
          end
        end
      end
    end
  end
  table.sort(order)
  local g = ctx.g
  local out = {}
  for _, key in ipairs(order) do
    local e = acc[key]
    local nodes = {}
    local sym = E.sum_products(e.syms)
    if not sym:is_zero() then
      local s, node = coef_node(ctx, sym)
      nodes[#nodes + 1] = { s, node }
    end
    if #e.list > 0 then nodes[#nodes + 1] = { 1, lincomb(ctx, e.list) } end
    local node = g:sum(nodes)
    if not g:is_zero(node) then out[#out + 1] = { i = e.i, j = e.j, rate = e.rate, node = node } end
  end
  return out
end

-- df/dt rows: d(acc_i)/du . ud + d(acc_i)/dud . udd, for every i.
local function dfdt_entries(ctx)
  local model = ctx.model
  local sc = scatter_table(ctx)
  local lists = {}
  for i = 1, #model.coords do lists[i] = {} end
  -- the part of an element's force rate that the inputs drive: slope
  -- times the rate its road inputs give its branch variable
  local function input_rate(el)
    local rate = el.kind == "damper"
    local inner = {}
    for _, l in ipairs(el.Jusparse) do
      inner[#inner + 1] = { el.Ju[l], (rate and ctx.udd or ctx.ud)[l] }
    end
    return lincomb(ctx, inner)
  end
  for k, grp in ipairs(ctx.groups) do
    for _, el in ipairs(grp.elements) do
      if el.kind == "drive" then
        -- d(scale beta load)/dt by the inputs: the slope's rate times the
        -- load, beta times the tyre elements' input-driven rates
        local g, beta = ctx.g, ctx.u[el.slope.index]
        local terms = { { el.coef, g:mul(ctx.ud[el.slope.index], drive_load(ctx, el)) } }
        for _, src in ipairs(el.sources) do
          local drive = input_rate(src)
          if not g:is_zero(drive) then
            local sym, node = force_slope(ctx, src)
            if sym then terms[#terms + 1] = { el.coef * sym, g:mul(beta, drive) }
            else terms[#terms + 1] = { el.coef, g:mul(beta, g:mul(node, drive)) } end
          end
        end
        local dt = lincomb(ctx, terms)
        for _, ic in ipairs(sc[k]) do
          local list = lists[ic[1]]
          list[#list + 1] = { ic[2], dt }
        end
      else
        local drive = input_rate(el)
        if not ctx.g:is_zero(drive) then
          local sym, node = force_slope(ctx, el)
          for _, ic in ipairs(sc[k]) do
            local list = lists[ic[1]]
            if sym then list[#list + 1] = { ic[2] * sym, drive }
            else list[#list + 1] = { ic[2], ctx.g:mul(node, drive) } end
          end
        end
        local clip = clip_slope(ctx, el)
        if clip then
          -- clipped, the damper follows the deflection the inputs drive
          local inner = {}
          for _, l in ipairs(el.Jusparse) do inner[#inner + 1] = { el.Ju[l], ctx.ud[l] } end
          local dd = lincomb(ctx, inner)
          if not ctx.g:is_zero(dd) then
            for _, ic in ipairs(sc[k]) do
              local list = lists[ic[1]]
              list[#list + 1] = { ic[2], ctx.g:mul(clip, dd) }
            end
          end
        end
      end
    end
  end
  local out = {}
  for i = 1, #model.coords do out[i] = lincomb(ctx, lists[i]) end
  return out
end

-- Time derivative of every acceleration (the jerk of each coordinate):
-- each element's force changes at its slope times the rate of its branch
-- variable (a spring's deflection rate, a damper's relative acceleration,
-- from the state derivative f and the input accelerations).
local function jerks(ctx)
  local model, g = ctx.model, ctx.g
  ctx.groups = ctx.groups or jacobian_groups(model)
  local out = {}
  local fdot = {}
  -- an element's force rate: its slope times its branch variable's rate
  local function force_rate(el)
    local rate
    if el.kind == "spring" then
      rate = deflection(ctx, el, true)
    else
      rate = motion_node(ctx, el.motion, 2)
    end
    local sym, node = force_slope(ctx, el)
    if sym then return sym, rate end
    return E.ONE, g:mul(node, rate)
  end
  for k, grp in ipairs(ctx.groups) do
    local list = {}
    for _, el in ipairs(grp.elements) do
      if el.kind == "drive" then
        -- d(scale beta load)/dt = scale (beta' load + beta load')
        local beta = ctx.u[el.slope.index]
        local inner = { { E.ONE, g:mul(ctx.ud[el.slope.index], drive_load(ctx, el)) } }
        for _, src in ipairs(el.sources) do
          local c, node = force_rate(src)
          inner[#inner + 1] = { c, g:mul(beta, node) }
        end
        list[#list + 1] = { el.coef, lincomb(ctx, inner) }
      else
        local c, node = force_rate(el)
        list[#list + 1] = { c, node }
        local clip = clip_slope(ctx, el)
        if clip then list[#list + 1] = { E.ONE, g:mul(clip, deflection(ctx, el, true)) } end
      end
    end
    fdot[k] = lincomb(ctx, list)
  end
  local lists = scattered(ctx, fdot)
  for i, c in ipairs(model.coords) do out[i] = g:name(lincomb(ctx, lists[i]), "j_" .. c.name) end
  return out
end

------------------------------------------------------------------------
-- The whole lowering
------------------------------------------------------------------------

-- Lower a derived model: every root the emitters print, in the order that
-- fixes the work-vector slots (right-hand side, Jacobian, second
-- derivative, switching functions, outputs).
function M.lower(model)
  local ctx = new_context(model)
  model.coord_index = model.coord_index or {}
  for _, c in ipairs(model.all_coords or model.coords) do model.coord_index[c.name] = c end
  leaves(ctx)
  inverse_mass(ctx)
  local n = #model.coords
  local N = 2 * n

  local acc = accelerations(ctx)
  local rhs = {}
  for i = 1, n do rhs[#rhs + 1] = { string.format("dxdt[%d]", i - 1), ctx.v[i] } end
  for i = 1, n do rhs[#rhs + 1] = { string.format("dxdt[%d]", n + i - 1), acc[i] } end
  ctx.rhs = rhs

  local nonzero = {}
  for i = 1, n do nonzero[(i - 1) * N + n + i - 1] = ctx.g:const(1) end
  for _, e in ipairs(jacobian_entries(ctx)) do
    nonzero[(n + e.i - 1) * N + (e.rate and n or 0) + e.j - 1] = e.node
  end
  local keys = {}
  for k in pairs(nonzero) do keys[#keys + 1] = k end
  table.sort(keys)
  local jac = {}
  for _, k in ipairs(keys) do jac[#jac + 1] = { string.format("dfdx[%d]", k), nonzero[k] } end
  for i = 1, n do jac[#jac + 1] = { string.format("dfdt[%d]", i - 1), ctx.g:const(0) } end
  local dt = dfdt_entries(ctx)
  for i = 1, n do jac[#jac + 1] = { string.format("dfdt[%d]", n + i - 1), dt[i] } end
  ctx.jac = jac

  local j = jerks(ctx)
  local xdd = {}
  for i = 1, n do xdd[#xdd + 1] = { string.format("xdd[%d]", i - 1), ctx.fa[i] } end
  for i = 1, n do xdd[#xdd + 1] = { string.format("xdd[%d]", n + i - 1), j[i] } end
  ctx.state_accel = xdd

  ctx.events = event_nodes(ctx)
  ctx.event_roots = {}
  for k, e in ipairs(ctx.events) do ctx.event_roots[k] = { string.format("g[%d]", k - 1), e.node } end

  ctx.out = {}
  for k, out in ipairs(model.outputs) do
    ctx.out[#ctx.out + 1] = { string.format("y[%d]", k - 1), output_node(ctx, out) }
  end
  return ctx
end

M.lincomb, M.new_context, M.coef_node = lincomb, new_context, coef_node

return M
