#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, and runs cairn on the bus until
# Ctrl-C. Extra arguments go to the stack's entry process.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/lcm-loopback.sh
scripts/build.sh
export LCM_DEFAULT_URL=${LCM_DEFAULT_URL:-"udpm://239.255.76.67:7667?ttl=0"}
exec build/bin/cairn-procman up configs/procman/sim.yaml "$@"
