#!/usr/bin/env bash
# Fuzzes the scenario loader for a bounded time (default 60 s): fails on any crash, leak, undefined
# behaviour or input slower than 10 s. Usage: tools/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
cmake --preset fuzz
cmake --build --preset fuzz -j "$(nproc)"
corpus=build/fuzz/corpus
mkdir -p "$corpus"
cp scenarios/*.yaml tests/data/bad/*.yaml "$corpus/"
# Scenario files name networks relative to themselves; run from scenarios/ so seeds resolve them.
cd scenarios
../build/fuzz/tests/fuzz/scenario_fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
  -print_final_stats=1 "../$corpus"
