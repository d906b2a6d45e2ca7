#!/usr/bin/env bash
# bad_information_test.sh BIN_DIR: cairn-posegraph refuses (exit 1) a graph whose edge has
# an information matrix that is not positive definite, naming the file and line, before
# any solver runs.
set -uo pipefail
bin=$1/cairn-posegraph
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
square='VERTEX_SE2 0 0 0 0
VERTEX_SE2 1 1 0 1.57
VERTEX_SE2 2 1 1 3.14
EDGE_SE2 0 1 1 0 1.5707963267948966 100 0 0 100 0 1000
EDGE_SE2 1 2 1 0 1.5707963267948966 100 0 0 100 0 1000'
for info in "100 0 0 100 0 0" "-100 0 0 -100 0 -1000" "1 5 0 1 0 1"; do
  printf '%s\nEDGE_SE2 2 0 1.4 0 2.3 %s\n' "$square" "$info" >"$tmp/bad.g2o"
  if "$bin" "$tmp/bad.g2o" >"$tmp/out.txt" 2>"$tmp/err.txt"; then fail "information '$info' was accepted"; fi
  grep -q "bad.g2o: line 6: bad EDGE_SE2 line (information matrix is not positive definite" "$tmp/err.txt" ||
    fail "information '$info': the line is not named: $(cat "$tmp/err.txt")"
done
echo PASS
