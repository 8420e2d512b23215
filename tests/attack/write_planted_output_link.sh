# attack: links planted where a study's outputs go: out/a.svg, out/a.csv,
# out/a.gp, out/a.dat -> a file outside, and the journal's name
. tests/attack/lib.sh
put study/s.lua <<LUA
local r = $QUARTER
csv("a.csv", r)
figure { file = "a.svg", png = true, series = { { rows = r, x = "speed_kmh", y = "vdv_body" } } }
LUA
for f in a.csv a.dat a.gp a.svg a.png .humpdyn-resume; do
  rm -rf "$W/out"; mkdir -p "$W/out"
  ln -s ../outside/victim.txt "$W/out/$f"
  before
  hd run study/s.lua --out out
  exit_is 2 "a link planted at out/$f"
  says "a symbolic link" "refused: humpdyn does not write through it"
  [ -L "$W/out/$f" ]; check $? "the link is left as it was"
  unchanged "out/$f"
  clean "out/$f"
done
