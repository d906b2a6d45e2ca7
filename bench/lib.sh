# bench/lib.sh: the data layer of the bench scripts, sourced (`source bench/lib.sh`).
#
#   CAIRN_DATA_DIR          the data folder (its README.md describes every recording);
#                           default below, the same as CMake's CAIRN_DATA_DIR
#   bench_need_data PATH... exits 77 (ctest's skip code) unless every PATH exists in it
#   bench_import BUILD PATH prints the LCM log of CAIRN_DATA_DIR/PATH imported by
#                           BUILD/bin/cairn-import, made once per build directory in
#                           BUILD/bench/data/ (PATH without its last extension, .lcmlog; the
#                           importer's report beside it, .import.txt) and made again when
#                           cairn-import is newer than it or BENCH_REIMPORT=1
# shellcheck shell=bash

# The data folder: CAIRN_DATA_DIR, else the shared one beside the repo (bench/../..).
CAIRN_DATA_DIR=${CAIRN_DATA_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)/shared/data}
export CAIRN_DATA_DIR

bench_need_data() {
  local path
  for path in "$@"; do
    if [[ ! -e $CAIRN_DATA_DIR/$path ]]; then
      echo "skip: $CAIRN_DATA_DIR/$path not found (CAIRN_DATA_DIR names the data folder)"
      exit 77
    fi
  done
}

bench_import() {
  local build=$1 path=$2
  local log=$build/bench/data/${path%.*}.lcmlog
  bench_need_data "$path" >&2
  if [[ ! -s $log || ${BENCH_REIMPORT:-0} == 1 || $build/bin/cairn-import -nt $log ]]; then
    mkdir -p "$(dirname "$log")"
    # Written beside and renamed: a bench killed halfway leaves no short log in the cache, and
    # two benches importing at once each rename a whole log.
    local partial=$log.$$.partial
    "$build/bin/cairn-import" "$CAIRN_DATA_DIR/$path" -o "$partial" > "$partial.txt" 2>&1 ||
      { cat "$partial.txt" >&2; rm -f "$partial" "$partial.txt"; return 1; }
    mv "$partial.txt" "${log%.lcmlog}.import.txt"
    mv "$partial" "$log"
  fi
  echo "$log"
}
