#!/usr/bin/env python3
"""Why the paper's gains herd and what `ergopark tune` does, in one figure: each suburb's occupancy
under two designs of the same scenario (mean and one-std band across runs, the reference dashed), and,
where a single run was recorded, that run's day-to-day path.

Usage: /usr/bin/python3 tools/plot_tuning.py BEFORE_DIR AFTER_DIR [--out FILE] [--steps K]
Each DIR holds an ensemble's stats.csv and summary.json (`ergopark ensemble`) and may hold run/trace.csv
(`ergopark run ... --out DIR/run`). Writes FILE (default AFTER_DIR/plots/tuning.png)."""
import argparse
from pathlib import Path

import plotlib
from plotlib import np, plt


def load(directory):
    directory = Path(directory)
    stats = plotlib.read_stats(directory / "stats.csv")
    summary = plotlib.read_json(directory / "summary.json")
    trace = None
    if (directory / "run" / "trace.csv").is_file():
        path = directory / "run" / "trace.csv"
        table = plotlib.read_table(path, ["step"])
        trace = {c: plotlib.floats(path, table, c) for c in table}
    return stats, summary, trace


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("before")
    parser.add_argument("after")
    parser.add_argument("--out")
    parser.add_argument("--steps", type=int, default=60, help="steps shown (default 60)")
    args = parser.parse_args()
    designs = [("the paper's gains", load(args.before)), ("tuned (ergopark tune)", load(args.after))]
    suburbs = plotlib.names(designs[0][1][0], "incentive.")
    references = designs[0][1][1].get("references", {})
    rows = 2 if any(d[2] is not None for _, d in designs) else 1
    fig, axes = plt.subplots(rows, len(designs), figsize=(11, 3.6 * rows), sharey="row", squeeze=False)
    for col, (title, (stats, summary, trace)) in enumerate(designs):
        ax = axes[0][col]
        for j, suburb in enumerate(suburbs):
            color = plotlib.colors(len(suburbs))[j]
            step, mean, std = stats[f"occupancy.{suburb}"]
            keep = step < args.steps
            spread = summary.get("signals", {}).get(f"occupancy.{suburb}", {}).get("std")
            label = suburb + (f" (std {spread:.1f})" if spread is not None else "")
            plotlib.band(ax, step[keep], mean[keep], std[keep], label=label, color=color)
            if suburb in references:
                plotlib.reference_line(ax, references[suburb], args.steps - 1, color=color, linestyle="--", linewidth=0.8)
        ax.set_title(f"{title}: {summary.get('runs', '?')} runs, mean ± 1 std")
        ax.set_xlabel("step (day)")
        ax.set_ylabel("vehicles in the suburb")
        ax.legend(handles=[line for line in ax.get_lines() if not line.get_label().startswith("_")], fontsize=8,
                  loc="upper right")
        if rows == 2:
            ax = axes[1][col]
            if trace is None:
                ax.set_visible(False)
                continue
            keep = trace["step"] < args.steps
            for j, suburb in enumerate(suburbs):
                color = plotlib.colors(len(suburbs))[j]
                ax.plot(trace["step"][keep], trace[f"occupancy.{suburb}"][keep], color=color, linewidth=1, label=suburb)
                if suburb in references:
                    plotlib.reference_line(ax, references[suburb], args.steps - 1, color=color, linestyle="--",
                                           linewidth=0.8)
            ax.set_title(f"{title}: one run")
            ax.set_xlabel("step (day)")
            ax.set_ylabel("vehicles in the suburb")
            ax.legend(fontsize=8, loc="upper right")
    fig.suptitle("Same drivers, same references (dashed): herding against holding the reference", fontsize=11)
    fig.tight_layout()
    out = Path(args.out) if args.out else Path(args.after) / "plots" / "tuning.png"
    plotlib.save(fig, out)


if __name__ == "__main__":
    plotlib.run_main(main)
