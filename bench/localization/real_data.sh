#!/usr/bin/env bash
# Localization on a real log with a map made by cairn-mapper from the log's first half:
# import the Kuemmerle benchmark bag, cut the first half, map it offline, export the map,
# localize over the whole log (AMCL and scan-to-map, starting at the mapper's first pose)
# and score POSE_LOCALIZED on the benchmark relations.
#
#   bench/localization/real_data.sh [fr079|mit-csail|intel] [BUILD_DIR]
#   REUSE_MAP=1 bench/localization/real_data.sh ...   keeps an earlier run's mapper output
#
# Exits 77 (skip) when ../shared/data is absent. Outputs land in BUILD_DIR/bench/localization/.
set -euo pipefail
cd "$(dirname "$0")/../.."
name=${1:-fr079}
build=${2:-${BUILD_DIR:-build}}
data=../shared/data
[[ -f "$data/slameval-rosbags/$name.sort.bag" ]] || { echo "skip: $data/slameval-rosbags/$name.sort.bag not found"; exit 77; }
bin=$build/bin
out=$build/bench/localization/$name
mkdir -p "$out"
map_config=configs/mapper/$name.yaml
loc_config=configs/localizer/$name.yaml
[[ -f "$loc_config" ]] || { echo "no $loc_config"; exit 2; }

if [[ "${REUSE_MAP:-0}" != 1 || ! -f "$out/mapper.tum" ]]; then
"$bin/cairn-import" "$data/slameval-rosbags/$name.sort.bag" -o "$out/full.lcmlog" > "$out/import.txt"
# The first half by log time (LCM log events: 28-byte big-endian header, channel, data).
python3 - "$out/full.lcmlog" "$out/half.lcmlog" <<'PY'
import struct, sys
src, dst = sys.argv[1], sys.argv[2]
data = open(src, "rb").read()
events, i = [], 0
while i + 28 <= len(data):
    sync, num, utime, clen, dlen = struct.unpack(">IqqII", data[i:i + 28])
    assert sync == 0xEDA1DA01, f"bad sync at {i}"
    events.append((i, i + 28 + clen + dlen, utime))
    i += 28 + clen + dlen
t_half = (events[0][2] + events[-1][2]) / 2
with open(dst, "wb") as f:
    for begin, end, utime in events:
        if utime > t_half:
            break
        f.write(data[begin:end])
print(f"first half: until utime {int(t_half)} of {events[0][2]}..{events[-1][2]}")
PY
start=$(date +%s)
"$bin/cairn-mapper" --config "$map_config" --offline "$out/half.lcmlog" -o "$out/mapper.lcmlog" \
  --trajectory-out "$out/mapper.tum" > "$out/mapper.txt" 2>&1
echo "mapper over the first half: $(( $(date +%s) - start )) s"
fi
map_yaml=$(sed -n 's/^  map_file: //p' "$loc_config")
"$bin/cairn-map-export" --log "$out/mapper.lcmlog" -o "$map_yaml"
# The localizer starts where the mapper started: its first pose is the map frame's.
read -r _ x y _ _ _ qz qw < <(grep -v '^#' "$out/mapper.tum" | head -1)
yaw=$(python3 -c "import math; print(2 * math.atan2($qz, $qw))")
for variant in "$name" "${name}_scan_to_map"; do
  cfg=configs/localizer/$variant.yaml
  [[ -f "$cfg" ]] || continue
  tmp_cfg=$out/$variant.yaml
  printf 'extends: %s\nprocess:\n  initial_pose_xyyaw: [%s, %s, %s]\n  initial_sigma_xyyaw: [0.1, 0.1, 0.05]\n' \
    "$PWD/$cfg" "$x" "$y" "$yaw" > "$tmp_cfg"
  start=$(date +%s.%N)
  "$bin/cairn-localizer" --config "$tmp_cfg" --offline "$out/full.lcmlog" -o "$out/$variant.lcmlog" > "$out/$variant.txt" 2>&1
  wall=$(python3 -c "import time; print(f'{time.time() - $start:.1f}')")
  "$bin/cairn-trajectory" "$out/$variant.lcmlog" --channel POSE_LOCALIZED -o "$out/$variant.tum" 2>/dev/null
  echo "== $variant ($wall s): $(grep -o 'localizer: [a-z_]* [a-z]*, .*' "$out/$variant.txt" | head -1)"
  "$bin/cairn-eval" relations --trajectory "$out/$variant.tum" --relations "$data/slameval-relations/$name.relations" \
    --lookup nearest --tolerance 0.001 | tee "$out/$variant.eval.txt"
done
"$bin/cairn-eval" relations --trajectory "$out/mapper.tum" --relations "$data/slameval-relations/$name.relations" \
  --lookup nearest --tolerance 0.001 > "$out/mapper.eval.txt" 2>&1 || true
echo "== mapper itself, first half only (relations in the second half are missing):"
cat "$out/mapper.eval.txt"
