#!/usr/bin/env bash
# Every cairn-* program's --help: it exits 0, its usage names cairn-<name>, and every flag it
# lists is one the program parses (given with a value of its type, it is not refused as
# unknown, while a made-up flag is). Benchmarks (cairn-bench-*) belong to bench/.
set -u
bin=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
: >"$dir/empty"
# No bus: a program that got past its flags and config stops at once instead of running on,
# and nothing reaches another test's bus.
export LCM_DEFAULT_URL="cairn-no-such-provider://"
failures=0
checked=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }

# help_items FILE: one line per item of a CLI11 help text: "opt NAME TYPE REQUIRED?",
# "pos NAME TYPE REQUIRED?" or "sub NAME".
help_items() {
  awk '
    /^Positionals:/ { section = "pos"; next }
    /^Options:/ { section = "opt"; next }
    /^Subcommands:/ { section = "sub"; next }
    /^[^ ]/ { section = "" }
    section != "" && /^  [^ ]/ {
      name = $1; type = ""; required = ""
      if (section == "opt") { n = split(name, names, ","); name = names[n]; sub(/\{.*\}$/, "", name) }
      # The type follows the name after one space; the description comes after two or more.
      rest = substr($0, 3 + length($1))
      if (section != "sub" && rest ~ /^ [^ ]/) { split(rest, words, " "); if (words[1] != "REQUIRED") type = words[1] }
      if ($0 ~ / REQUIRED( |$)/) required = "required"
      print section, name, (type == "" ? "-" : type), required
    }' "$1"
}

value_of() {  # a value of a CLI11 type
  case "$1" in
    -) ;;
    *:{*) local words=${1#*:\{}; echo "${words%%[,\}]*}" ;;
    *FILE*) echo "$dir/empty" ;;
    *DIR*) echo "$dir" ;;
    *INT* | *UINT* | *FLOAT* | *NUMBER*) echo 1 ;;
    *) echo "$dir/value" ;;
  esac
}

# required_args FILE: the required positionals and options of a help text, with values.
required_args() {
  local kind name type required
  help_items "$1" | while read -r kind name type required; do
    [ "$required" = required ] || continue
    if [ "$kind" = pos ]; then value_of "$type"; else echo "$name"; value_of "$type"; fi
  done
}

refused() {  # refused ARGS...: true when the parser rejects an argument as unknown
  timeout 20 "$@" >"$dir/out" 2>&1
  [ $? -eq 124 ] && { fail "$*: did not stop within 20 s"; return 1; }
  grep -qE "not expected|Could not find" "$dir/out"
}

# check_flags PROGRAM HELP_FILE BEFORE... -- AFTER...: each listed option of HELP_FILE,
# placed between BEFORE and AFTER, is parsed.
check_flags() {
  local program=$1 help=$2 kind name type
  shift 2
  local before=() after=() required=()
  while [ $# -gt 0 ] && [ "$1" != -- ]; do before+=("$1"); shift; done
  [ $# -gt 0 ] && shift
  after=("$@")
  mapfile -t required < <(required_args "$help")
  if ! refused "$program" "${before[@]}" "${required[@]}" --no-such-flag-at-all "${after[@]}"; then
    fail "$(basename "$program") ${before[*]}: a made-up flag is not refused, so listed flags cannot be checked: $(head -3 "$dir/out")"
    return
  fi
  while read -r kind name type _; do
    [ "$kind" = opt ] || continue
    case "$name" in --help | -h) continue ;; esac
    local value=()
    [ "$type" != - ] && value=("$(value_of "$type")")
    checked=$((checked + 1))
    if refused "$program" "${before[@]}" "${required[@]}" "$name" "${value[@]}" "${after[@]}"; then
      fail "$(basename "$program") ${before[*]}: lists $name but refuses it: $(head -3 "$dir/out")"
    fi
  done < <(help_items "$help")
}

for program in "$bin"/cairn-*; do
  name=$(basename "$program")
  case "$name" in cairn-bench-*) continue ;; esac
  # cairn-spy-text is what `cairn-spy list|echo|hz` runs, and says so.
  usage_name=$name
  [ "$name" = cairn-spy-text ] && usage_name=cairn-spy
  help="$dir/$name.help"
  "$program" --help >"$help" 2>&1
  rc=$?
  [ $rc -eq 0 ] || fail "$name --help: exit $rc"
  if ! grep -q "^Options:" "$help"; then
    # A launcher script with a usage text of its own.
    grep -qE "^ *$usage_name( |:)" "$help" || fail "$name --help does not name $usage_name: $(head -2 "$help")"
    echo "ok   $name (usage text)"
    continue
  fi
  grep -qE "^Usage: $usage_name( |$)" "$help" || fail "$name --help: usage does not name $usage_name: $(grep Usage "$help")"
  mapfile -t subcommands < <(help_items "$help" | awk '$1 == "sub" { print $2 }')
  if [ ${#subcommands[@]} -eq 0 ]; then
    check_flags "$program" "$help" --
  else
    first="$dir/$name.${subcommands[0]}.help"
    "$program" "${subcommands[0]}" --help >"$first" 2>&1
    mapfile -t first_required < <(required_args "$first")
    check_flags "$program" "$help" -- "${subcommands[0]}" "${first_required[@]}"
    for sub in "${subcommands[@]}"; do
      "$program" "$sub" --help >"$dir/$name.$sub.help" 2>&1 || fail "$name $sub --help: exit $?"
      check_flags "$program" "$dir/$name.$sub.help" "$sub" --
    done
  fi
  echo "ok   $name"
done

echo "help: $checked listed flags checked, $failures failures"
[ "$failures" -eq 0 ]
