#!/usr/bin/env bash
# The particle filter offline (cairn-bench-rbpf) over a simulated log whose wheel odometry
# has an undeclared 1% wheel radius error: the best particle's trajectory must stay close
# to ground truth while the raw odometry drifts, and two runs must write identical output.
# The second writes the lidar's poses: the first run's moved by the 0.1 m mount.
set -u
source "$(dirname "$0")/../support/offline_slam.sh" "$1" rbpf

simulate configs/sim/wheel_radius.yaml 60
for run in a b; do
  frame=base; [ "$run" = b ] && frame=lidar
  "$bin/cairn-bench-rbpf" --config configs/mapper/rbpf_sim.yaml --offline "$tmp/sim.lcmlog" -o "$tmp/out_$run.lcmlog" \
    --particles 10 --trajectory-out "$tmp/rbpf_$run.tum" --trajectory-frame "$frame" --stats-out "$tmp/stats_$run.json" >"$tmp/rbpf_$run.txt" 2>&1 ||
    { cat "$tmp/rbpf_$run.txt"; fail "cairn-bench-rbpf"; }
done
same_files "$tmp/out_a.lcmlog" "$tmp/out_b.lcmlog" logs
moved_by_mount "$tmp/rbpf_a.tum" "$tmp/rbpf_b.tum" 0.1
beats_odometry "$tmp/rbpf_a.tum" rbpf 560 3
grep -q '"resamples"' "$tmp/stats_a.json" || fail "no statistics"
echo "rbpf offline: ok"
