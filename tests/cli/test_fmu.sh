#!/bin/sh
# tests/cli/test_fmu.sh: `humpdyn fmu` (FMI 2.0 Model Exchange).  The FMU's
# modelDescription.xml against the official FMI 2.0 schemas (xmllint), its
# sources against the official headers, and tests/fmu/harness.c, an
# importer that loads the FMU's library with dlopen and drives it through
# the FMI API (instantiate, parameters, inputs, states, derivatives, event
# indicators and event mode) with its own fixed-step RK4 and road, against
# `humpdyn simulate` at tight tolerances: to 1e-6 of each signal's peak, for
# the thesis car, its bilinear variant (state events; parameters set
# through fmi2SetReal as well as by --set), a single DOF with a damper to
# the road (the input rates), and tyres that leave the road (contact).
# The official schemas and headers are the developers' copy in
# ../shared/fmi: where it is absent (a user's clone) those checks skip,
# saying so, and the harness builds against humpdyn's own declarations.
H=${HUMPDYN:-build/humpdyn}
H=$(cd "$(dirname "$H")" && pwd)/$(basename "$H")
ROOT=$(pwd)
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
. tests/lib.sh
PY=${PYTHON:-/usr/bin/python3}
FMI=$ROOT/../shared/fmi/fmi2
skip() { n=$((n + 1)); echo "ok $n - # SKIP $1"; }
have_official() { [ -f "$FMI/schema/fmi2ModelDescription.xsd" ] && [ -f "$FMI/headers/fmi2Functions.h" ]; }

# build NAME MODEL [humpdyn fmu options]: write and unpack $T/NAME.fmu into $T/NAME/
build() {
  _name=$1; shift
  "$H" fmu "$@" -o "$T/$_name.fmu" > "$T/$_name.log" 2>&1 &&
    "$PY" -m zipfile -e "$T/$_name.fmu" "$T/$_name"
}
# vr DIR NAME: a variable's value reference, from modelDescription.xml
vr() { xmllint --xpath "string(//ScalarVariable[@name='$2']/@valueReference)" "$T/$1/modelDescription.xml"; }
xp() { xmllint --xpath "$2" "$T/$1/modelDescription.xml"; }

if build car full_car_8dof; then ok "humpdyn fmu writes an FMU"; else nok "humpdyn fmu writes an FMU" "$T/car.log"; fi
if grep -q "16 states, 4 inputs, 2 outputs, 32 tunable parameters, 8 event indicators" "$T/car.log"; then
  ok "it says what the FMU holds"; else nok "it says what the FMU holds" "$T/car.log"; fi
"$PY" -m zipfile -l "$T/car.fmu" | awk 'NR > 1 { print $1 }' | sort > "$T/entries"
printf '%s\n' binaries/linux64/full_car_8dof.so documentation/index.html modelDescription.xml sources/fmi2.h \
  sources/fmu2.c sources/fmu_model.h sources/model.c sources/model.h > "$T/want"
if cmp -s "$T/entries" "$T/want"; then ok "the archive: modelDescription.xml, binaries/linux64/, sources/, documentation/"
else nok "the archive's entries" "$T/entries"; fi
"$H" fmu full_car_8dof -o "$T/again.fmu" 2> /dev/null
if cmp -s "$T/car.fmu" "$T/again.fmu"; then ok "the same model gives the same FMU, byte for byte"; else nok "the FMU is reproducible"; fi
if nm -D --defined-only "$T/car/binaries/linux64/full_car_8dof.so" | awk '{ print $3 }' | grep -v '^fmi2' | grep -q .; then
  nok "the library exports only the FMI functions"
else ok "the library exports only the FMI functions (the model's own symbols are hidden)"; fi

# the schemas and the official headers
# every in-tree model exports (3-D points, constraints, contact, slope inputs)
models=$(for f in "$ROOT"/models/*.lua; do basename "$f" .lua; done)
bad=""
for m in $models; do build "v_$m" "$m" || bad="$bad $m"; done
if [ -z "$bad" ]; then ok "every in-tree model exports an FMU ($(echo $models | wc -w) models)"
else nok "humpdyn fmu fails for:$bad" "$T/v_${bad##* }.log"; fi
# the ride model's slope inputs are dimensionless slopes, not heights
if [ "$(xp v_full_car_ride 'string(//ScalarVariable[@name="slope_y_FR"]/@description)' | grep -c 'effective road slope')" = 1 ] \
   && [ "$(xp v_full_car_ride 'string(//ScalarVariable[@name="slope_y_FR"]/Real/@unit)')" = 1 ] \
   && [ "$(xp v_full_car_ride 'string(//ScalarVariable[@name="y_FR"]/Real/@unit)')" = m ]; then
  ok "a longitudinal force's slope input is described and united as a slope (1), a height input as m"
else nok "the ride model's slope inputs in modelDescription.xml" "$T/v_full_car_ride/modelDescription.xml"; fi
if have_official; then
  bad=""
  for m in $models; do
    xmllint --noout --schema "$FMI/schema/fmi2ModelDescription.xsd" "$T/v_$m/modelDescription.xml" > "$T/xsd.log" 2>&1 || bad="$bad $m"
  done
  if [ -z "$bad" ]; then ok "modelDescription.xml of every in-tree model validates against the FMI 2.0 schema"
  else nok "modelDescription.xml against the FMI 2.0 schema:$bad" "$T/xsd.log"; fi
  if (cd "$T/car/sources" && cc -std=c11 -Wall -Wextra -Werror -fPIC -shared -fvisibility=hidden -DHD_FMI2_OFFICIAL \
      -I"$FMI/headers" -o "$T/official.so" model.c fmu2.c -lm) > "$T/cc.log" 2>&1; then
    ok "the FMU's sources compile against the official FMI 2.0 headers (the declarations agree)"
  else nok "the FMU's sources against the official FMI 2.0 headers" "$T/cc.log"; fi
  HFLAGS="-DHD_FMI2_OFFICIAL -I$FMI/headers"
else
  skip "../shared/fmi is absent (a user's clone): modelDescription.xml is not validated against the FMI 2.0 schemas"
  skip "../shared/fmi is absent: the sources are not compiled against the official FMI 2.0 headers"
  HFLAGS=""
fi
if (cd "$T/car/sources" && cc -std=c11 -Wall -Wextra -Werror -fPIC -shared -o "$T/own.so" model.c fmu2.c -lm) > "$T/cc.log" 2>&1; then
  ok "the FMU's sources compile alone (sources/ is complete)"; else nok "the FMU's sources compile alone" "$T/cc.log"; fi

# ModelStructure
nd=$(xp car 'count(//ModelStructure/Derivatives/Unknown)')
no=$(xp car 'count(//ModelStructure/Outputs/Unknown)')
nout=$(xp car "count(//ScalarVariable[@causality='output'])")
ninit=$(xp car 'count(//ModelStructure/InitialUnknowns/Unknown)')
if [ "$nd" = 16 ] && [ "$no" = "$nout" ] && [ "$ninit" = $((8 + nout + 8)) ]; then
  ok "ModelStructure: 16 derivatives, every output, the initial unknowns"
else nok "ModelStructure: $nd derivatives, $no of $nout outputs, $ninit initial unknowns"; fi
# der(z_FR,2) depends on exactly z_FR, the body's z_G, theta_x, theta_y, their rates and y_FR
idx() { xp car "count(//ScalarVariable[@name='$1']/preceding-sibling::ScalarVariable) + 1"; }
want=$(for v in z_FR z_G theta_x theta_y 'der(z_FR)' 'der(z_G)' 'der(theta_x)' 'der(theta_y)' y_FR; do idx "$v"; done | sort -n | tr '\n' ' ' | sed 's/ $//')
got=$(xp car "string(//Derivatives/Unknown[@index='$(idx 'der(z_FR,2)')']/@dependencies)")
if [ "$got" = "$want" ]; then ok "the wheel's acceleration depends on its own states, the body's and its road input only"
else nok "dependencies of der(z_FR,2): '$got', expected '$want'"; fi

# the harness
if cc -std=c11 -Wall -Wextra -Werror $HFLAGS -I"$ROOT/src/fmu" "$ROOT/tests/fmu/harness.c" -o "$T/harness" -ldl -lm > "$T/cc.log" 2>&1; then
  ok "the dlopen harness builds${HFLAGS:+ against the official headers}"; else nok "the dlopen harness builds" "$T/cc.log"; fi

# run DIR MODEL_ID OUT [harness args]: the car's four road inputs by name
inputs() { # DIR NAMES...: --input options (with the rate where the FMU has one); slope_* inputs as --slope
  _d=$1; shift
  for _u in "$@"; do
    _r=$(vr "$_d" "der($_u)")
    case "$_u" in slope_*) _k=--slope ;; *) _k=--input ;; esac
    printf -- '%s %s:%s%s ' "$_k" "$(vr "$_d" "$_u")" "$(vr "$_d" "x_$_u")" "${_r:+:$_r}"
  done
}
harness() { # DIR OUT ARGS...
  _d=$1; _o=$2; shift 2
  "$T/harness" "$T/$_d/binaries/linux64/$(xp "$_d" 'string(//ModelExchange/@modelIdentifier)').so" \
    "$(xp "$_d" 'string(/fmiModelDescription/@guid)')" "$T/$_o" \
    --nx "$(xp "$_d" 'count(//Derivatives/Unknown)')" --nz "$(xp "$_d" 'number(/fmiModelDescription/@numberOfEventIndicators)')" "$@"
}
# compare NAME FMU.csv SIMULATE.csv COLS: max |fmu - simulate| / peak <= 1e-6 per column (FMU col=sim col)
compare() {
  if "$PY" - "$T/$2" "$T/$3" "$4" > "$T/cmp.log" 2>&1 <<'EOF'
import csv, sys
f = list(csv.DictReader(open(sys.argv[1])))
s = list(csv.DictReader(open(sys.argv[2])))
assert len(f) == len(s) > 10, (len(f), len(s))
worst = 0
for pair in sys.argv[3].split():
    a, b = pair.split("=")
    x = [float(r[a]) for r in f]
    y = [float(r[b]) for r in s]
    peak = max(abs(v) for v in y)
    assert peak > 0, pair
    err = max(abs(p - q) for p, q in zip(x, y)) / peak
    print("# %s: %.2e of its peak %.4g" % (a, err, peak))
    worst = max(worst, err)
sys.exit(0 if worst <= 1e-6 else 1)
EOF
  then ok "$1"; sed -n 's/^# /#   /p' "$T/cmp.log"; else nok "$1" "$T/cmp.log"; fi
}
CAR_IN="y_FR y_FL y_RR y_RL"
SIM="--input point --window 2 --rate 100 --rtol 1e-10 --atol 1e-12"
HUMP='haversine{n=1, height=0.05, length=2}'
ROADARGS="--height 0.05 --length 2 --t-end 2 --rate 100 --step 1e-4"

# 1. the thesis car
harness car car.csv --speed 30 $ROADARGS $(inputs car $CAR_IN) --output a_driver:"$(vr car a_driver)" \
  --output a_body:"$(vr car a_body)" --output z_G:"$(vr car z_G)" --output theta_y:"$(vr car theta_y)" > "$T/h.log" 2>&1 ||
  nok "the harness runs the car's FMU" "$T/h.log"
"$H" simulate full_car_8dof --road "$HUMP" --speed 30 $SIM > "$T/car_sim.csv" 2> /dev/null
compare "the car's FMU through the FMI API = humpdyn simulate (a_driver, a_body, z_G, theta_y)" car.csv car_sim.csv \
  "a_driver=a_driver a_body=a_body z_G=z_G_m theta_y=theta_y_rad"

# 1b. the ride model: 3-D points (the seat's fore-aft output), one-sided
# contacts, rate inputs and the longitudinal force's slope inputs
RIDE_IN="y_FR y_FL y_RR y_RL slope_y_FR slope_y_FL slope_y_RR slope_y_RL"
harness v_full_car_ride ride.csv --speed 30 $ROADARGS $(inputs v_full_car_ride $RIDE_IN) \
  --output a_driver:"$(vr v_full_car_ride a_driver)" --output a_driver_x:"$(vr v_full_car_ride a_driver_x)" \
  --output F_long_FR:"$(vr v_full_car_ride F_long_FR)" > "$T/h.log" 2>&1 || nok "the harness runs the ride model's FMU" "$T/h.log"
"$H" simulate full_car_ride --road "$HUMP" --speed 30 $SIM > "$T/ride_sim.csv" 2> /dev/null
compare "the ride model's FMU (slopes, rates, contacts) through the FMI API = humpdyn simulate (a_driver, a_driver_x, F_long_FR)" \
  ride.csv ride_sim.csv "a_driver=a_driver a_driver_x=a_driver_x F_long_FR=F_long_FR"

# 2. bilinear suspension: state events
build bil full_car_8dof --set beta_k=0.5 --set beta_c=0.3 || nok "the bilinear FMU builds" "$T/bil.log"
harness bil bil.csv --speed 30 $ROADARGS $(inputs bil $CAR_IN) --output a_driver:"$(vr bil a_driver)" \
  --output a_body:"$(vr bil a_body)" > "$T/h.log" 2>&1
if grep -q "[1-9][0-9]* state events" "$T/h.log"; then ok "the bilinear car raises state events ($(grep -o '[0-9]* state events' "$T/h.log"))"
else nok "the bilinear car raises state events" "$T/h.log"; fi
"$H" simulate full_car_8dof --road "$HUMP" --speed 30 $SIM --set beta_k=0.5 --set beta_c=0.3 > "$T/bil_sim.csv" 2> /dev/null
compare "the bilinear car's FMU, events located by the importer = humpdyn simulate" bil.csv bil_sim.csv \
  "a_driver=a_driver a_body=a_body"
# the same parameters set through the API in the linear car's FMU
harness car tuned.csv --speed 30 $ROADARGS $(inputs car $CAR_IN) --output a_driver:"$(vr car a_driver)" \
  --output a_body:"$(vr car a_body)" --param "$(vr car beta_k)=0.5" --param "$(vr car beta_c)=0.3" > "$T/h.log" 2>&1
if cmp -s "$T/tuned.csv" "$T/bil.csv"; then ok "parameters are tunable: fmi2SetReal of beta_k, beta_c = an FMU written with --set"
else nok "parameters set through fmi2SetReal" "$T/h.log"; fi

# 3. a damper to the road: the rate inputs
build sdof "$ROOT/tests/models/sdof.lua" || nok "the single DOF's FMU builds" "$T/sdof.log"
if [ -n "$(vr sdof 'der(y)')" ]; then ok "a damper to the road: the FMU takes the road's rate der(y) as an input"
else nok "the single DOF's FMU has the input der(y)"; fi
harness sdof sdof.csv --speed 18 --height 0.05 --length 1.5 --t-end 1 --rate 200 --step 1e-4 $(inputs sdof y) \
  --output a:"$(vr sdof a)" --output x:"$(vr sdof x)" > "$T/h.log" 2>&1
"$H" simulate "$ROOT/tests/models/sdof.lua" --road 'haversine{n=1, height=0.05, length=1.5}' --speed 18 --input point \
  --window 1 --rate 200 --rtol 1e-10 --atol 1e-12 > "$T/sdof_sim.csv" 2> /dev/null
compare "single DOF with a damper to the road, rate input fed = humpdyn simulate (a has a direct term in the rate)" \
  sdof.csv sdof_sim.csv "a=a x=x"
harness sdof norate.csv --speed 18 --height 0.05 --length 1.5 --t-end 1 --rate 200 --step 1e-4 \
  --input "$(vr sdof y):$(vr sdof x_y)" --output a:"$(vr sdof a)" > "$T/h.log" 2>&1
if "$PY" - "$T/norate.csv" "$T/sdof_sim.csv" > "$T/cmp.log" 2>&1 <<'EOF'
import csv, sys
f = [float(r["a"]) for r in csv.DictReader(open(sys.argv[1]))]
s = [float(r["a"]) for r in csv.DictReader(open(sys.argv[2]))]
assert len(f) == len(s) > 10
err = max(abs(p - q) for p, q in zip(f, s)) / max(map(abs, s))
print("# without the rate: %.2e of the peak" % err)
sys.exit(0 if err > 1e-2 else 1)
EOF
then ok "without the rate input the acceleration is wrong by more than 1 % (the comparison can fail)"
else nok "the rate input makes a difference" "$T/cmp.log"; fi

# 4. tyres that leave the road: contact events
build lift full_car_8dof_liftoff || nok "the lift-off car's FMU builds" "$T/lift.log"
harness lift lift.csv --speed 40 --height 0.1 --length 1 --t-end 2 --rate 100 --step 1e-4 $(inputs lift $CAR_IN) \
  --output a_driver:"$(vr lift a_driver)" --output F_tyre_FR:"$(vr lift F_tyre_FR)" > "$T/h.log" 2>&1
"$H" simulate full_car_8dof_liftoff --road 'haversine{n=1, height=0.1, length=1}' --speed 40 $SIM > "$T/lift_sim.csv" 2> /dev/null
if grep -q "[1-9][0-9]* state events" "$T/h.log"; then ok "the tyres leave the road: contact events"; else nok "contact events" "$T/h.log"; fi
compare "tyres that leave the road: the FMU = humpdyn simulate (a_driver, the front right tyre's force)" lift.csv lift_sim.csv \
  "a_driver=a_driver F_tyre_FR=F_tyre_FR"

# mistakes an importer or a user can make
harness car bad.csv --speed 30 $ROADARGS $(inputs car $CAR_IN) --param "$(vr car m_G)=-1" --expect-error "mass" > "$T/h.log" 2>&1
if grep -q "refused as expected: parameter check failed:.*m_G" "$T/h.log"; then
  ok "a parameter that fails its check: fmi2ExitInitializationMode returns fmi2Error, the log names the check"
else nok "a parameter that fails its check is refused" "$T/h.log"; fi
if "$T/harness" "$T/car/binaries/linux64/full_car_8dof.so" "{00000000-0000-0000-0000-000000000000}" "$T/x.csv" \
    --nx 16 --nz 8 --speed 30 $ROADARGS > "$T/h.log" 2>&1; then nok "a wrong GUID is refused"
elif grep -q "is not this FMU's" "$T/h.log"; then ok "a wrong GUID is refused by fmi2Instantiate, with a message"
else nok "a wrong GUID is refused with a message" "$T/h.log"; fi
expect "an unknown model" 2 "unknown model 'nope'" "$H" fmu nope
expect "an FMU that cannot be written names the file" 2 "$T/no/dir.fmu" "$H" fmu quarter_car -o "$T/no/dir.fmu"
expect "--set of an unknown parameter" 2 "nope" "$H" fmu quarter_car -o "$T/q.fmu" --set nope=1
expect "start values that fail the model's check are refused, naming it" 2 "the parameters fail the model's check: mass m_s of body S must be positive" \
  "$H" fmu quarter_car -o "$T/q.fmu" --set m_s=-1
if [ ! -e "$T/q.fmu" ]; then ok "... and no FMU is written"; else nok "no FMU is written for bad parameters"; fi
# a model whose strings would break the XML or the HTML
cat > "$T/hostile.lua" <<'EOF'
model { name = "hostile", title = "a </title><script>alert(1)</script> & \"quoted\" 'model'" }
local p = params { { "m", 100, "kg", "mass <b>&</b> \"x\"" }, { "k", 1e4, "N/m", "stiffness" } }
mass { "z", m = p.m }
road { "y", x = 0 }
spring { "s", "z", "y", k = p.k }
output { "a", accel = "z" }
EOF
if build hostile "$T/hostile.lua" && ! grep -q "<script>" "$T/hostile/documentation/index.html" &&
    xmllint --noout "$T/hostile/modelDescription.xml" 2> "$T/x.log"; then
  ok "a model's title and descriptions are escaped in the XML and the HTML"
else nok "a model's strings are escaped" "$T/x.log"; fi
if have_official; then
  if xmllint --noout --schema "$FMI/schema/fmi2ModelDescription.xsd" "$T/hostile/modelDescription.xml" > "$T/x.log" 2>&1; then
    ok "... and it still validates"; else nok "the hostile model's description validates" "$T/x.log"; fi
else skip "../shared/fmi is absent: the hostile model's description is not validated against the schema"; fi
