# tests/lib.sh: helpers of the shell tests (sourced; the test sets T, a
# scratch directory).  Each check prints one TAP-like line for tests/run.sh.
n=${n:-0}

# ok NAME / nok NAME [LOG]: a passed / failed check (nok shows LOG's head)
ok() { n=$((n + 1)); echo "ok $n - $1"; }
nok() { n=$((n + 1)); echo "not ok $n - $1"; [ -f "${2:-/dev/null}" ] && sed 's/^/#   /' "$2" | head -12; }

# expect NAME STATUS TEXT COMMAND...: the command exits with STATUS and
# TEXT appears in what it printed (stdout or stderr)
expect() {
  _name=$1; _want=$2; _text=$3; shift 3
  "$@" > "$T/out" 2> "$T/err"
  _rc=$?
  if [ "$_rc" -eq "$_want" ] && grep -qF -- "$_text" "$T/out" "$T/err"; then ok "$_name"
  else echo "# exit $_rc, expected $_want"; nok "$_name" "$T/err"; fi
}

# chrome_dom FILE.html OUT [BUDGET_MS]: the page's DOM after its scripts ran,
# in headless Chromium (Debian's chromium); returns 1 when it is missing
chrome_dom() {
  _chrome=$(command -v chromium || command -v chromium-browser || true)
  [ -n "$_chrome" ] || return 1
  "$_chrome" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking \
    --disable-component-update --disable-sync --user-data-dir="$T/chrome" --virtual-time-budget="${3:-10000}" \
    --dump-dom "file://$(cd "$(dirname "$1")" && pwd)/$(basename "$1")" > "$2" 2>> "$T/chrome.err"
}

# wait_caught PID SIGNUM [SECONDS]: wait until process PID catches signal
# SIGNUM (its SigCgt mask in /proc has the bit), so that a test's signal
# comes once humpdyn's handler is in place, however slowly the machine
# started it; returns 1 if it never does
wait_caught() {
  _i=0
  while [ "$_i" -lt $((${3:-30} * 20)) ]; do
    _m=$(sed -n 's/^SigCgt:[[:space:]]*//p' "/proc/$1/status" 2>/dev/null)
    [ -n "$_m" ] || return 1
    _lo=${_m#????????}
    [ $(((0x$_lo >> ($2 - 1)) & 1)) -eq 1 ] && return 0
    sleep 0.05
    _i=$((_i + 1))
  done
  return 1
}
