#!/usr/bin/env bash
# cairn-mapper --save-state / --load-state on a simulated log:
#  1. map the first half, save the state; reloading it with no new scans writes the same
#     map and trajectory, byte for byte;
#  2. mapping the whole log from the half-way state continues (more nodes, every scan has a
#     pose) and stays close to ground truth;
#  3. a truncated or foreign state file stops the mapper with a non-zero exit naming the file.
set -u
bin=$1
tmp=$(mktemp -d /tmp/cairn_mapper_state_test_XXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
mapper() { "$bin/cairn-mapper" --config configs/mapper/sim.yaml "$@"; }
nodes() { sed -n 's/.*mapper: [0-9]* scans, \([0-9]*\) nodes.*/\1/p' "$1"; }

# The sim is deterministic: the 30 s log is the first half of the 60 s one.
"$bin/cairn-sim" --config configs/sim/wheel_radius.yaml --duration 30 -o "$tmp/half.lcmlog" 2>/dev/null || fail "cairn-sim"
"$bin/cairn-sim" --config configs/sim/wheel_radius.yaml --duration 60 -o "$tmp/full.lcmlog" 2>/dev/null || fail "cairn-sim"

mapper --offline "$tmp/half.lcmlog" -o "$tmp/a.lcmlog" --map-out "$tmp/a.yaml" --trajectory-out "$tmp/a.tum" \
  --save-state "$tmp/half.state" >"$tmp/a.txt" 2>&1 || { cat "$tmp/a.txt"; fail "mapping and saving"; }
grep -q "saved the state" "$tmp/a.txt" || { cat "$tmp/a.txt"; fail "no 'saved the state' line"; }
mapper --offline "$tmp/half.lcmlog" -o "$tmp/b.lcmlog" --map-out "$tmp/b.yaml" --trajectory-out "$tmp/b.tum" \
  --load-state "$tmp/half.state" >"$tmp/b.txt" 2>&1 || { cat "$tmp/b.txt"; fail "reloading"; }
grep -q "continuing from" "$tmp/b.txt" || { cat "$tmp/b.txt"; fail "no 'continuing from' line"; }
cmp -s "$tmp/a.pgm" "$tmp/b.pgm" || fail "the reloaded state wrote another map image"
cmp -s <(grep -v "^image:" "$tmp/a.yaml") <(grep -v "^image:" "$tmp/b.yaml") || fail "the reloaded state wrote another map origin or resolution"
cmp -s "$tmp/a.tum" "$tmp/b.tum" || fail "the reloaded state wrote another trajectory"
[ "$(nodes "$tmp/b.txt")" = "$(nodes "$tmp/a.txt")" ] || fail "node counts differ after reloading"

mapper --offline "$tmp/full.lcmlog" -o "$tmp/c.lcmlog" --trajectory-out "$tmp/c.tum" --load-state "$tmp/half.state" \
  >"$tmp/c.txt" 2>&1 || { cat "$tmp/c.txt"; fail "continuing"; }
half_nodes=$(nodes "$tmp/a.txt")
full_nodes=$(nodes "$tmp/c.txt")
"$bin/cairn-trajectory" "$tmp/full.lcmlog" --channel GROUND_TRUTH -o "$tmp/gt.tum" 2>/dev/null
ate=$("$bin/cairn-eval" ate --trajectory "$tmp/c.tum" --ground-truth "$tmp/gt.tum" | sed -n 's/.*ATE rmse \([0-9.]*\) m.*/\1/p')
poses=$(grep -c . "$tmp/c.tum")
echo "nodes: $half_nodes after the first half, $full_nodes continued; $poses poses, ATE rmse $ate m"
[ "$full_nodes" -gt $((half_nodes + 20)) ] || fail "continuing added too few nodes ($half_nodes -> $full_nodes)"
[ "$poses" -ge 570 ] || fail "expected a pose for every scan of the whole log (about 599), got $poses"
awk -v a="$ate" 'BEGIN { exit !(a != "" && a < 0.15) }' || fail "continued trajectory is far from ground truth"

head -c $(($(stat -c %s "$tmp/half.state") / 2)) "$tmp/half.state" >"$tmp/cut.state"
mapper --offline "$tmp/half.lcmlog" -o "$tmp/d.lcmlog" --load-state "$tmp/cut.state" >"$tmp/d.txt" 2>&1 &&
  fail "a truncated state loaded"
grep -q "cut.state: not a readable map state" "$tmp/d.txt" || { cat "$tmp/d.txt"; fail "no clear error for a truncated state"; }
mapper --offline "$tmp/half.lcmlog" -o "$tmp/e.lcmlog" --load-state "$tmp/a.yaml" >"$tmp/e.txt" 2>&1 &&
  fail "a map YAML loaded as a state"
grep -q "a.yaml: not a cairn map state" "$tmp/e.txt" || { cat "$tmp/e.txt"; fail "no clear error for a foreign file"; }
echo "mapper state: ok"
