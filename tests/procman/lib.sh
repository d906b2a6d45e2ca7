# Shared helpers for the procman shell tests.
fail() { echo "FAIL: $*"; [ -f "$tmp/sheriff.out" ] && { echo "--- sheriff output"; tail -30 "$tmp/sheriff.out"; }; exit 1; }

# wait_for SECONDS COMMAND...: re-runs COMMAND until it succeeds or the deadline passes.
wait_for() {
  local deadline=$(( $(date +%s%N) + $1 * 1000000000 )); shift
  until "$@"; do
    [ "$(date +%s%N)" -lt "$deadline" ] || return 1
    sleep 0.05
  done
}

count() { pgrep -f -- "$1" | wc -l; }
none_left() { [ "$(count "$1")" -eq 0 ]; }
exactly() { [ "$(count "$2")" -eq "$1" ]; }
