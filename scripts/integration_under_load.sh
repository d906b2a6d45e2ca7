#!/usr/bin/env bash
# Runs the integration suite RUNS times (default 5), each beside HOGS busy loops (default:
# one per core) at the tests' own priority, the way a loaded CI machine runs them, and
# prints one line per run and the tests that failed in any run. Exit status 1 when any
# run failed. Usage: scripts/integration_under_load.sh [RUNS] [HOGS] [NAME_REGEX]   (BUILD_DIR=build)
# (NAME_REGEX: only the integration tests whose names match, e.g. browser)
set -uo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
hogs=${2:-$(nproc)}
only=()
[ -n "${3:-}" ] && only=(-R "$3")
build_dir=${BUILD_DIR:-build}
out="$build_dir/integration_under_load"
mkdir -p "$out"
failed_any=0
: >"$out/failures.txt"
for run in $(seq 1 "$runs"); do
  # The hogs in a process group of their own, so that one kill stops them all.
  setsid bash -c "for i in \$(seq $hogs); do while :; do :; done & done; wait" &
  hog=$!
  start=$(date +%s)
  (cd "$build_dir" && ctest -L integration "${only[@]}" --output-on-failure >"../$out/run_$run.log" 2>&1)
  rc=$?
  kill -- -"$hog" 2>/dev/null
  wait "$hog" 2>/dev/null
  summary=$(grep -E 'tests passed|tests failed' "$out/run_$run.log")
  echo "run $run: rc $rc, $(($(date +%s) - start)) s, $hogs busy loops beside it: $summary"
  if [ "$rc" -ne 0 ]; then
    failed_any=1
    sed -n '/The following tests FAILED/,$p' "$out/run_$run.log" | grep -E '^\s+[0-9]+ - ' | sed "s/^/run $run: /" >>"$out/failures.txt"
  fi
done
if [ "$failed_any" -ne 0 ]; then
  echo "failures:"
  cat "$out/failures.txt"
fi
exit "$failed_any"
