#!/usr/bin/env bash
# The particle-filter parameter study on the Kuemmerle et al. 2009 benchmark: particles x
# minimum_score on intel, fr079 and mit-csail. Each cell runs cairn-bench-rbpf offline under
# /usr/bin/time -v (wall time, peak RSS), scores the best particle's trajectory with
# `cairn-eval relations`, and the table, JSON and an SVG plot are rebuilt from every cell
# run so far (cells already done are kept, so the grid can be filled over several runs).
#
#   bench/particle_slam/run.sh [--particles "30 50 70 90 120"] [--scores "0 25 50"]
#                              [--datasets "intel fr079 mit-csail"] [--seeds "1 2 3"] [--force] [BUILD_DIR]
#   bench/particle_slam/run.sh --report [BUILD_DIR]     (only rebuild table, JSON and plot)
#
# The defaults run the full grid. Output: BUILD/bench/particle_slam/{study.md,study.json,study.svg}
# and one folder per cell. --seeds (default 1) also runs rbpf.filter.seed 2, 3, ...: cells
# <name>-p<n>-s<score>-seed<k>, summarised per seed in the report (seed 1 is the study cell).
# The bags are imported once per build directory (bench/lib.sh). Exits 77 (skip) when the
# data folder (CAIRN_DATA_DIR) is absent.
set -euo pipefail
cd "$(dirname "$0")/../.."

particles="30 50 70 90 120"
scores="0 25 50"
datasets="intel fr079 mit-csail"
seeds="1"
force=0
report_only=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --particles) particles=$2; shift 2 ;;
    --scores) scores=$2; shift 2 ;;
    --datasets) datasets=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --force) force=1; shift ;;
    --report) report_only=1; shift ;;
    *) break ;;
  esac
done
build=${1:-${BUILD_DIR:-build}}
source bench/lib.sh
bench_need_data slameval-rosbags slameval-relations
bin=$build/bin
out=$build/bench/particle_slam
mkdir -p "$out"

if [[ $report_only == 0 ]]; then
  declare -A logs
  for name in $datasets; do logs[$name]=$(bench_import "$build" "slameval-rosbags/$name.sort.bag"); done
  # Cheapest cells first: every dataset at the first particle count before the next count.
  for n in $particles; do
    for s in $scores; do
      for name in $datasets; do
        for seed in $seeds; do
          cell=$out/cells/$name-p$n-s$s
          [[ $seed == 1 ]] || cell=$cell-seed$seed
          if [[ $force == 0 && -s $cell/eval.json ]]; then continue; fi
          mkdir -p "$cell"
          # The code the cell ran: the commit, and "+" when the particle filter's files differ from it.
          commit=$(git rev-parse --short HEAD)
          git diff --quiet HEAD -- libs/particle_slam bench/particle_slam/bench_rbpf.cpp configs/mapper || commit="$commit+"
          echo "$commit" > "$cell/commit.txt"
          echo "$(date -u +%H:%M:%S) $name particles=$n minimum_score=$s seed=$seed"
          /usr/bin/time -v "$bin/cairn-bench-rbpf" --config configs/mapper/rbpf.yaml \
            --offline "${logs[$name]}" -o "$cell/out.lcmlog" --particles "$n" --minimum-score "$s" --seed "$seed" \
            --trajectory-out "$cell/trajectory.tum" --trajectory-frame lidar --stats-out "$cell/stats.json" > "$cell/run.txt" 2> "$cell/time.txt"
          "$bin/cairn-eval" relations --trajectory "$cell/trajectory.tum" \
            --relations "$CAIRN_DATA_DIR/slameval-relations/$name.relations" --lookup nearest --tolerance 0.001 --json \
            > "$cell/eval.json"
          rm -f "$cell/out.lcmlog"
        done
      done
    done
  done
fi

python3 bench/particle_slam/report.py "$out"
