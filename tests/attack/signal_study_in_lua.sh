# attack: a study busy in Lua (a loop inside its budget, or --unsafe with
# no budget) holds SIGTERM; one SIGTERM (what `timeout` sends) must end it
# at once, with 143 and the kept cases said
. tests/attack/lib.sh
printf 'note("looping")\nlocal x = 0\nwhile true do x = x + 1 end\n' > "$W/study/s.lua"
before
for flags in "" "--unsafe"; do
  # a fresh stderr first: the wait below must not see the last round's
  # "looping" and signal a process that has not started yet
  : > "$W/.harness/stderr"
  (cd "$W" && exec "$H" run study/s.lua --out out $flags) > "$W/.harness/stdout" 2> "$W/.harness/stderr" & pid=$!
  # until the script runs (the signal is then the study's to handle)
  i=0; while ! grep -q looping "$W/.harness/stderr" && [ $i -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
  start=$(date +%s)
  kill -TERM $pid
  wait $pid; rc=$?; took=$(( $(date +%s) - start ))
  exit_is 143 "SIGTERM ends a looping study ($flags)"
  [ "$took" -le 3 ]; check $? "at once (${took} s), not after the grace period or the budget"
  says "interrupted by signal 15" "the message names the signal"
  clean "signal in Lua ($flags)"
done
unchanged "signal in Lua"
