#!/usr/bin/env bash
# Graph SLAM at scale: the cost of mapping large logs with the one config for imported logs
# (configs/mapper/imported.yaml, the lidar mount from each log's TF_STATIC). Each dataset is
# imported once, mapped offline under /usr/bin/time -v, and the table gives wall time, user
# CPU, peak RSS, input and output log sizes, how often the map was rendered, the loop
# closures, and (where the log has relations) the relation error. JSON goes to
# BUILD/bench/mapping_scale.json.
#
#   bench/mapping_scale/run.sh [BUILD_DIR] [DATASET ...]   (BUILD_DIR default: $BUILD_DIR or build)
#
# DATASET: killian (MIT Killian Court, 17,480 scans), intel, hospital (the Freiburg hospital,
# fr-clinic); default killian intel. CONFIG=... maps with another config. BENCH_REUSE=1 keeps a
# dataset's existing run and only rebuilds the table. Run each dataset under /work/bin/heavy
# on the shared machine (one run per hold). Exits 77 (skip) when the data folder
# (CAIRN_DATA_DIR, bench/lib.sh) is absent. The bags are imported once per build directory.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-${BUILD_DIR:-build}}
shift || true
datasets=("$@")
[[ ${#datasets[@]} -gt 0 ]] || datasets=(killian intel)
config=${CONFIG:-configs/mapper/imported.yaml}
source bench/lib.sh
bench_need_data slameval-rosbags
bin=$build/bin
out=$build/bench/mapping_scale
mkdir -p "$out"

bag() {
  case "$1" in
    killian) echo "slameval-rosbags/mit-killian.clf2bag.bag" ;;
    intel) echo "slameval-rosbags/intel.sort.bag" ;;
    hospital) echo "slameval-rosbags/fr-clinic_robotlaser.sort.bag" ;;
    *) echo "unknown dataset $1 (killian, intel, hospital)" >&2; exit 2 ;;
  esac
}
relations() {
  case "$1" in
    intel) echo "$CAIRN_DATA_DIR/slameval-relations/intel.relations" ;;
    hospital) echo "$CAIRN_DATA_DIR/slameval-relations/fr-clinic.relations" ;;
  esac
}

for name in "${datasets[@]}"; do
  in=$(bench_import "$build" "$(bag "$name")")
  if [[ "${BENCH_REUSE:-0}" == 1 && -s "$out/$name.time.txt" && -s "$out/$name.mapper.txt" ]]; then
    echo "$name: reusing the mapper run in $out"
  else
    /usr/bin/time -v -o "$out/$name.time.txt" "$bin/cairn-mapper" --config "$config" --offline "$in" \
      -o "$out/$name.out.lcmlog" --trajectory-out "$out/$name.tum" --trajectory-frame lidar \
      --map-out "$out/$name.map.yaml" > "$out/$name.mapper.txt" 2>&1
  fi
  rel=$(relations "$name")
  rm -f "$out/$name.eval.json"
  if [[ -n $rel && -f $rel ]]; then
    "$bin/cairn-eval" relations --trajectory "$out/$name.tum" --relations "$rel" --lookup nearest --tolerance 0.001 \
      --json > "$out/$name.eval.json"
  fi
done

python3 - "$out" "$build/bench/mapping_scale.json" "$config" "${datasets[@]}" <<'PY'
import json, os, re, sys
out, json_path, config, names = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
rows = {}
print(f"{'dataset':9} {'scans':>6} {'log (s)':>8} {'wall (s)':>8} {'user (s)':>8} {'x real time':>11} {'peak MB':>8} "
      f"{'in MB':>6} {'out MB':>7} {'out/in':>6} {'renders':>7} {'loops':>6} {'relations (m)':>18}")
for name in names:
    timing = open(f"{out}/{name}.time.txt").read()
    wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", timing)
    wall_s = int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3))
    user_s = float(re.search(r"User time \(seconds\): ([\d.]+)", timing).group(1))
    peak_mb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", timing).group(1)) / 1024
    span_s = float(re.search(r"\(([\d.]+) s\)", open(f"{out}/{name}.import.txt").read()).group(1))
    summary = open(f"{out}/{name}.mapper.txt").read()
    m = re.search(r"(\d+) scans, (\d+) nodes, (\d+) submaps, (\d+) loop closures", summary)
    renders = int(re.search(r"map rendered (\d+) times", summary).group(1))
    in_mb = os.path.getsize(f"{out}/{name}.lcmlog") / 1e6
    out_mb = os.path.getsize(f"{out}/{name}.out.lcmlog") / 1e6
    row = {"scans": int(m.group(1)), "nodes": int(m.group(2)), "submaps": int(m.group(3)),
           "loop_closures": int(m.group(4)), "log_span_s": span_s, "wall_s": wall_s, "user_cpu_s": user_s,
           "real_time_factor": span_s / wall_s, "peak_rss_mb": peak_mb, "input_mb": in_mb, "output_mb": out_mb,
           "map_renders": renders}
    rel = ""
    if os.path.exists(f"{out}/{name}.eval.json"):
        r = json.load(open(f"{out}/{name}.eval.json"))
        row["relations"] = {"used": r["used"], "missing": r["missing"], "translation_m": r["translation_m"],
                            "rotation_deg": r["rotation_deg"]}
        rel = f"{r['translation_m']['mean']:.4f} ± {r['translation_m']['std']:.4f}"
    rows[name] = row
    print(f"{name:9} {row['scans']:6d} {span_s:8.1f} {wall_s:8.1f} {user_s:8.1f} {span_s / wall_s:11.1f} {peak_mb:8.0f} "
          f"{in_mb:6.1f} {out_mb:7.1f} {out_mb / in_mb:6.2f} {renders:7d} {row['loop_closures']:6d} {rel:>18}")
json.dump({"method": "cairn-mapper --offline under /usr/bin/time -v; relations by nearest stamp within 0.001 s",
           "config": config, "datasets": rows}, open(json_path, "w"), indent=2)
print(f"wrote {json_path}")
PY
