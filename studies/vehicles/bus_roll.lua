-- studies/vehicles/bus_roll.lua: the city bus (models/bus_2axle.lua) with
-- its body's roll angle as an output, for studies/fleet.lua's asymmetric
-- crossings.
include("bus_2axle")
model { name = "bus_2axle_roll", title = "bus_2axle with its body's roll angle as an output", source = "models/bus_2axle.lua" }
output { "roll", position = "theta_x", unit = "rad" }
