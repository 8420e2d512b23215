# attack: a full disk while outputs are written: gnuplot's cut SVG or
# empty PNG, a CSV cut short; the study must fail and keep the previous
# files whole (root only: a 96 KiB tmpfs as --out)
. tests/attack/lib.sh
put study/s.lua <<LUA
local r = cases { model = "quarter_car", vary = { { "speed", range(2, 80, 2) } }, road = circular { n = 1, height = 0.1, gap = 0, tire_radius = 0.3 } }
csv("a.csv", r)
figure { file = "a.svg", png = true, width = 2400, height = 1600, series = { { rows = r, x = "speed_kmh", y = "vdv_body" } } }
LUA
mkdir -p "$W/out/disk"
if [ "$(id -u)" != 0 ] || ! mount -t tmpfs -o size=96k tmpfs "$W/out/disk" 2>/dev/null; then
  ok "skipped: mounting a small tmpfs needs root"
  exit 0
fi
trap 'umount "$W/out/disk" 2>/dev/null; chmod -R u+rwX "$W" 2>/dev/null; rm -rf "$W"' EXIT
printf 'old,csv\n' > "$W/out/disk/a.csv"
printf '<svg>old</svg>\n' > "$W/out/disk/a.svg"
before
hd run study/s.lua --out out/disk
[ "$rc" -ne 0 ]; check $? "a full disk fails the study (exit $rc)"
says "No space left on device|incomplete" "the message says why"
grep -q '^old,csv$' "$W/out/disk/a.csv" || [ "$(tail -c 1 "$W/out/disk/a.csv" | od -An -c | tr -d ' ')" = '\n' ]; check $? "the CSV is the old one or whole"
svg=$(cat "$W/out/disk/a.svg")
[ "$svg" = '<svg>old</svg>' ] || tail -c 10 "$W/out/disk/a.svg" | grep -q '</svg>'; check $? "the SVG is the old one or whole, never cut"
[ ! -e "$W/out/disk/a.png" ] || [ "$(tail -c 8 "$W/out/disk/a.png" | od -An -tx1 | tr -d ' ')" = 49454e44ae426082 ]; check $? "no empty or cut PNG"
unchanged "full disk"
clean "full disk"
