#!/usr/bin/env bash
# The particle filter offline (cairn-bench-rbpf) over a simulated log whose wheel odometry
# has an undeclared 1% wheel radius error: the best particle's trajectory must stay close
# to ground truth while the raw odometry drifts, and two runs must write identical output.
set -u
bin=$1
tmp=$(mktemp -d /tmp/cairn_rbpf_test_XXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
rmse() { "$bin/cairn-eval" ate --trajectory "$1" --ground-truth "$tmp/gt.tum" | sed -n 's/.*ATE rmse \([0-9.]*\) m.*/\1/p'; }

"$bin/cairn-sim" --config configs/sim/wheel_radius.yaml --duration 60 -o "$tmp/sim.lcmlog" 2>/dev/null || fail "cairn-sim"
for run in a b; do
  "$bin/cairn-bench-rbpf" --config configs/mapper/rbpf_sim.yaml --offline "$tmp/sim.lcmlog" -o "$tmp/out_$run.lcmlog" \
    --particles 10 --trajectory-out "$tmp/rbpf_$run.tum" --stats-out "$tmp/stats_$run.json" >"$tmp/rbpf_$run.txt" 2>&1 ||
    { cat "$tmp/rbpf_$run.txt"; fail "cairn-bench-rbpf"; }
done
cmp -s "$tmp/out_a.lcmlog" "$tmp/out_b.lcmlog" || fail "two offline runs wrote different logs"
cmp -s "$tmp/rbpf_a.tum" "$tmp/rbpf_b.tum" || fail "two offline runs wrote different trajectories"
"$bin/cairn-trajectory" "$tmp/sim.lcmlog" --channel GROUND_TRUTH -o "$tmp/gt.tum" 2>/dev/null
"$bin/cairn-trajectory" "$tmp/sim.lcmlog" --channel ODOM_WHEEL --at LIDAR_SCAN -o "$tmp/odom.tum" 2>/dev/null
slam=$(rmse "$tmp/rbpf_a.tum")
odom=$(rmse "$tmp/odom.tum")
scans=$(grep -c . "$tmp/rbpf_a.tum")
echo "ATE rmse: rbpf $slam m, wheel odometry $odom m, $scans poses"
[ "$scans" -ge 560 ] || fail "expected a pose for every scan (about 599), got $scans"
awk -v s="$slam" -v o="$odom" 'BEGIN { exit !(s < 0.15 && o > 3 * s) }' || fail "RBPF is not well below odometry drift"
grep -q '"resamples"' "$tmp/stats_a.json" || fail "no statistics"
echo "rbpf offline: ok"
