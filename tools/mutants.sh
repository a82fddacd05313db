#!/usr/bin/env bash
# Mutation check of the loop's key lines: applies each mutant of tools/mutants.txt (one small change: a
# sign, an index, a normalisation), rebuilds, and requires the tests the entry names to fail. A mutant
# they let through is a hole in the tests: kill it with a new test, or replace it if it cannot change
# behaviour. Every file is restored byte for byte, even if the run is interrupted.
#
#   tools/mutants.sh [--build DIR] [--only ID]
#
# DIR (default build/release, configured with `cmake --preset release` if missing) is built first.
# Exit 0: every mutant killed; 1: some survived; 2: bad usage or list (text not found exactly once, a
# regex that names no test, a mutant that does not compile, or named tests that fail unmutated).
set -euo pipefail
cd "$(dirname "$0")/.."
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}

readonly list=tools/mutants.txt
readonly test_timeout_s=120  # per test (unless it sets its own TIMEOUT): a hang is a kill, not a stuck CI
build=build/release
only=

usage() {
  echo "usage: tools/mutants.sh [--build DIR] [--only ID]" >&2
  exit 2
}
while (($#)); do
  case $1 in
    --build) (($# >= 2)) || usage; build=$2; shift 2 ;;
    --only) (($# >= 2)) || usage; only=$2; shift 2 ;;
    *) usage ;;
  esac
done

# --- The list: blocks of `key: value` lines (id, file, from, to, tests, breaks), blank-line separated.
ids=() files=() froms=() tos=() regexes=() breaks=()
list_error() {
  echo "tools/mutants.sh: $list: $*" >&2
  exit 2
}
declare -A entry=()
close_entry() {
  ((${#entry[@]})) || return 0
  local key
  for key in id file from to tests breaks; do
    [[ -n ${entry[$key]:-} ]] || list_error "mutant '${entry[id]:-?}' has no '$key:' line"
  done
  ids+=("${entry[id]}") files+=("${entry[file]}") froms+=("${entry[from]}") tos+=("${entry[to]}")
  regexes+=("${entry[tests]}") breaks+=("${entry[breaks]}")
  entry=()
}
line_number=0
while IFS= read -r line || [[ -n $line ]]; do
  line_number=$((line_number + 1))
  [[ $line == \#* ]] && continue
  if [[ -z $line ]]; then
    close_entry
    continue
  fi
  [[ $line == *': '* ]] || list_error "line $line_number: expected 'key: value', got '$line'"
  key=${line%%: *}
  case $key in
    id | file | from | to | tests | breaks) ;;
    *) list_error "line $line_number: unknown key '$key'" ;;
  esac
  [[ -z ${entry[$key]:-} ]] || list_error "line $line_number: a second '$key:' in mutant '${entry[id]:-?}'"
  entry[$key]=${line#*: }
done <"$list"
close_entry

# Occurrences of $2 in file $1, exactly (not lines: text may repeat within a line).
occurrences() {
  /usr/bin/python3 -c 'import sys; print(open(sys.argv[1], encoding="utf-8").read().count(sys.argv[2]))' "$1" "$2"
}

selected=()
declare -A seen=()
for i in "${!ids[@]}"; do
  id=${ids[i]} file=${files[i]}
  [[ -z ${seen[$id]:-} ]] || list_error "mutant id '$id' appears twice"
  seen[$id]=1
  [[ -f $file ]] || list_error "mutant '$id': no file $file (the list is stale)"
  count=$(occurrences "$file" "${froms[i]}")
  [[ $count == 1 ]] || list_error "mutant '$id': its text occurs $count times in $file, not once (the list is stale)"
  if [[ -z $only || $only == "$id" ]]; then selected+=("$i"); fi
done
((${#selected[@]})) || list_error "no mutant '$only'"

# --- The build, and the named tests passing on the unmutated code (else a "kill" would mean nothing).
if [[ ! -f $build/CMakeCache.txt ]]; then
  [[ $build == build/release ]] || { echo "tools/mutants.sh: $build is not a configured build" >&2; exit 2; }
  cmake --preset release
fi
jobs=$(nproc)
logs=$build/mutants
mkdir -p "$logs"
cmake --build "$build" -j "$jobs" >"$logs/original.build.log" || {
  tail -n 30 "$logs/original.build.log" >&2
  echo "tools/mutants.sh: the unmutated tree does not build" >&2
  exit 2
}
run_tests() {  # regex, log: ctest's status
  ctest --test-dir "$build" -R "$1" -j "$jobs" --timeout "$test_timeout_s" --no-tests=error >"$2" 2>&1
}
# One regex at a time: CMake's regular expressions take only a few parentheses, so no union of them.
for i in "${selected[@]}"; do
  id=${ids[i]}
  n=$(ctest --test-dir "$build" -N -R "${regexes[i]}" | sed -n 's/^Total Tests: //p')
  ((n > 0)) || list_error "mutant '$id': tests '${regexes[i]}' match no test"
  if ! run_tests "${regexes[i]}" "$logs/$id.original.log"; then
    grep -A 100 'tests FAILED' "$logs/$id.original.log" >&2 || tail -n 30 "$logs/$id.original.log" >&2
    echo "tools/mutants.sh: mutant '$id': its tests fail without any mutant; fix them first" >&2
    exit 2
  fi
done

# --- Each mutant: back up, apply, build, test, restore (the trap restores on any exit too).
backup=$(mktemp)
mutated=
restore() {
  if [[ -n $mutated ]]; then
    cp "$backup" "$mutated"  # not cp -p: a fresh mtime makes the build recompile the original
    cmp -s "$backup" "$mutated" || { echo "tools/mutants.sh: could not restore $mutated (copy in $backup)" >&2; exit 2; }
    mutated=
  fi
}
trap 'restore; rm -f "$backup"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

results=() seconds=() killed=0 survived=0 broken=0
for i in "${selected[@]}"; do
  id=${ids[i]} file=${files[i]}
  start=$SECONDS
  rm -f "$logs/$id".{build,test}.log
  cp "$file" "$backup"
  mutated=$file
  /usr/bin/python3 -c '
import sys
path, old, new = sys.argv[1:]
text = open(path, encoding="utf-8").read()
open(path, "w", encoding="utf-8").write(text.replace(old, new, 1))' "$file" "${froms[i]}" "${tos[i]}"
  if ! cmake --build "$build" -j "$jobs" >"$logs/$id.build.log" 2>&1; then
    result="NO BUILD"
    broken=$((broken + 1))
    echo "tools/mutants.sh: mutant '$id' does not compile:" >&2
    grep -m 5 'error' "$logs/$id.build.log" >&2 || true
  elif run_tests "${regexes[i]}" "$logs/$id.test.log"; then
    result=SURVIVED
    survived=$((survived + 1))
  else
    result=killed
    killed=$((killed + 1))
  fi
  restore
  results+=("$result") seconds+=($((SECONDS - start)))
  # ctest lists failures as "<tab>  12 - Suite.Name (Failed)" after "The following tests FAILED:".
  mapfile -t failed < <(sed -n '/tests FAILED/,$ s/^[[:space:]]*[0-9]* - \([^ ]*\) .*/\1/p' "$logs/$id.test.log" 2>/dev/null)
  by=
  ((${#failed[@]} == 0)) || by=" by ${failed[0]}"
  ((${#failed[@]} < 2)) || by+=" and $((${#failed[@]} - 1)) more"
  echo "mutant $id: $result$by ($((SECONDS - start)) s)"
done
cmake --build "$build" -j "$jobs" >"$logs/original.build.log" || {
  echo "tools/mutants.sh: the restored tree does not build (log $logs/original.build.log)" >&2
  exit 2
}

echo
printf '%-24s %-9s %5s  %s\n' mutant result s breaks
for n in "${!selected[@]}"; do
  i=${selected[n]}
  printf '%-24s %-9s %5d  %s\n' "${ids[i]}" "${results[n]}" "${seconds[n]}" "${breaks[i]}"
done
echo "mutants: $killed of ${#selected[@]} killed ($SECONDS s in all)"
((broken == 0)) || { echo "tools/mutants.sh: $broken mutants do not compile: fix the list (logs in $logs)" >&2; exit 2; }
((survived == 0)) || exit 1
