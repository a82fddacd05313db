#!/usr/bin/env bash
# The quick start's main job: sets up, builds, runs the bundled default scenario and draws its figures.
# Usage: tools/demo.sh [OUT_DIR]   (default: out/)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
tools/setup.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
cmake --preset release
cmake --build --preset release -j "$(nproc)"
ergopark=build/release/src/app/ergopark
"$ergopark" ensemble scenarios/paper.yaml --out "$out/paper"
"$ergopark" probabilities scenarios/paper.yaml --out "$out/paper/probabilities.csv"
/usr/bin/python3 tools/plot_ensemble.py "$out/paper"
echo "demo: results and figures in $out/paper"
