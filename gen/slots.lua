-- gen/slots.lua: a large model's work-vector slots as a program.
--
-- precompute() fills the work vector w once per case.  A 200-DOF model
-- has some 1400 slots, and as C statements (built without optimisation)
-- they were a tenth of the model's compile.  Here each slot's C
-- expression, the very text gen/cgen.lua would print, is parsed as C
-- parses it (unary minus first, then * and /, then + and -, each left to
-- right; parentheses) into a program for a small stack machine that
-- gen/cgen.lua prints once into the generated file (eval_slots).  The
-- machine does the same double operations in the same order as the C
-- expression, so w holds the same bits.  An expression with anything else
-- (a function call: sqrt, sin, ...) stays a C statement.

local M = {}

-- Operation codes of the machine (the C switch of cgen's eval_slots).
-- A binary operation whose right operand is a name or a constant pushed
-- just before it is one operation (ADDV i: the top plus v[i], and so on):
-- half the dispatches.
M.OP = { END = 0, VAR = 1, CONST = 2, ADD = 3, SUB = 4, MUL = 5, DIV = 6, NEG = 7, STORE = 8,
         ADDV = 9, SUBV = 10, MULV = 11, DIVV = 12, ADDK = 13, SUBK = 14, MULK = 15, DIVK = 16 }
local OP = M.OP
local FUSED = {
  [OP.VAR] = { [OP.ADD] = OP.ADDV, [OP.SUB] = OP.SUBV, [OP.MUL] = OP.MULV, [OP.DIV] = OP.DIVV },
  [OP.CONST] = { [OP.ADD] = OP.ADDK, [OP.SUB] = OP.SUBK, [OP.MUL] = OP.MULK, [OP.DIV] = OP.DIVK },
}

-- The tokens of a C expression: { kind = "num"|"name"|"op", text }, or nil
-- for text outside the subset (a function call, any other character).
local find, byte, sub = string.find, string.byte, string.sub
local OPS = { [40] = "(", [41] = ")", [42] = "*", [43] = "+", [45] = "-", [47] = "/" }
local function tokens(text)
  local list, n, pos, len = {}, 0, 1, #text
  while pos <= len do
    local b = byte(text, pos)
    if b == 32 then
      pos = pos + 1
    elseif OPS[b] then
      n = n + 1; list[n] = { kind = "op", text = OPS[b] }
      pos = pos + 1
    else
      local s, e = find(text, "^[%a_][%w_]*", pos)
      if s then
        if byte(text, e + 1) == 40 then return nil end -- a call
        n = n + 1; list[n] = { kind = "name", text = sub(text, s, e) }
      else
        s, e = find(text, "^%d+%.?%d*[eE][-+]?%d+", pos)
        if not s then s, e = find(text, "^%d+%.?%d*", pos) end
        if not s then return nil end
        n = n + 1; list[n] = { kind = "num", text = sub(text, s, e) }
      end
      pos = e + 1
    end
  end
  return list
end

-- A program under construction: code (a list of integers), the names and
-- constants it reads (each once, in order of first use), and the deepest
-- stack it needs.
function M.new()
  return { code = {}, names = {}, name_index = {}, consts = {}, const_index = {}, depth = 0, stores = 0 }
end

-- The 0-based index of text in list (with its index table), appended at
-- its first use.
local function intern(list, index, text)
  local k = index[text]
  if not k then
    k = #list
    list[k + 1] = text
    index[text] = k
  end
  return k
end

-- Append the program that stores C expression text into w[slot]; false
-- (and nothing appended) when the text is outside the machine's subset.
function M.add(prog, slot, text)
  local toks = tokens(text)
  if not toks then return false end
  local code, pos, sp, depth, last = {}, 1, 0, 0, nil
  local function push(op, arg)
    local fused = last and FUSED[code[last]] and FUSED[code[last]][op]
    if fused then
      code[last] = fused -- (its operand stays)
      last = nil
      return
    end
    last = #code + 1
    code[#code + 1] = op
    if arg then code[#code + 1] = arg end
  end
  local function grow(d)
    sp = sp + d
    if sp > depth then depth = sp end
  end
  local function peek() return toks[pos] end
  local expr
  -- primary := number | name | ( expr )
  local function primary()
    local t = toks[pos]
    if not t then return false end
    pos = pos + 1
    if t.kind == "num" then
      push(OP.CONST, intern(prog.consts, prog.const_index, t.text)); grow(1)
      return true
    elseif t.kind == "name" then
      push(OP.VAR, intern(prog.names, prog.name_index, t.text)); grow(1)
      return true
    elseif t.text == "(" then
      if not expr() then return false end
      local close = toks[pos]
      if not (close and close.text == ")") then return false end
      pos = pos + 1
      return true
    end
    return false
  end
  -- unary := - unary | primary (C: tighter than * and /)
  local function unary()
    local t = peek()
    if t and t.kind == "op" and t.text == "-" then
      pos = pos + 1
      if not unary() then return false end
      push(OP.NEG)
      return true
    end
    return primary()
  end
  -- term := unary { (* | /) unary }, left to right
  local function term()
    if not unary() then return false end
    while true do
      local t = peek()
      if not (t and t.kind == "op" and (t.text == "*" or t.text == "/")) then return true end
      pos = pos + 1
      if not unary() then return false end
      push(t.text == "*" and OP.MUL or OP.DIV); grow(-1)
    end
  end
  -- expr := term { (+ | -) term }, left to right
  expr = function()
    if not term() then return false end
    while true do
      local t = peek()
      if not (t and t.kind == "op" and (t.text == "+" or t.text == "-")) then return true end
      pos = pos + 1
      if not term() then return false end
      push(t.text == "+" and OP.ADD or OP.SUB); grow(-1)
    end
  end
  if not expr() or pos <= #toks or sp ~= 1 then return false end
  push(OP.STORE, slot)
  table.move(code, 1, #code, #prog.code + 1, prog.code)
  if depth > prog.depth then prog.depth = depth end
  prog.stores = prog.stores + 1
  return true
end

-- Run a program in Lua on values (name -> number) into a table w (the
-- machine of eval_slots, for the tests).
function M.run(prog, values, w)
  local st, sp, pc, code = {}, 0, 1, prog.code
  while true do
    local op = code[pc]
    pc = pc + 1
    if op == OP.END then return w
    elseif op == OP.VAR then sp = sp + 1; st[sp] = values[prog.names[code[pc] + 1]]; pc = pc + 1
    elseif op == OP.CONST then sp = sp + 1; st[sp] = tonumber(prog.consts[code[pc] + 1]); pc = pc + 1
    elseif op == OP.ADD then st[sp - 1] = st[sp - 1] + st[sp]; sp = sp - 1
    elseif op == OP.SUB then st[sp - 1] = st[sp - 1] - st[sp]; sp = sp - 1
    elseif op == OP.MUL then st[sp - 1] = st[sp - 1] * st[sp]; sp = sp - 1
    elseif op == OP.DIV then st[sp - 1] = st[sp - 1] / st[sp]; sp = sp - 1
    elseif op == OP.NEG then st[sp] = -st[sp]
    elseif op == OP.STORE then w[code[pc]] = st[sp]; sp = sp - 1; pc = pc + 1
    elseif op >= OP.ADDV and op <= OP.DIVK then
      local x = op <= OP.DIVV and values[prog.names[code[pc] + 1]] or tonumber(prog.consts[code[pc] + 1])
      local f = (op - OP.ADDV) % 4
      if f == 0 then st[sp] = st[sp] + x elseif f == 1 then st[sp] = st[sp] - x
      elseif f == 2 then st[sp] = st[sp] * x else st[sp] = st[sp] / x end
      pc = pc + 1
    else error("slots: bad operation " .. tostring(op)) end
  end
end

-- Finish a program (its END).
function M.finish(prog)
  prog.code[#prog.code + 1] = OP.END
  return prog
end

return M
