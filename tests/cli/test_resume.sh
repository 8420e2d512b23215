#!/bin/sh
# tests/cli/test_resume.sh: an interrupted study (SIGINT, SIGTERM) stops
# between cases, keeps every finished case in its resume journal, writes
# nothing half-done, and the same command resumes it, computing only the
# missing cases; the result is byte-identical to an uninterrupted run.
H=${HUMPDYN:-build/humpdyn}
PY=${PYTHON:-/usr/bin/python3}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
# a shell's background jobs start with SIGINT ignored, and humpdyn leaves
# an ignored signal ignored (as it should); to test SIGINT, start the job
# with the default action restored
fg_signals() { exec "$PY" -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execvp(sys.argv[1], sys.argv[1:])' "$@"; }
. tests/lib.sh
# the records of a journal (its lines less the headers, "# humpdyn-journal ...")
# whole records in a journal: its complete lines less its headers (a
# SIGKILL in the middle of an append leaves a last line cut short, which
# the resume reports as damaged and recomputes)
records() {
  [ -f "$1" ] || { echo 0; return; }
  echo $(( $(wc -l < "$1") - $(grep -c '^#' "$1") ))
}

cat > "$T/long.lua" <<'EOF2'
-- a small group first (its cases reach the journal), then a long one
local road = function(c) return circular { n = 1, height = 0.1, tire_radius = tyre(15) } end
local a = cases { model = "full_car_8dof", vary = { { "speed", range(1, 100) } }, road = road }
local b = cases { model = "full_car_8dof", vary = { { "speed", range(1, 100, 0.0125) } }, road = road }
csv("a.csv", a)
csv("b.csv", b)
EOF2

"$H" run "$T/long.lua" --out "$T/ref" -j 1 > "$T/ref.log" 2>&1 || nok "reference run" "$T/ref.log"

interrupt() { # signal expected-status journal-lines-to-wait-for
  rm -rf "$T/out"
  fg_signals "$H" run "$T/long.lua" --out "$T/out" -j 2 > "$T/int.log" 2>&1 &
  pid=$!
  i=0
  # until the journal holds more than $3 cases (it grows a chunk of 512
  # cases at a time), at most 20 s
  while [ "$(records "$T/out/.humpdyn-resume")" -le "$3" ] && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
  kill -"$1" $pid
  wait $pid
  rc=$?
  if [ "$rc" -eq "$2" ] && grep -q "interrupted by signal" "$T/int.log"; then ok "SIG$1 stops the study with exit $2"
  else nok "SIG$1 stops the study with exit $2 (got $rc)" "$T/int.log"; fi
  kept=$(records "$T/out/.humpdyn-resume")
  # 100 cases of the first group, then the second group's 7921 less the
  # 100 it shares with the first
  if [ "$kept" -ge 100 ] && [ "$kept" -lt 7921 ]; then ok "SIG$1: the journal keeps the finished cases ($kept of 7921)"
  else nok "SIG$1: the journal keeps the finished cases ($kept of 7921)"; fi
  if [ ! -e "$T/out/a.csv" ] && [ ! -e "$T/out/b.csv" ]; then ok "SIG$1: nothing half-written"
  else nok "SIG$1: nothing half-written"; fi
}

# SIGINT while the second group is being set up (in Lua): the first
# group's 100 cases are in the journal
interrupt INT 130 0
# a line cut short by a kill -9 in the middle of a write is not used
printf '0123456789abcdef0123456789abcdef\t{metrics={{vdv=1.2' >> "$T/out/.humpdyn-resume"
"$H" run "$T/long.lua" --out "$T/out" -j 2 > "$T/res.log" 2>&1
rc=$?
if [ "$rc" -eq 0 ] && grep -q "resuming: $kept finished cases" "$T/res.log"; then ok "the same command resumes ($kept cases from the journal)"
else nok "the same command resumes" "$T/res.log"; fi
# the journal's cases, and the second group's 100 that repeat the first
if grep -q "8021 cases in .*, $((kept + 100)) of them from the journal" "$T/res.log"; then ok "only the missing cases are computed"
else nok "only the missing cases are computed" "$T/res.log"; fi
if cmp -s "$T/ref/a.csv" "$T/out/a.csv" && cmp -s "$T/ref/b.csv" "$T/out/b.csv"; then ok "resumed CSV byte-identical to an uninterrupted run"
else nok "resumed CSV byte-identical to an uninterrupted run"; fi
if [ ! -e "$T/out/.humpdyn-resume" ]; then ok "the journal is removed when the study completes"; else nok "the journal is removed when the study completes"; fi

# SIGTERM while the second group's cases run (in C): its first chunks are in
interrupt TERM 143 700
if [ "$kept" -gt 100 ]; then ok "SIGTERM in the middle of a group keeps its finished cases"
else nok "SIGTERM in the middle of a group keeps its finished cases ($kept)"; fi
"$H" run "$T/long.lua" --out "$T/out" -j 1 > "$T/res.log" 2>&1
if cmp -s "$T/ref/b.csv" "$T/out/b.csv"; then ok "resumed after SIGTERM: byte-identical"; else nok "resumed after SIGTERM: byte-identical" "$T/res.log"; fi

# SIGKILL (no chance to clean up: a crash, a lost node): the chunks already
# journalled survive and the rerun resumes from them
rm -rf "$T/out"
"$H" run "$T/long.lua" --out "$T/out" -j 2 > "$T/kill.log" 2>&1 &
pid=$!
i=0
while [ "$(records "$T/out/.humpdyn-resume")" -le 700 ] && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
kill -KILL $pid
wait $pid
kept=$(records "$T/out/.humpdyn-resume")
"$H" run "$T/long.lua" --out "$T/out" -j 2 > "$T/res.log" 2>&1
if [ "$kept" -gt 600 ] && grep -q "resuming: $kept finished cases" "$T/res.log" && cmp -s "$T/ref/b.csv" "$T/out/b.csv"; then
  ok "after SIGKILL the journalled chunks ($kept cases) resume, byte-identical"
else nok "after SIGKILL the journalled chunks ($kept cases) resume, byte-identical" "$T/res.log"; fi

# a sweep interrupted writes nothing and says so
# (one thread and 40 000 cases: tens of seconds on any machine)
fg_signals "$H" sweep full_car_8dof --road 'circular{n=1, height=0.1, tire_radius=0.381}' --speeds 1:100:0.0025 -j 1 --csv "$T/sw.csv" > "$T/sw.log" 2>&1 &
pid=$!
# the signal as soon as humpdyn catches it: while it loads the model and
# builds its 40 000 cases (the command catches from its start)
wait_caught $pid 2 || nok "the sweep never caught SIGINT"
kill -0 $pid 2> /dev/null || nok "the sweep was still running when the signal came"
kill -INT $pid
wait $pid
rc=$?
if [ "$rc" -eq 130 ] && [ ! -e "$T/sw.csv" ] && grep -q "interrupted" "$T/sw.log"; then ok "an interrupted sweep exits 130 and writes nothing"
else nok "an interrupted sweep exits 130 and writes nothing (rc $rc)" "$T/sw.log"; fi

# a study whose results carry every kind of row (weighted channels, contacts
# and seats: the ride model with standards) resumes from its journal: none
# of its records is refused as damaged and the CSV is byte-identical
cat > "$T/seats.lua" <<'EOF2'
local road = function(c) return circular { n = 2, height = 0.1, gap_ratio = 1, tire_radius = tyre(15) } end
local a = cases { model = "full_car_ride", input = "tandem", tire_radius = tyre(15), window = "passage", units = "si",
                  standards = true, vary = { { "speed", { 20, 40 } } }, road = road }
csv("seats.csv", a)
EOF2
# the same cases, then a failure: the study stops with its journal kept
sed 's/^csv.*/error("stopped after the cases")/' "$T/seats.lua" > "$T/seats_fail.lua"
"$H" run "$T/seats.lua" --out "$T/sref" -j 1 > "$T/sref.log" 2>&1 || nok "seats: reference run" "$T/sref.log"
"$H" run "$T/seats_fail.lua" --out "$T/sout" -j 1 > "$T/sfail.log" 2>&1
"$H" run "$T/seats.lua" --out "$T/sout" -j 1 > "$T/sres.log" 2>&1
if grep -q "resuming: 2 finished cases" "$T/sres.log" && ! grep -q "damaged" "$T/sres.log" &&
   cmp -s "$T/sref/seats.csv" "$T/sout/seats.csv"; then
  ok "a result with channels, contacts and seats resumes from the journal, byte-identical"
else nok "a result with channels, contacts and seats resumes from the journal, byte-identical" "$T/sres.log"; fi
