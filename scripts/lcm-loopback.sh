#!/usr/bin/env bash
# LCM's UDP multicast needs a route; on a machine without one (containers, CI), send
# multicast over loopback so that all traffic stays on this machine.
set -euo pipefail
# Read the table whole first: with pipefail, `ip ... | grep -q` fails when grep stops
# reading early and ip gets SIGPIPE.
routes=$(ip route show table all 2>/dev/null || true)
if ! grep -qE "^(multicast )?224\.0\.0\.0/4" <<<"$routes"; then
  if [ "$(id -u)" -eq 0 ]; then
    if out=$(ip route add 224.0.0.0/4 dev lo 2>&1); then
      echo "lcm-loopback: routed 224.0.0.0/4 to lo"
    elif [[ "$out" == *"File exists"* ]]; then
      echo "lcm-loopback: a route for 224.0.0.0/4 exists"
    else
      echo "lcm-loopback: ip route add 224.0.0.0/4 dev lo: $out" >&2
      exit 1
    fi
  else
    echo "lcm-loopback: no multicast route; run as root: ip route add 224.0.0.0/4 dev lo" >&2
  fi
fi
# procman asks for 8 MB UDP receive buffers (procman/control/lcm_url.h) so that a burst is not
# dropped by the kernel before a process reads it; the kernel caps them at rmem_max.
want=$((8 << 20))
have=$(cat /proc/sys/net/core/rmem_max 2>/dev/null || echo "$want")
if [ "$have" -lt "$want" ]; then
  if [ "$(id -u)" -eq 0 ] && echo "$want" >/proc/sys/net/core/rmem_max 2>/dev/null; then
    echo "lcm-loopback: net.core.rmem_max $have -> $want"
  else
    echo "lcm-loopback: net.core.rmem_max is $have; as root: sysctl -w net.core.rmem_max=$want" >&2
  fi
fi
