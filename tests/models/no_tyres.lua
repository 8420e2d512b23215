-- tests/models/no_tyres.lua: a mass on a spring and damper to the ground,
-- with no road input at all: a model without tyres, which an enveloping
-- tyre input must refuse (tests/cli/test_tyres.sh).
model { name = "no_tyres", title = "a mass on the ground's spring (no tyres; test model)" }
local p = params { { "m", 100, "kg", "mass" }, { "k", 1e4, "N/m", "stiffness" }, { "c", 100, "N*s/m", "damping" } }
mass { "z", m = p.m }
spring { "s", "z", "ground", k = p.k }
damper { "d", "z", "ground", c = p.c }
output { "a_driver", accel = "z" }
