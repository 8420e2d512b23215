# attack: a study's tyre property file (cases{tyre=}, profile{tyre=}, issue
# 14's .tir parser) through a link to a file outside, by a path that
# leaves the study's directory, and one that is a FIFO: each refused by
# the safe file layer, naming the study's line, showing nothing of what
# lies outside; a bad line of a real file is named by file:line
. tests/attack/lib.sh
ln -s ../outside/secret.txt "$W/study/link.tir"
mkfifo "$W/study/fifo.tir"
printf '[DIMENSION]\nUNLOADED_RADIUS = abc\n' > "$W/study/bad.tir"
ROAD='circular { n = 1, height = 0.05, gap = 0, tire_radius = 0.3 }'
for t in link.tir ../outside/secret.txt fifo.tir; do
  put study/s.lua <<LUA
local r = cases { model = "full_car_ride", speed = 20, road = $ROAD, input = "tandem", tyre = "$t" }
LUA
  before
  LIMIT=20 hd run study/s.lua --out out
  exit_is 2 "tyre = $t"
  says "s.lua:1: " "the refusal of $t names the study's line"
  silent "the secret" "nothing of the file outside is shown ($t)"
  unchanged "tyre = $t"
done
put study/p.lua <<LUA
local p = profile { road = $ROAD, input = "tandem", tyre = "link.tir" }
LUA
hd run study/p.lua --out out
exit_is 2 "profile{tyre=} through a link"
says "p.lua:1: tyre file: cannot read .*link.tir: a symbolic link" "profile{}'s refusal names the link and the line"
put study/b.lua <<LUA
local r = cases { model = "full_car_ride", speed = 20, road = $ROAD, input = "tandem", tyre = "bad.tir" }
LUA
hd run study/b.lua --out out
exit_is 2 "a bad tyre file"
says "bad.tir:2: UNLOADED_RADIUS" "the bad value is named by the tyre file's line"
clean "tyre files"
