#!/usr/bin/env bash
# bad_input_test.sh BIN_DIR: cairn-eval scores a small trajectory, and refuses (exit 1, the
# file and line on stderr) trajectories and relations with absurd values or a zero quaternion.
set -uo pipefail
bin=$1/cairn-eval
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

printf '1.0 0 0 0 0 0 0 1\n2.0 1 0 0 0 0 0 1\n3.0 2 0 0 0 0 0 1\n' >"$tmp/good.tum"
printf '1.0 2.0 1 0 0 0 0 0\n2.0 3.0 1.1 0 0 0 0 0\n' >"$tmp/good.relations"
"$bin" relations --trajectory "$tmp/good.tum" --relations "$tmp/good.relations" >"$tmp/out.txt" 2>"$tmp/err.txt" ||
  fail "a good trajectory was refused: $(cat "$tmp/err.txt")"
grep -q "relations used 2" "$tmp/out.txt" || fail "unexpected output: $(cat "$tmp/out.txt")"

# expect_refused NAME ARGS...: exit 1, the bad file's line named, no metric printed.
expect_refused() {
  local line=$1; shift
  if "$bin" "$@" >"$tmp/out.txt" 2>"$tmp/err.txt"; then fail "$* should be refused: $(cat "$tmp/out.txt")"; fi
  grep -q "$line" "$tmp/err.txt" || fail "$*: expected '$line' on stderr, got: $(cat "$tmp/err.txt")"
  ! grep -q "nan\|inf" "$tmp/out.txt" || fail "$*: printed a metric: $(cat "$tmp/out.txt")"
}
printf '1.0 0 0 0 0 0 0 1\n2.0 1e308 0 0 0 0 0 1\n3.0 2 0 0 0 0 0 1\n' >"$tmp/huge.tum"
expect_refused "huge.tum: line 2" relations --trajectory "$tmp/huge.tum" --relations "$tmp/good.relations"
printf '1.0 0 0 0 0 0 0 1\n2.0 1 0 0 0 0 0 0\n3.0 2 0 0 0 0 0 1\n' >"$tmp/zero_q.tum"
expect_refused "zero_q.tum: line 2" ate --trajectory "$tmp/good.tum" --ground-truth "$tmp/zero_q.tum"
printf '1.0 2.0 1 0 0 0 0 0\n2.0 3.0 1e308 0 0 0 0 0\n' >"$tmp/huge.relations"
expect_refused "huge.relations: line 2" relations --trajectory "$tmp/good.tum" --relations "$tmp/huge.relations"
echo PASS
