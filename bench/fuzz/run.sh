#!/usr/bin/env bash
# bench/fuzz/run.sh [SECONDS_PER_TARGET [TARGET...]]: the long fuzz run (issue 22). Every
# target of tests/fuzz for SECONDS_PER_TARGET (default 60, so 11 minutes for the 11 targets),
# fuzzing on past crashes (FUZZ_KEEP_GOING=1 of scripts/fuzz.sh), corpora kept in
# build-fuzz/fuzz/corpus/ from run to run. Writes the table, the exact command, the commit and
# the crash files to bench/fuzz/results/DATE.md (and the full output beside it) and fails
# when a target crashed: fix the reader, then copy its input from build-fuzz/fuzz/crashes/TARGET/
# to tests/fuzz/regressions/TARGET/. On the shared machine: /work/bin/heavy bench/fuzz/run.sh 60.
set -uo pipefail
cd "$(dirname "$0")/../.."
source bench/lib.sh
seconds=${1:-60}
stamp=$(date -u +%Y-%m-%dT%H%M)
out=bench/fuzz/results
mkdir -p "$out"
log=$out/$stamp.log
marker=$(mktemp)
commit="$(git rev-parse --short HEAD)$(git diff --quiet HEAD -- libs processes tests scripts || echo ' + uncommitted changes')"
FUZZ_KEEP_GOING=1 scripts/fuzz.sh "$@" 2>&1 | tee "$log"
rc=${PIPESTATUS[0]}
{
  echo "# Fuzz run $stamp UTC"
  echo
  echo "Command: \`/work/bin/heavy bench/fuzz/run.sh ${*:-60}\` (= \`FUZZ_KEEP_GOING=1 scripts/fuzz.sh ${*:-60}\`), commit $commit at the start,"
  echo "$(nproc) cores, $(clang++-14 --version | head -1). Corpus: files in build-fuzz/fuzz/corpus/TARGET after the run"
  echo "(seeds from slices of the data folder, CAIRN_DATA_DIR=$CAIRN_DATA_DIR, and the inputs found by earlier runs). Exit status $rc."
  echo
  echo '```'
  sed -n '/^target  *executions/,/^fuzz: .* in all$/p' "$log"
  echo '```'
  echo
  crashes=$(find build-fuzz/fuzz/crashes -type f -newer "$marker" 2>/dev/null | sort)
  if [[ -n $crashes ]]; then
    echo "Crash, leak, timeout and out-of-memory inputs of this run:"
    echo
    for f in $crashes; do echo "- \`$f\` ($(stat -c %s "$f") bytes)"; done
  else
    echo "No crash, timeout or out-of-memory input."
  fi
} >"$out/$stamp.md"
rm -f "$marker"
echo "fuzz: results in $out/$stamp.md"
exit "$rc"
