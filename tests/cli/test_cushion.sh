#!/bin/sh
# tests/cli/test_cushion.sh: speed cushions from the command line: `profile
# --model` shows every input of a model, all zero for a track wider than
# the cushion (the car with half-tracks of 1 m: a 2 m track, a bus's) and
# 7.5 cm for the car's 1.52 m track; an off-centre cushion under one side
# only excites roll; sweeps build the road for the model's inputs; bad
# input exits 2 with a message.
H=${HUMPDYN:-build/humpdyn}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
. tests/lib.sh

C='cushion{height=0.075, width=1.7, length=2.5}'
# the largest value of each input column (3..6)
maxes() { awk -F, 'NR == 1 { for (i = 3; i <= NF; i++) h[i] = $i } NR > 1 { for (i = 3; i <= NF; i++) if ($i + 0 > m[i]) m[i] = $i + 0 }
  END { for (i = 3; i in h; i++) printf "%s=%g ", h[i], m[i] }' "$1"; }

"$H" profile --model full_car_8dof --road "$C" --speed 20 --input envelope --tire-radius 0.3 > "$T/car.csv" 2> "$T/err"
if [ "$(maxes "$T/car.csv")" = "y_FR_m=0.075 y_FL_m=0.075 y_RR_m=0.075 y_RL_m=0.075 " ]; then
  ok "profile --model: the car's four wheels climb the 1.7 m cushion ($(maxes "$T/car.csv"))"
else nok "profile --model: the car's four wheels climb the cushion ($(maxes "$T/car.csv"))" "$T/err"; fi
"$H" profile --model full_car_8dof --set a=1.0 --set b=1.0 --road "$C" --speed 20 --input envelope --tire-radius 0.45 > "$T/wide.csv" 2> "$T/err"
if [ "$(maxes "$T/wide.csv")" = "y_FR_m=0 y_FL_m=0 y_RR_m=0 y_RL_m=0 " ] && [ "$(wc -l < "$T/wide.csv")" -gt 100 ]; then
  ok "profile --model: a 2 m track straddles the 1.7 m cushion, every input stays at zero"
else nok "profile --model: a 2 m track straddles the cushion ($(maxes "$T/wide.csv"))" "$T/err"; fi
"$H" profile --model full_car_8dof --road 'cushion{height=0.075, width=1.7, length=2.5, offset=0.5}' --speed 20 --input point > "$T/off.csv"
if [ "$(maxes "$T/off.csv")" = "y_FR_m=0 y_FL_m=0.075 y_RR_m=0 y_RL_m=0.075 " ]; then ok "an off-centre cushion: the left wheels only"
else nok "an off-centre cushion: the left wheels only ($(maxes "$T/off.csv"))"; fi
# the generator's bus (wheels 1.0 m either side) straddles the same cushion:
# every input stays at zero, point contacts and single 0.275 m treads alike
"$H" profile --model bus_2axle --road "$C" --speed 20 --input envelope --tire-radius 0.48 > "$T/bus.csv" 2> "$T/err"
"$H" profile --model bus_2axle --road "$C" --speed 20 --input envelope --tire-radius 0.48 --tire-width 0.275 > "$T/bus2.csv" 2>> "$T/err"
if [ "$(maxes "$T/bus.csv")" = "y_FR_m=0 y_FL_m=0 y_RR_m=0 y_RL_m=0 " ] && [ "$(maxes "$T/bus2.csv")" = "$(maxes "$T/bus.csv")" ] \
   && [ "$(wc -l < "$T/bus.csv")" -gt 100 ]; then
  ok "profile --model bus_2axle: over the 1.7 m cushion every input of the bus stays at zero (and with 0.275 m treads)"
else nok "profile --model bus_2axle: every input of the bus stays at zero ($(maxes "$T/bus.csv"); $(maxes "$T/bus2.csv"))" "$T/err"; fi
# a 0.6 m tread (twin tyres) 1.0 m out reaches 0.15 m onto it: a quarter of its height
"$H" profile --model bus_2axle --road "$C" --speed 20 --input point --tire-width 0.6 > "$T/bus6.csv"
if [ "$(maxes "$T/bus6.csv")" = "y_FR_m=0.01875 y_FL_m=0.01875 y_RR_m=0.01875 y_RL_m=0.01875 " ]; then
  ok "a 0.6 m tread 1.0 m out reads a quarter of the cushion's height"
else nok "a 0.6 m tread 1.0 m out reads a quarter of the cushion's height ($(maxes "$T/bus6.csv"))"; fi
if head -1 "$T/car.csv" | grep -qx 't_s,x_m,y_FR_m,y_FL_m,y_RR_m,y_RL_m'; then ok "profile --model: a column per input, named by the model"
else nok "profile --model: a column per input" "$T/car.csv"; fi
"$H" profile --model full_car_8dof --road "$C" --speed 20 --input point --svg "$T/p.svg" > /dev/null 2>&1
if [ -s "$T/p.svg" ]; then ok "profile --model --svg draws the inputs"; else nok "profile --model --svg draws the inputs"; fi

# roll: one side on excites it, both sides on much less (the thesis car's
# seat is off centre, so not zero)
roll() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "theta_x_rad") c = i } NR > 1 { v = $c < 0 ? -$c : $c; if (v > m) m = v } END { print m }' "$1"; }
"$H" simulate full_car_8dof --road "$C" --input envelope --tire-radius 0.3 --speed 20 --window passage --csv "$T/s0.csv" 2> "$T/err"
"$H" simulate full_car_8dof --road 'cushion{height=0.075, width=1.7, length=2.5, offset=0.5}' --input envelope --tire-radius 0.3 \
  --speed 20 --window passage --csv "$T/s5.csv" 2>> "$T/err"
r0=$(roll "$T/s0.csv"); r5=$(roll "$T/s5.csv")
if awk -v a="$r0" -v b="$r5" 'BEGIN { exit !(b > 5 * a && b > 0.01) }'; then
  ok "an asymmetric crossing (one side on) excites roll: peak |theta_x| $r5 rad against $r0 centred"
else nok "an asymmetric crossing excites roll ($r5 against $r0)" "$T/err"; fi

# sweeps: the road is built for the model's inputs (and the tyre's width)
"$H" sweep full_car_8dof --set a=1.0 --set b=1.0 --road "$C" --input point --speeds 20,30 --window passage --units si > "$T/w.csv" 2> "$T/err"
if awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "vdv_wk_body") c = i } NR > 1 && ($c != 0 || $NF != "ok") { bad = 1 } END { exit bad || NR != 3 }' "$T/w.csv"; then
  ok "sweep: the straddling vehicle feels nothing (VDV 0)"
else nok "sweep: the straddling vehicle feels nothing" "$T/w.csv"; fi
E='cushion{height=0.075, width=1.7, length=2.5, offset=1.561, lane=5}'
"$H" sweep full_car_8dof --road "$E" --input point --speeds 20 --window passage --units si > "$T/t0.csv"
"$H" sweep full_car_8dof --road "$E" --input point --speeds 20 --window passage --units si --tire-width 0.2 > "$T/t2.csv"
if ! cmp -s "$T/t0.csv" "$T/t2.csv"; then ok "sweep --tire-width: a tread partly on the cushion changes the case"
else nok "sweep --tire-width: a tread partly on the cushion changes the case"; fi

# bad input
expect "a cushion wider than the lane: exit 2" 2 "a cushion 3.6 m wide is as wide as the lane (3.5 m) or wider" \
  "$H" profile --road 'cushion{height=0.075, width=3.6, length=2.5}' --speed 20
expect "a cushion beyond the lane: exit 2" 2 "reaches beyond the lane" \
  "$H" sweep full_car_8dof --road 'cushion{height=0.075, width=1.7, length=2.5, offset=1.2}' --speeds 20
expect "--tire-width needs --model in profile" 2 "--tire-width needs --model MODEL" \
  "$H" profile --road "$C" --speed 20 --tire-width 0.2
expect "a negative --tire-width" 2 "--tire-width: '-1' must be a non-negative number of metres" \
  "$H" sweep full_car_8dof --road "$C" --speeds 20 --input point --tire-width -1
expect "the thesis input is for circular humps only" 2 "--input thesis is defined for a train of circular{} humps only" \
  "$H" sweep full_car_8dof --road "$C" --speeds 20
expect "profile --model with an unknown model" 2 "nosuch" "$H" profile --model nosuch --road "$C" --speed 20

# profile{} in a study: a model's inputs as rows
cat > "$T/prof.lua" <<'EOS'
local wide = profile { model = "full_car_8dof", set = { a = 1.0, b = 1.0 }, input = "point", speed = 20,
  road = cushion { height = 0.075, width = 1.7, length = 2.5 } }
local car = profile { model = "full_car_8dof", input = "point", speed = 20, road = cushion { height = 0.075, width = 1.7, length = 2.5 } }
local mw, mc = 0, 0
for _, r in ipairs(wide.rows) do mw = math.max(mw, r.y_FR_m, r.y_FL_m, r.y_RR_m, r.y_RL_m) end
for _, r in ipairs(car.rows) do mc = math.max(mc, r.y_FR_m, r.y_FL_m, r.y_RR_m, r.y_RL_m) end
csv("p.csv", results({ { wide = mw, car = mc, rows = #car.rows } }, { "wide", "car", "rows" }))
EOS
if "$H" run "$T/prof.lua" --out "$T/po" > "$T/po.log" 2>&1 && [ "$(tail -1 "$T/po/p.csv" | cut -d, -f1,2)" = "0,0.075" ]; then
  ok "profile{model = ...} in a study: the inputs as rows (wide track 0, car 7.5 cm)"
else nok "profile{model = ...} in a study" "$T/po.log"; fi
