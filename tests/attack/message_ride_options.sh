# attack: bad values for issue 14's options and fields (--cam, --tyre,
# cases{cam =}, profile{tyre =}, a road that is no table with an
# enveloping input): each message names the option, or the study's line,
# never another option (--cam's values were reported as --set's) or
# humpdyn's own source
. tests/attack/lib.sh
R='circular{n=1, height=0.05, gap=0, tire_radius=0.3}'
i=0
for body in 'cases { model = "full_car_ride", speed = 20, road = 5, input = "tandem" }' \
            'cases { model = "full_car_ride", speed = 20, road = circular { n = 1, height = 0.05, gap = 0, tire_radius = 0.3 }, input = "tandem", cam = { c_e = "x" } }' \
            'cases { model = "full_car_ride", speed = 20, road = circular { n = 1, height = 0.05, gap = 0, tire_radius = 0.3 }, input = "tandem", tyre = 7 }' \
            'local p = profile { road = 5, input = "tandem" }' \
            'local p = profile { road = circular { n = 1, height = 0.05, gap = 0, tire_radius = 0.3 }, input = "tandem", cam = { cams = 0 } }'; do
  i=$((i + 1))
  printf '%s\n' "$body" > "$W/study/s$i.lua"
done
before
hd simulate full_car_ride --road "$R" --input tandem --cam c_e=abc --speed 20
exit_is 2 "--cam c_e=abc"
says "^humpdyn: --cam c_e: 'abc' is not a finite number" "names --cam, not --set"
clean "--cam c_e=abc"
hd simulate full_car_ride --road "$R" --input tandem --cam c_e --speed 20
exit_is 2 "--cam c_e"
says "^humpdyn: --cam: expected NAME=VALUE" "a malformed --cam names --cam"
hd simulate full_car_ride --road "$R" --input tandem --cam cams=1e12 --speed 20
exit_is 2 "--cam cams=1e12"
says "^humpdyn: --cam: tyre parameter cams" "a value out of range is bounded, named"
hd sweep full_car_ride --road "$R" --input rigid --tyre x.tir --speeds 20
exit_is 2 "--tyre without an enveloping input"
clean "--tyre"
for i in 1 2 3 4 5; do
  hd run "study/s$i.lua" --out out
  exit_is 2 "study field $i"
  says "s$i.lua:1: " "study field $i: the message names the study's line"
  clean "study field $i"
done
unchanged "ride options"
