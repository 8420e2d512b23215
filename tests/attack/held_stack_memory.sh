# what held, kept: a stack overflow and a memory bomb are bad input (2),
# at the study's line
. tests/attack/lib.sh
printf 'local function f() return 1 + f() end\nf()\n' > "$W/study/a.lua"
printf 'local t = {}\nfor i = 1, 1e10 do t[i] = ("x"):rep(1000) .. i end\n' > "$W/study/b.lua"
before
LIMIT=60 hd run study/a.lua --out out
exit_is 2 "a stack overflow"
says "a.lua:1: stack overflow" "at the line"
if [ -n "${ASAN_OPTIONS:-}" ]; then
  # (AddressSanitizer reserves terabytes of shadow memory: it cannot run
  # under ulimit -v, which is how this attack bounds the bomb)
  ok "# SKIP a memory bomb under ulimit -v: not on a sanitized build (make check-asan)"
else
  (ulimit -v 4000000; LIMIT=120 hd run study/b.lua --out out --budget 100000000000)
  exit_is 2 "a memory bomb"
  says "b.lua:2: not enough memory|b.lua:2: stopped after|not enough memory" "said"
fi
unchanged "stack and memory"
clean "stack and memory"
