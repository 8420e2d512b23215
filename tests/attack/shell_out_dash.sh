# attack: an output directory whose name starts with '-' (a shell or a
# program would read it as an option)
. tests/attack/lib.sh
put study/s.lua <<LUA
local r = $QUARTER
figure { file = "a.svg", png = true, series = { { rows = r, x = "speed_kmh", y = "vdv_body" } } }
LUA
before
hd run study/s.lua --out -odd
exit_is 0 "--out -odd"
[ -s "$W/-odd/a.svg" ] && [ -s "$W/-odd/a.png" ]; check $? "the figures are drawn in ./-odd"
clean "--out -odd"
