#!/bin/sh
# tests/cli/test_optimize.sh: optimize{} in studies: Rosenbrock on
# [-2, 2] x [-1, 3] to 1e-3, a bounded quadratic with an explicit and a
# penalised constraint, a small hump case (the gap between two humps that
# minimises the driver's VDV) against a brute-force grid of 351 cases, the
# convergence figure and the evaluated points, results that do not depend
# on -j, an interrupted optimisation that resumes from the journal to the
# same bytes, and the mistakes a study author can make (exit 2, named).
H=${HUMPDYN:-build/humpdyn}
H=$(cd "$(dirname "$H")" && pwd)/$(basename "$H")
PY=${PYTHON:-/usr/bin/python3}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fg_signals() { exec "$PY" -c 'import os, signal, sys; signal.signal(signal.SIGINT, signal.SIG_DFL); os.execvp(sys.argv[1], sys.argv[1:])' "$@"; }
. tests/lib.sh

cat > "$T/pure.lua" <<'EOF'
local r = optimize { name = "rosenbrock", params = { { "x", -2, 2 }, { "y", -1, 3 } }, seed = 1,
  objective = function(p) return (1 - p.x) ^ 2 + 100 * (p.y - p.x ^ 2) ^ 2 end,
  figure = "conv.svg", csv = "points.csv" }
-- a bounded quadratic whose free minimum (1, 1) violates x + y <= 1: the
-- constrained one is (0.5, 0.5)
local q = optimize { name = "quadratic", params = { { "x", -1, 2 }, { "y", -1, 2 } },
  constraints = { function(p) return p.x + p.y - 1 end },
  objective = function(p) return (p.x - 1) ^ 2 + (p.y - 1) ^ 2 end }
local qp = optimize { name = "penalised", params = { { "x", -1, 2 }, { "y", -1, 2 } }, penalty = 1e6,
  objective = function(p) return { f = (p.x - 1) ^ 2 + (p.y - 1) ^ 2, g = p.x + p.y - 1 } end }
local rows = {
  { case = "rosenbrock", x = r.best.x, y = r.best.y, f = r.f, evaluations = r.evaluations, state = r.state },
  { case = "explicit", x = q.best.x, y = q.best.y, f = q.f, evaluations = q.evaluations, state = q.state },
  { case = "penalised", x = qp.best.x, y = qp.best.y, f = qp.f, evaluations = qp.evaluations, state = qp.state },
}
csv("best.csv", results(rows, { "case", "x", "y", "f", "evaluations", "state" }))
csv("history.csv", r.history)
EOF
if "$H" run "$T/pure.lua" --out "$T/p" > "$T/p.log" 2>&1; then ok "optimize{} in a study runs"; else nok "optimize{} in a study runs" "$T/p.log"; fi
if awk -F, '$1 == "rosenbrock" { bad = ($2 - 1) ^ 2 > 1e-6 || ($3 - 1) ^ 2 > 1e-6; found = 1 } END { exit !found || bad }' "$T/p/best.csv"
then ok "Rosenbrock on [-2, 2] x [-1, 3]: (1, 1) to 1e-3 ($(grep rosenbrock "$T/p/best.csv"))"
else nok "Rosenbrock on [-2, 2] x [-1, 3]: (1, 1) to 1e-3" "$T/p/best.csv"; fi
if awk -F, '$1 == "explicit" { bad = ($2 - 0.5) ^ 2 > 1e-8 || ($3 - 0.5) ^ 2 > 1e-8 || $2 + $3 > 1; found = 1 } END { exit !found || bad }' "$T/p/best.csv"
then ok "an explicit constraint: the constrained minimum (0.5, 0.5) to 1e-4, feasible"
else nok "an explicit constraint: the constrained minimum (0.5, 0.5) to 1e-4, feasible" "$T/p/best.csv"; fi
if awk -F, '$1 == "penalised" { bad = ($2 - 0.5) ^ 2 > 1e-4 || ($3 - 0.5) ^ 2 > 1e-4; found = 1 } END { exit !found || bad }' "$T/p/best.csv"
then ok "a penalised constraint: near (0.5, 0.5) (the penalty's offset is 1/(2W))"
else nok "a penalised constraint: near (0.5, 0.5)" "$T/p/best.csv"; fi
n_eval=$(awk -F, '$1 == "rosenbrock" { print $5 }' "$T/p/best.csv")
if [ "$(($(wc -l < "$T/p/points.csv") - 1))" = "$n_eval" ]; then ok "the evaluated points as rows: one per evaluation ($n_eval)"
else nok "the evaluated points as rows: one per evaluation" "$T/p/points.csv"; fi
if head -1 "$T/p/points.csv" | grep -qx 'evaluation,phase,start,run,x,y,f,value,violation,status'; then ok "the points' columns"
else nok "the points' columns" "$T/p/points.csv"; fi
if [ "$(grep -c ',design,' "$T/p/points.csv")" = 25 ]; then ok "a 5 x 5 design first (the default grid for 2 parameters)"
else nok "a 5 x 5 design first" "$T/p/points.csv"; fi
# the best so far never increases
if awk -F, 'NR > 2 && $3 > prev + 0 { bad = 1 } NR > 1 { prev = $3 } END { exit bad }' "$T/p/history.csv"; then ok "the history's best never increases"
else nok "the history's best never increases" "$T/p/history.csv"; fi
for f in conv.svg conv.gp conv.dat; do
  if [ -s "$T/p/$f" ]; then ok "convergence figure: $f"; else nok "convergence figure: $f"; fi
done
if [ ! -e "$T/p/conv.png" ]; then ok "convergence figure: no PNG unless asked (png = true)"; else nok "convergence figure: a PNG nobody asked for"; fi
if grep -q 'logscale y' "$T/p/conv.gp"; then ok "convergence figure: a logarithmic axis for positive values"; else nok "convergence figure: log axis" "$T/p/conv.gp"; fi
if grep -q 'optimize{} rosenbrock: converged after' "$T/p.log"; then ok "a note says how it ended"; else nok "a note says how it ended" "$T/p.log"; fi
# the same seed, the same points; another seed, another design
"$H" run "$T/pure.lua" --out "$T/p2" > /dev/null 2>&1
if cmp -s "$T/p/points.csv" "$T/p2/points.csv"; then ok "reproducible: the same points, byte for byte"; else nok "reproducible: the same points"; fi

# a small hump case: the gap between two sine humps (7.5 cm, 1 m) that
# minimises the driver's Wk-weighted VDV at 20 km/h, against a brute-force
# grid; the landscape has two local minima (near 1.2 m and 2.3 m)
cat > "$T/hump.lua" <<'EOF'
local function spec(gaps)
  return { model = "full_car_8dof", vary = { { "gap", gaps }, { "speed", { 20 } } }, input = "point",
    tire_radius = 0.3, window = "passage", standards = true,
    road = function(c) return sine { n = 2, height = 0.075, length = 1.0, gap = c.gap } end }
end
local brute = cases(spec(range(0.5, 4, 0.01)))
local bg, bv = nil, math.huge
for _, row in ipairs(brute.rows) do if row.vdv_wk_driver < bv then bg, bv = row.gap, row.vdv_wk_driver end end
local r = optimize { name = "gap", params = { { "gap", 0.5, 4, "m" } }, grid = 8, seed = 3, xtol = 1e-6,
  objective = function(p) return cases(spec({ p.gap })).rows[1].vdv_wk_driver end, csv = "gap_points.csv" }
csv("gap.csv", results({ { brute_gap = bg, brute_vdv = bv, opt_gap = r.best.gap, opt_vdv = r.f, evaluations = r.evaluations } },
  { "brute_gap", "brute_vdv", "opt_gap", "opt_vdv", "evaluations" }))
EOF
if "$H" run "$T/hump.lua" --out "$T/h1" -j 1 > "$T/h1.log" 2>&1; then ok "the hump optimisation runs"; else nok "the hump optimisation runs" "$T/h1.log"; fi
if awk -F, 'NR == 2 { d = $1 - $3; bad = d * d > 0.01 * 0.01 || $4 > $2 * (1 + 1e-9) } END { exit NR != 2 || bad }' "$T/h1/gap.csv"
then ok "hump case: the optimiser's gap within a grid step of the brute force's, and its VDV no higher ($(tail -1 "$T/h1/gap.csv"))"
else nok "hump case: the optimum against the brute-force grid" "$T/h1/gap.csv"; fi
if awk -F, 'NR == 2 { exit !($5 < 351) }' "$T/h1/gap.csv"; then ok "hump case: fewer evaluations than the grid's 351 cases"
else nok "hump case: fewer evaluations than the grid" "$T/h1/gap.csv"; fi
"$H" run "$T/hump.lua" --out "$T/h2" -j 2 > "$T/h2.log" 2>&1
if cmp -s "$T/h1/gap_points.csv" "$T/h2/gap_points.csv" && cmp -s "$T/h1/gap.csv" "$T/h2/gap.csv"; then ok "the same points and optimum with -j 1 and -j 2"
else nok "the same points and optimum with -j 1 and -j 2"; fi

# interrupted in the middle of an optimisation: the cases run are kept and
# the same command resumes to the same bytes
cat > "$T/long.lua" <<'EOF'
local r = optimize { name = "long", params = { { "gap", 0.5, 4 }, { "length", 0.6, 1.4 } }, grid = 4, seed = 2,
  xtol = 1e-4, restarts = 0,
  objective = function(p)
    local res = cases { model = "full_car_8dof", vary = { { "speed", range(10, 40, 2) } }, input = "point",
      tire_radius = 0.3, window = "passage", standards = true,
      road = function(c) return sine { n = 2, height = 0.075, length = p.length, gap = p.gap } end }
    local s = 0
    for _, row in ipairs(res.rows) do s = s + row.vdv_wk_driver ^ 4 end
    return s ^ 0.25
  end, csv = "points.csv" }
EOF
"$H" run "$T/long.lua" --out "$T/ref" -j 2 > "$T/ref.log" 2>&1 || nok "the long optimisation (reference)" "$T/ref.log"
fg_signals "$H" run "$T/long.lua" --out "$T/int" -j 2 > "$T/int.log" 2>&1 &
pid=$!
i=0
while [ "$(grep -v "^#" "$T/int/.humpdyn-resume" 2>/dev/null | wc -l)" -le 300 ] && [ $i -lt 600 ]; do sleep 0.05; i=$((i + 1)); done
kill -INT $pid
wait $pid
rc=$?
kept=$(grep -v "^#" "$T/int/.humpdyn-resume" 2>/dev/null | wc -l)
if [ "$rc" -eq 130 ] && [ ! -e "$T/int/points.csv" ] && [ "$kept" -gt 300 ]; then ok "SIGINT stops the optimisation (exit 130), nothing written, $kept cases kept"
else nok "SIGINT stops the optimisation (exit $rc, $kept cases kept)" "$T/int.log"; fi
"$H" run "$T/long.lua" --out "$T/int" -j 2 > "$T/res.log" 2>&1
if grep -q "resuming: $kept finished cases" "$T/res.log" && cmp -s "$T/ref/points.csv" "$T/int/points.csv"; then
  ok "the same command resumes from the journal to the same points"
else nok "the same command resumes from the journal to the same points" "$T/res.log"; fi

# mistakes: exit 2, the message names the study line and what is wrong
bad() { # name text lua-source
  printf '%s\n' "$3" > "$T/bad.lua"
  expect "$1" 2 "$2" "$H" run "$T/bad.lua" --out "$T/bad"
}
bad "lo >= hi is refused, naming the parameter" "bad.lua:1: optimize{}: parameter 'h': lo (0.2) must be below hi (0.1)" \
  'optimize { params = { { "h", 0.2, 0.1 } }, objective = function(p) return p.h end }'
bad "lo == hi is refused" "parameter 'h': lo (0.1) must be below hi (0.1)" \
  'optimize { params = { { "h", 0.1, 0.1 } }, objective = function(p) return p.h end }'
bad "an objective returning NaN is named with its point" "optimize{} nan: evaluation 1 at h = 0.1: the objective returned NaN" \
  'optimize { name = "nan", params = { { "h", 0, 1 } }, grid = 5, objective = function(p) return 0/0 end }'
bad "an objective returning nothing" "the objective returned nil, not a number" \
  'optimize { params = { { "h", 0, 1 } }, objective = function(p) end }'
bad "an objective that errors: the evaluation and the error's line" "evaluation 3 at h = 0.5: " \
  'optimize { params = { { "h", 0, 1 } }, objective = function(p)
  if p.h > 0.4 then error("boom") end return p.h end }'
if grep -q 'bad.lua:2: boom' "$T/err"; then ok "... and the objective's own file and line"; else nok "... and the objective's own file and line" "$T/err"; fi
bad "an unknown field" "optimize{}: unknown field 'tolerance'" \
  'optimize { params = { { "h", 0, 1 } }, tolerance = 1, objective = function(p) return p.h end }'
bad "no objective" "objective = function(p) ... return f end is required" 'optimize { params = { { "h", 0, 1 } } }'
bad "on_error must be stop or skip" "on_error must be 'stop' or 'skip'" \
  'optimize { params = { { "h", 0, 1 } }, on_error = "ignore", objective = function(p) return p.h end }'
bad "a constraint returning a string" "constraint 1 returned a value that must be a number" \
  'optimize { params = { { "h", 0, 1 } }, constraints = { function(p) return "x" end }, objective = function(p) return p.h end }'
printf '%s\n' 'local r = optimize { params = { { "h", 0, 1 } }, on_error = "skip", objective = function(p)
  if p.h > 0.5 then error("no value here") end return (p.h - 0.3) ^ 2 end, csv = "pts.csv" }
assert(math.abs(r.best.h - 0.3) < 1e-4, "best " .. r.best.h)' > "$T/skip.lua"
if "$H" run "$T/skip.lua" --out "$T/skip" > "$T/skip.log" 2>&1 && grep -q 'failed: .*no value here' "$T/skip/pts.csv" \
  && grep -q 'on_error = "skip"' "$T/skip.log"; then
  ok "on_error = \"skip\": failed evaluations are rows saying why, and the optimisation finds its minimum"
else nok "on_error = \"skip\"" "$T/skip.log"; fi
expect "optimize{} does not run in shards" 2 "an optimisation does not run in shards" "$H" run "$T/pure.lua" --out "$T/sh" --shard 1/2
