#!/usr/bin/env bash
# cairn-mapper offline over a simulated log whose wheel odometry has an undeclared 1%
# wheel radius error: the SLAM trajectory must stay close to ground truth while the raw
# odometry drifts, and two runs must write identical logs.
set -u
bin=$1
tmp=$(mktemp -d /tmp/cairn_mapper_test_XXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
rmse() { "$bin/cairn-eval" ate --trajectory "$1" --ground-truth "$tmp/gt.tum" | sed -n 's/.*ATE rmse \([0-9.]*\) m.*/\1/p'; }

"$bin/cairn-sim" --config configs/sim/wheel_radius.yaml --duration 120 -o "$tmp/sim.lcmlog" 2>/dev/null || fail "cairn-sim"
for run in a b; do
  "$bin/cairn-mapper" --config configs/mapper/sim.yaml --offline "$tmp/sim.lcmlog" -o "$tmp/map_$run.lcmlog" \
    --trajectory-out "$tmp/slam_$run.tum" >"$tmp/mapper_$run.txt" 2>&1 || { cat "$tmp/mapper_$run.txt"; fail "cairn-mapper"; }
done
cmp -s "$tmp/map_a.lcmlog" "$tmp/map_b.lcmlog" || fail "two offline runs wrote different logs"
cmp -s "$tmp/slam_a.tum" "$tmp/slam_b.tum" || fail "two offline runs wrote different trajectories"
"$bin/cairn-trajectory" "$tmp/sim.lcmlog" --channel GROUND_TRUTH -o "$tmp/gt.tum" 2>/dev/null
"$bin/cairn-trajectory" "$tmp/sim.lcmlog" --channel ODOM_WHEEL --at LIDAR_SCAN -o "$tmp/odom.tum" 2>/dev/null
slam=$(rmse "$tmp/slam_a.tum")
odom=$(rmse "$tmp/odom.tum")
scans=$(grep -c . "$tmp/slam_a.tum")
echo "ATE rmse: slam $slam m, wheel odometry $odom m, $scans poses"
[ "$scans" -ge 1150 ] || fail "expected a pose for every scan (about 1199), got $scans"
awk -v s="$slam" -v o="$odom" 'BEGIN { exit !(s < 0.15 && o > 5 * s) }' || fail "SLAM is not well below odometry drift"
grep -q "loop closures" "$tmp/mapper_a.txt" || fail "no summary line"
echo "mapper offline: ok"
