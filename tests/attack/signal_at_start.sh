# attack: SIGINT or SIGTERM before humpdyn has done anything (here already
# pending when it starts: its parent blocked it, raised it and ran
# humpdyn): the handlers are humpdyn's first instruction, so the signal is
# a request to stop whatever the timing, never the default action; a
# sweep, a study and a command that does not stop on signals each end
# with 128 + N and say so, and nothing is written
. tests/attack/lib.sh
PY=${PYTHON:-/usr/bin/python3}
# early SIG ARGS...: run humpdyn in W with signal SIG pending at its start
early() {
  _sig=$1; shift
  (cd "$W" && exec timeout -k 5 "${LIMIT:-60}" "$PY" -c '
import os, signal, sys
s = getattr(signal, "SIG" + sys.argv[1])
signal.signal(s, signal.SIG_DFL)
signal.pthread_sigmask(signal.SIG_BLOCK, [s])
os.kill(os.getpid(), s)
os.execvp(sys.argv[2], sys.argv[2:])' "$_sig" "$H" "$@") > "$T/stdout" 2> "$T/stderr"
  rc=$?
}
put study/s.lua <<LUA
local r = $QUARTER
csv("a.csv", r)
LUA
before
for sig in INT TERM; do
  case $sig in INT) want=130 ;; TERM) want=143 ;; esac
  early $sig sweep quarter_car --road 'circular{n=1, height=0.1, tire_radius=0.3}' --speeds 10:20 --csv out/sw.csv
  exit_is $want "SIG$sig pending at a sweep's start"
  says "interrupted" "the sweep says it was interrupted (SIG$sig)"
  [ ! -e "$W/out/sw.csv" ]; check $? "the sweep wrote nothing (SIG$sig)"
  early $sig run study/s.lua --out out/st
  exit_is $want "SIG$sig pending at a study's start"
  says "interrupted" "the study says it was interrupted (SIG$sig)"
  [ ! -e "$W/out/st/a.csv" ]; check $? "the study wrote no output (SIG$sig)"
  early $sig models
  exit_is $want "SIG$sig pending at 'humpdyn models'"
  says "interrupted by signal [0-9]+ before the command started" "a command that does not stop on signals says so (SIG$sig)"
done
unchanged "signals at the start"
clean "signals at the start"
