#!/usr/bin/env bash
# Bad configuration, flags and logs: a one-line error naming the cause and position,
# exit code 2 for configuration, and no crash.
set -u
bin=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0

expect() {  # expect NAME EXIT_CODE PATTERN -- command...
  local name=$1 code=$2 pattern=$3; shift 4
  "$@" >"$dir/out" 2>&1
  local rc=$?
  if [ "$rc" -ne "$code" ] || ! grep -qE -- "$pattern" "$dir/out"; then
    echo "FAIL $name: exit $rc (want $code), output:"; cat "$dir/out"; failures=$((failures + 1))
  else
    echo "ok   $name: $(grep -E -- "$pattern" "$dir/out" | head -1)"
  fi
}

printf 'rate_hz: [10\nroom_radius_m: 5\n' >"$dir/malformed.yaml"
expect "malformed YAML" 2 "malformed.yaml:[0-9]+:[0-9]+: YAML syntax error" -- \
  "$bin/cairn-demo" --config "$dir/malformed.yaml"

printf 'rate_hz: 10\nroom_radius_m: 5\ndrive_radius_m: 2\nspeed_mps: 0.5\nnum_beams: 360\nnum_beam: 3\n' >"$dir/unknown.yaml"
expect "unknown key" 2 "unknown.yaml:6:1: num_beam: unknown key" -- "$bin/cairn-demo" --config "$dir/unknown.yaml"

printf 'rate_hz: fast\nroom_radius_m: 5\ndrive_radius_m: 2\nspeed_mps: 0.5\nnum_beams: 360\n' >"$dir/type.yaml"
expect "wrong type" 2 "type.yaml:1:10: rate_hz: expected a number, got 'fast'" -- "$bin/cairn-demo" --config "$dir/type.yaml"

printf 'rate_hz: 10\nroom_radius_m: 5\ndrive_radius_m: 9\nspeed_mps: 0.5\nnum_beams: 360\n' >"$dir/invalid.yaml"
expect "invalid combination" 2 "drive_radius_m must be inside room_radius_m" -- "$bin/cairn-demo" --config "$dir/invalid.yaml"

expect "missing --config" 2 "--config FILE is required" -- "$bin/cairn-demo"
expect "unknown flag" 2 "--bogus" -- "$bin/cairn-demo" --bogus

# A log of two 8-byte events on channel X, the second cut short.
event() { printf '\xed\xa1\xda\x01\0\0\0\0\0\0\0\0\0\0\0\0\0\x0f\x42\x40\0\0\0\x01\0\0\0\x08X12345678'; }
{ event; event; } | head -c 70 >"$dir/truncated.lcmlog"
printf 'rate_hz: 10\nroom_radius_m: 5\ndrive_radius_m: 2\nspeed_mps: 0.5\nnum_beams: 360\n' >"$dir/good.yaml"
expect "truncated log" 0 "truncated.lcmlog: byte 37: truncated event" -- \
  "$bin/cairn-demo" --config "$dir/good.yaml" --offline "$dir/truncated.lcmlog" -o "$dir/out.lcmlog"

echo "bad input: $failures failures"
[ "$failures" -eq 0 ]
