#!/usr/bin/env bash
# Mapper ATE on simulated logs with motion distortion on, with and without the
# de-skewing of cairn-feature-extractor:
#   raw       cairn-mapper on LIDAR_SCAN (configs/mapper/sim.yaml)
#   filtered  cairn-mapper on SCAN_FILTERED, every filter but no de-skew (no_deskew.yaml)
#   deskewed  cairn-mapper on SCAN_FILTERED, every filter and de-skewed with ODOM_WHEEL
#   deskew-only  cairn-mapper on SCAN_FILTERED, de-skewed, no occlusion/grazing filter
# plus raw on the same world without distortion (configs/sim/no_distortion.yaml) as the floor.
# Usage: bench/feature_extractor/run.sh [BIN_DIR] [DURATION_S]   (from the repo root)
set -eu
bin=${1:-build/bin}
duration=${2:-120}
here=bench/feature_extractor
tmp=$(mktemp -d /tmp/cairn_fe_bench_XXXX)
trap 'rm -rf "$tmp"' EXIT
ate() { "$bin/cairn-eval" ate --trajectory "$1" --ground-truth "$2" | sed -n 's/.*ATE rmse \([0-9.]*\) m, heading rmse \([0-9.]*\) deg.*/\1 \2/p'; }
mapper() { "$bin/cairn-mapper" --config "$1" --offline "$2" -o "$tmp/map.lcmlog" --trajectory-out "$3" >/dev/null 2>&1; }

printf '| sim preset | mapper input | ATE rmse (m) | heading rmse (deg) |\n|---|---|---|---|\n'
for preset in sim sim/wheel_radius; do
  log=$tmp/sim.lcmlog
  "$bin/cairn-sim" --config "configs/$preset.yaml" --duration "$duration" -o "$log" >/dev/null 2>&1
  "$bin/cairn-trajectory" "$log" --channel GROUND_TRUTH -o "$tmp/gt.tum" >/dev/null 2>&1
  mapper configs/mapper/sim.yaml "$log" "$tmp/raw.tum"
  "$bin/cairn-feature-extractor" --config $here/no_deskew.yaml --offline "$log" --copy-input -o "$tmp/fe_off.lcmlog" >/dev/null 2>&1
  mapper $here/mapper_scan_filtered.yaml "$tmp/fe_off.lcmlog" "$tmp/filtered.tum"
  "$bin/cairn-feature-extractor" --config configs/feature_extractor.yaml --offline "$log" --copy-input -o "$tmp/fe_on.lcmlog" >/dev/null 2>&1
  mapper $here/mapper_scan_filtered.yaml "$tmp/fe_on.lcmlog" "$tmp/deskewed.tum"
  "$bin/cairn-feature-extractor" --config $here/deskew_only.yaml --offline "$log" --copy-input -o "$tmp/fe_d.lcmlog" >/dev/null 2>&1
  mapper $here/mapper_scan_filtered.yaml "$tmp/fe_d.lcmlog" "$tmp/deskew-only.tum"
  for input in raw filtered deskewed deskew-only; do
    read -r t r <<<"$(ate "$tmp/$input.tum" "$tmp/gt.tum")"
    printf '| %s | %s | %s | %s |\n' "$preset" "$input" "$t" "$r"
  done
done
"$bin/cairn-sim" --config configs/sim/no_distortion.yaml --duration "$duration" -o "$tmp/nd.lcmlog" >/dev/null 2>&1
"$bin/cairn-trajectory" "$tmp/nd.lcmlog" --channel GROUND_TRUTH -o "$tmp/gt.tum" >/dev/null 2>&1
mapper configs/mapper/sim.yaml "$tmp/nd.lcmlog" "$tmp/nd.tum"
read -r t r <<<"$(ate "$tmp/nd.tum" "$tmp/gt.tum")"
printf '| sim/no_distortion | raw (no distortion) | %s | %s |\n' "$t" "$r"
