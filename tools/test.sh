#!/usr/bin/env bash
# Sets up, builds and runs every test: the release build (unit, cli, regression and sumo tests) and its
# mutants (tools/mutants.sh: each change to a key line of the loop must fail a named test), then
# the unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer, then 60 s of fuzzing the
# scenario loader (libFuzzer), then the debug build with warnings as errors (built, not run: it is there
# so that no warning in our code goes unseen).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
jobs=$(nproc)
cmake --preset release
cmake --build --preset release -j "$jobs"
ctest --preset release -j "$jobs"
tools/mutants.sh --build build/release
cmake --preset asan
cmake --build --preset asan -j "$jobs"
ctest --preset asan -j "$jobs"
tools/fuzz.sh 60
cmake --preset dev
cmake --build --preset dev -j "$jobs"
