#!/usr/bin/env bash
# Seed 002's deviation at the goal against speed, with SLAM in the loop: the default
# deployment live (configs/procman/sim.yaml: the simulator in commanded mode with
# bench/seed002/sim.yaml's effects, fusion, the mapper on fusion's prior, the planner on the
# mapper's POSE_MAP), the planner's max speed set to each speed, six goals 2 m apart along
# the south corridor, their tolerances in turn the planner's default (0: 0.15 m), 0.05 m (one
# map cell) and 0.02 m (TOLERANCES). Arrival error: GROUND_TRUTH to the goal when the planner
# reports it reached. One deployment per seed and speed, in real time (0.5-2.5 min each,
# about 8 min a seed). Table on stdout, JSON in build/bench/seed002/arrival.json.
# Usage: bench/seed002/arrival.sh [BIN_DIR] [SEEDS...]   (from the repo root; default seeds 1 2)
set -eu
bin=${1:-build/bin}
shift || true
seeds=${*:-1 2}
here=bench/seed002
out=build/bench/seed002/arrival
tolerances=${TOLERANCES:-0 0.05 0.02}
speeds=${SPEEDS:-0.1 0.2 0.3 0.4 0.5}
goals="7,5 9,5 11,5 13,5 15,5 17,5"
mkdir -p "$out"
for seed in $seeds; do
  for speed in $speeds; do
    run="$out/seed${seed}_${speed}"
    mkdir -p "$run"
    printf 'extends: %s/%s/sim.yaml\nseed: %s\nroute: {waypoints_xy_m: []}\n' "$PWD" "$here" "$seed" >"$run/sim.yaml"
    printf 'extends: %s/configs/planner/mapping.yaml\nnavigator: {local_planner: {limits: {max_speed_mps: %s}}}\n' \
      "$PWD" "$speed" >"$run/planner.yaml"
    echo "seed $seed, $speed m/s:" >&2
    "$bin/cairn-bench-seed002-arrival" --sim-config "$run/sim.yaml" --planner-config "$run/planner.yaml" --goals $goals \
      --tolerances $tolerances --speed "$speed" --out "$run/deployment" >&2
    python3 - "$run/deployment/arrival.json" "$seed" "$speed" >"$run/arrival.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1])); r["seed"] = int(sys.argv[2]); r["speed_mps"] = float(sys.argv[3])
print(json.dumps(r))
PY
  done
done
python3 "$here/arrival_table.py" "$out" $seeds
