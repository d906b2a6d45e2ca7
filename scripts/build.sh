#!/usr/bin/env bash
# Configures and builds cairn into build/ (Release, Ninja). Extra arguments go to cmake,
# e.g. scripts/build.sh -DCAIRN_SANITIZE=ON with BUILD_DIR=build-asan.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
cmake -S . -B "$build_dir" -G Ninja "$@" >/dev/null
cmake --build "$build_dir" -j "${JOBS:-$(nproc)}"
