#!/usr/bin/env bash
# The README's test command: installs dependencies, builds, and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
# Each phase's wall time, printed last so that the tail of a CI log shows where the time went.
phases=()
timed() {
  local name=$1 start rc=0
  shift
  start=$(date +%s)
  "$@" || rc=$?
  phases+=("$(printf '%-8s %5d s%s' "$name" $(($(date +%s) - start)) "$( ((rc == 0)) || echo "  (exit $rc)")")")
  return $rc
}
report() { printf 'test.sh: %s\n' "${phases[@]}"; }
trap report EXIT
timed setup scripts/setup.sh
scripts/lcm-loopback.sh
timed build scripts/build.sh
export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0"
timed ctest bash -c 'cd "${BUILD_DIR:-build}" && exec ctest --output-on-failure -j "${JOBS:-2}" "$@"' ctest "$@"
# A short run of every fuzz target (tests/fuzz, clang build included) from a fixed seed, so
# that a fresh clone fuzzes the same inputs every time; FUZZ_SECONDS=0 skips it.
if [[ ${FUZZ_SECONDS:-5} != 0 ]]; then export FUZZ_SEED=${FUZZ_SEED:-1}; timed fuzz scripts/fuzz.sh "${FUZZ_SECONDS:-5}"; fi
