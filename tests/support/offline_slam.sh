# Sourced by the offline SLAM tests (tests/mapper, tests/particle_slam) with the bin folder
# and a name: a temporary folder, a simulated log with its ground truth and wheel odometry,
# and the checks they share. Run from the repository root.
bin=$1
tmp=$(mktemp -d "/tmp/cairn_${2}_test_XXXX")
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
rmse() { "$bin/cairn-eval" ate --trajectory "$1" --ground-truth "$tmp/gt.tum" | sed -n 's/.*ATE rmse \([0-9.]*\) m.*/\1/p'; }

# simulate PRESET SECONDS: $tmp/sim.lcmlog, its ground truth $tmp/gt.tum and the wheel
# odometry at the scan stamps $tmp/odom.tum.
simulate() {
  "$bin/cairn-sim" --config "$1" --duration "$2" -o "$tmp/sim.lcmlog" 2>/dev/null || fail "cairn-sim"
  "$bin/cairn-trajectory" "$tmp/sim.lcmlog" --channel GROUND_TRUTH -o "$tmp/gt.tum" 2>/dev/null || fail "ground truth"
  "$bin/cairn-trajectory" "$tmp/sim.lcmlog" --channel ODOM_WHEEL --at LIDAR_SCAN -o "$tmp/odom.tum" 2>/dev/null ||
    fail "wheel odometry"
}

# same_files A B WHAT: two offline runs must write identical files.
same_files() { cmp -s "$1" "$2" || fail "two offline runs wrote different $3"; }

# beats_odometry TUM NAME MIN_POSES RATIO: a pose for (nearly) every scan, ATE under 0.15 m
# and at least RATIO times below the wheel odometry's.
beats_odometry() {
  local slam odom poses
  slam=$(rmse "$1")
  odom=$(rmse "$tmp/odom.tum")
  poses=$(grep -c . "$1")
  echo "ATE rmse: $2 $slam m, wheel odometry $odom m, $poses poses"
  [ "$poses" -ge "$3" ] || fail "expected a pose for every scan, got $poses"
  awk -v s="$slam" -v o="$odom" -v r="$4" 'BEGIN { exit !(s < 0.15 && o > r * s) }' ||
    fail "$2 is not well below odometry drift"
}

# moved_by_mount BASE_TUM LIDAR_TUM MOUNT_X: the second run's --trajectory-frame lidar poses
# must be the first run's base poses moved MOUNT_X ahead (a mount without y or yaw), pose for pose.
moved_by_mount() {
  python3 - "$1" "$2" "$3" <<'PY' || fail "the lidar trajectory is not the base trajectory moved by the mount"
import math, sys
rows = [[l.split() for l in open(p) if not l.startswith("#")] for p in sys.argv[1:3]]
mount = float(sys.argv[3])
assert len(rows[0]) == len(rows[1]) > 0, "different pose counts"
for base, lidar in zip(*rows):
    b, l = [float(v) for v in base], [float(v) for v in lidar]
    yaw = 2 * math.atan2(b[6], b[7])
    assert b[0] == l[0] and b[3:] == l[3:], f"stamp or rotation differs at {b[0]}"
    assert abs(b[1] + mount * math.cos(yaw) - l[1]) < 1e-9 and abs(b[2] + mount * math.sin(yaw) - l[2]) < 1e-9, f"at {b[0]}"
PY
}
