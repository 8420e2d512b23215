# attack: two runs of one study into one --out at once: each output is
# whole (written by rename) and the same as a run alone
. tests/attack/lib.sh
put study/s.lua <<LUA
local r = cases { model = "quarter_car", vary = { { "speed", range(5, 60, 5) } }, road = circular { n = 1, height = 0.1, gap = 0, tire_radius = 0.3 } }
csv("a.csv", r)
figure { file = "a.svg", png = true, series = { { rows = r, x = "speed_kmh", y = "vdv_body" } } }
LUA
before
hd run study/s.lua --out ref
(cd "$W" && "$H" run study/s.lua --out out > .harness/1.log 2>&1) & p1=$!
(cd "$W" && "$H" run study/s.lua --out out > .harness/2.log 2>&1) & p2=$!
wait $p1; r1=$?; wait $p2; r2=$?
[ $r1 = 0 ] && [ $r2 = 0 ]; check $? "both runs succeed"
cmp -s "$W/ref/a.csv" "$W/out/a.csv" && cmp -s "$W/ref/a.svg" "$W/out/a.svg" && cmp -s "$W/ref/a.png" "$W/out/a.png"; check $? "the outputs are those of a run alone"
[ -z "$(ls -A "$W/out" | grep -v '^a\.\(csv\|svg\|png\|dat\|gp\)$')" ]; check $? "no temporary is left behind"
rm -rf "$W/ref"
unchanged "concurrent runs"
clean "concurrent runs"
