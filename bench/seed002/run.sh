#!/usr/bin/env bash
# Seed 002's experiment, like for like, in simulation (bench/seed002/sim.yaml: wheel slip,
# IMU noise, motion distortion). At each route speed the robot drives the same 45 m
# (along the south corridor, up the east one and through the wet floor), and three
# pipelines map the same log:
#   original  cairn-mapper on LIDAR_SCAN with wheel odometry, no de-skew
#   improved  cairn-fusion (adaptive UKF, wheels + gyro) -> ODOM_ESTIMATE as the mapper's
#             motion prior, and the mapper's de-skew of LIDAR_SCAN with it
#   filtered  improved, on cairn-feature-extractor's SCAN_FILTERED (de-skew, occlusion and
#             grazing-incidence filters) instead of LIDAR_SCAN
# Reported against the simulator's ground truth after SE(2) alignment: the maximum offset
# and the mean and rmse position error, per speed and seed. No parameter is chosen here:
# every config is the stack's default (configs/), chosen before this bench existed.
# Each row also says where the maximum offset is: its distance along the route (m) and its
# true position. PIPELINES (default "original improved filtered") picks the pipelines.
# Usage: bench/seed002/run.sh [BIN_DIR] [SEEDS...]   (from the repo root; default seeds 1 2)
set -eu
bin=${1:-build/bin}
shift || true
seeds=${*:-1 2}
here=bench/seed002
out=${OUT:-build/bench/seed002}
mkdir -p "$out"
tmp=$(mktemp -d /tmp/cairn_seed002_XXXX)
trap 'rm -rf "$tmp"' EXIT
distance_m=45
pipelines=${PIPELINES:-original improved filtered}
quiet() { "$@" >>"$tmp/log.txt" 2>&1 || { echo "failed: $*" >&2; tail -5 "$tmp/log.txt" >&2; exit 1; }; }
ate() {  # trajectory ground_truth -> "max mean rmse"
  "$bin/cairn-eval" ate --trajectory "$1" --ground-truth "$2" --json |
    python3 -c 'import json,sys; r=json.load(sys.stdin); t=r["translation_m"]; print(t["max"], t["mean"], r["rmse_m"])'
}
rows=()
printf '| speed (m/s) | seed | pipeline | max offset (m) | mean (m) | ATE rmse (m) | max at: route (m), x, y |\n|---|---|---|---|---|---|---|\n'
for seed in $seeds; do
  for speed in 0.1 0.2 0.3 0.4 0.5; do
    duration=$(python3 -c "print(round($distance_m / $speed, 1))")
    printf 'extends: %s/sim.yaml\nseed: %s\nroute: {speed_mps: %s}\n' "$PWD/$here" "$seed" "$speed" >"$tmp/sim.yaml"
    quiet "$bin/cairn-sim" --config "$tmp/sim.yaml" --duration "$duration" -o "$tmp/sim.lcmlog"
    quiet "$bin/cairn-trajectory" "$tmp/sim.lcmlog" --channel GROUND_TRUTH -o "$tmp/gt.tum"
    quiet "$bin/cairn-mapper" --config $here/mapper_original.yaml --offline "$tmp/sim.lcmlog" -o "$tmp/m.lcmlog" \
      --trajectory-out "$tmp/original.tum"
    quiet "$bin/cairn-fusion" --config configs/fusion/aukf.yaml --offline "$tmp/sim.lcmlog" --copy-input -o "$tmp/fused.lcmlog"
    improved_in="$tmp/fused.lcmlog"  # SCAN_FILTERED added to it only for the filtered pipeline
    if [[ " $pipelines " == *" filtered "* ]]; then
      quiet "$bin/cairn-feature-extractor" --config configs/feature_extractor.yaml --offline "$tmp/fused.lcmlog" --copy-input \
        -o "$tmp/improved_in.lcmlog"
      improved_in="$tmp/improved_in.lcmlog"
    fi
    for pipeline in improved filtered; do
      [[ " $pipelines " == *" $pipeline "* ]] || continue
      quiet "$bin/cairn-mapper" --config $here/mapper_$pipeline.yaml --offline "$improved_in" -o "$tmp/m.lcmlog" \
        --trajectory-out "$tmp/$pipeline.tum"
    done
    for pipeline in $pipelines; do
      read -r max mean rmse <<<"$(ate "$tmp/$pipeline.tum" "$tmp/gt.tum")"
      read -r _ at_route at_x at_y _ <<<"$(python3 $here/offset_where.py "$tmp/$pipeline.tum" "$tmp/gt.tum")"
      printf '| %s | %s | %s | %.3f | %.3f | %.3f | %s, %s, %s |\n' "$speed" "$seed" "$pipeline" "$max" "$mean" "$rmse" \
        "$at_route" "$at_x" "$at_y"
      rows+=("{\"speed_mps\": $speed, \"seed\": $seed, \"pipeline\": \"$pipeline\", \"max_m\": $max, \"mean_m\": $mean, \"rmse_m\": $rmse, \"max_at_route_m\": $at_route, \"max_at_xy_m\": [$at_x, $at_y]}")
    done
  done
done
(IFS=,; echo "[${rows[*]}]") | python3 -m json.tool >"$out/seed002.json"
echo "json: $out/seed002.json"
