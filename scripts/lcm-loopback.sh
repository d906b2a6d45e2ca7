#!/usr/bin/env bash
# LCM's UDP multicast needs a route; on a machine without one (containers, CI), send
# multicast over loopback so that all traffic stays on this machine.
set -euo pipefail
if ! ip route show table all 2>/dev/null | grep -qE "^(multicast )?224\.0\.0\.0/4"; then
  if [ "$(id -u)" -eq 0 ]; then
    ip route add 224.0.0.0/4 dev lo && echo "lcm-loopback: routed 224.0.0.0/4 to lo"
  else
    echo "lcm-loopback: no multicast route; run as root: ip route add 224.0.0.0/4 dev lo" >&2
  fi
fi
