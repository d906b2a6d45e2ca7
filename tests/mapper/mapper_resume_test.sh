#!/usr/bin/env bash
# Crash-safe mapping (issue 22, item 6), offline over a simulated log with the flags a
# restarted mapper runs with (--save-state X --load-state X --checkpoint-every S, S in log
# time offline):
#   1. X does not exist yet: a fresh start; killed with SIGKILL after a checkpoint;
#   2. the same command again resumes with at least the checkpoint's nodes; SIGTERM after
#      its next checkpoint saves the state on the way out (exit code 0);
#   3. the same command again resumes from that state, maps to the end of the log, and the
#      whole trajectory beats the drifting odometry;
#   4. a corrupt X is a clear error with exit code 2.
set -u
source "$(dirname "$0")/../support/offline_slam.sh" "$1" mapper_resume

# nodes WHAT FILE: the node count of the last "WHAT (N nodes" line of a mapper's output.
nodes() { sed -n "s|.*$1 (\([0-9]*\) nodes.*|\1|p" "$2" | tail -1; }
# wait_for_line PID PATTERN FILE: waits until FILE holds PATTERN (true) or PID ended (false).
wait_for_line() {
  until grep -qs "$2" "$3"; do
    kill -0 "$1" 2>/dev/null || return 1
    sleep 0.02
  done
}

pid=
trap '[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null; rm -rf "$tmp"' EXIT  # no mapper left behind on a failure

simulate configs/sim/wheel_radius.yaml 120
state=$tmp/map.state
# mapper RUN: the mapper itself (exec: a `(mapper a) &` has the mapper's pid in $!).
mapper() {
  exec "$bin/cairn-mapper" --config configs/mapper/sim.yaml --offline "$tmp/sim.lcmlog" -o "$tmp/out_$1.lcmlog" \
    --save-state "$state" --load-state "$state" --checkpoint-every 10 --trajectory-out "$tmp/slam_$1.tum"
}

(mapper a) >"$tmp/a.txt" 2>&1 &
pid=$!
wait_for_line "$pid" "saved a checkpoint" "$tmp/a.txt" || { cat "$tmp/a.txt"; fail "run a ended without a checkpoint"; }
kill -KILL "$pid"
wait "$pid" 2>/dev/null
pid=
grep -q "does not exist yet: mapping from scratch" "$tmp/a.txt" || fail "run a did not start fresh"
grep -q " scans, .* nodes, " "$tmp/a.txt" && fail "run a reached the end of the log before SIGKILL"
checkpoint=$(nodes "saved a checkpoint" "$tmp/a.txt")
[ -s "$state" ] || fail "no state after the checkpoint"
echo "run a: killed (SIGKILL) after a checkpoint of $checkpoint nodes"

(mapper b) >"$tmp/b.txt" 2>&1 &
pid=$!
wait_for_line "$pid" "continuing from $state" "$tmp/b.txt" || { cat "$tmp/b.txt"; fail "run b did not resume"; }
resumed=$(nodes "continuing from $state" "$tmp/b.txt")
[ "$resumed" -ge "$checkpoint" ] || fail "run b resumed with $resumed nodes, the checkpoint had $checkpoint"
# SIGTERM once a checkpoint holds nodes beyond the ones resumed with.
until [ "$(nodes "saved a checkpoint" "$tmp/b.txt")" -gt "$resumed" ] 2>/dev/null; do
  kill -0 "$pid" 2>/dev/null || { cat "$tmp/b.txt"; fail "run b ended without a checkpoint of new nodes"; }
  sleep 0.02
done
kill -TERM "$pid"
wait "$pid" || { rc=$?; cat "$tmp/b.txt"; fail "run b exited with $rc after SIGTERM"; }
pid=
saved=$(nodes "saved the state" "$tmp/b.txt")
[ -n "$saved" ] && [ "$saved" -gt "$resumed" ] || fail "SIGTERM did not save the state with the new nodes ($saved)"
echo "run b: resumed with $resumed nodes (>= $checkpoint), SIGTERM saved $saved nodes"

(mapper c) >"$tmp/c.txt" 2>&1 || { cat "$tmp/c.txt"; fail "run c"; }
resumed=$(nodes "continuing from $state" "$tmp/c.txt")
[ "$resumed" = "$saved" ] || fail "run c resumed with $resumed nodes, run b saved $saved"
final=$(sed -n 's/.* scans, \([0-9]*\) nodes, .*/\1/p' "$tmp/c.txt")
[ "$final" -gt "$resumed" ] || fail "run c added no nodes: run b had reached the end of the log before SIGTERM"
echo "run c: resumed with $resumed nodes, mapped to the end: $final nodes"
beats_odometry "$tmp/slam_c.tum" "resumed SLAM" 1150 5

printf 'CAIRN_MAP_STATE, but not really' >"$state"
(mapper d) >"$tmp/d.txt" 2>&1
rc=$?
[ "$rc" = 2 ] || { cat "$tmp/d.txt"; fail "a corrupt state gave exit code $rc, not 2"; }
grep -q -- "--load-state: $state" "$tmp/d.txt" || { cat "$tmp/d.txt"; fail "the error does not name the state"; }
echo "run d: a corrupt state is refused with exit code 2"
echo "mapper resume: ok"
