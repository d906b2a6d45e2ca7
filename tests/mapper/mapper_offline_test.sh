#!/usr/bin/env bash
# cairn-mapper offline over a simulated log whose wheel odometry has an undeclared 1%
# wheel radius error: the SLAM trajectory must stay close to ground truth while the raw
# odometry drifts, and two runs must write identical logs. The second writes the lidar's
# poses (--trajectory-frame lidar): they must be the first run's base poses moved by the
# configured mount (0.1 m ahead), pose for pose.
set -u
source "$(dirname "$0")/../support/offline_slam.sh" "$1" mapper

simulate configs/sim/wheel_radius.yaml 120
for run in a b; do
  frame=base; [ "$run" = b ] && frame=lidar
  "$bin/cairn-mapper" --config configs/mapper/sim.yaml --offline "$tmp/sim.lcmlog" -o "$tmp/map_$run.lcmlog" \
    --trajectory-out "$tmp/slam_$run.tum" --trajectory-frame "$frame" >"$tmp/mapper_$run.txt" 2>&1 ||
    { cat "$tmp/mapper_$run.txt"; fail "cairn-mapper"; }
done
same_files "$tmp/map_a.lcmlog" "$tmp/map_b.lcmlog" logs
moved_by_mount "$tmp/slam_a.tum" "$tmp/slam_b.tum" 0.1
beats_odometry "$tmp/slam_a.tum" slam 1150 5
grep -q "loop closures" "$tmp/mapper_a.txt" || fail "no summary line"
echo "mapper offline: ok"
