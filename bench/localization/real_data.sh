#!/usr/bin/env bash
# Localization on a real log with a map made by cairn-mapper from the log's first half:
# cut the imported Kuemmerle benchmark log at half its time span, map the first half
# offline (cairn-mapper --map-out: PGM+YAML), localize over the whole log (AMCL and
# scan-to-map, starting at the mapper's first pose, which is the map frame's origin) and
# score POSE_LOCALIZED on the benchmark relations with real_data_report.py: all relations,
# first half, second half (not mapped), second half where the robot is inside the map;
# coverage, lost episodes and CPU time per update (against a run that never initialises).
#
#   bench/localization/real_data.sh [fr079|mit-csail|intel] [BUILD_DIR]
#   REUSE_MAP=1 ...        keeps an earlier run's first-half map
#   FULL_LOG=path ...      the imported log (default: the bag imported once per build
#                          directory, bench/lib.sh)
#   REFERENCE=path.tum ... a whole-log trajectory for the in-map split (default: the graph
#                          mapper's, build/bench/mapping/NAME.tum, when it exists)
#   VARIANTS="a b" ...     localizer configs under configs/localizer/ (default NAME NAME_scan_to_map)
#   MAP_FORMAT=state ...   the localizer loads the mapper's saved state (--save-state, msgpack)
#                          instead of its PGM+YAML export; outputs in BUILD_DIR/bench/localization/NAME-state/
#
# Exits 77 (skip) when the data (CAIRN_DATA_DIR) is absent. Outputs land in BUILD_DIR/bench/localization/NAME/
# (NAME.json, NAME.md).
set -euo pipefail
cd "$(dirname "$0")/../.."
name=${1:-fr079}
build=${2:-${BUILD_DIR:-build}}
source bench/lib.sh
bench_need_data "slameval-relations/$name.relations"
relations=$CAIRN_DATA_DIR/slameval-relations/$name.relations
bin=$build/bin
format=${MAP_FORMAT:-pgm}
case $format in
  pgm) out=$build/bench/localization/$name; map_file=map.yaml ;;
  state) out=$build/bench/localization/$name-state; map_file=map.state ;;
  *) echo "MAP_FORMAT is pgm or state"; exit 2 ;;
esac
mkdir -p "$out"
variants=${VARIANTS:-"$name ${name}_scan_to_map"}
for variant in $variants; do
  [[ -f configs/localizer/$variant.yaml ]] || { echo "no configs/localizer/$variant.yaml"; exit 2; }
done

full=${FULL_LOG:-$(bench_import "$build" "slameval-rosbags/$name.sort.bag")}
echo "log: $full"

# The first half by log time.
t_half=$(python3 bench/tools/lcmlog.py first-half "$full" "$out/half.lcmlog")
echo "first half: log time up to $t_half s"

if [[ "${REUSE_MAP:-0}" != 1 || ! -f "$out/$map_file" || ! -f "$out/mapper.tum" ]]; then
  start=$(date +%s)
  state_args=()
  [[ $format == state ]] && state_args=(--save-state "$out/map.state")
  "$bin/cairn-mapper" --config configs/mapper/imported.yaml --offline "$out/half.lcmlog" -o "$out/mapper.lcmlog" \
    --trajectory-out "$out/mapper.tum" --map-out "$out/map.yaml" "${state_args[@]}" > "$out/mapper.txt" 2>&1
  echo "mapper over the first half: $(( $(date +%s) - start )) s wall"
fi

# The localizer starts where the mapper started: its first pose is the map frame's.
read -r x y yaw < <(python3 bench/tools/trajectory.py first-pose "$out/mapper.tum")
localize() {  # localize RUN CONFIG [extra process lines]
  local run=$1 cfg=$2 extra=${3:-}
  printf 'extends: %s\nprocess:\n  map_file: %s\n  initial_pose_xyyaw: [%s, %s, %s]\n  initial_sigma_xyyaw: [0.1, 0.1, 0.05]\n%s' \
    "$PWD/$cfg" "$PWD/$out/$map_file" "$x" "$y" "$yaw" "$extra" > "$out/$run.yaml"
  /usr/bin/time -f '%U %S %e' -o "$out/$run.time" \
    "$bin/cairn-localizer" --config "$out/$run.yaml" --offline "$full" -o "$out/$run.lcmlog" > "$out/$run.txt" 2>&1
  "$bin/cairn-trajectory" "$out/$run.lcmlog" --channel POSE_LOCALIZED -o "$out/$run.tum" > /dev/null 2>&1 || : > "$out/$run.tum"
  echo "== $run: $(grep -o 'localizer: [a-z_]* [a-z]*, .*' "$out/$run.txt" | head -1)"
}
# The same log through a localizer that never gets a pose: the cost of reading and decoding.
localize baseline "configs/localizer/$name.yaml" "  start: wait
"
for variant in $variants; do localize "$variant" "configs/localizer/$variant.yaml"; done

reference=${REFERENCE:-build/bench/mapping/$name.tum}
python3 bench/localization/real_data_report.py --name "$name" --dir "$out" --runs $variants \
  --baseline-time "$out/baseline.time" --relations "$relations" --t-half "$t_half" --map "$out/map.yaml" \
  --first-half-trajectory "$out/mapper.tum" --reference "$reference" --eval "$bin/cairn-eval" \
  --json "$out/$name.json" | tee "$out/$name.md"
"$bin/cairn-eval" relations --trajectory "$out/mapper.tum" --relations "$relations" \
  --lookup nearest --tolerance 0.001 > "$out/mapper.eval.txt" 2>&1 || true
echo "== cairn-mapper itself over the first half (relations in the second half are missing):"
cat "$out/mapper.eval.txt"
