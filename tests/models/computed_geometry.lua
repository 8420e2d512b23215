-- tests/models/computed_geometry.lua: positions computed in the file
-- (1/3, 0.1 + 0.2, 3.0 - 3.3): each is taken as its simplest fraction, so
-- the equations stay exact (tests/lua/test_expr.lua, tests/cli/test_bad_models.sh).
model { name = "computed_geometry", title = "a rolling body on two springs at computed positions" }
local B = body { "B", heave = "z", roll = "r", m = 100, Ixx = 10 }
B:point("P", 0, 1 / 3, 0)
B:point("Q", 0, 3.0 - 3.3, 0)
spring { "s", "P", "ground", k = 1000 * (0.1 + 0.2) }
spring { "s2", "Q", "ground", k = 1000 }
output { "a", accel = "z" }
