#!/usr/bin/env bash
# The quick start's main job: sets up, builds, and runs the bundled default scenarios with figures:
# `compare` on the small SUMO network (what the incentives buy), and the paper's abstract ensemble.
# Usage: tools/demo.sh [OUT_DIR]   (default: out/)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out}
tools/setup.sh
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
cmake --preset release
cmake --build --preset release -j "$(nproc)"
ergopark=build/release/src/app/ergopark
# 20 mornings, summarised from day 8: the loop has settled from the random first day by then.
"$ergopark" compare scenarios/small.yaml --out "$out/small" --days 20 --from-step 8 --overwrite
/usr/bin/python3 tools/plot_compare.py "$out/small"
"$ergopark" ensemble scenarios/paper.yaml --out "$out/paper" --overwrite
"$ergopark" probabilities scenarios/paper.yaml --out "$out/paper/probabilities.csv"
/usr/bin/python3 tools/plot_ensemble.py "$out/paper"
# The paper's gains herd; its tuned twin holds the references: both, with one run each, in one figure.
"$ergopark" check scenarios/paper.yaml > "$out/paper/check.txt"
"$ergopark" run scenarios/paper.yaml --out "$out/paper/run" --steps 100
"$ergopark" ensemble scenarios/paper-tuned.yaml --out "$out/paper-tuned" --overwrite
"$ergopark" check scenarios/paper-tuned.yaml > "$out/paper-tuned/check.txt"
"$ergopark" run scenarios/paper-tuned.yaml --out "$out/paper-tuned/run" --steps 100
/usr/bin/python3 tools/plot_tuning.py "$out/paper" "$out/paper-tuned"
# Every interval in the comparison, recomputed from its per-run file (runs.csv) independently.
/usr/bin/python3 tools/recompute_intervals.py "$out/small"
echo "demo: $out/small/comparison.md (intervals, what is more than noise, runs needed) and $out/small/plots/ (SUMO);"
echo "      $out/paper/plots/ (the paper's figures);"
echo "      $out/paper-tuned/plots/tuning.png (the paper's gains against tuned ones; check.txt says why)"
