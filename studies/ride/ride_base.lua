-- studies/ride/ride_base.lua: the ride model with its one-sided contacts
-- made two-sided (tyres and seat that pull as well as push): the start of
-- studies/ride_refinements.lua's chain (its stops and longitudinal force
-- are switched off there by parameters).
include("full_car_ride", { tyres = "two-sided", seat = "two-sided" })
model { name = "ride_base", title = "full_car_ride with two-sided tyres and seat" }
