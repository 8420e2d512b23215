#!/bin/sh
# tests/cli/test_bad_models.sh: every file of the tests/bad/ corpus is a
# model with one mistake; its first line "-- expect: TEXT" is the message
# humpdyn must print (naming the file and line), with exit status 2.
H=${HUMPDYN:-build/humpdyn}
n=0
for f in tests/bad/*.lua; do
  n=$((n + 1))
  exp=$(sed -n 's/^-- expect: //p' "$f" | head -1)
  out=$("$H" matrices "$f" 2>&1 >/dev/null)
  rc=$?
  case "$out" in
    *"$exp"*) if [ "$rc" -eq 2 ]; then echo "ok $n - $f"; else echo "not ok $n - $f: exit $rc"; fi ;;
    *) echo "not ok $n - $f"; echo "#   expected: $exp"; echo "#   got:      $out" ;;
  esac
done
# numbers computed in a model file (1/3, 0.1 + 0.2, 3.0 - 3.3) are not
# mistakes: they derive exactly, as their simplest fractions
n=$((n + 1))
K=$("$H" matrices tests/models/computed_geometry.lua 2>&1 | tr -d ' \n' | sed -n 's/.*"K":\[\(\[[^]]*\],\[[^]]*\]\)\].*/\1/p')
if [ "$K" = '["1300","-200"],["-200","370/3"]' ]; then echo "ok $n - computed positions derive exactly (K = $K)"
else echo "not ok $n - computed positions: K = '$K'"; fi
