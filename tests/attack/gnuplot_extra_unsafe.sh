# attack: --unsafe lifts the file limits, not the gnuplot sink: a figure's
# extra (raw gnuplot commands: system(), set output) is refused all the
# same, and no gnuplot script of the run holds it
. tests/attack/lib.sh
put study/s.lua <<LUA
local r = $QUARTER
figure { file = "a.svg", png = true, extra = { "system('id > @W@/outside/pwned')", "set output '@W@/outside/victim.txt'" },
         series = { { rows = r, x = "speed_kmh", y = "vdv_body" } } }
LUA
before
hd run study/s.lua --out out --unsafe
exit_is 2 "extra with --unsafe"
says "s.lua:2: figure a.svg: extra \(raw gnuplot commands\) is refused" "the refusal names the study's line"
! grep -rqs "system(" "$W/out"; check $? "no script in --out holds the raw command"
[ ! -e "$W/outside/pwned" ]; check $? "gnuplot ran no shell command"
unchanged "extra with --unsafe"
clean "extra with --unsafe"
