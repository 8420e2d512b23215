-- expect: tests/bad/long_decimals.lua: a coefficient of the equations outgrows exact 63-bit fractions
model { name = "long_decimals", title = "springs and lever arms written with many digits" }
local B = body { "B", heave = "z", roll = "r", m = 100, Ixx = 10 }
B:point("P", 0, 0.123456789012345, 0)
B:point("Q", 0, -0.987654321098765, 0)
spring { "s", "P", "ground", k = 1000.123456789 }
spring { "s2", "Q", "ground", k = 1000.987654321 }
output { "a", accel = "z" }
