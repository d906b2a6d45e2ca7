#!/usr/bin/env bash
# The README's test command: installs dependencies, builds, and runs every test.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/lcm-loopback.sh
scripts/build.sh
export LCM_DEFAULT_URL="udpm://239.255.76.67:7667?ttl=0"
(cd "${BUILD_DIR:-build}" && ctest --output-on-failure -j "${JOBS:-2}" "$@")
# A short run of every fuzz target (tests/fuzz, clang build included); FUZZ_SECONDS=0 skips it.
if [[ ${FUZZ_SECONDS:-5} != 0 ]]; then scripts/fuzz.sh "${FUZZ_SECONDS:-5}"; fi
