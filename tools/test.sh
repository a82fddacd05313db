#!/usr/bin/env bash
# Sets up, builds and tests ergopark, in two tiers (docs/testing.md has what each holds and its times):
#   tools/test.sh        a contributor's tier: the release build once, then every test not labelled `long`
#                        (ctest -LE long).
#   tools/test.sh --all  what CI runs (.ci/run): that tier, then the `long` tests (the statistical SUMO
#                        targets and the other slowest), the mutants (tools/mutants.sh: each change to a key
#                        line of the loop must fail a named test), the unit tests under AddressSanitizer +
#                        UndefinedBehaviorSanitizer, 60 s of fuzzing the scenario loader (libFuzzer), and the
#                        debug build with warnings as errors (built, not run: no warning in our code goes unseen).
# At the end (also after a failure) it prints the wall time of each stage, and after each ctest run its
# 10 slowest tests, so that a test creeping towards minutes is seen.
set -euo pipefail
cd "$(dirname "$0")/.."
all=false
case "${1:-}" in
  "") ;;
  --all) all=true ;;
  *) echo "usage: tools/test.sh [--all]" >&2; exit 2 ;;
esac
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
jobs=$(nproc)

stages=()
print_times() {
  local total=0 entry name seconds
  echo
  printf '%-34s %8s\n' "stage" "wall"
  for entry in "${stages[@]}"; do
    name=${entry%=*} seconds=${entry##*=}
    total=$((total + seconds))
    printf '%-34s %5d:%02d\n' "$name" $((seconds / 60)) $((seconds % 60))
  done
  printf '%-34s %5d:%02d\n' "total" $((total / 60)) $((total % 60))
}
trap print_times EXIT

# stage NAME COMMAND...: runs COMMAND and records its wall time under NAME; returns COMMAND's status
# (set -e then ends the script).
stage() {
  local name=$1 start=$SECONDS status=0
  shift
  echo "== $name: $*"
  "$@" || status=$?
  stages+=("$name$( ((status == 0)) || echo " (FAILED)")=$((SECONDS - start))")
  return "$status"
}

# ctest_tier NAME ARGS...: the release tests ARGS select, then their 10 slowest.
ctest_tier() {
  local name=$1 junit="$PWD/build/release/junit-$1.xml" status=0
  shift
  rm -f "$junit"
  stage "ctest $name" ctest --preset release -j "$jobs" --output-junit "$junit" "$@" || status=$?
  [[ -f $junit ]] && /usr/bin/python3 - "$junit" "$name" <<'EOF'
import sys, xml.etree.ElementTree as ET
cases = ET.parse(sys.argv[1]).getroot().iter("testcase")
slowest = sorted(((float(c.get("time", 0)), c.get("name")) for c in cases), reverse=True)[:10]
print(f"10 slowest tests ({sys.argv[2]}):")
for seconds, name in slowest:
    print(f"  {seconds:7.1f} s  {name}")
EOF
  return "$status"
}

stage "setup" tools/setup.sh
stage "configure release" cmake --preset release
stage "build release" cmake --build --preset release -j "$jobs"
ctest_tier fast -LE long
if $all; then
  ctest_tier long -L long
  stage "mutants" tools/mutants.sh --build build/release
  stage "configure asan" cmake --preset asan
  stage "build asan" cmake --build --preset asan -j "$jobs"
  stage "ctest asan (unit)" ctest --preset asan -j "$jobs"
  stage "fuzz 60 s" tools/fuzz.sh 60
  stage "configure dev" cmake --preset dev
  stage "build dev (-Werror)" cmake --build --preset dev -j "$jobs"
fi
