-- studies/vehicles/car_roll.lua: the thesis car (models/full_car_8dof.lua)
-- with its body's roll angle as an output, for studies/fleet.lua's
-- asymmetric crossings (the in-tree model has acceleration outputs only).
include("full_car_8dof")
model { name = "full_car_8dof_roll", title = "full_car_8dof with its body's roll angle as an output",
        source = "models/full_car_8dof.lua" }
output { "roll", position = "theta_x", unit = "rad" }
