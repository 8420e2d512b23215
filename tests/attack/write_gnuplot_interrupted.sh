# attack: a rerun killed (SIGKILL) or interrupted (SIGINT) while gnuplot
# draws must leave the previous run's good figures whole
. tests/attack/lib.sh
put study/s.lua <<LUA
local r = $QUARTER
for i = 1, 40 do figure { file = "f" .. i .. ".svg", png = true, series = { { rows = r, x = "speed_kmh", y = "vdv_body" } } } end
LUA
hd run study/s.lua --out out
exit_is 0 "the first run"
md5sum "$W"/out/*.svg "$W"/out/*.png | sort > "$W/.harness/good"
before
for sig in KILL INT; do
  # (a SIGKILL leaves its private drawing directory behind: wait for a new one)
  rm -rf "$W"/out/.humpdyn-gnuplot-*
  (cd "$W" && exec python3 -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execvp(sys.argv[1], sys.argv[1:])' "$H" run study/s.lua --out out > .harness/r.log 2>&1) & pid=$!
  i=0; while [ -z "$(ls -A "$W/out" | grep humpdyn-gnuplot)" ] && [ $i -lt 400 ]; do sleep 0.01; i=$((i + 1)); done
  kill -$sig $pid; wait $pid 2>/dev/null; r=$?
  md5sum "$W"/out/*.svg "$W"/out/*.png | sort > "$W/.harness/now"
  cmp -s "$W/.harness/good" "$W/.harness/now"; check $? "SIG$sig while drawing: every figure is whole, as before"
  [ "$sig" = KILL ] || { [ $r -eq 130 ]; check $? "SIGINT while drawing: exit 130, not 'gnuplot failed' ($r)"; }
  [ "$sig" = KILL ] || { [ -z "$(ls -A "$W/out" | grep humpdyn-gnuplot)" ]; check $? "SIGINT while drawing: its private directory is removed"; }
done
unchanged "interrupted drawing"
