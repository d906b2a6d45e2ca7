#!/usr/bin/env bash
# Loop-closure precision in simulation (issue 5): cairn-sim -> cairn-feature-extractor
# (de-skewing only) -> cairn-mapper --constraints-out, every accepted loop closure checked
# against GROUND_TRUTH by bench/mapping_sim/closure_precision.py: at least 99% must be within
# 0.2 m and 2 deg, and there must be closures to check. The closures the mapper kept are
# within pose_graph.max_loop_closure_residual_m (0.5 m) of the optimised graph, the ones it
# dropped are counted in the file. The checker itself must see a closure moved by 0.3 m as wrong.
# With INPUT raw, cairn-mapper maps the raw LIDAR_SCAN (motion distortion on) and de-skews the
# sweeps itself (configs/mapper/sim.yaml, process.deskew): its summary must count them de-skewed.
#   loop_closure_precision_test.sh BIN_DIR [MAPPER_CONFIG] [DURATION_S] [INPUT: filtered|raw]
set -u
bin=$1
input=${4:-filtered}
case $input in
  filtered) default_config=bench/feature_extractor/mapper_scan_filtered.yaml ;;
  raw) default_config=configs/mapper/sim.yaml ;;
  *) echo "INPUT must be filtered or raw, not $input"; exit 2 ;;
esac
config=${2:-$default_config}
[ -n "$config" ] || config=$default_config
duration=${3:-120}
tmp=$(mktemp -d /tmp/cairn_closure_test_XXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
check() { python3 bench/mapping_sim/closure_precision.py "$@"; }
precision() { sed -n 's/.*anchor *precision \([0-9.]*\)% (\([0-9]*\)\/\([0-9]*\)).*/\1 \2 \3/p' "$1"; }

"$bin/cairn-sim" --config configs/sim.yaml --duration "$duration" -o "$tmp/sim.lcmlog" 2>/dev/null || fail "cairn-sim"
"$bin/cairn-trajectory" "$tmp/sim.lcmlog" --channel GROUND_TRUTH -o "$tmp/gt.tum" 2>/dev/null || fail "cairn-trajectory"
if [ "$input" = filtered ]; then
  "$bin/cairn-feature-extractor" --config bench/feature_extractor/deskew_only.yaml --offline "$tmp/sim.lcmlog" \
    --copy-input -o "$tmp/fe.lcmlog" >"$tmp/fe.txt" 2>&1 || { cat "$tmp/fe.txt"; fail "cairn-feature-extractor"; }
  mapper_input=$tmp/fe.lcmlog
else
  mapper_input=$tmp/sim.lcmlog
fi
"$bin/cairn-mapper" --config "$config" --offline "$mapper_input" -o "$tmp/map.lcmlog" --trajectory-out "$tmp/slam.tum" \
  --constraints-out "$tmp/constraints.txt" >"$tmp/mapper.txt" 2>&1 || { cat "$tmp/mapper.txt"; fail "cairn-mapper"; }
grep -q "loop closures) to" "$tmp/mapper.txt" || { cat "$tmp/mapper.txt"; fail "no 'wrote ... constraints' line"; }
if [ "$input" = raw ]; then
  # Every sweep of cairn-sim has beam timing and odometry around it: all but the last few de-skewed.
  read -r deskewed no_odometry untimed <<<"$(sed -n 's/.*de-skew: \([0-9]*\) sweeps de-skewed, \([0-9]*\) without odometry.*, \([0-9]*\) without beam timing.*/\1 \2 \3/p' "$tmp/mapper.txt")"
  [ -n "${untimed:-}" ] || { cat "$tmp/mapper.txt"; fail "no de-skew summary from cairn-mapper"; }
  [ "$untimed" -eq 0 ] || fail "$untimed raw sweeps without beam timing"
  [ "$deskewed" -gt 100 ] && [ "$no_odometry" -le 5 ] ||
    fail "cairn-mapper de-skewed $deskewed sweeps, $no_odometry without odometry"
  echo "cairn-mapper de-skewed $deskewed sweeps ($no_odometry without odometry)"
fi

dropped=$(sed -n 's/^#.* \([0-9]*\) dropped\.$/\1/p' "$tmp/constraints.txt")
[ -n "$dropped" ] || fail "no dropped loop closure count in the constraints file"
grep -q "$dropped loop closures dropped" "$tmp/mapper.txt" || fail "the mapper's summary does not say $dropped dropped"
max_residual=$(awk '$1 == "loop" && $9 > m { m = $9 } END { print m + 0 }' "$tmp/constraints.txt")
awk -v m="$max_residual" 'BEGIN { exit !(m <= 0.5) }' || fail "a kept loop closure has an optimised residual of $max_residual m (> 0.5)"
echo "loop closures dropped by the mapper: $dropped; largest residual kept: $max_residual m"

check "$tmp/constraints.txt" "$tmp/gt.tum" --list >"$tmp/check.txt" || { cat "$tmp/check.txt"; fail "checker"; }
cat "$tmp/check.txt"
read -r percent correct checked <<<"$(precision "$tmp/check.txt")"
[ -n "${checked:-}" ] || fail "no precision line"
[ "$checked" -ge 10 ] || fail "only $checked loop closures checked (expected at least 10)"
awk -v c="$correct" -v n="$checked" 'BEGIN { exit !(c >= 0.99 * n) }' ||
  fail "loop-closure precision $percent% ($correct/$checked) is below 99%"

# The checker can fail: the first loop closure moved by 0.3 m along x must count as wrong.
awk '!done && $1 == "loop" { $5 = $5 + 0.3; done = 1 } { print }' "$tmp/constraints.txt" >"$tmp/moved.txt"
check "$tmp/moved.txt" "$tmp/gt.tum" >"$tmp/moved_check.txt" || fail "checker on the moved closure"
read -r _ moved_correct _ <<<"$(precision "$tmp/moved_check.txt")"
[ "$moved_correct" -eq $((correct - 1)) ] || fail "a closure moved by 0.3 m was not counted wrong ($correct -> $moved_correct)"
echo "loop-closure precision: ok ($percent%, $checked closures)"
