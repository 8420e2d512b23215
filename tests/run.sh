#!/bin/sh
# tests/run.sh: run every test and end with "N passed, N failed".
#
# A test is an executable or script that prints TAP-like lines "ok ..." and
# "not ok ..." (one per check); a test that exits non-zero without printing
# a "not ok" line counts as one failure.  Logs go to $BUILD/tests/logs/ (BUILD=build by default).
# Usage: sh tests/run.sh [--fast] [--update-golden] [PATTERN]
#   PATTERN          run only tests whose path contains PATTERN
#   --fast           `make check`: the C unit tests, the Lua tests and the CLI
#                    smoke test (tests/cli/test_smoke.sh), in well under a minute
#                    (make test adds the other CLI tests, the attack corpus
#                    tests/attack/, the Python references and the thesis)
#   --no-references  without the reference tiers (tests/python/: SymPy and
#                    SciPy; tests/thesis/: Octave and the golden reproduction),
#                    which check numbers the full tier checks already: make
#                    check-asan runs the rest (every C, Lua, CLI and attack
#                    test) under the sanitizers
#   --update-golden  tests with golden data (the emitter's fragments in
#                    tests/golden/*.c, the thesis reproduction's in
#                    tests/golden/thesis, docs/metrics.md) write it anew instead of
#                    comparing (HUMPDYN_UPDATE_GOLDEN=1); review with `git diff`

fast=
norefs=
while :; do
  case "${1:-}" in
    --fast) fast=1; shift ;;
    --no-references) norefs=1; shift ;;
    --update-golden) HUMPDYN_UPDATE_GOLDEN=1; export HUMPDYN_UPDATE_GOLDEN; shift ;;
    *) break ;;
  esac
done

# The references (Octave, SciPy) load Debian's default OpenBLAS, whose
# thread server spins on a core for about 0.1 s in every process: one
# thread each (humpdyn links the serial build; see the Makefile).
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}
export OPENBLAS_NUM_THREADS

BUILD=${BUILD:-build}
HUMPDYN=${HUMPDYN:-$BUILD/humpdyn}
export HUMPDYN
PY=${PYTHON:-/usr/bin/python3}
LOGS=$BUILD/tests/logs
mkdir -p "$LOGS"
pattern=${1:-}
TEST_TIMEOUT=${TEST_TIMEOUT:-900}
passed=0
failed=0
failures=""

run() { # name command...
  name=$1; shift
  case "$name" in *"$pattern"*) ;; *) return ;; esac
  log="$LOGS/$(echo "$name" | tr '/ ' '__').log"
  # a test that hangs is stopped and fails; one that checks nothing fails
  timeout "$TEST_TIMEOUT" "$@" > "$log" 2>&1
  rc=$?
  p=$(grep -c '^ok ' "$log")
  f=$(grep -c '^not ok ' "$log")
  if [ "$rc" -eq 124 ]; then
    f=$((f + 1))
    echo "not ok - $name did not finish in $TEST_TIMEOUT s" >> "$log"
  elif [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
    f=1
    echo "not ok - $name exited with status $rc" >> "$log"
  elif [ "$p" -eq 0 ] && [ "$f" -eq 0 ]; then
    f=1
    echo "not ok - $name checked nothing" >> "$log"
  fi
  passed=$((passed + p))
  failed=$((failed + f))
  if [ "$f" -gt 0 ]; then
    failures="$failures $name"
    printf '%-44s %4d passed %4d FAILED  (%s)\n' "$name" "$p" "$f" "$log"
    grep -A3 '^not ok' "$log" | head -20 | sed 's/^/    /'
  else
    printf '%-44s %4d passed\n' "$name" "$p"
  fi
}

units=0
for t in "$BUILD"/tests/unit_*; do
  [ -x "$t" ] && run "unit/$(basename "$t")" "$t" && units=$((units + 1))
done
case "unit/" in *"$pattern"*)
  if [ "$units" -eq 0 ]; then echo "no C unit tests in $BUILD/tests (make $BUILD/humpdyn and the tests first)"; failed=$((failed + 1)); fi ;;
esac
for t in tests/lua/test_*.lua; do
  run "lua/$(basename "$t")" "$HUMPDYN" lua "$t"
done
for t in tests/cli/test_*.sh; do
  [ -n "$fast" ] && [ "$t" != tests/cli/test_smoke.sh ] && continue
  run "cli/$(basename "$t")" sh "$t"
done
# the attack corpus (tests/attack/lib.sh is its harness): each file one
# attack, asserting the refusal and that nothing outside the sandbox changed
if [ -z "$fast" ]; then
  for t in tests/attack/*.sh; do
    [ "$t" = tests/attack/lib.sh ] && continue
    run "attack/$(basename "$t")" sh "$t"
  done
fi
if [ -n "$fast" ]; then
  echo "$passed passed, $failed failed"
  [ "$failed" -eq 0 ]
  exit
fi
if [ -n "$norefs" ]; then
  echo "(the reference tiers tests/python/ and tests/thesis/ are not run: --no-references)"
elif [ -x "$PY" ] && "$PY" -c 'import sympy' 2>/dev/null; then
  for t in tests/python/test_*.py; do
    [ -f "$t" ] && run "python/$(basename "$t")" "$PY" "$t"
  done
else
  echo "sympy tests need python3-sympy (apt-get install -y python3-sympy)"; failed=$((failed + 1))
fi
for t in tests/thesis/test_*.sh; do
  [ -z "$norefs" ] && [ -f "$t" ] && run "thesis/$(basename "$t")" sh "$t"
done
# the Slurm test starts daemons as root: only when asked (make check-slurm)
case "$pattern" in slurm/*)
  for t in tests/slurm/test_*.sh; do run "slurm/$(basename "$t")" sh "$t"; done ;;
esac

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
