#!/usr/bin/python3
"""Recompute every interval of an `ergopark compare` result from its per-run file, independently of the
C++ code (SciPy's Student's t), and check comparison.json, comparison.csv and comparison.md against it.

    /usr/bin/python3 tools/recompute_intervals.py DIR

For each policy and signal of DIR/runs.csv (and each rms_error.<location>, the root of the run's
square_error.<location>): the mean with its t interval, and the paired differences against none and
against the top-ranked policy over the runs both have. JSON and CSV must agree to 1e-9 (relative);
comparison.md's "Every signal" table to its printed precision (4 significant digits). Exit 0 when all
agree, 1 listing what does not, 2 on missing or malformed input.
"""
import argparse
import csv
import json
import math
import re
import sys
from pathlib import Path

from scipy import stats

from runs_csv import InputError, read_runs


def read_runs_with_rms(path):
    """runs.csv, each square_error.<location> joined by rms_error.<location>, the root of it per run."""
    out = read_runs(path)
    for signals in out.values():
        for signal in list(signals):
            if signal.startswith("square_error."):
                signals["rms_error." + signal.split(".", 1)[1]] = [math.sqrt(v) for v in signals[signal]]
    return out


def interval(x, confidence):
    n = len(x)
    mean = sum(x) / n
    if n < 2:
        return mean, None, None
    sd = math.sqrt(sum((v - mean) ** 2 for v in x) / (n - 1))
    h = stats.t.ppf(1 - (1 - confidence) / 2, n - 1) * sd / math.sqrt(n)
    return mean, mean - h, mean + h


def paired(x, y, confidence):
    n = min(len(x), len(y))
    return interval([a - b for a, b in zip(x[:n], y[:n])], confidence)


def close(a, b):
    if a is None or b is None:
        return a is None and b is None
    return abs(a - b) <= 1e-9 * max(1.0, abs(a), abs(b))


def printed(value, text):
    """Whether `text` is `value` as comparison.md prints it ({:.4g}, signs as printed)."""
    return abs(float(text) - float(f"{value:.4g}")) <= 1e-12 * max(1.0, abs(value)) or f"{value:+.4g}" == text or f"{value:.4g}" == text


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", type=Path, help="compare output directory (runs.csv, comparison.json, comparison.csv, comparison.md)")
    args = ap.parse_args()
    runs = read_runs_with_rms(args.dir / "runs.csv")
    try:
        report = json.loads((args.dir / "comparison.json").read_text())
        confidence, top = report["confidence"], report["ranking"][0]
        table = report["policies"]
    except (OSError, ValueError, KeyError, IndexError) as e:
        raise InputError(f"{args.dir / 'comparison.json'}: expected ergopark's comparison.json ({e})") from None
    if "none" not in runs or top not in runs:
        raise InputError(f"{args.dir / 'runs.csv'}: expected the policies none and {top}")
    expected = {}  # (policy, signal) -> (own, vs_none, vs_top)
    for policy, signals in runs.items():
        for signal, x in signals.items():
            if signal.startswith("square_error."):
                continue
            expected[policy, signal] = (interval(x, confidence), paired(x, runs["none"][signal], confidence),
                                        paired(x, runs[top][signal], confidence))
    wrong, checked = [], 0

    def check(where, got, want):
        nonlocal checked
        checked += 1
        if not close(got, want):
            wrong.append(f"{where}: {got} where recomputed {want}")

    for (policy, signal), (own, vs_none, vs_top) in expected.items():
        cell = table.get(policy, {}).get(signal)
        if cell is None:
            wrong.append(f"comparison.json: {policy} {signal} missing")
            continue
        for name, (mean, low, high) in (("", own), ("vs_none.", vs_none), ("vs_top.", vs_top)):
            part = cell if not name else cell[name[:-1]]
            check(f"comparison.json {policy} {signal} {name}mean", part["mean"], mean)
            check(f"comparison.json {policy} {signal} {name}ci_low", part["ci_low"], low)
            check(f"comparison.json {policy} {signal} {name}ci_high", part["ci_high"], high)
    with (args.dir / "comparison.csv").open(newline="") as f:
        for row in csv.DictReader(f):
            key = (row["policy"], row["metric"])
            if key not in expected:
                continue
            for column, value in (("mean", expected[key][0][0]), ("ci_low", expected[key][0][1]),
                                  ("ci_high", expected[key][0][2]), ("vs_none_low", expected[key][1][1]),
                                  ("vs_none_high", expected[key][1][2]), ("vs_top_low", expected[key][2][1]),
                                  ("vs_top_high", expected[key][2][2])):
                check(f"comparison.csv {key[0]} {key[1]} {column}", float(row[column]) if row[column] else None, value)
    # comparison.md's "Every signal" table: | signal | mean [low, high] per policy | change per policy |
    md = (args.dir / "comparison.md").read_text().split("## Every signal", 1)
    if len(md) != 2:
        raise InputError(f"{args.dir / 'comparison.md'}: no 'Every signal' table")
    lines = [l for l in md[1].splitlines() if l.startswith("|")]
    policies = [c.strip() for c in lines[0].strip("|").split("|")[1:] if not c.strip().startswith("change")]
    for line in lines[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        signal = cells[0]
        for i, policy in enumerate(policies):
            if (policy, signal) not in expected:
                continue
            mean, low, high = expected[policy, signal][0]
            numbers = re.findall(r"[-+]?[0-9.]+(?:e[-+]?[0-9]+)?", cells[1 + i])
            want = [mean] if low is None else [mean, low, high]
            checked += 1
            if len(numbers) != len(want) or not all(printed(v, t) for v, t in zip(want, numbers)):
                wrong.append(f"comparison.md {policy} {signal}: '{cells[1 + i]}' where recomputed {want}")
    for line in wrong:
        print(line)
    print(f"{checked} values checked, {len(wrong)} disagree ({len(expected)} policy-signal pairs, confidence {confidence})")
    sys.exit(1 if wrong else 0)


if __name__ == "__main__":
    try:
        main()
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
