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
python3 - "$tmp/slam_a.tum" "$tmp/slam_b.tum" <<'PY' || fail "the lidar trajectory is not the base trajectory moved by the mount"
import math, sys
rows = [[l.split() for l in open(p) if not l.startswith("#")] for p in sys.argv[1:]]
assert len(rows[0]) == len(rows[1]) > 0, "different pose counts"
for base, lidar in zip(*rows):
    b, l = [float(v) for v in base], [float(v) for v in lidar]
    yaw = 2 * math.atan2(b[6], b[7])
    assert b[0] == l[0] and b[3:] == l[3:], f"stamp or rotation differs at {b[0]}"
    assert abs(b[1] + 0.1 * math.cos(yaw) - l[1]) < 1e-9 and abs(b[2] + 0.1 * math.sin(yaw) - l[2]) < 1e-9, f"at {b[0]}"
PY
beats_odometry "$tmp/slam_a.tum" slam 1150 5
grep -q "loop closures" "$tmp/mapper_a.txt" || fail "no summary line"
echo "mapper offline: ok"
