#!/bin/sh
# tests/cli/test_study.sh: `humpdyn run` on a small study: the CSV (header
# with units, rows in sweep order), figures (SVG, and the PNG the study
# asks for, non-empty, with their data and .gp script beside them; no PNG
# where none is asked), the HTML report opened in
# headless Chromium (the page must say all its figures rendered), results
# identical with -j 1 and -j 2, and the errors a study author can make.
H=${HUMPDYN:-build/humpdyn}
H=$(cd "$(dirname "$H")" && pwd)/$(basename "$H")
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
. tests/lib.sh

cat > "$T/small.lua" <<'EOF'
-- a small study: two heights, four speeds, one figure, a report
local res = cases {
  model = "full_car_8dof",
  vary = { { "height", { 0.05, 0.10 } }, { "speed", { 10, 20, 40, 80 } } },
  road = function(c) return circular { n = 2, height = c.height, gap_ratio = 1, tire_radius = tyre(15) } end,
}
csv("vdv.csv", res, { "height", "speed_kmh", "vdv_driver", "amax_body", "status" })
local series = {}
for i, h in ipairs(res:unique("height")) do
  series[i] = { rows = res:where { height = h }, x = "speed_kmh", y = "vdv_driver", title = "h = " .. h }
end
local f = figure { file = "figs/vdv.svg", title = "VDV", xlabel = "speed (km/h)", ylabel = "VDV (g s^{1/4})", series = series,
                   png = true }
figure { file = "figs/svg_only.svg", title = "VDV", series = series }
section { id = "s1", title = "VDV against speed", claim = "VDV grows with height",
  verdict = { status = "supported", evidence = "by construction" }, figures = { f } }
report { file = "report.html", title = "small" }
EOF

if "$H" run "$T/small.lua" --out "$T/o1" -j 1 > "$T/log1" 2>&1; then ok "run a small study"; else nok "run a small study" "$T/log1"; fi
"$H" run "$T/small.lua" --out "$T/o2" -j 2 > "$T/log2" 2>&1
if cmp -s "$T/o1/vdv.csv" "$T/o2/vdv.csv"; then ok "CSV identical with -j 1 and -j 2"; else nok "CSV identical with -j 1 and -j 2"; fi
if head -1 "$T/o1/vdv.csv" | grep -qF 'height [m],speed_kmh [km/h],vdv_driver [g s^(1/4)],amax_body [g],status'; then
  ok "CSV header names units"; else nok "CSV header names units" "$T/o1/vdv.csv"; fi
if [ "$(wc -l < "$T/o1/vdv.csv")" -eq 9 ]; then ok "one row per case"; else nok "one row per case" "$T/o1/vdv.csv"; fi
if awk -F, 'NR > 1 { print $1 "/" $2 }' "$T/o1/vdv.csv" | tr '\n' ' ' | grep -q '^0.05/10 0.05/20 0.05/40 0.05/80 0.1/10 0.1/20 0.1/40 0.1/80 $'; then
  ok "rows in sweep order"; else nok "rows in sweep order" "$T/o1/vdv.csv"; fi
if awk -F, 'NR > 1 && ($3 + 0 <= 0 || $5 != "ok") { bad = 1 } END { exit bad }' "$T/o1/vdv.csv"; then
  ok "every row has a positive VDV and status ok"; else nok "every row has a positive VDV and status ok" "$T/o1/vdv.csv"; fi
for f in figs/vdv.svg figs/vdv.png figs/vdv.gp figs/vdv.dat figs/vdv_2.dat; do
  if [ -s "$T/o1/$f" ]; then ok "figure file $f written, non-empty"; else nok "figure file $f written, non-empty"; fi
done
if grep -q '<svg' "$T/o1/figs/vdv.svg" && grep -q 'polyline\|<path' "$T/o1/figs/vdv.svg"; then ok "the SVG has curves"; else nok "the SVG has curves"; fi
if head -c 8 "$T/o1/figs/vdv.png" | od -An -c | grep -q 'P   N   G'; then ok "the PNG is a PNG"; else nok "the PNG is a PNG"; fi
if [ -s "$T/o1/figs/svg_only.svg" ] && [ ! -e "$T/o1/figs/svg_only.png" ]; then
  ok "a figure without png = true has its SVG and no PNG"; else nok "a figure without png = true has its SVG and no PNG"; fi
# the .gp script re-renders the figure where it lies
rm "$T/o1/figs/vdv.svg"
if (cd "$T/o1/figs" && gnuplot vdv.gp > /dev/null 2>&1) && [ -s "$T/o1/figs/vdv.svg" ]; then
  ok "the .gp script re-renders the figure from its data"; else nok "the .gp script re-renders the figure from its data"; fi

# the report: open it in headless Chromium; its script counts figures that loaded
if ! chrome_dom "$T/o2/report.html" "$T/dom"; then
  nok "headless Chromium for the report test (apt-get install -y chromium)"
else
  if grep -q 'figures rendered: 1 of 1' "$T/dom"; then ok "the report shows its figure in Chromium"
  else nok "the report shows its figure in Chromium" "$T/chrome.err"; fi
  if grep -q 'VDV against speed' "$T/dom" && grep -q 'class="verdict supported"' "$T/dom"; then
    ok "the report has the section and its verdict"; else nok "the report has the section and its verdict"; fi
  # a report whose figure is missing must say so (the check is not vacuous)
  sed 's#data:image/svg+xml;base64,[A-Za-z0-9+/=]*#data:image/svg+xml;base64,AAAA#' "$T/o2/report.html" > "$T/broken.html"
  chrome_dom "$T/broken.html" "$T/dom2"
  if grep -q 'figures rendered: 0 of 1' "$T/dom2"; then ok "a broken figure is counted as not rendered"
  else nok "a broken figure is counted as not rendered" "$T/dom2"; fi
fi

# errors a study author can make: file:line, exit 2, nothing written outside --out
err() { # name text study-body
  name=$1; text=$2
  printf '%s\n' "$3" > "$T/bad.lua"
  expect "$name" 2 "$text" "$H" run "$T/bad.lua" --out "$T/ob"
}
err "syntax error names file and line" "bad.lua:2:" 'local x = 1
x = = 2'
err "unknown word names the line" "bad.lua:1:" 'frobnicate {}'
err "no os in a study" "bad.lua:1:" 'os.execute("true")'
err "no writing outside the output directory" "bad.lua:2: output file '../escape.csv'" 'local r = cases { model = "quarter_car", vary = { { "speed", { 10 } } }, road = circular { n = 1, height = 0.1, gap = 0, tire_radius = 0.3 } }
csv("../escape.csv", r)'
if [ ! -e "$T/escape.csv" ]; then ok "nothing escaped"; else nok "nothing escaped"; fi
err "a study reads no file outside its folder" "a study reads only files next to it" 'cases { model = "quarter_car", vary = { { "speed", { 10 } } }, road = measured { file = "/etc/passwd" }, input = "point" }'
err "nor a model file outside it" "model file '../x.lua': a study reads only files next to it" 'cases { model = "../x.lua", vary = { { "speed", { 10 } } }, road = flat() }'
err "figure needs an .svg name" "file must be NAME.svg" 'figure { file = "x.png", series = {} }'
err "a bad road names the line" "bad.lua:1: circular{}: n must be" 'cases { model = "quarter_car", vary = { { "speed", { 10 } } }, road = circular { n = 0, height = 0.1, gap = 0 } }'
err "the host's string library is out of reach" "bad.lua:1: attempt to index a nil value" 'getmetatable("").__index.format = nil'
err "endless loops stop at the budget" "budget" 'while true do end'
err "pcall does not escape the budget" "budget" 'while true do pcall(function() while true do end end) end'
err "a vocabulary error names the calling line" "bad.lua:3: cases{}: road is required" '
-- comment
local r = cases { model = "quarter_car", vary = { { "speed", { 10 } } } }'
err "an error in a callback names the study line" "bad.lua:1: circular{}: height must be positive" 'cases { model = "quarter_car", vary = { { "speed", { 10 } } },
  road = function(c) return circular { n = 1, height = -1, gap = 0, tire_radius = 0.3 } end }'
err "an unknown cases{} field is refused, not ignored" "bad.lua:1: cases{}: unknown field 'mat'" 'cases { model = "quarter_car", vary = { { "speed", { 10 } } }, road = circular { n = 1, height = 0.05, tire_radius = 0.3 }, mat = true }'
err "a parameter value that is not a number is refused in the study's terms" 'bad.lua:1: cases{} set k_s: the value must be a finite number, got "x"' 'cases { model = "quarter_car", vary = { { "speed", { 10 } } }, road = circular { n = 1, height = 0.05, tire_radius = 0.3 }, set = { k_s = "x" } }'
err "csv() of a column the results do not have is refused, not written empty" "bad.lua:2: csv(r.csv, ...): no column 'vdv_drvier'" 'local r = cases { model = "quarter_car", vary = { { "speed", { 10 } } }, road = circular { n = 1, height = 0.05, tire_radius = 0.3 } }
csv("r.csv", r, { "speed_kmh", "vdv_drvier" })'
if "$H" run "$T/nosuch.lua" > "$T/out" 2> "$T/err"; then nok "missing study file"; elif grep -q "cannot open study file" "$T/err"; then ok "missing study file"; else nok "missing study file" "$T/err"; fi

# the studies beyond the thesis run to the end, every case succeeds and
# their reports embed every figure they name
for s in studies/*.lua; do
  b=$(basename "$s" .lua)
  if "$H" run "$s" --out "$T/$b" > "$T/$b.log" 2>&1 && grep -q ", 0 failed;" "$T/$b.log" \
     && [ -s "$T/$b/report.html" ] && ! grep -q 'class="missing"' "$T/$b/report.html"; then
    ok "studies/$b.lua runs and reports ($(grep -o '[0-9]* cases in [0-9.]* s' "$T/$b.log"))"
  else
    nok "studies/$b.lua runs and reports" "$T/$b.log"
  fi
  # none of them reproduces a thesis figure, so none may caption one so
  if [ -s "$T/$b/report.html" ] && grep -q 'thesis-faithful' "$T/$b/report.html"; then
    nok "studies/$b.lua: no figure is captioned thesis-faithful" "$T/$b/report.html"
  else ok "studies/$b.lua: no figure is captioned thesis-faithful"; fi
done
# the fleet's findings that the issue asks for hold in its report: the bus
# straddles a 1.7 m cushion the car climbs; one-side crossings excite roll
section_of() { awk -v id="$2" 'index($0, "<section id=\"" id "\">") { on = 1 } on { print } on && /<\/section>/ { exit }' "$1"; }
if section_of "$T/fleet/report.html" straddle | grep -q 'class="verdict supported"' \
   && section_of "$T/fleet/report.html" cushions | grep -q '(c) a crossing with one side on rolls the vehicle at least 5 times more[^;]*: supported, 3 of 3'; then
  ok "fleet: the bus straddles the 1.7 m cushion the car climbs; a one-side crossing excites roll (supported)"
else nok "fleet: the bus straddles the cushion; a one-side crossing excites roll" "$T/fleet.log"; fi
if section_of "$T/hump_design/report.html" bus | grep -q 'class="verdict supported"'; then
  ok "hump_design: the bus stays within the health guidance over every family's design"
else nok "hump_design: the bus stays within the health guidance over every family's design" "$T/hump_design.log"; fi
# the car's comfort is Annex C's scale read against a_v (not MTVV): every
# feasible design's a_v at the speed limit is within 0.8 m/s^2
if python3 -c 'import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
ok = [r for r in rows if r["feasible"] == "yes"]
sys.exit(not (len(ok) >= 2 and all(float(r["av_v [m/s^2]"]) <= 0.8 + 1e-6 for r in ok)))' "$T/hump_design/designs.csv"; then
  ok "hump_design: the car's comfort at the limit is a_v <= 0.8 for every feasible design"
else nok "hump_design: the car's comfort at the limit is a_v <= 0.8 for every feasible design" "$T/hump_design/designs.csv"; fi
# a map figure: the image, its grid data and the traced contour lines
if [ -s "$T/design_map/vdv_gap_1m.svg" ] && grep -q '<image' "$T/design_map/vdv_gap_1m.svg" \
   && [ "$(grep -c '^ *[0-9]' "$T/design_map/vdv_gap_1m_c1.dat")" -gt 3 ]; then
  ok "a map figure has its image and its contour lines"; else nok "a map figure has its image and its contour lines"; fi

# a measured profile next to the study
printf 'x,z\n0,0\n0.5,0.05\n1,0.08\n1.5,0.05\n2,0\n' > "$T/p.csv"
printf 'csv("r.csv", cases { model = "quarter_car", vary = { { "speed", { 10, 30 } } }, road = measured { file = "p.csv" }, input = "envelope", tire_radius = 0.3, window = "passage" })\n' > "$T/meas.lua"
if "$H" run "$T/meas.lua" --out "$T/om" > "$T/out" 2> "$T/err" && [ "$(grep -c ',ok$' "$T/om/r.csv")" -eq 2 ]; then
  ok "a study reads a measured profile next to it"; else nok "a study reads a measured profile next to it" "$T/err"; fi

# --unsafe lifts the sandbox: os and io are reachable, absolute paths allowed
printf 'local f = io.open(os.getenv("HD_T") .. "/unsafe.txt", "w"); f:write("x"); f:close()\n' > "$T/unsafe.lua"
if HD_T="$T" "$H" run "$T/unsafe.lua" --out "$T/ou" --unsafe > "$T/out" 2> "$T/err" && [ -s "$T/unsafe.txt" ]; then
  ok "--unsafe gives the study os and io"; else nok "--unsafe gives the study os and io" "$T/err"; fi
if HD_T="$T" "$H" run "$T/unsafe.lua" --out "$T/ou" > "$T/out" 2> "$T/err"; then nok "without --unsafe, io is refused"
elif grep -q "unsafe.lua:1: undeclared name 'io'" "$T/err"; then ok "without --unsafe, io is refused"; else nok "without --unsafe, io is refused" "$T/err"; fi
