#!/usr/bin/env bash
# posegraph_test.sh small BIN_DIR        a hand-written graph, corrupt and unusable files
# posegraph_test.sh data BIN_DIR DATA    intel.g2o and CSAIL.g2o reach SE-Sync's published
#                                        optimum (data README section 6) within 0.1%
set -uo pipefail
mode=$1
bin=$2/cairn-posegraph
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
field() { awk -v k="$1:" '$1 == k { print $2 }' "$2"; }
# within REL FINAL OPTIMUM: |final - optimum| <= REL * optimum
within() { awk -v r="$1" -v f="$2" -v o="$3" 'BEGIN { d = f - o; if (d < 0) d = -d; exit !(d <= r * o) }'; }

if [[ $mode == small ]]; then
  # A square of four poses 1 m apart, measured exactly (optimum objective 0), with vertex
  # guesses off by up to 0.3 m and 0.2 rad.
  cat >"$tmp/square.g2o" <<'G2O'
VERTEX_SE2 0 0 0 0
VERTEX_SE2 1 1.2 0.1 1.7
VERTEX_SE2 2 0.8 1.3 3.0
VERTEX_SE2 3 -0.2 0.9 -1.5
EDGE_SE2 0 1 1 0 1.5707963267948966 100 0 0 100 0 1000
EDGE_SE2 1 2 1 0 1.5707963267948966 100 0 0 100 0 1000
EDGE_SE2 2 3 1 0 1.5707963267948966 100 0 0 100 0 1000
EDGE_SE2 3 0 1 0 1.5707963267948966 100 0 0 100 0 1000
EDGE_SE2 0 2 1 1 3.141592653589793 50 0 0 50 0 500
G2O
  for init in file odometry chordal; do
    "$bin" "$tmp/square.g2o" --init "$init" -o "$tmp/out-$init.g2o" >"$tmp/run.txt" 2>"$tmp/err.txt" ||
      fail "square --init $init exited $?: $(cat "$tmp/err.txt")"
    before=$(field sesync_objective_initial "$tmp/run.txt")
    after=$(field sesync_objective_final "$tmp/run.txt")
    [[ -n $before && -n $after ]] || fail "no objective printed: $(cat "$tmp/run.txt")"
    awk -v a="$after" 'BEGIN { exit !(a < 1e-12) }' || fail "--init $init: final objective $after, expected 0"
    [[ $init != file ]] || awk -v b="$before" 'BEGIN { exit !(b > 1) }' || fail "guess objective $before should be large"
    [[ $(grep -c '^VERTEX_SE2' "$tmp/out-$init.g2o") == 4 && $(grep -c '^EDGE_SE2' "$tmp/out-$init.g2o") == 5 ]] ||
      fail "--init $init: output graph lacks vertices or edges"
    # The written optimum read back is already optimal.
    "$bin" "$tmp/out-$init.g2o" >"$tmp/again.txt" 2>&1 || fail "cannot read back $tmp/out-$init.g2o"
    again=$(field sesync_objective_initial "$tmp/again.txt")
    awk -v a="$again" 'BEGIN { exit !(a < 1e-12) }' || fail "written graph has objective $again"
    # Vertex 2 ends at (1, 1, pi), x and y within 1e-6 (vertex 0 stays fixed at the origin).
    awk 'function abs(v) { return v < 0 ? -v : v }
         $1 == "VERTEX_SE2" && $2 == 2 { found = 1; ok = abs($3 - 1) + abs($4 - 1) < 1e-6 } END { exit !(found && ok) }' \
      "$tmp/out-$init.g2o" || fail "--init $init: vertex 2 not at (1, 1): $(grep 'VERTEX_SE2 2 ' "$tmp/out-$init.g2o")"
  done

  # expect_error FILE TEXT: non-zero exit and TEXT on stderr.
  expect_error() {
    if "$bin" "$1" >"$tmp/out.txt" 2>"$tmp/err.txt"; then fail "$1 should be refused"; fi
    grep -q "$2" "$tmp/err.txt" || fail "$1: expected '$2' on stderr, got: $(cat "$tmp/err.txt")"
  }
  { head -6 "$tmp/square.g2o"; echo "EDGE_SE2 2 3 1 0 nan 100 0 0 100 0 1000"; echo "EDGE_SE2 3 0 1 0"; } >"$tmp/corrupt.g2o"
  expect_error "$tmp/corrupt.g2o" "2 lines did not parse"
  grep -q "corrupt.g2o: line 7: bad EDGE_SE2 line" "$tmp/err.txt" || fail "the bad line is not named: $(cat "$tmp/err.txt")"
  head -c 3000 /dev/urandom | tr -d '\0' >"$tmp/binary.g2o"
  expect_error "$tmp/binary.g2o" "binary.g2o: no edges read"
  printf 'VERTEX_SE2 0 0 0 0\n' >"$tmp/vertices_only.g2o"
  expect_error "$tmp/vertices_only.g2o" "no edges read"
  printf 'EDGE_SE2 0 1 1 0 0 1 0 0 1 0 1\nEDGE_SE2 2 3 1 0 0 1 0 0 1 0 1\n' >"$tmp/split.g2o"
  expect_error "$tmp/split.g2o" "not connected"
  cp "$tmp/square.g2o" "$tmp/square.txt"
  expect_error "$tmp/square.txt" "unknown pose graph format"
  echo "PASS"
  exit 0
fi

data=${3:-}
graphs=$data/pose-graphs-2d-sesync
[[ -f $graphs/intel.g2o && -f $graphs/CSAIL.g2o ]] || { echo "SKIP: $graphs absent"; exit 77; }
# name optimum (SE-Sync IJRR 2019 Table 1, as in the data README, CAIRN_DATA_DIR/README.md)
for case in "intel 52.35" "CSAIL 31.70"; do
  read -r name optimum <<<"$case"
  for init in file chordal; do
    "$bin" "$graphs/$name.g2o" --init "$init" >"$tmp/run.txt" 2>"$tmp/err.txt" ||
      fail "$name --init $init exited $?: $(cat "$tmp/err.txt")"
    final=$(field sesync_objective_final "$tmp/run.txt")
    echo "$name --init $init: objective $final (published optimum $optimum)," \
      "$(field iterations "$tmp/run.txt") iterations, $(field total_time_s "$tmp/run.txt") s"
    # The published optimum has 4 significant digits: 0.1% is well above its rounding.
    within 0.001 "$final" "$optimum" || fail "$name --init $init: objective $final is not within 0.1% of $optimum"
  done
done
echo "PASS"
