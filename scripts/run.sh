#!/usr/bin/env bash
# The README's main job: installs dependencies, builds, and runs cairn on the bus until
# Ctrl-C. Extra arguments go to the stack's entry process.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/lcm-loopback.sh
scripts/build.sh
export LCM_DEFAULT_URL=${LCM_DEFAULT_URL:-"udpm://239.255.76.67:7667?ttl=0"}
# The dashboard acts (goals, process buttons) only for pages that carry this token; it is
# shown here once and kept out of every log.
export CAIRN_DASHBOARD_TOKEN=${CAIRN_DASHBOARD_TOKEN:-$(od -An -N16 -tx1 /dev/urandom | tr -d ' \n')}
echo "run: open http://127.0.0.1:8080/?token=${CAIRN_DASHBOARD_TOKEN}"
exec build/bin/cairn-procman up configs/procman/sim.yaml "$@"
