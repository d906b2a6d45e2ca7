#!/usr/bin/env bash
# Raw-odometry baseline on the Kuemmerle et al. 2009 benchmark: import the intel, fr079
# and mit-csail bags (once per build directory, bench/lib.sh), take the nearest /odom at
# every /scan stamp (the method of the data README, CAIRN_DATA_DIR/README.md §6), score it
# against the relations, print a table and write JSON to BUILD/bench/baseline.json. The
# import speed is that of the import the cache holds (BENCH_REIMPORT=1 imports again).
#
#   bench/baseline/run.sh [--check] [BUILD_DIR]     (BUILD_DIR default: $BUILD_DIR or build)
#
# --check: exit 1 unless the numbers equal the README's raw-odometry column to its printed
# precision. Exits 77 (skip) when the data folder (CAIRN_DATA_DIR) is absent.
set -euo pipefail
cd "$(dirname "$0")/../.."

check=0
if [[ "${1:-}" == "--check" ]]; then check=1; shift; fi
build=${1:-${BUILD_DIR:-build}}
source bench/lib.sh
bench_need_data slameval-rosbags slameval-relations
bin=$build/bin
out=$build/bench/baseline
mkdir -p "$out"

for name in intel fr079 mit-csail; do
  log=$(bench_import "$build" "slameval-rosbags/$name.sort.bag")
  cp "${log%.lcmlog}.import.txt" "$out/$name.import.txt"
  "$bin/cairn-trajectory" "$log" --channel ODOM_WHEEL --at LIDAR_SCAN --lookup nearest --tolerance 1.0 \
    -o "$out/$name.odom.tum" 2> "$out/$name.trajectory.txt"
  "$bin/cairn-eval" relations --trajectory "$out/$name.odom.tum" --relations "$CAIRN_DATA_DIR/slameval-relations/$name.relations" \
    --lookup nearest --tolerance 0.001 --json > "$out/$name.eval.json"
done

python3 - "$out" "$build/bench/baseline.json" "$check" <<'PY'
import json, re, sys
out, json_path, check = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
# The data README §6, raw odometry (computed): mean ± std m, mean deg.
readme = {"intel": (7.376, 14.346, 39.3), "mit-csail": (1.681, 5.292, 5.1), "fr079": (6.507, 13.661, 30.4)}
rows, ok = {}, True
print(f"{'dataset':10} {'relations':>9} {'missing':>7} {'trans (m)':>18} {'rot (deg)':>16} {'max (m)':>8} "
      f"{'import MB/s':>11}  README")
for name in ("intel", "fr079", "mit-csail"):
    r = json.load(open(f"{out}/{name}.eval.json"))
    speed = float(re.search(r"([0-9.]+) MB/s", open(f"{out}/{name}.import.txt").read()).group(1))
    t, rot = r["translation_m"], r["rotation_deg"]
    got = (round(t["mean"], 3), round(t["std"], 3), round(rot["mean"], 1))
    match = got == readme[name] and r["missing"] == 0
    ok &= match
    rows[name] = {"relations_used": r["used"], "relations_missing": r["missing"], "translation_m": t,
                  "translation_sq_m2": r["translation_sq_m2"], "rotation_deg": rot,
                  "rotation_sq_deg2": r["rotation_sq_deg2"], "import_mb_per_s": speed,
                  "readme": dict(zip(("translation_mean_m", "translation_std_m", "rotation_mean_deg"), readme[name])),
                  "matches_readme": match}
    print(f"{name:10} {r['used']:9d} {r['missing']:7d} {t['mean']:8.3f} ± {t['std']:7.3f} {rot['mean']:7.1f} ± "
          f"{rot['std']:6.1f} {t['max']:8.2f} {speed:11.1f}  {readme[name][0]:.3f} ± {readme[name][1]:.3f} / "
          f"{readme[name][2]:.1f}° {'ok' if match else 'MISMATCH'}")
json.dump({"method": "nearest /odom (header stamp) at every /scan stamp; relations looked up by nearest stamp "
                     "within 0.001 s; population std", "datasets": rows}, open(json_path, "w"), indent=2)
print(f"wrote {json_path}")
sys.exit(0 if ok or not check else 1)
PY
