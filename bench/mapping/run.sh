#!/usr/bin/env bash
# Graph SLAM on the Kuemmerle et al. 2009 benchmark: import the intel, fr079 and mit-csail
# bags, map each offline with cairn-mapper (one config for all, configs/mapper/imported.yaml:
# the lidar mount comes from each log's TF_STATIC), score the trajectory at every scan against the relations, and
# print a table (ours vs Cartographer 2016 and GMapping) with wall time, peak memory and
# local SLAM latency. JSON goes to BUILD/bench/mapping.json.
#
#   bench/mapping/run.sh [BUILD_DIR] [DATASET ...]   (BUILD_DIR default: $BUILD_DIR or build)
#
# The bags are imported once per build directory (bench/lib.sh, BUILD_DIR/bench/data/).
# BENCH_REUSE=1 keeps a dataset's existing mapper run (its .time.txt, .mapper.txt and .tum)
# and only scores it, so the table of several datasets can be put together from runs made
# one at a time.
# Exits 77 (skip) when the data folder (CAIRN_DATA_DIR, bench/lib.sh) is absent.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-${BUILD_DIR:-build}}
shift || true
datasets=("$@")
[[ ${#datasets[@]} -gt 0 ]] || datasets=(mit-csail fr079 intel)
source bench/lib.sh
bench_need_data slameval-rosbags slameval-relations
bin=$build/bin
out=$build/bench/mapping
mkdir -p "$out"
for name in "${datasets[@]}"; do
  log=$(bench_import "$build" "slameval-rosbags/$name.sort.bag")
  if [[ "${BENCH_REUSE:-0}" == 1 && -s "$out/$name.time.txt" && -s "$out/$name.tum" && -s "$out/$name.mapper.txt" ]]; then
    echo "$name: reusing the mapper run in $out"
  else
    /usr/bin/time -v -o "$out/$name.time.txt" "$bin/cairn-mapper" --config configs/mapper/imported.yaml --offline "$log" \
      -o "$out/$name.out.lcmlog" --trajectory-out "$out/$name.tum" --trajectory-frame lidar --map-out "$out/$name.map.yaml" > "$out/$name.mapper.txt" 2>&1
  fi
  "$bin/cairn-eval" relations --trajectory "$out/$name.tum" --relations "$CAIRN_DATA_DIR/slameval-relations/$name.relations" \
    --lookup nearest --tolerance 0.001 --json > "$out/$name.eval.json"
done

python3 - "$out" "$build/bench/mapping.json" "${datasets[@]}" <<'PY'
import json, re, sys
out, json_path, names = sys.argv[1], sys.argv[2], sys.argv[3:]
# Published: Hess et al. 2016 (Cartographer) Table I; Kuemmerle et al. 2009 (GMapping, 50 particles).
cartographer = {"intel": (0.0229, 0.0239, 0.453), "fr079": (0.0452, 0.0354, 0.538), "mit-csail": (0.0319, 0.0363, 0.369)}
gmapping = {"intel": (0.070, 0.083), "fr079": (0.061, 0.044), "mit-csail": (0.049, 0.049)}
log_span_s = {"intel": 2691.3, "fr079": 1061.7, "mit-csail": 424.0}
rows = {}
print(f"{'dataset':10} {'relations':>9} {'cairn transl. (m)':>19} {'rot (deg)':>10} {'Cartographer':>22} {'GMapping':>15} "
      f"{'user CPU (s)':>12} {'wall (s)':>8} {'x real time':>11} {'peak MB':>8} {'local SLAM median/p99 (ms)':>27} {'loop closures':>13}")
for name in names:
    r = json.load(open(f"{out}/{name}.eval.json"))
    timing = open(f"{out}/{name}.time.txt").read()
    wall = re.search(r"Elapsed \(wall clock\) time.*: (?:(\d+):)?(\d+):([\d.]+)", timing)
    wall_s = (int(wall.group(1) or 0) * 3600 + int(wall.group(2)) * 60 + float(wall.group(3)))
    user_s = float(re.search(r"User time \(seconds\): ([\d.]+)", timing).group(1))
    peak_mb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", timing).group(1)) / 1024
    summary = open(f"{out}/{name}.mapper.txt").read()
    m = re.search(r"(\d+) loop closures; local SLAM per scan median ([\d.]+) ms, p99 ([\d.]+) ms", summary)
    closures, median_ms, p99_ms = int(m.group(1)), float(m.group(2)), float(m.group(3))
    t, rot = r["translation_m"], r["rotation_deg"]
    c, g = cartographer[name], gmapping[name]
    rows[name] = {"relations_used": r["used"], "relations_missing": r["missing"], "translation_m": t, "rotation_deg": rot,
                  "translation_sq_m2": r["translation_sq_m2"], "rotation_sq_deg2": r["rotation_sq_deg2"],
                  "user_cpu_s": user_s, "wall_s": wall_s, "real_time_factor": log_span_s[name] / wall_s, "peak_rss_mb": peak_mb,
                  "local_slam_median_ms": median_ms, "local_slam_p99_ms": p99_ms, "loop_closures": closures,
                  "cartographer_2016": {"translation_mean_m": c[0], "translation_std_m": c[1], "rotation_mean_deg": c[2]},
                  "gmapping_2009": {"translation_mean_m": g[0], "translation_std_m": g[1]}}
    print(f"{name:10} {r['used']:9d} {t['mean']:8.4f} ± {t['std']:7.4f} {rot['mean']:10.3f} "
          f"{c[0]:8.4f} ± {c[1]:.4f} / {c[2]:.3f} {g[0]:7.3f} ± {g[1]:.3f} {user_s:12.1f} {wall_s:8.1f} {log_span_s[name] / wall_s:11.1f} "
          f"{peak_mb:8.0f} {median_ms:13.2f} / {p99_ms:8.2f}   {closures:13d}")
json.dump({"method": "cairn-mapper offline at every /scan; relations by nearest stamp within 0.001 s; population std",
           "datasets": rows}, open(json_path, "w"), indent=2)
print(f"wrote {json_path}")
PY
