#!/usr/bin/env bash
# map_cli_test.sh BIN_DIR SOURCE_DIR: cairn-eval map on a small room rasterised by
# cairn-map-export: the world scores precision = recall = 1 against itself (from the PGM
# and from the sim config), a map placed 5 cells off drops them unless --T-gt-map puts it
# back, the metrics without ground truth run; bad files and options are refused (exit != 0,
# the reason on stderr, no metric on stdout).
set -uo pipefail
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# A 6 x 4 m room split by a wall with a doorway.
printf '0 0 6 0\n6 0 6 4\n6 4 0 4\n0 4 0 0\n3 0 3 1.5\n3 2.5 3 4\n' >"$tmp/room.world"
printf 'extends: %s/configs/sim.yaml\ninitial_pose_xyyaw: [1.0, 1.0, 0.0]\nworld: {segments_file: %s/room.world}\n' \
  "$src" "$tmp" >"$tmp/room_sim.yaml"
"$bin/cairn-map-export" --sim-config "$tmp/room_sim.yaml" -o "$tmp/truth.yaml" >/dev/null || fail "cairn-map-export"

# json_value FILE KEY.PATH: a number from cairn-eval's JSON.
json_value() { python3 -c 'import json,sys; v=json.load(open(sys.argv[1]))
for k in sys.argv[2].split("."): v=v[k]
print(v)' "$1" "$2"; }
expect() {  # expect FILE KEY OP VALUE
  local v; v=$(json_value "$1" "$2") || fail "no $2 in $(cat "$1")"
  python3 -c "import sys; sys.exit(0 if $v $3 $4 else 1)" || fail "$2 = $v, expected $3 $4"
}

"$bin/cairn-eval" map --map "$tmp/truth.yaml" --ground-truth "$tmp/truth.yaml" --json >"$tmp/self.json" ||
  fail "the truth against itself was refused"
expect "$tmp/self.json" occupancy.precision == 1.0
expect "$tmp/self.json" occupancy.recall == 1.0
expect "$tmp/self.json" slope_error.walls.max_deg '<' 0.01
expect "$tmp/self.json" walls.blurred_share == 0.0
expect "$tmp/self.json" walls.walls '>=' 5
# From the sim config: the world rasterised again; the map's frame is given (it is the world's).
"$bin/cairn-eval" map --map "$tmp/truth.yaml" --sim-config "$tmp/room_sim.yaml" --T-gt-map 0 0 0 --json >"$tmp/sim.json" ||
  fail "the sim config as ground truth was refused"
expect "$tmp/sim.json" occupancy.precision == 1.0
# By default the map's frame is the sim's initial pose (1, 1): the same map is 20 cells off.
"$bin/cairn-eval" map --map "$tmp/truth.yaml" --sim-config "$tmp/room_sim.yaml" --json >"$tmp/start.json" 2>"$tmp/err.txt" ||
  fail "the sim config with its start pose was refused"
expect "$tmp/start.json" occupancy.precision '<' 0.3
grep -q "one frame" "$tmp/err.txt" || fail "no warning about the frames: $(cat "$tmp/err.txt")"

# The map moved 5 cells (0.25 m) east in its YAML: off beyond 2 cells, back with --T-gt-map.
python3 - "$tmp/truth.yaml" "$tmp/moved.yaml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
x = float(re.search(r"origin: \[([^,]+),", text).group(1))
open(sys.argv[2], "w").write(re.sub(r"origin: \[[^,]+,", f"origin: [{x + 0.25},", text))
PY
"$bin/cairn-eval" map --map "$tmp/moved.yaml" --ground-truth "$tmp/truth.yaml" --json >"$tmp/moved.json" 2>/dev/null ||
  fail "the moved map was refused"
expect "$tmp/moved.json" occupancy.precision '<' 0.6
"$bin/cairn-eval" map --map "$tmp/moved.yaml" --ground-truth "$tmp/truth.yaml" --T-gt-map -0.25 0 0 --json >"$tmp/back.json" ||
  fail "the moved map with --T-gt-map was refused"
expect "$tmp/back.json" occupancy.precision == 1.0
# Without ground truth: the wall metrics, as text.
"$bin/cairn-eval" map --map "$tmp/truth.yaml" >"$tmp/walls.txt" || fail "the map alone was refused"
grep -q "straightness rms" "$tmp/walls.txt" || fail "no straightness: $(cat "$tmp/walls.txt")"

# expect_refused REASON ARGS...: exit != 0, REASON on stderr, no metric on stdout.
expect_refused() {
  local reason=$1; shift
  if "$bin/cairn-eval" map "$@" >"$tmp/out.txt" 2>"$tmp/err.txt"; then fail "$* should be refused: $(cat "$tmp/out.txt")"; fi
  grep -q -- "$reason" "$tmp/err.txt" || fail "$*: expected '$reason' on stderr, got: $(cat "$tmp/err.txt")"
  ! grep -qi "precision\|straightness" "$tmp/out.txt" || fail "$*: printed a metric: $(cat "$tmp/out.txt")"
}
expect_refused "does not exist" --map "$tmp/none.yaml"
sed 's/truth.pgm/none.pgm/' "$tmp/truth.yaml" >"$tmp/no_pgm.yaml"
expect_refused "none.pgm" --map "$tmp/no_pgm.yaml"
head -c 300 "$tmp/truth.pgm" >"$tmp/cut.pgm"
sed 's/truth.pgm/cut.pgm/' "$tmp/truth.yaml" >"$tmp/cut.yaml"
expect_refused "truncated" --map "$tmp/cut.yaml" --ground-truth "$tmp/truth.yaml"
expect_refused "truncated" --map "$tmp/truth.yaml" --ground-truth "$tmp/cut.yaml"
printf 'P2\n4 3\n255\n254 254 254 254\n254 254 254 254\n254 254 254 254\n' >"$tmp/free.pgm"
sed 's/truth.pgm/free.pgm/' "$tmp/truth.yaml" >"$tmp/free.yaml"
expect_refused "no occupied cells" --map "$tmp/free.yaml"
expect_refused "no occupied cells" --map "$tmp/truth.yaml" --ground-truth "$tmp/free.yaml"
expect_refused "tolerance_cells" --map "$tmp/truth.yaml" --tolerance-cells 0
expect_refused "max_blur_m" --map "$tmp/truth.yaml" --max-blur-m nan
expect_refused "T-gt-map" --map "$tmp/truth.yaml" --ground-truth "$tmp/truth.yaml" --T-gt-map 0 nan 0
expect_refused "needs --ground-truth" --map "$tmp/truth.yaml" --T-gt-map 0 0 0
expect_refused "excludes" --map "$tmp/truth.yaml" --ground-truth "$tmp/truth.yaml" --sim-config "$tmp/room_sim.yaml"
printf 'extends: %s/configs/sim.yaml\nworld: {segments_file: %s/room.world, bogus: 1}\n' "$src" "$tmp" >"$tmp/bad_sim.yaml"
expect_refused "bogus" --map "$tmp/truth.yaml" --sim-config "$tmp/bad_sim.yaml"
echo PASS
