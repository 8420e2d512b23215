-- studies/ride/ride_tyres.lua: the ride model with one-sided tyres but a
-- two-sided seat (studies/ride_refinements.lua's middle steps).
include("full_car_ride", { seat = "two-sided" })
model { name = "ride_tyres", title = "full_car_ride with a two-sided seat" }
