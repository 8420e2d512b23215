-- gen/dag.lua: a computation graph for the C emitter, with common-
-- subexpression elimination by hash-consing.
--
-- Nodes are leaves (a C expression such as x[3] or w[7]), rational
-- constants, signed sums, products, and selects (c >= d ? a : b).  Building
-- the same node twice returns the first, so a quantity used by several
-- outputs is computed once.  emit() writes the statements for a set of
-- roots through gen.writer: only the nodes the roots reach, a named local
-- for every node used more than once (or given a name), everything else
-- inlined, in creation order (which is a topological order).
-- emit_pieces() returns the same statements in the order the roots need
-- them, cut into pieces that share values through a scratch array (a
-- large model's functions, one C function per piece).

local Q = require "gen.rational"

local M = {}
local G = {}
G.__index = G

function M.new()
  return setmetatable({ nodes = {}, bykey = {}, names = {} }, G)
end

local function intern(g, key, fields)
  local n = g.bykey[key]
  if n then return n end
  fields.key = key
  fields.id = #g.nodes + 1
  g.nodes[fields.id] = fields
  g.bykey[key] = fields
  return fields
end

-- A leaf: text is its C expression; decl (optional) is the local
-- declaration that introduces it, e.g. "const double z_FR = x[0];".
function G:leaf(text, decl)
  return intern(self, "L:" .. text, { op = "leaf", text = text, decl = decl })
end

function G:const(q)
  if type(q) == "number" then q = Q.from_number(q) end
  return intern(self, "K:" .. Q.tostring(q), { op = "const", value = q, text = Q.to_c(q) })
end

function G:is_zero(n) return n.op == "const" and Q.is_zero(n.value) end
function G:is_one(n) return n.op == "const" and Q.is_one(n.value) end

-- Signed sum: list of { sign (1 | -1), node }.  Zero terms are dropped; a
-- single positive term is the term itself.
function G:sum(list)
  local terms = {}
  for _, t in ipairs(list) do
    local s, n = t[1], t[2]
    if not self:is_zero(n) then
      if n.op == "neg" then s, n = -s, n.arg end
      terms[#terms + 1] = { s, n }
    end
  end
  if #terms == 0 then return self:const(0) end
  if #terms == 1 and terms[1][1] == 1 then return terms[1][2] end
  if #terms == 1 then return self:neg(terms[1][2]) end
  -- a positive term first reads better ("b - a", not "-a + b")
  if terms[1][1] < 0 then
    for i = 2, #terms do
      if terms[i][1] > 0 then
        table.insert(terms, 1, table.remove(terms, i))
        break
      end
    end
  end
  local parts = {}
  for i, t in ipairs(terms) do parts[i] = (t[1] > 0 and "+" or "-") .. t[2].id end
  return intern(self, "S:" .. table.concat(parts, ","), { op = "sum", terms = terms })
end

function G:neg(n)
  if self:is_zero(n) then return n end
  if n.op == "neg" then return n.arg end
  if n.op == "const" then return self:const(Q.neg(n.value)) end
  return intern(self, "N:" .. n.id, { op = "neg", arg = n })
end

function G:mul(a, b)
  if self:is_zero(a) or self:is_zero(b) then return self:const(0) end
  if self:is_one(a) then return b end
  if self:is_one(b) then return a end
  if a.op == "const" and b.op == "const" then return self:const(Q.mul(a.value, b.value)) end
  if a.op == "const" and Q.eq(a.value, Q.MINUS_ONE) then return self:neg(b) end
  if b.op == "const" and Q.eq(b.value, Q.MINUS_ONE) then return self:neg(a) end
  if a.op == "neg" then return self:neg(self:mul(a.arg, b)) end
  if b.op == "neg" then return self:neg(self:mul(a, b.arg)) end
  -- canonical order for commutative products (constants first)
  if b.op == "const" or (a.op ~= "const" and b.id < a.id) then a, b = b, a end
  return intern(self, "M:" .. a.id .. "," .. b.id, { op = "mul", a = a, b = b })
end

-- c >= d ? a : b
function G:select(c, d, a, b)
  if a == b then return a end
  return intern(self, "Q:" .. c.id .. "," .. d.id .. "," .. a.id .. "," .. b.id,
    { op = "select", c = c, d = d, a = a, b = b })
end

-- A call of a one-argument C function (sqrt, ...).
function G:call(fname, a)
  return intern(self, "F:" .. fname .. "," .. a.id, { op = "call", fname = fname, arg = a })
end

-- Give node n a preferred local name (it will be a local if emitted).
function G:name(n, name)
  if n.op == "leaf" or n.op == "const" then return n end
  if not n.local_name then
    local base, k = name, 1
    while self.names[name] do k = k + 1; name = base .. "_" .. k end
    self.names[name] = true
    n.local_name = name
  end
  return n
end

local function children(n)
  if n.op == "sum" then
    local c = {}
    for i, t in ipairs(n.terms) do c[i] = t[2] end
    return c
  elseif n.op == "mul" then return { n.a, n.b }
  elseif n.op == "neg" or n.op == "call" then return { n.arg }
  elseif n.op == "select" then return { n.c, n.d, n.a, n.b }
  end
  return {}
end

-- Rendering precedence: 1 additive, 2 multiplicative, 3 atom.
local function render(n, ctx, locals)
  if locals[n] then return locals[n] end
  if n.op == "leaf" or n.op == "const" then
    if n.op == "const" and Q.sign(n.value) < 0 and ctx > 1 then return "(" .. n.text .. ")" end
    return n.text
  end
  local s, prec
  if n.op == "sum" then
    local parts = {}
    for i, t in ipairs(n.terms) do
      local r = render(t[2], 1.5, locals)
      if i == 1 then parts[1] = (t[1] < 0 and "-" or "") .. r
      else parts[#parts + 1] = (t[1] < 0 and " - " or " + ") .. r end
    end
    s, prec = table.concat(parts), 1
  elseif n.op == "neg" then
    s, prec = "-" .. render(n.arg, 2.5, locals), 2
  elseif n.op == "mul" then
    s, prec = render(n.a, 2, locals) .. "*" .. render(n.b, 2.5, locals), 2
  elseif n.op == "call" then
    s, prec = n.fname .. "(" .. render(n.arg, 0, locals) .. ")", 3
  elseif n.op == "select" then
    s = render(n.c, 1.5, locals) .. " >= " .. render(n.d, 1.5, locals) .. " ? " ..
        render(n.a, 1, locals) .. " : " .. render(n.b, 1, locals)
    prec = 0
  end
  if prec < ctx then return "(" .. s .. ")" end
  return s
end

-- The nodes the roots reach, how often each is used (by other reached
-- nodes and by the roots), and the floating-point operations of the
-- reached nodes (a cost measure).
local function reached(self, roots)
  local reach, uses = {}, {}
  local function visit(n)
    uses[n] = (uses[n] or 0) + 1
    if reach[n] then return end
    reach[n] = true
    for _, c in ipairs(children(n)) do visit(c) end
  end
  for _, r in ipairs(roots) do visit(r[2]) end
  local flops = 0
  for _, n in ipairs(self.nodes) do
    if reach[n] then
      if n.op == "sum" then flops = flops + #n.terms - 1
      elseif n.op == "mul" or n.op == "neg" or n.op == "select" or n.op == "call" then flops = flops + 1 end
    end
  end
  return reach, uses, flops
end

-- Whether a reached node gets a named local (used more than once, or
-- given a name) rather than being inlined into its one user.
local function is_local(n, uses)
  return n.op ~= "leaf" and n.op ~= "const" and (n.local_name ~= nil or uses[n] > 1)
end

-- Emit statements computing roots = { {target, node}, ... } (target is a
-- C lvalue such as "dxdt[8]") through writer w.  Returns the number of
-- floating-point operations in the emitted code (a cost measure).
function G:emit(w, roots)
  local reach, uses, flops = reached(self, roots)
  local locals = {}
  local decls = {}
  for _, n in ipairs(self.nodes) do
    if reach[n] then
      if n.op == "leaf" and n.decl and not decls[n.decl] then
        decls[n.decl] = true
        w:line("%s", n.decl)
      end
    end
  end
  local counter = 0
  for _, n in ipairs(self.nodes) do
    if reach[n] and is_local(n, uses) then
      local name = n.local_name
      if not name then counter = counter + 1; name = "t" .. counter end
      w:line("const double %s = %s;", name, render(n, 0, locals))
      locals[n] = name
    end
  end
  for _, r in ipairs(roots) do
    w:line("%s = %s;", r[1], render(r[2], 0, locals))
  end
  return flops
end

-- The statements of emit() in the order the roots need them (depth
-- first, root by root): { node, target (a root's lvalue, or nil for a
-- local), refs (the locals and leaves its expression reads) }.  A value
-- is then computed just before its first use, not with every value of
-- its kind at the top: GCC's register allocator, combiner and dead-store
-- passes grow faster than the live values of a function, and a large
-- model's right-hand side runs faster too.
local function schedule(roots, uses)
  local list, done = {}, {}
  local define
  -- the locals and leaves an inlined expression reads, defining the locals
  local function collect(n, refs)
    for _, c in ipairs(children(n)) do
      if c.op == "leaf" then refs[#refs + 1] = c
      elseif is_local(c, uses) then define(c); refs[#refs + 1] = c
      elseif c.op ~= "const" then collect(c, refs) end
    end
  end
  define = function(n)
    if done[n] then return end
    done[n] = true
    local refs = {}
    collect(n, refs)
    list[#list + 1] = { node = n, refs = refs }
  end
  for _, r in ipairs(roots) do
    local n, refs = r[2], {}
    if n.op == "leaf" then refs[1] = n
    elseif is_local(n, uses) then define(n); refs[1] = n
    elseif n.op ~= "const" then collect(n, refs) end
    list[#list + 1] = { node = n, target = r[1], refs = refs }
  end
  return list
end

-- The statements of emit() for one function split into pieces of at most
-- size statements each (a large model: each piece becomes its own C
-- function, and GCC's time grows faster than a function's size), in the
-- order of schedule().  A local one piece computes and a later one reads
-- passes through the scratch array s (s[k] = name; after it is computed,
-- const double name = s[k]; at the top of the reader); each piece
-- declares the leaves it reads.  The statements and their operands are
-- those emit() writes, so the numbers are the same bits.  Returns the
-- pieces (a list of line lists), the scratch length and the flops.
function G:emit_pieces(roots, size)
  local _, uses, flops = reached(self, roots)
  local list = schedule(roots, uses)
  local piece_of = {}
  for k, st in ipairs(list) do
    st.piece = (k - 1) // size + 1
    if not st.target then piece_of[st.node] = st.piece end
  end
  -- scratch slots: the locals read by a later piece than their own
  local slot_of, n_slot = {}, 0
  for _, st in ipairs(list) do
    for _, c in ipairs(st.refs) do
      local p = piece_of[c]
      if p and p < st.piece and not slot_of[c] then slot_of[c] = n_slot; n_slot = n_slot + 1 end
    end
  end
  local pieces, locals, counter = {}, {}, 0
  local current, declared
  for _, st in ipairs(list) do
    if st.piece ~= #pieces then
      current = {}
      pieces[#pieces + 1] = current
      declared = {}
      current.head, current.loads, current.body = {}, {}, {}
    end
    for _, c in ipairs(st.refs) do
      if not declared[c] then
        declared[c] = true
        if c.op == "leaf" then
          if c.decl then current.head[#current.head + 1] = c.decl end
        elseif piece_of[c] ~= st.piece then
          current.loads[#current.loads + 1] = string.format("const double %s = s[%d];", locals[c], slot_of[c])
        end
      end
    end
    local n = st.node
    if st.target then
      current.body[#current.body + 1] = string.format("%s = %s;", st.target, render(n, 0, locals))
    else
      local name = n.local_name
      if not name then counter = counter + 1; name = "t" .. counter end
      current.body[#current.body + 1] = string.format("const double %s = %s;", name, render(n, 0, locals))
      locals[n] = name
      declared[n] = true
      if slot_of[n] then current.body[#current.body + 1] = string.format("s[%d] = %s;", slot_of[n], name) end
    end
  end
  local out = {}
  for k, p in ipairs(pieces) do
    local lines = {}
    for _, l in ipairs(p.head) do lines[#lines + 1] = l end
    for _, l in ipairs(p.loads) do lines[#lines + 1] = l end
    for _, l in ipairs(p.body) do lines[#lines + 1] = l end
    out[k] = lines
  end
  return out, n_slot, flops
end

-- The roots of a variant of a function in which every select that
-- collapse(node) picks is its first branch (c >= d ? a : b -> a): the
-- variant where those selects' two branches are known to be the same
-- number (a bilinear law at ratio 1, gen/lower.lua).  The nodes above a
-- collapsed select are built anew with the same operands in the same
-- order (no normalisation: a sum keeps its terms, even a zero one, a
-- product its operand order), so every other operation is the same and
-- the variant gives the bits of the original wherever the branches
-- agree.  A new node keeps its original's local name.
function G:collapse(roots, collapse)
  local map, count = {}, #self.nodes
  local function get(n) return map[n] or n end
  local function raw(key, fields, like)
    local n = intern(self, key, fields)
    if n.id > count and not n.local_name then n.local_name = like.local_name end
    return n
  end
  for id = 1, count do
    local n, m = self.nodes[id], nil
    if n.op == "sum" then
      local terms, parts, changed = {}, {}, false
      for i, t in ipairs(n.terms) do
        local c = get(t[2])
        changed = changed or c ~= t[2]
        terms[i] = { t[1], c }
        parts[i] = (t[1] > 0 and "+" or "-") .. c.id
      end
      if changed then m = raw("S:" .. table.concat(parts, ","), { op = "sum", terms = terms }, n) end
    elseif n.op == "mul" then
      local a, b = get(n.a), get(n.b)
      if a ~= n.a or b ~= n.b then m = raw("M:" .. a.id .. "," .. b.id, { op = "mul", a = a, b = b }, n) end
    elseif n.op == "neg" or n.op == "call" then
      local a = get(n.arg)
      if a ~= n.arg then
        m = n.op == "neg" and raw("N:" .. a.id, { op = "neg", arg = a }, n)
            or raw("F:" .. n.fname .. "," .. a.id, { op = "call", fname = n.fname, arg = a }, n)
      end
    elseif n.op == "select" then
      if collapse(n) then
        m = get(n.a)
      else
        local c, d, a, b = get(n.c), get(n.d), get(n.a), get(n.b)
        if c ~= n.c or d ~= n.d or a ~= n.a or b ~= n.b then
          m = raw("Q:" .. c.id .. "," .. d.id .. "," .. a.id .. "," .. b.id, { op = "select", c = c, d = d, a = a, b = b }, n)
        end
      end
    end
    if m ~= nil and m ~= n then map[n] = m end
  end
  local out = {}
  for i, r in ipairs(roots) do out[i] = { r[1], get(r[2]) } end
  return out
end

-- The C expression of a node with no locals (for one-off expressions).
function G:render(n) return render(n, 0, {}) end

return M
