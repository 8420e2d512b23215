-- tests/models/ride_two_sided.lua: models/full_car_ride.lua with two-sided
-- tyres and seat (linear laws: they pull as well as push), for the tests
-- that show the one-sided contacts matter (tests/lua/test_ride.lua).
include("full_car_ride", { tyres = "two-sided", seat = "two-sided" })
model { name = "ride_two_sided", title = "full_car_ride with two-sided tyres and seat (test model)" }
