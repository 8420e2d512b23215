#!/bin/sh
# tools/deps.sh build|test|thesis|fuzz|slurm: make sure the Debian packages humpdyn
# needs are installed.  As root it installs what is missing (apt-get update,
# apt-get install -y); otherwise it prints the exact apt-get line and exits 2.
# On systems without dpkg it checks nothing (install the equivalents).
set -u
BUILD="gcc make pkg-config liblua5.4-dev libgsl-dev libmatio-dev libopenblas-serial-dev"
TEST="$BUILD python3 python3-sympy python3-scipy octave gnuplot-nox chromium libxml2-utils groff-base man-db"
THESIS="$BUILD gnuplot-nox"
FUZZ="$BUILD clang libclang-rt-14-dev"
SLURM="$BUILD slurm-wlm munge"
case "${1:-build}" in
  build) want=$BUILD ;;
  test) want=$TEST ;;
  thesis) want=$THESIS ;;
  fuzz) want=$FUZZ ;;
  slurm) want=$SLURM ;;
  *) echo "usage: tools/deps.sh build|test|thesis|fuzz|slurm" >&2; exit 2 ;;
esac
command -v dpkg-query >/dev/null 2>&1 || exit 0
missing=""
for p in $want; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" -eq 0 ]; then
  echo "humpdyn: installing the missing Debian packages:$missing"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update && apt-get install -y --no-install-recommends $missing || exit 2
else
  echo "humpdyn needs these Debian packages:$missing"
  echo "  sudo apt-get install -y --no-install-recommends$missing"
  exit 2
fi
