#!/usr/bin/python3
"""Coverage of compare's intervals on a SUMO scenario, where a large ensemble is too dear to be the truth
of many compares: one compare of G x n runs is split into G compares of n consecutive runs (independent:
run r draws only from (seed, r)), and each group's intervals are checked against the mean of the other
runs (the leave-group-out truth, independent of the group).

    /usr/bin/python3 tools/validate_sumo_intervals.py DIR [--group 3] [--confidence 0.95]

DIR is a finished `ergopark compare` (its runs.csv). Prints, per signal checked, how many of the G groups'
intervals of each policy's mean and of its paired difference against none cover the truth, and the
binomial standard error of a 95 % coverage at G groups. Exit 2 on missing or malformed input.
"""
import argparse
import math
import sys
from pathlib import Path


sys.path.insert(0, str(Path(__file__).resolve().parent))
from recompute_intervals import interval, read_runs_with_rms  # noqa: E402
from runs_csv import InputError  # noqa: E402

SIGNALS = ["rms_error", "occupancy.city", "metric.cbd_vehicle_km", "metric.person_hours", "metric.cbd_halting"]


def ranking(policy):
    """The ranking metric run by run: the mean of the suburbs' RMS errors (the City has no reference)."""
    rms = [v for k, v in policy.items() if k.startswith("rms_error.") and not k.endswith(".city")]
    return [sum(r) / len(rms) for r in zip(*rms)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", type=Path)
    ap.add_argument("--group", type=int, default=3, help="runs per compare (default 3)")
    ap.add_argument("--confidence", type=float, default=0.95)
    args = ap.parse_args()
    runs = read_runs_with_rms(args.dir / "runs.csv")
    for p in runs.values():
        p["rms_error"] = ranking(p)
    n = min(len(v) for p in runs.values() for v in p.values())
    groups = n // args.group
    if groups < 2:
        raise InputError(f"{args.dir / 'runs.csv'}: {n} runs make fewer than 2 groups of {args.group}")
    print(f"{groups} compares of {args.group} runs from {n} runs; a 95 % coverage has a standard error of "
          f"{100 * math.sqrt(0.95 * 0.05 / groups):.1f} % at {groups}")
    for signal in SIGNALS:
        for policy in runs:
            x = runs[policy].get(signal)
            if x is None:
                continue
            d = [a - b for a, b in zip(x, runs["none"][signal])]
            for label, series in (("mean", x), ("vs none", d)):
                if label == "vs none" and policy == "none":
                    continue
                covered = 0
                for g in range(groups):
                    inside = series[g * args.group:(g + 1) * args.group]
                    rest = series[:g * args.group] + series[(g + 1) * args.group:n]
                    truth = sum(rest) / len(rest)
                    mean, low, high = interval(inside, args.confidence)
                    covered += low is not None and low <= truth <= high or (low is None and mean == truth)
                print(f"{signal:24s} {policy:12s} {label:8s} {covered:3d} / {groups} covered ({100 * covered / groups:.0f} %)")


if __name__ == "__main__":
    try:
        main()
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)
