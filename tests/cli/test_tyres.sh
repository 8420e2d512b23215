#!/bin/sh
# tests/cli/test_tyres.sh: the enveloping inputs and the ride model from
# the command line: --input tandem | footprint in profile and sweep, the
# tyre property file (--tyre) and its refusals naming the key and line,
# --cam and its refusals naming the parameter, a tandem input on a model
# without tyres, a stop with a negative gap, the matrix engine refusing a
# longitudinal force; each bad input exits 2.
H=${HUMPDYN:-build/humpdyn}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
. tests/lib.sh
HUMP='circular{n=1, height=0.10, tire_radius=0.381}'
TRAIN='circular{n=10, height=0.10, gap_ratio=2, tire_radius=0.381}'

expect "profile --input tandem --slope" 0 "front_slope" "$H" profile --road "$HUMP" --speed 20 --input tandem --slope --window 0.3
expect "profile --input footprint" 0 "front_m" "$H" profile --road "$HUMP" --speed 20 --input footprint --window 0.3
expect "profile --tyre FILE.tir notes ELLIPS_MAX_STEP" 0 "above ELLIPS_MAX_STEP = 0.025 m of tyres/205_60R15.tir (line 40)" \
  "$H" profile --road "$HUMP" --speed 20 --input tandem --tyre tyres/205_60R15.tir --window 0.3
"$H" profile --road "$HUMP" --speed 20 --input tandem --tyre tyres/205_60R15.tir --window 0.3 --rate 100 > "$T/m.csv" 2>/dev/null
"$H" profile --road "$HUMP" --speed 20 --input tandem --tyre tests/tyres/205_60R15_mm.tir --window 0.3 --rate 100 > "$T/mm.csv" 2>/dev/null
if cmp -s "$T/m.csv" "$T/mm.csv"; then ok "a property file in millimetres gives the same input as in metres"
else nok "a property file in millimetres gives the same input as in metres"; fi

# the property file's refusals: key and line
expect "tir: a semi-axis written as a length" 2 "ellips_length_as_length.tir:37: ELLIPS_LENGTH = 115" \
  "$H" profile --road "$HUMP" --speed 20 --input tandem --tyre tests/bad/tyres/ellips_length_as_length.tir
expect "tir: a missing key" 2 "Q_RA2 is missing" \
  "$H" profile --road "$HUMP" --speed 20 --input tandem --tyre tests/bad/tyres/missing_q_ra2.tir
expect "tir: a key twice" 2 "duplicate_order.tir:40: ELLIPS_ORDER is given twice" \
  "$H" sweep full_car_ride --road "$HUMP" --speeds 20 --input tandem --tyre tests/bad/tyres/duplicate_order.tir
expect "tir: not a number" 2 "fnomin_not_a_number.tir:26: FNOMIN = 4 kN is not a finite number" \
  "$H" profile --road "$HUMP" --speed 20 --input tandem --tyre tests/bad/tyres/fnomin_not_a_number.tir
expect "tir: an unknown unit" 2 "unknown_force_unit.tir:12: FORCE = 'pound'" \
  "$H" profile --road "$HUMP" --speed 20 --input tandem --tyre tests/bad/tyres/unknown_force_unit.tir
expect "tir: a tandem base beyond the contact length" 2 "shift_beyond_contact.tir:36: ELLIPS_SHIFT = 1.3 out of range" \
  "$H" profile --road "$HUMP" --speed 20 --input tandem --tyre tests/bad/tyres/shift_beyond_contact.tir
expect "tir: an exponent below 1" 2 "order_below_one.tir:39: ELLIPS_ORDER = 0.8" \
  "$H" profile --road "$HUMP" --speed 20 --input tandem --tyre tests/bad/tyres/order_below_one.tir
expect "tir: a file that is not there" 2 "--tyre no/such.tir" \
  "$H" profile --road "$HUMP" --speed 20 --input tandem --tyre no/such.tir

# the cam's refusals: the parameter named
expect "--cam b_e=0" 2 "tyre parameter b_e = 0 is out of range" \
  "$H" sweep full_car_ride --road "$HUMP" --speeds 20 --input tandem --cam b_e=0
expect "--cam c_e=0.9" 2 "tyre parameter c_e = 0.9 is out of range" \
  "$H" sweep full_car_ride --road "$HUMP" --speeds 20 --input tandem --cam c_e=0.9
expect "--cam l_s beyond the contact length" 2 "tyre parameter l_s = 0.3 is out of range: the tandem base must be positive and at most the contact length" \
  "$H" sweep full_car_ride --road "$HUMP" --speeds 20 --input tandem --cam l_s=0.3
expect "--cam unknown" 2 "unknown tyre parameter 'width'" \
  "$H" profile --road "$HUMP" --speed 20 --input tandem --cam width=0.2
expect "--cam without an enveloping input" 2 "--cam applies to the enveloping inputs" \
  "$H" sweep full_car_ride --road "$HUMP" --speeds 20 --input envelope --cam c_e=2
expect "a wall higher than the cam" 2 "higher than the cam's height b_e" \
  "$H" profile --road 'bars{n=1, height=0.5, width=0.3}' --speed 20 --input tandem --tire-radius 0.381

# models
expect "a tandem input on a model without tyres" 2 "model no_tyres has no tyres" \
  "$H" sweep tests/models/no_tyres.lua --road "$HUMP" --speeds 20 --input tandem
expect "a stop with a negative gap" 2 "clearance gap gap_bump" \
  "$H" sweep full_car_ride --road "$HUMP" --speeds 20 --input tandem --set gap_bump=-0.01
expect "the matrix engine refuses the ride model" 2 "--engine matrix is linear" \
  "$H" sweep full_car_ride --road "$HUMP" --speeds 20 --engine matrix

# the multi-axis seat columns, with --units si
expect "sweep --units si: the seat's multi-axis columns" 0 "av_driver" \
  "$H" sweep full_car_ride --road "$TRAIN" --speeds 20 --input tandem --window passage --units si -j 1
grep -q "vdv_total_driver" "$T/out" && grep -q "comfort_driver" "$T/out" && grep -q "eu_action_crossings_driver" "$T/out" &&
  grep -q "seat_driver" "$T/out" && ok "... vdv_total, comfort, the Directive's crossings and SEAT" ||
  nok "... vdv_total, comfort, the Directive's crossings and SEAT" "$T/out"
"$H" sweep full_car_8dof --road "$TRAIN" --speeds 20 --window passage --units si -j 1 > "$T/8dof.csv" 2>/dev/null
if grep -q "av_driver" "$T/8dof.csv"; then nok "a model without the seat's x or y has no seat columns" "$T/8dof.csv"
else ok "a model without the seat's x or y has no seat columns"; fi
expect "help sweep lists --tyre and --cam" 0 "--cam NAME=VALUE" "$H" help sweep

# a road varying across the lane: each input reads its own band, the
# effective slope beside its height (a cushion under the left wheels only)
CUSHION='cushion{n=1, height=0.075, width=1.0, length=3.7, offset=0.6}'
"$H" profile --model full_car_ride --road "$CUSHION" --input tandem --speed 20 --tire-radius 0.31 --window 1 --rate 200 \
  --tire-width 0.2 > "$T/cushion.csv" 2> "$T/err"
if awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { if ($c["slope_y_FR"] != 0 || $c["y_FR_m"] != 0) bad = 1
    if ($c["slope_y_FL"] > fl) fl = $c["slope_y_FL"]; if ($c["y_FL_m"] > hl) hl = $c["y_FL_m"] }
  END { exit !(bad == 0 && fl > 0.12 && fl < 0.1251 && hl > 0.0749 && hl < 0.0751) }' "$T/cushion.csv"; then
  ok "a cushion: the tandem's height and slope per input (left 0.075 m and 1:8, right flat)"
else nok "a cushion: the tandem's height and slope per input (left 0.075 m and 1:8, right flat)" "$T/err"; fi
expect "the ride model over a cushion on the tandem" 0 "vdv_wk_driver" \
  "$H" sweep full_car_ride --road "$CUSHION" --speeds 20 --input tandem --tire-radius 0.31 --tire-width 0.2 --window passage --units si -j 1
