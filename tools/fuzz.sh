#!/usr/bin/env bash
# Fuzzes what ergopark reads from a user's files for a bounded time (default 60 s): scenarios, a network
# folder's layout.json and parking areas, checkpoints (tests/fuzz/scenario_fuzzer.cpp: an input's first
# byte picks the reader). Fails on any crash, leak, undefined behaviour or input slower than 10 s.
# Usage: tools/fuzz.sh [SECONDS]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
cmake --preset fuzz
cmake --build --preset fuzz -j "$(nproc)"
corpus=build/fuzz/corpus
rm -rf "$corpus"
mkdir -p "$corpus"
seed() {  # seed SELECTOR FILE...: each file, prefixed by the reader's byte
  local selector=$1 file
  shift
  for file in "$@"; do
    { printf "\\x$selector"; cat "$file"; } >"$corpus/$selector-$(basename "$(dirname "$file")")-$(basename "$file")"
  done
}
seed 00 scenarios/*.yaml tests/data/bad/*.yaml
seed 01 networks/*/layout.json tests/data/bad/*/layout.json
seed 02 networks/*/parking.add.xml tests/data/bad/*/parking.add.xml
# A checkpoint as ensemble writes one (of scenarios/paper.yaml, nothing merged yet), fingerprints right.
/usr/bin/python3 - "$corpus/03-checkpoint.json" <<'PY'
import json, os, sys
path = os.path.abspath("scenarios/paper.yaml")
text = open(path, encoding="utf-8").read()
h = 14695981039346656037
for b in text.encode():
    h = ((h ^ b) * 1099511628211) % 2**64
checkpoint = {"inputs": {path: f"{h:016x}"}, "scenario_path": path, "scenario_text": text, "policy": "controlled",
              "runs": 100, "steps": 50, "seed": 7, "threads": 2, "workers": 2, "window_from": 0,
              "sumo_outputs": False, "trace": False, "sumo_options": [], "connect": "", "gui": False,
              "max_day_wall_s": None, "keep_checkpoint": False, "resume_command": "ergopark ensemble --resume o",
              "batches_merged": 0, "statistics": []}
with open(sys.argv[1], "wb") as f:
    f.write(b"\x03" + json.dumps(checkpoint).encode())
PY
# Scenario files name networks relative to themselves; run from scenarios/ so seeds resolve them.
cd scenarios
../build/fuzz/tests/fuzz/scenario_fuzzer -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
  -print_final_stats=1 "../$corpus"
