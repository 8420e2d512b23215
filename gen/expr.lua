-- gen/expr.lua: exact symbolic expressions.
--
-- An expression is a sum of terms, each a rational coefficient times a
-- monomial; a monomial is a product of atoms raised to non-zero integer
-- powers (negative powers allowed, so 1/m_G is the monomial m_G^-1).  An
-- atom is a named symbol or a function node: sin, cos, sqrt, exp, or a
-- parenthesised sum ("group") that carries powers the monomial form cannot
-- expand, such as 1/(a + b).  Atoms and monomials are interned, so the
-- sum-of-products form is canonical: two expressions are equal exactly
-- when their term maps are equal, and E.equal compares them directly.
--
-- Groups are not factorised: 1/(x + a)^2 written as a division by the
-- expanded square is a different form from (x + a)^-2; the derivation never
-- builds such quotients (reciprocals are of monomials: masses, inertias).
--
-- Expressions are immutable.  Lua operators work on them (+ - * / ^ and
-- unary minus), mixing in plain numbers, which become exact rationals by
-- their shortest decimal form (0.761 is 761/1000).

local Q = require "gen.rational"

local M = {}
local Expr = {}
Expr.__index = Expr

local pairs, ipairs, setmetatable, getmetatable = pairs, ipairs, setmetatable, getmetatable
local concat, sort = table.concat, table.sort

------------------------------------------------------------------------
-- Atoms
------------------------------------------------------------------------

local atoms = {}        -- id -> atom
local atom_by_key = {}  -- key -> atom

-- Function nodes: evaluation and derivative (with respect to the argument).
local functions = {}

local function intern_atom(key, fields)
  local a = atom_by_key[key]
  if a then return a end
  a = fields
  a.id = #atoms + 1
  a.key = key
  atoms[a.id] = a
  atom_by_key[key] = a
  return a
end

------------------------------------------------------------------------
-- Monomials
------------------------------------------------------------------------

local monos = {}      -- key -> monomial
local mulcache = setmetatable({}, { __mode = "k" })

-- ids: ascending atom ids; pows: matching non-zero integer powers.
-- sqrt_even marks a monomial with sqrt(a)^k, |k| >= 2, which new()
-- rewrites as a^(k div 2) times at most one sqrt(a).
local function mono_make(ids, pows)
  local parts = {}
  for i = 1, #ids do parts[i] = ids[i] .. "^" .. pows[i] end
  local key = concat(parts, "*")
  local m = monos[key]
  if m then return m end
  local deg, even = 0, false
  for i = 1, #pows do
    deg = deg + pows[i]
    local a = atoms[ids[i]]
    if a and a.fname == "sqrt" and (pows[i] >= 2 or pows[i] <= -2) then even = true end
  end
  m = { key = key, ids = ids, pows = pows, deg = deg, sqrt_even = even }
  monos[key] = m
  return m
end

local ONE_MONO = mono_make({}, {})

local function mono_mul(a, b)
  if a == ONE_MONO then return b end
  if b == ONE_MONO then return a end
  local row = mulcache[a]
  if not row then row = setmetatable({}, { __mode = "k" }); mulcache[a] = row end
  local r = row[b]
  if r then return r end
  local ia, pa, ib, pb = a.ids, a.pows, b.ids, b.pows
  local ids, pows = {}, {}
  local i, j, n = 1, 1, 0
  while i <= #ia or j <= #ib do
    local x, y = ia[i], ib[j]
    if y == nil or (x ~= nil and x < y) then
      n = n + 1; ids[n], pows[n] = x, pa[i]; i = i + 1
    elseif x == nil or y < x then
      n = n + 1; ids[n], pows[n] = y, pb[j]; j = j + 1
    else
      local p = pa[i] + pb[j]
      if p ~= 0 then n = n + 1; ids[n], pows[n] = x, p end
      i, j = i + 1, j + 1
    end
  end
  r = mono_make(ids, pows)
  row[b] = r
  return r
end

-- The monomial with every power multiplied by k.
local function mono_pow(m, k)
  if k == 1 then return m end
  local pows = {}
  for i = 1, #m.pows do pows[i] = m.pows[i] * k end
  return mono_make(m.ids, pows)
end

-- Power of atom id in monomial m (0 if absent).
local function mono_power_of(m, id)
  local ids = m.ids
  for i = 1, #ids do
    if ids[i] == id then return m.pows[i] end
    if ids[i] > id then return 0 end
  end
  return 0
end

-- The monomial with atom id's power changed by dp.
local function mono_shift(m, id, dp)
  local ids, pows = {}, {}
  local n, done = 0, false
  for i = 1, #m.ids do
    local x, p = m.ids[i], m.pows[i]
    if not done and x >= id then
      done = true
      if x == id then p = p + dp; x = id
      else n = n + 1; ids[n], pows[n] = id, dp end
    end
    if p ~= 0 then n = n + 1; ids[n], pows[n] = x, p end
  end
  if not done then n = n + 1; ids[n], pows[n] = id, dp end
  return mono_make(ids, pows)
end

-- Deterministic order key built from atom names (ids depend on creation
-- order; printed output must not).
local function mono_sortkey(m)
  local s = m.sortkey
  if s then return s end
  local parts = {}
  for i = 1, #m.ids do
    parts[i] = { atoms[m.ids[i]].sortkey, m.pows[i] }
  end
  sort(parts, function(x, y) return x[1] < y[1] end)
  local out = {}
  for i, p in ipairs(parts) do out[i] = p[1] .. "^" .. string.format("%+04d", p[2]) end
  s = string.format("%03d|", 500 - m.deg) .. concat(out, "*")
  m.sortkey = s
  return s
end

------------------------------------------------------------------------
-- Expressions
------------------------------------------------------------------------

-- terms: mono -> rational (no zero coefficients).  Once a sqrt() exists,
-- even powers of it are reduced: sqrt(2)^-2 is 1/2.
local have_sqrt = false
local reduce_sqrt
local function new(terms)
  if have_sqrt then
    for m in pairs(terms) do
      if m.sqrt_even then return reduce_sqrt(terms) end
    end
  end
  return setmetatable({ terms = terms }, Expr)
end

local ZERO = new({})
M.ZERO = ZERO

local function const(q)
  if Q.is_zero(q) then return ZERO end
  return new({ [ONE_MONO] = q })
end

M.ONE = const(Q.ONE)

local function lift(x)
  if getmetatable(x) == Expr then return x end
  local t = type(x)
  if t == "number" then return const(Q.from_number(x)) end
  if Q.is(x) then return const(x) end
  error("expected an expression or a number, got " .. t, 3)
end
M.lift = lift

function M.is_expr(x) return getmetatable(x) == Expr end

-- A number or rational as an exact constant expression.
function M.num(n, d)
  if d then return const(Q.new(n, d)) end
  return lift(n)
end

-- The symbol of the given name (the same atom every time).
function M.sym(name)
  assert(type(name) == "string" and name ~= "", "symbol needs a name")
  local a = intern_atom("s:" .. name, { kind = "sym", name = name, sortkey = name })
  if not a.expr then
    a.deps = { [a.id] = true }
    a.expr = new({ [mono_make({ a.id }, { 1 })] = Q.ONE })
  end
  return a.expr
end

local function term_list(e)
  local list = {}
  for m, q in pairs(e.terms) do list[#list + 1] = { m, q } end
  return list
end

-- Terms in a deterministic, name-based order: { {mono, coef}, ... }.
local function sorted_terms(e)
  local list = e._sorted
  if list then return list end
  list = term_list(e)
  sort(list, function(x, y) return mono_sortkey(x[1]) < mono_sortkey(y[1]) end)
  e._sorted = list
  return list
end

-- Canonical string, equal for equal expressions (within one run).
function Expr:key()
  local k = self._key
  if k then return k end
  local m, q = next(self.terms)
  if m and next(self.terms, m) == nil then
    -- (one term, the most common coefficient: no list to sort)
    k = Q.tostring(q) .. "[" .. m.key .. "]"
    self._key = k
    return k
  end
  local list = term_list(self)
  sort(list, function(x, y) return x[1].key < y[1].key end)
  local parts = {}
  for i, t in ipairs(list) do parts[i] = Q.tostring(t[2]) .. "[" .. t[1].key .. "]" end
  k = concat(parts, "+")
  self._key = k
  return k
end

local function accumulate(acc, e, scale)
  for m, q in pairs(e.terms) do
    local v = scale and Q.mul(q, scale) or q
    local old = acc[m]
    if old then
      v = Q.add(old, v)
      if Q.is_zero(v) then v = nil end
    end
    acc[m] = v
  end
end

function M.add(a, b)
  a, b = lift(a), lift(b)
  if next(a.terms) == nil then return b end
  if next(b.terms) == nil then return a end
  local acc = {}
  accumulate(acc, a)
  accumulate(acc, b)
  return new(acc)
end

-- Sum of a list of expressions in one pass.
function M.sum(list)
  local acc = {}
  for _, e in ipairs(list) do accumulate(acc, lift(e)) end
  return new(acc)
end

function M.neg(a)
  a = lift(a)
  local t = {}
  for m, q in pairs(a.terms) do t[m] = Q.neg(q) end
  return new(t)
end

function M.sub(a, b)
  a, b = lift(a), lift(b)
  local acc = {}
  accumulate(acc, a)
  accumulate(acc, b, Q.MINUS_ONE)
  return new(acc)
end

-- acc += a * b, term by term (exact: the order of the terms does not
-- change the sum).
local function add_product(acc, a, b)
  for ma, qa in pairs(a.terms) do
    for mb, qb in pairs(b.terms) do
      local m = mono_mul(ma, mb)
      local v = Q.mul(qa, qb)
      local old = acc[m]
      if old then
        v = Q.add(old, v)
        if Q.is_zero(v) then v = nil end
      end
      acc[m] = v
    end
  end
end

function M.mul(a, b)
  local acc = {}
  add_product(acc, lift(a), lift(b))
  return new(acc)
end

-- The sum of the products a * b over list = { {a, b}, ... }, in one
-- pass: the value of summing the products one by one (the arithmetic is
-- exact), without an expression per product.
function M.sum_products(list)
  local acc = {}
  for _, ab in ipairs(list) do add_product(acc, lift(ab[1]), lift(ab[2])) end
  return new(acc)
end

-- Scale by a rational.
function M.scale(a, q)
  if Q.is_zero(q) then return ZERO end
  local t = {}
  for m, c in pairs(a.terms) do t[m] = Q.mul(c, q) end
  return new(t)
end

local function nterms(e)
  local n = 0
  for _ in pairs(e.terms) do n = n + 1 end
  return n
end

function Expr:nterms() return nterms(self) end

-- The single term of a one-term expression, or nil.
local function single(e)
  local m, q = next(e.terms)
  if m and next(e.terms, m) == nil then return m, q end
  return nil
end

local group

function M.pow(a, k)
  a = lift(a)
  if getmetatable(k) == Expr then
    local c = k:constant()
    if not c or not Q.is_integer(c) then error("only integer powers of expressions are supported (got " .. k:tostring() .. ")", 2) end
    k = c[1]
  end
  if math.type(k) ~= "integer" then
    local kk = math.tointeger(k)
    if not kk then error("only integer powers of expressions are supported (got " .. tostring(k) .. ")", 2) end
    k = kk
  end
  if k == 0 then return M.ONE end
  if k == 1 then return a end
  local m, q = single(a)
  if m then return new({ [mono_pow(m, k)] = Q.pow(q, k) }) end
  if next(a.terms) == nil then
    if k < 0 then error("division by zero", 2) end
    return ZERO
  end
  if k < 0 then return M.pow(group(a), k) end
  local r, base = M.ONE, a
  while k > 0 do
    if k % 2 == 1 then r = M.mul(r, base) end
    k = k // 2
    if k > 0 then base = M.mul(base, base) end
  end
  return r
end

function M.div(a, b)
  b = lift(b)
  if next(b.terms) == nil then error("division by zero", 2) end
  return M.mul(a, M.pow(b, -1))
end

Expr.__add = M.add
Expr.__sub = M.sub
Expr.__mul = M.mul
Expr.__div = M.div
Expr.__pow = M.pow
Expr.__unm = M.neg

function M.equal(a, b)
  a, b = lift(a), lift(b)
  if rawequal(a, b) then return true end
  local n = 0
  for m, q in pairs(a.terms) do
    local r = b.terms[m]
    if not r or not Q.eq(q, r) then return false end
    n = n + 1
  end
  return n == nterms(b)
end

Expr.__eq = function(a, b) return M.equal(a, b) end

function Expr:is_zero() return next(self.terms) == nil end

-- The rational value of a constant expression, or nil.
function Expr:constant()
  local m, q = single(self)
  if next(self.terms) == nil then return Q.ZERO end
  if m == ONE_MONO then return q end
  return nil
end

function Expr:is_const() return self:constant() ~= nil end

-- The atom of a bare symbol expression, or nil.
local function as_symbol(e)
  local m, q = single(e)
  if m and #m.ids == 1 and m.pows[1] == 1 and Q.is_one(q) then
    local a = atoms[m.ids[1]]
    if a.kind == "sym" then return a end
  end
  return nil
end

function Expr:symbol_name()
  local a = as_symbol(self)
  return a and a.name or nil
end

-- Set of symbol names the expression depends on (through function nodes too).
function Expr:symbols()
  local out = {}
  for m in pairs(self.terms) do
    for _, id in ipairs(m.ids) do
      for dep in pairs(atoms[id].deps) do out[atoms[dep].name] = true end
    end
  end
  return out
end

function Expr:depends_on(sym)
  local a = as_symbol(lift(sym))
  if not a then error("depends_on needs a symbol", 2) end
  for m in pairs(self.terms) do
    for _, id in ipairs(m.ids) do
      if atoms[id].deps[a.id] then return true end
    end
  end
  return false
end

------------------------------------------------------------------------
-- Function nodes
------------------------------------------------------------------------

-- Make (or find) the function atom fname(arg) and return it as an
-- expression.
local function fn_atom(fname, arg)
  local spec = functions[fname]
  local key = "f:" .. fname .. "(" .. arg:key() .. ")"
  local a = atom_by_key[key]
  if not a then
    local deps = {}
    for m in pairs(arg.terms) do
      for _, id in ipairs(m.ids) do
        for d in pairs(atoms[id].deps) do deps[d] = true end
      end
    end
    a = intern_atom(key, {
      kind = "fn", fname = fname, arg = arg, deps = deps,
      sortkey = "~" .. fname .. "(" .. arg:tostring() .. ")", spec = spec,
    })
    if fname == "sqrt" then have_sqrt = true end
    a.expr = new({ [mono_make({ a.id }, { 1 })] = Q.ONE })
  end
  return a.expr
end

-- A parenthesised sum kept as one factor, so that it can carry a negative
-- power.  A single term needs no group.
group = function(e)
  if single(e) then return e end
  return fn_atom("grp", e)
end

functions.grp = {
  eval = function(x) return x end,
  deriv = function() return M.ONE end,
}
functions.sin = {
  eval = math.sin,
  deriv = function(arg) return fn_atom("cos", arg) end,
  simplify = function(arg) if arg:is_zero() then return ZERO end end,
}
functions.cos = {
  eval = math.cos,
  deriv = function(arg) return -fn_atom("sin", arg) end,
  simplify = function(arg) if arg:is_zero() then return M.ONE end end,
}
functions.exp = {
  eval = math.exp,
  deriv = function(arg) return fn_atom("exp", arg) end,
  simplify = function(arg) if arg:is_zero() then return M.ONE end end,
}
functions.sqrt = {
  eval = math.sqrt,
  deriv = function(arg) return M.num(1, 2) * M.pow(fn_atom("sqrt", arg), -1) end,
  simplify = function(arg) if arg:is_zero() then return ZERO end end,
}

local function apply(fname)
  return function(x)
    x = lift(x)
    local simp = functions[fname].simplify
    local s = simp and simp(x)
    if s then return s end
    return fn_atom(fname, x)
  end
end

M.sin, M.cos, M.exp, M.sqrt = apply("sin"), apply("cos"), apply("exp"), apply("sqrt")

-- The terms with every sqrt(a)^k, |k| >= 2, written a^(k div 2) sqrt(a)^(k mod 2).
reduce_sqrt = function(terms)
  local parts = {}
  for m, q in pairs(terms) do
    if not m.sqrt_even then
      parts[#parts + 1] = setmetatable({ terms = { [m] = q } }, Expr)
    else
      local t = const(q)
      for i, id in ipairs(m.ids) do
        local a, p = atoms[id], m.pows[i]
        if a.fname == "sqrt" and (p >= 2 or p <= -2) then
          local r = p % 2
          t = M.mul(t, M.pow(a.arg, (p - r) // 2))
          if r ~= 0 then t = M.mul(t, a.expr) end
        else
          t = M.mul(t, M.pow(a.expr, p))
        end
      end
      parts[#parts + 1] = t
    end
  end
  local acc = {}
  for _, e in ipairs(parts) do accumulate(acc, e) end
  return setmetatable({ terms = acc }, Expr)
end

------------------------------------------------------------------------
-- Calculus and substitution
------------------------------------------------------------------------

-- d/ds of atom a (as an expression), by the chain rule through function nodes.
local function atom_diff(a, sid)
  if a.id == sid then return M.ONE end
  if not a.deps[sid] then return ZERO end
  local inner = a.arg:diff_atom(sid)
  if inner:is_zero() then return ZERO end
  return M.mul(a.spec.deriv(a.arg), inner)
end

function Expr:diff_atom(sid)
  local acc = {}
  for m, q in pairs(self.terms) do
    for i, id in ipairs(m.ids) do
      local a = atoms[id]
      if id == sid then
        local p = m.pows[i]
        local mm = mono_shift(m, id, -1)
        local v = Q.mul(q, Q.new(p))
        local old = acc[mm]
        if old then v = Q.add(old, v); if Q.is_zero(v) then v = nil end end
        acc[mm] = v
      elseif a.deps[sid] then
        -- p * a^(p-1) * a' * rest
        local p = m.pows[i]
        local da = atom_diff(a, sid)
        local rest = new({ [mono_shift(m, id, -1)] = Q.mul(q, Q.new(p)) })
        accumulate(acc, M.mul(rest, da))
      end
    end
  end
  return new(acc)
end

-- Derivative with respect to a symbol.
function Expr:diff(sym)
  local a = as_symbol(lift(sym))
  if not a then error("diff needs a symbol to differentiate by", 2) end
  return self:diff_atom(a.id)
end

-- Gradient with respect to a list of symbols, in one pass over the terms
-- when no function node depends on them (the common, polynomial case).
-- Returns a list of expressions, one per symbol.
function Expr:gradient(syms)
  local index, ids = {}, {}
  for i, s in ipairs(syms) do
    local a = as_symbol(lift(s))
    if not a then error("gradient needs symbols", 2) end
    index[a.id] = i
    ids[i] = a.id
  end
  local accs = {}
  local slow = {}
  for m, q in pairs(self.terms) do
    for k, id in ipairs(m.ids) do
      local i = index[id]
      if i then
        local mm = mono_shift(m, id, -1)
        local v = Q.mul(q, Q.new(m.pows[k]))
        local acc = accs[i]
        if not acc then acc = {}; accs[i] = acc end
        local old = acc[mm]
        if old then v = Q.add(old, v); if Q.is_zero(v) then v = nil end end
        acc[mm] = v
      elseif atoms[id].kind == "fn" then
        for dep in pairs(atoms[id].deps) do
          if index[dep] then slow[index[dep]] = true end
        end
      end
    end
  end
  local out = {}
  for i = 1, #syms do
    if slow[i] then out[i] = self:diff_atom(ids[i])
    elseif accs[i] then out[i] = new(accs[i])
    else out[i] = ZERO end
  end
  return out
end

-- Hessian: H[i][j] = d2 e / (d xi d xj), symmetric by construction.
function Expr:hessian(syms)
  local g = self:gradient(syms)
  local H = {}
  for i = 1, #syms do H[i] = g[i]:gradient(syms) end
  return H
end

-- Substitute symbols: map from symbol name to expression (or number).
function Expr:subs(map)
  local images = {}
  for name, v in pairs(map) do
    local a = atom_by_key["s:" .. name]
    if a then images[a.id] = lift(v) end
  end
  local function atom_image(a)
    if images[a.id] then return images[a.id] end
    if a.kind == "sym" then return nil end
    for d in pairs(a.deps) do
      if images[d] then
        local arg = a.arg:subs(map)
        if a.fname == "grp" then return group(arg) end
        return apply(a.fname)(arg)
      end
    end
    return nil
  end
  local acc = {}
  for m, q in pairs(self.terms) do
    local touched = false
    for _, id in ipairs(m.ids) do
      if atom_image(atoms[id]) then touched = true break end
    end
    if not touched then
      accumulate(acc, new({ [m] = q }))
    else
      local t = const(q)
      for k, id in ipairs(m.ids) do
        local img = atom_image(atoms[id]) or atoms[id].expr
        t = M.mul(t, M.pow(img, m.pows[k]))
      end
      accumulate(acc, t)
    end
  end
  return new(acc)
end

-- Coefficient of sym^k (k >= 1, or 0 for the part free of sym), for
-- expressions polynomial in sym.  Errors if sym occurs inside a function.
function Expr:coeff(sym, k)
  local a = as_symbol(lift(sym))
  if not a then error("coeff needs a symbol", 2) end
  k = k or 1
  local acc = {}
  for m, q in pairs(self.terms) do
    local p = mono_power_of(m, a.id)
    for _, id in ipairs(m.ids) do
      if id ~= a.id and atoms[id].deps[a.id] then
        error("coeff: " .. a.name .. " occurs inside " .. atoms[id].fname .. "()", 2)
      end
    end
    if p == k then
      local mm = p == 0 and m or mono_shift(m, a.id, -p)
      acc[mm] = q
    end
  end
  return new(acc)
end

-- Numeric value; values maps symbol names to numbers.  Terms are summed
-- in their printing order, so a value is the same bits in every run.
function Expr:eval(values)
  local total = 0.0
  for _, t in ipairs(sorted_terms(self)) do
    local m, q = t[1], t[2]
    local v = Q.tonumber(q)
    for k, id in ipairs(m.ids) do
      local a = atoms[id]
      local x
      if a.kind == "sym" then
        x = values[a.name]
        if x == nil then error("no value for symbol '" .. a.name .. "'", 0) end
      else
        x = a.spec.eval(a.arg:eval(values))
      end
      v = v * x ^ m.pows[k]
    end
    total = total + v
  end
  return total
end

------------------------------------------------------------------------
-- Printers
------------------------------------------------------------------------

-- Shared printer: style = { name(atom) -> string, num(rational) -> string,
-- pow(base, k) -> string, call(fname, argstring) -> string, mul, frac }.
local function render(e, style)
  local list = sorted_terms(e)
  if #list == 0 then return style.zero end
  local out = {}
  for i, t in ipairs(list) do
    local m, q = t[1], t[2]
    local sign = Q.sign(q) < 0 and "-" or "+"
    q = Q.abs(q)
    local numf, denf = {}, {}
    if q[1] ~= 1 or (#m.ids == 0 and q[2] == 1) then numf[1] = style.int(q[1]) end
    if q[2] ~= 1 then denf[1] = style.int(q[2]) end
    local order = {}
    for k, id in ipairs(m.ids) do order[k] = { atoms[id], m.pows[k] } end
    sort(order, function(x, y) return x[1].sortkey < y[1].sortkey end)
    for _, ap in ipairs(order) do
      local a, p = ap[1], ap[2]
      local base
      if a.kind == "sym" then base = style.name(a)
      elseif a.fname == "grp" then base = "(" .. render(a.arg, style) .. ")"
      else base = style.call(a.fname, render(a.arg, style)) end
      if p > 0 then numf[#numf + 1] = style.pow(base, p)
      else denf[#denf + 1] = style.pow(base, -p) end
    end
    if #numf == 0 then numf[1] = style.int(1) end
    local body = style.product(numf, denf)
    if i == 1 then
      out[1] = (sign == "-" and "-" or "") .. body
    else
      out[#out + 1] = " " .. sign .. " " .. body
    end
  end
  return concat(out)
end

local function plain_product(numf, denf, mulop)
  local s = concat(numf, mulop)
  if #denf == 0 then return s end
  local d = concat(denf, mulop)
  if #denf > 1 then d = "(" .. d .. ")" end
  return s .. "/" .. d
end

local function plain_style(namefn)
  return {
    zero = "0",
    int = function(n) return tostring(n) end,
    name = namefn or function(a) return a.name end,
    pow = function(b, k) if k == 1 then return b end return b .. "^" .. k end,
    call = function(f, s) return f .. "(" .. s .. ")" end,
    product = function(n, d) return plain_product(n, d, "*") end,
  }
end

-- Plain text: "C_FR*a - K_FR*e/2"; parses back as Lua, or as SymPy with ^ for **.
function Expr:tostring(namefn) return render(self, plain_style(namefn)) end
Expr.__tostring = function(e) return e:tostring() end

-- Lua source; namefn maps an atom to the Lua expression for its symbol.
function Expr:to_lua(namefn)
  local st = plain_style(namefn)
  st.int = function(n) return string.format("%d", n) end
  st.call = function(f, s) return "math." .. f .. "(" .. s .. ")" end
  return render(self, st)
end

-- C source in doubles: integer powers expanded into products.
function Expr:to_c(namefn)
  local st = plain_style(namefn)
  st.zero = "0.0"
  st.int = function(n) return string.format("%d.0", n) end
  st.pow = function(b, k)
    if k == 1 then return b end
    local r = {}
    for i = 1, k do r[i] = b end
    return "(" .. concat(r, "*") .. ")"
  end
  return render(self, st)
end

local greek = {
  alpha = true, beta = true, gamma = true, delta = true, epsilon = true,
  zeta = true, eta = true, theta = true, iota = true, kappa = true,
  lambda = true, mu = true, nu = true, xi = true, pi = true, rho = true,
  sigma = true, tau = true, phi = true, chi = true, psi = true, omega = true,
}

-- LaTeX for a symbol name: m_FR -> m_{FR}, theta_x -> \theta_{x}.
function M.latex_name(name)
  local base, sub = name:match("^([^_]+)_(.+)$")
  if not base then base = name end
  if greek[base] then base = "\\" .. base end
  if sub then
    sub = sub:gsub("_", ",")
    if greek[sub] then sub = "\\" .. sub end
    return base .. "_{" .. sub .. "}"
  end
  return base
end

function Expr:to_latex(namefn)
  local st = {
    zero = "0",
    int = function(n) return tostring(n) end,
    name = namefn or function(a) return M.latex_name(a.name) end,
    pow = function(b, k) if k == 1 then return b end return "{" .. b .. "}^{" .. k .. "}" end,
    call = function(f, s)
      if f == "sqrt" then return "\\sqrt{" .. s .. "}" end
      return "\\" .. f .. "\\left(" .. s .. "\\right)"
    end,
    product = function(n, d)
      local s = concat(n, " ")
      if #d == 0 then return s end
      return "\\frac{" .. s .. "}{" .. concat(d, " ") .. "}"
    end,
  }
  return render(self, st)
end

-- The sign (1 or -1) of the first term in printing order (0 for zero):
-- the emitters' canonical sign, without building the term list.
function Expr:lead_sign()
  local m, q = next(self.terms)
  if m and next(self.terms, m) == nil then return Q.sign(q) end
  local list = sorted_terms(self)
  if #list == 0 then return 0 end
  return Q.sign(list[1][2])
end

-- Terms for emitters: list of { coef = rational, factors = { {atom, power}, ... } }
-- in the deterministic printing order.
function Expr:term_list()
  local out = {}
  for i, t in ipairs(sorted_terms(self)) do
    local m = t[1]
    local f = {}
    for k, id in ipairs(m.ids) do f[k] = { atom = atoms[id], power = m.pows[k] } end
    sort(f, function(x, y) return x.atom.sortkey < y.atom.sortkey end)
    out[i] = { coef = t[2], factors = f }
  end
  return out
end

-- Parse a string written with symbol names, numbers, + - * / ^ ( ) and
-- sin cos sqrt exp, by Lua's own parser in an environment where every free
-- name is a symbol.
function M.parse(s)
  local env = setmetatable({
    sin = M.sin, cos = M.cos, sqrt = M.sqrt, exp = M.exp,
    __n = function(lit) return const(Q.from_number(tonumber(lit))) end,
  }, { __index = function(_, k) return M.sym(k) end })
  -- number literals become exact rationals (so 2/3 stays 2/3)
  local text = s:gsub("()(%d+%.?%d*[eE]?[-+]?%d*)", function(pos, lit)
    local before = pos > 1 and s:sub(pos - 1, pos - 1) or ""
    if before:match("[%w_.]") then return nil end
    return '__n("' .. lit .. '")'
  end)
  local chunk, err = load("return " .. text, "=expression", "t", env)
  if not chunk then error("cannot parse expression '" .. s .. "': " .. err, 2) end
  local ok, v = pcall(chunk)
  if not ok then error("cannot parse expression '" .. s .. "': " .. tostring(v), 2) end
  return lift(v)
end

M.Q = Q

return M
