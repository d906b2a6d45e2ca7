#!/usr/bin/env bash
# scripts/fuzz.sh [SECONDS_PER_TARGET [TARGET...]]: builds the libFuzzer targets of tests/fuzz
# (clang, ASan + UBSan) into build-fuzz/, makes seed corpora from small slices of
# the data folder (CAIRN_DATA_DIR, bench/lib.sh), runs each target for SECONDS_PER_TARGET
# (default 60) and prints a table of executions, coverage and crashes. FUZZ_KEEP_GOING=1 (the
# long runs of bench/fuzz/run.sh) fuzzes on past a crash (libFuzzer's -fork=1), so one run
# collects every crash of a target instead of its first. Found inputs stay in
# build-fuzz/fuzz/corpus/ for the next run; a crash, hang or unbounded allocation leaves its
# input in build-fuzz/fuzz/crashes/TARGET/ and makes the script fail: fix the reader and copy
# the input to tests/fuzz/regressions/TARGET/, which ctest replays in the normal build.
# FUZZ_SEED=N fixes libFuzzer's random seed (the README's test command uses 1), so that a run
# on a fresh clone mutates the same inputs in the same order and what it finds replays.
# Seeds from the tools need the normal build (BUILD_DIR, default build/: cairn-import,
# cairn-mapper); without it those seeds are left out.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift $(($# > 0 ? 1 : 0))
fuzz_build=${FUZZ_BUILD_DIR:-build-fuzz}
build=${BUILD_DIR:-build}
source bench/lib.sh
data=$CAIRN_DATA_DIR
all_targets=(bag carmen mines pose_graph tum relations map_server map_state options log_file lcm_message log_messages)
[[ $# -gt 0 ]] && targets=("$@") || targets=("${all_targets[@]}")

# --- build ------------------------------------------------------------------------------
start=$(date +%s)
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache); fi
flags="-O1 -g1 -fsanitize=fuzzer-no-link -Wno-unknown-warning-option"
cmake -S . -B "$fuzz_build" -G Ninja "${launcher[@]}" -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_BUILD_TYPE=None "-DCMAKE_C_FLAGS=$flags" "-DCMAKE_CXX_FLAGS=$flags" -DCAIRN_SANITIZE=ON -DCAIRN_FUZZ=ON >/dev/null
cmake --build "$fuzz_build" --target fuzzers -j "${JOBS:-$(nproc)}"
echo "fuzz: built in $(($(date +%s) - start)) s"

# --- seeds --------------------------------------------------------------------------------
work=$fuzz_build/fuzz
seeds=$work/seeds
rm -rf "$seeds" "$work/logs"
mkdir -p "$work/logs" "$work/tmp"
for t in "${all_targets[@]}"; do mkdir -p "$seeds/$t" "$work/corpus/$t" "$work/crashes/$t"; done
tool=$fuzz_build/bin/fuzz_seeds
"$tool" lcm-types "$seeds/lcm_message"
# Two files in one input: the first, a NUL byte, the second (map_server, options).
pair() { cat "$1"; printf '\0'; cat "$2"; }
python3 - "$seeds/map_server" <<'PY'
import sys
out = sys.argv[1]
def pgm(magic, w, h, maxval, pixels):
    header = f"{magic}\n# cairn fuzz seed\n{w} {h}\n{maxval}\n".encode()
    if magic == "P2":
        return header + " ".join(str(p) for p in pixels).encode() + b"\n"
    if maxval > 255:
        return header + b"".join(p.to_bytes(2, "big") for p in pixels)
    return header + bytes(pixels)
cells = [(0 if (x + y) % 7 == 0 else 254 if x % 3 else 205) for y in range(12) for x in range(16)]
yaml = b"image: map.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
for name, image in [("p5", pgm("P5", 16, 12, 255, cells)), ("p2", pgm("P2", 16, 12, 255, cells)),
                    ("p5_16bit", pgm("P5", 16, 12, 65535, [c * 257 for c in cells]))]:
    open(f"{out}/{name}", "wb").write(yaml + b"\0" + image)
PY
for f in configs/mapper.yaml configs/mapper/sim.yaml; do  # configs whose base does not extend another
  base=$(sed -n 's/^extends: *//p' "$f")
  if [[ -n $base ]]; then
    pair <(sed 's/^extends: .*/extends: base.yaml/' "$f") "$(dirname "$f")/$base" >"$seeds/options/$(basename "$f")"
  else
    cp "$f" "$seeds/options/"
  fi
done
if [[ -d $data ]]; then
  "$tool" bag "$data/slameval-rosbags/mit-csail.sort.bag" "$seeds/bag/csail_bz2.bag" 3 bz2
  "$tool" bag "$data/slameval-rosbags/fr079.sort.bag" "$seeds/bag/fr079_none.bag" 2 none
  "$tool" bag "$data/robot-localization-bags/test1.bag" "$seeds/bag/husky_bz2.bag" 3 bz2
  head -c 65536 "$data/slameval-rosbags/intel.sort.bag" >"$seeds/bag/intel_cut.bag"
  head -n 8 "$data/slameval-mit-csail/mit-csail.clf" >"$seeds/carmen/csail.clf"
  zcat "$data/radish-corrected-intel/intel-corrected.log.gz" | grep -v '^FLASER' | head -n 30 >"$seeds/carmen/intel_gfs.log" || true
  zcat "$data/radish-corrected-intel/intel-corrected.log.gz" | head -n 12 | gzip -c >"$seeds/carmen/intel_gfs.log.gz" || true
  head -n 2 "$data/breezyslam-mines/exp1.dat" >"$seeds/mines/exp1.dat"
  { printf '0'; head -n 40 "$data/pose-graphs-2d-sesync/intel.g2o"; } >"$seeds/pose_graph/intel.g2o"
  { printf '0'; grep -m 20 EDGE "$data/pose-graphs-2d-cplslam/victoriaPark.g2o"; } >"$seeds/pose_graph/victoria.g2o"
  { printf '1'; head -n 40 "$data/pose-graphs-2d-carlone/INTEL_P_toro.graph"; } >"$seeds/pose_graph/intel.graph"
  { printf '2'; head -n 40 "$data/isam-2d/victoriaPark.txt"; } >"$seeds/pose_graph/victoria.isam"
  awk '$1 == "VERTEX_SE2" && n++ < 30 { printf "%.6f %s %s 0 0 0 %.9f %.9f\n", 1000 + 0.1 * $2, $3, $4, sin($5 / 2), cos($5 / 2) }' \
    "$data/pose-graphs-2d-sesync/intel.g2o" >"$seeds/tum/intel.tum"
  for f in intel fr079 mit-csail; do head -n 20 "$data/slameval-relations/$f.relations" >"$seeds/relations/$f"; done
  # LCM logs (the log reader's seeds, and the bus's from their messages) from imported slices.
  if [[ -x $build/bin/cairn-import ]]; then
    tmp=$work/tmp
    "$build/bin/cairn-import" "$seeds/carmen/csail.clf" -o "$tmp/csail.lcmlog" >/dev/null 2>&1 || true
    "$build/bin/cairn-import" "$seeds/bag/husky_bz2.bag" -o "$tmp/husky.lcmlog" >/dev/null 2>&1 || true
    "$build/bin/cairn-import" "$seeds/mines/exp1.dat" -o "$tmp/mines.lcmlog" >/dev/null 2>&1 || true
    for log in "$tmp"/*.lcmlog; do
      [[ -s $log ]] || continue
      head -c 32768 "$log" >"$seeds/log_file/$(basename "$log")"
      "$tool" lcm-events "$log" "$seeds/lcm_message" 2
      "$tool" log-slice "$log" "$seeds/log_messages/$(basename "$log")" 3
    done
    # The mapper's state after the first seconds of MIT CSAIL, on 0.5 m cells to keep it small.
    head -n 33 "$data/slameval-mit-csail/mit-csail.clf" >"$tmp/csail30.clf"
    printf 'extends: %s\nlocal_slam: {submaps: {grid: {resolution_m: 0.5}}}\nprocess: {lidar_mount_xyyaw: [0.0, 0.0, 0.0]}\n' \
      "$PWD/configs/mapper/imported.yaml" \
      >"$tmp/coarse.yaml"
    if "$build/bin/cairn-import" "$tmp/csail30.clf" -o "$tmp/csail30.lcmlog" >/dev/null 2>&1; then
      "$build/bin/cairn-mapper" --config "$tmp/coarse.yaml" --offline "$tmp/csail30.lcmlog" -o "$tmp/csail30_out.lcmlog" \
        --save-state "$seeds/map_state/csail30.state" >"$tmp/mapper.txt" 2>&1 || echo "fuzz: no map state seed: $(tail -1 "$tmp/mapper.txt")"
      # Its MAP and pose channels, as cairn-map-export and cairn-trajectory read them from a log.
      if [[ -s $tmp/csail30_out.lcmlog ]]; then
        "$tool" log-slice "$tmp/csail30_out.lcmlog" "$seeds/log_messages/csail30_out.lcmlog" 2
      fi
    fi
  fi
else
  echo "fuzz: no ${data} folder: seeds only from the repository"
fi

# --- run --------------------------------------------------------------------------------
max_len() {
  case $1 in
    bag) echo 131072 ;; map_state) echo 1048576 ;; log_file | log_messages | options) echo 65536 ;;
    mines | lcm_message) echo 32768 ;; carmen) echo 16384 ;; *) echo 4096 ;;
  esac
}
keep_going=()
seed=()
if [[ -n ${FUZZ_SEED:-} ]]; then seed=(-seed="$FUZZ_SEED"); fi
if [[ ${FUZZ_KEEP_GOING:-0} == 1 ]]; then keep_going=(-fork=1 -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1); fi
failed=0
rows=()
# Crash reports with file:line (setup.sh installs llvm-14 for its symbolizer).
if [[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ]]; then export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer; fi
# The targets write each input to a file for the readers: on tmpfs where there is one.
if [[ -d /dev/shm ]]; then export TMPDIR=/dev/shm; fi
for t in "${targets[@]}"; do
  log=$work/logs/$t.txt
  before=$(find "$work/crashes/$t" -type f | wc -l)
  "$fuzz_build/bin/fuzz_$t" "${keep_going[@]}" "${seed[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=256 \
    -max_len="$(max_len "$t")" -print_final_stats=1 -artifact_prefix="$work/crashes/$t/" \
    "$work/corpus/$t" "$seeds/$t" tests/fuzz/regressions/$t >"$log" 2>&1 || true
  crashes=$(($(find "$work/crashes/$t" -type f | wc -l) - before))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  # -fork=1 prints no final stats: its last status line "#EXECS: cov: ..." has the count.
  [[ -n $execs ]] || execs=$(sed -n 's/^#\([0-9]*\): cov:.*/\1/p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  corpus=$(find "$work/corpus/$t" -type f | wc -l)
  rows+=("$(printf '%-12s %12s %8s %8s %8s %8s' "$t" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$corpus" "$crashes")")
  if ((crashes > 0)) || [[ -z $execs ]]; then
    failed=1
    echo "fuzz: $t FAILED (log $log):" >&2
    grep -m 5 -E 'ERROR|SUMMARY|Test unit written' "$log" >&2 || tail -5 "$log" >&2
  fi
done
printf '%-12s %12s %8s %8s %8s %8s\n' target executions cov ft corpus crashes
printf '%s\n' "${rows[@]}"
echo "fuzz: ${#targets[@]} targets, $seconds s each, $(($(date +%s) - start)) s in all"
exit $failed
