-- studies/vehicles/truck_roll.lua: the three-axle truck
-- (models/truck_3axle_cab.lua) with its frame's and cab's roll angles as
-- outputs, for studies/fleet.lua's asymmetric crossings.
include("truck_3axle_cab")
model { name = "truck_3axle_cab_roll", title = "truck_3axle_cab with its frame's and cab's roll angles as outputs",
        source = "models/truck_3axle_cab.lua" }
output { "roll", position = "theta_x_frame", unit = "rad" }
output { "roll_cab", position = "theta_x_cab", unit = "rad" }
