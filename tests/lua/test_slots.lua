-- tests/lua/test_slots.lua: gen/slots.lua, a large model's work-vector
-- slots as a stack-machine program.  The program must do the operations
-- of the C text in C's order: Lua parses + - * / and unary minus with C's
-- precedence and associativity and computes in IEEE doubles, so the
-- program run by the Lua machine must give the bits of Lua evaluating the
-- same text.  (The C machine is checked in test_cgen.lua: a large model's
-- code against the plain emission, bit for bit.)
local T = require "testlib"
local slots = require "gen.slots"
local models = require "hd.models"
local dsl = require "gen.dsl"
local derive = require "gen.derive"
local lower = require "gen.lower"

math.randomseed(16)

-- random values for the names of a program, and the text evaluated by Lua
local function values_for(prog)
  local v = {}
  for _, name in ipairs(prog.names) do v[name] = (math.random() - 0.3) * 10 ^ math.random(-3, 4) end
  return v
end
local function lua_value(text, v)
  local chunk = assert(load("return " .. text, "=slot", "t", setmetatable({}, { __index = v })))
  return chunk()
end

-- every slot of two large models parses, and computes the same bits
for _, spec in ipairs({ { "units6", require("hd.benchmark").units_source(6) },
                        { "chain_large", require("hd.benchmark").chain_source(45) } }) do
  local m = dsl.load_string(spec[2], spec[1] .. ".lua", { resolve = models.resolver(true) })
  derive.derive(m)
  local ctx = lower.lower(m)
  local namefn = function(a)
    if a.name:match("^__minv_") then return "minv_" .. a.name:sub(8) end
    if a.name:match("^__delta0_") then return "delta0_" .. a.name:sub(10) end
    return "p_" .. a.name
  end
  local prog, texts, parsed = slots.new(), {}, 0
  for idx, e in ipairs(ctx.slots) do
    texts[idx - 1] = e:to_c(namefn)
    if slots.add(prog, idx - 1, texts[idx - 1]) then parsed = parsed + 1 end
  end
  slots.finish(prog)
  T.eq(parsed, #ctx.slots, spec[1] .. ": every work-vector slot is a program")
  local same, worst = true, nil
  for _ = 1, 20 do
    local v = values_for(prog)
    local w = slots.run(prog, v, {})
    for k, text in pairs(texts) do
      if w[k] ~= lua_value(text, v) then same, worst = false, text end
    end
  end
  T.ok(same, spec[1] .. ": the program gives the bits of the C text, at 20 random values", worst)
end

-- C's precedence and associativity, operand fusion, the depth
do
  local cases = {
    "a*b*c/d", "-a*b/c - d*e + f", "a - b - c", "a/b/c", "a/(b*c)", "(a + b)*(c - d)/(e*e*e)",
    "-(a + b)*c", "- -a - b", "3.0*a*b/20.0 - 5.0", "a - (b - (c - (d - e)))", "(1.0/3.0)*a",
  }
  local all = true
  for _, text in ipairs(cases) do
    local prog = slots.new()
    local ok = slots.add(prog, 0, text)
    slots.finish(prog)
    for _ = 1, 50 do
      local v = { a = math.random() * 7, b = math.random() - 0.5, c = math.random() * 1e3, d = math.random() * 1e-3 + 0.1,
                  e = math.random() + 0.5, f = math.random() * 3 }
      if not ok or slots.run(prog, v, {})[0] ~= lua_value(text, v) then all = false end
    end
    if not all then T.ok(false, "program of " .. text) break end
  end
  T.ok(all, string.format("%d expressions with C's precedence give Lua's bits", #cases))
  local prog = slots.new()
  slots.add(prog, 3, "a*b*c")
  T.eq(#prog.code, 8, "a*b*c is VAR a, MULV b, MULV c, STORE 3 (a name or constant operand fused)")
  local deep = slots.new()
  slots.add(deep, 0, "a - (b - (c - d))")
  T.eq(deep.depth, 4, "the depth of the stack is counted")
end

-- anything else stays a C statement
do
  local refused = true
  for _, text in ipairs({ "sqrt(a)", "a*sin(b)", "a % b", "a[1]", "a +", "(a", "a)", "+a" }) do
    local prog = slots.new()
    if slots.add(prog, 0, text) or #prog.code ~= 0 then refused = false end
  end
  T.ok(refused, "calls, other operators (unary plus too: never printed) and malformed text are refused, and nothing is appended")
end

return T.done()
