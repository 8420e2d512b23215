-- tests/lua/test_expr.lua: the expression algebra (gen/expr.lua) and
-- rationals (gen/rational.lua): canonical form, arithmetic identities,
-- derivatives, substitution, printers.
local T = require "testlib"
local E = require "gen.expr"
local Q = require "gen.rational"

local a, b, c, x, y = E.sym("a"), E.sym("b"), E.sym("c"), E.sym("x"), E.sym("y")

-- rationals
T.ok(Q.eq(Q.from_number(0.761), Q.new(761, 1000)), "0.761 is exactly 761/1000")
T.ok(E.equal(E.num(0.1) + E.num(0.2), E.num(3, 10)), "0.1 + 0.2 = 3/10 exactly")
T.eq(Q.tostring(Q.mul(Q.new(2, 3), Q.new(9, 4))), "3/2", "2/3 * 9/4 = 3/2")
T.raises(function() Q.mul(Q.new(2^40), Q.new(2^40)) end, "outgrows exact", "coefficient overflow is an error")
-- a number computed in a model file is its simplest fraction within 4 ulps
for _, c in ipairs({ { 0.1 + 0.2, 3, 10 }, { 1 / 3, 1, 3 }, { 3.0 - 3.3, -3, 10 }, { 2 / 7, 2, 7 }, { -5 / 3, -5, 3 } }) do
  T.ok(Q.eq(Q.from_number(c[1]), Q.new(c[2], c[3])), string.format("%.17g becomes %d/%d", c[1], c[2], c[3]))
end
T.ok(Q.eq(Q.from_number(math.pi), Q.new(314159265358979, 10 ^ 14)), "pi (no small fraction) becomes its 15-digit decimal")
T.ok(Q.eq(Q.from_number(1.011), Q.new(1011, 1000)) and Q.eq(Q.from_number(19.96e3), Q.new(19960)),
  "a number written with 15 digits or fewer keeps its exact decimal")
T.ok(pcall(function() return Q.mul(Q.mul(Q.from_number(1 / 3), Q.from_number(1 / 3)), Q.from_number(0.1 + 0.2)) end),
  "products of computed numbers stay exact fractions (1/3 * 1/3 * 3/10)")
T.raises(function() Q.from_number(1e-20 / 3) end, "declare it as a parameter", "a number too small for 63-bit fractions says what to do")
T.raises(function() E.num(0 / 0) end, "non-finite", "NaN is refused")

-- canonical form: equal expressions compare equal
T.ok((a + b) ^ 2 == a ^ 2 + 2 * a * b + b ^ 2, "(a+b)^2 expands canonically")
T.ok(a * (b + c) == a * c + b * a, "distributivity and commutativity")
T.ok((a - b) * (a + b) == a ^ 2 - b ^ 2, "difference of squares")
T.ok((a + b) - (b + a) == E.ZERO, "a + b - (b + a) = 0")
T.ok((a + b):is_zero() == false and ((a + b) - a - b):is_zero(), "is_zero")
T.ok(E.equal(a / a, 1), "a/a = 1 (Laurent monomials)")
T.ok(E.equal((a * b ^ 2) / (b * a ^ 3), b / a ^ 2), "monomial division")
T.ok(((a + b) ^ 3):nterms() == 4, "(a+b)^3 has four terms")
T.ok(E.equal((x + 1) ^ 0, 1), "e^0 = 1")
T.raises(function() return (a + b) ^ 0.5 end, "integer powers", "non-integer powers are refused")

-- derivatives
T.ok((a * x ^ 3):diff(x) == 3 * a * x ^ 2, "d/dx a x^3")
T.ok((x * y):diff(x) == y, "d/dx x y")
T.ok(((x + a) ^ 2):diff(a) == 2 * x + 2 * a, "d/da (x+a)^2")
T.ok(E.sin(a * x):diff(x) == a * E.cos(a * x), "d/dx sin(ax) = a cos(ax)")
T.ok(E.cos(x ^ 2):diff(x) == -2 * x * E.sin(x ^ 2), "d/dx cos(x^2)")
T.ok((1 / (x + a)):diff(x) == -(x + a) ^ -2, "d/dx 1/(x+a)")
T.ok(E.sqrt(x):diff(x) == E.num(1, 2) / E.sqrt(x), "d/dx sqrt(x)")
T.ok(E.sin(E.ZERO) == E.ZERO and E.cos(E.ZERO) == E.ONE, "sin 0 = 0, cos 0 = 1")
local q = a * x ^ 2 + 3 * b * x * y + c * y ^ 2
local H = q:hessian({ x, y })
T.ok(H[1][1] == 2 * a and H[1][2] == 3 * b and H[2][1] == 3 * b and H[2][2] == 2 * c, "Hessian of a quadratic form")
local g = (E.sin(x) * y):gradient({ x, y })
T.ok(g[1] == E.cos(x) * y and g[2] == E.sin(x), "gradient through function nodes")

-- product rule and chain rule, checked numerically
local f = E.sin(a * x) * (x ^ 2 + b) / (1 + x ^ 2)
local df = f:diff(x)
local vals = { a = 1.3, b = -0.7, x = 0.4 }
local hstep = 1e-6
local function fx(xx) vals.x = xx; return f:eval(vals) end
local num = (fx(0.4 + hstep) - fx(0.4 - hstep)) / (2 * hstep)
vals.x = 0.4
T.near(df:eval(vals), num, 1e-8, "derivative agrees with a central difference")

-- substitution and coefficients
T.ok((a * x + b):subs({ x = a + 1 }) == a ^ 2 + a + b, "subs")
T.ok(E.sin(x + a):subs({ x = -a }) == E.ZERO, "subs into a function node simplifies")
T.ok((a * x ^ 2 + b * x + c):coeff(x, 1) == b, "coeff of x")
T.ok((a * x ^ 2 + b * x + c):coeff(x, 0) == c, "coeff of x^0")

-- printers
T.eq((a * b ^ 2 / (2 * c)):tostring(), "a*b^2/(2*c)", "plain text")
T.eq((a ^ 2 * b / c):to_c(), "(a*a)*b/c", "C")
T.eq(E.parse("m_FR*theta_x^2/2"):to_latex(), "\\frac{m_{FR} {\\theta_{x}}^{2}}{2}", "LaTeX names")
T.eq((-a - b):tostring(), "-a - b", "signs")

-- parse(tostring(e)) round-trips on random expressions
math.randomseed(7)
local syms = { a, b, c, x, y }
local all = true
for _ = 1, 200 do
  local e = E.ZERO
  for _ = 1, math.random(1, 5) do
    local t = E.num(math.random(-9, 9), math.random(1, 5))
    for _ = 1, math.random(0, 3) do t = t * syms[math.random(#syms)] ^ math.random(-2, 3) end
    e = e + t
  end
  if not E.equal(E.parse(e:tostring()), e) then all = false; print("# round trip failed: " .. e:tostring()) end
end
T.ok(all, "200 random expressions round-trip through text")

-- the C printer evaluates to the same number
local e = (a + 2 * b) ^ 3 / (c * (a + b)) - E.num(1, 3) * a * c
local src = "local a, b, c = ... return " .. e:to_c()
local fnc = load(src)
T.near(fnc(0.3, -1.2, 2.5), e:eval({ a = 0.3, b = -1.2, c = 2.5 }), 1e-14, "C text evaluates like eval()")

-- speed: 200-DOF chain quadratic form, Hessian
local t0 = os.clock()
local V = E.ZERO
local qs = {}
for i = 1, 200 do qs[i] = E.sym("q" .. i) end
local terms = {}
for i = 2, 200 do terms[#terms + 1] = E.num(1, 2) * E.sym("k" .. i) * (qs[i] - qs[i - 1]) ^ 2 end
V = E.sum(terms)
local HH = V:hessian(qs)
local dt = os.clock() - t0
T.ok(HH[10][11] == -E.sym("k11"), "chain Hessian entry")
io.write(string.format("# 200-DOF chain quadratic form and Hessian: %.3f s\n", dt))

return T.done()
