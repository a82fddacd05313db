#!/usr/bin/python3
"""Plot an `ergopark estimate` result: the shares the estimated model predicts against those observed,
by alternative, and by segment when the estimation was given --segment.

    /usr/bin/python3 tools/plot_estimates.py DIR [--out PLOTDIR]

Reads DIR/shares.csv and writes PLOTDIR/shares.png (default DIR/plots). Exit status 2 on missing or
malformed input.
"""
import argparse
from pathlib import Path

import numpy as np

from plotlib import colors, floats, plt, read_table, run_main, save


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dir", type=Path)
    parser.add_argument("--out", type=Path)
    args = parser.parse_args()
    path = args.dir / "shares.csv"
    table = read_table(path, ["segment", "alternative", "observed", "predicted", "observations"])
    observed, predicted = floats(path, table, "observed"), floats(path, table, "predicted")
    segments = list(dict.fromkeys(table["segment"]))
    alternatives = list(dict.fromkeys(table["alternative"]))
    fig, (bars, scatter) = plt.subplots(1, 2, figsize=(12, 4.8), gridspec_kw={"width_ratios": [2, 1]})
    width = 0.8 / len(alternatives)
    palette = colors(len(alternatives))
    x = np.arange(len(segments))
    for a, (alternative, colour) in enumerate(zip(alternatives, palette)):
        rows = [i for i, name in enumerate(table["alternative"]) if name == alternative]
        at = x + (a - (len(alternatives) - 1) / 2) * width
        bars.bar(at, observed[rows], width * 0.9, color=colour, alpha=0.45, label=f"{alternative} observed")
        bars.plot(at, predicted[rows], "o", color=colour, markeredgecolor="black", label=f"{alternative} predicted")
        scatter.plot(observed[rows], predicted[rows], "o", color=colour, label=alternative)
    bars.set_xticks(x, segments, rotation=30 if len(segments) > 4 else 0)
    bars.set_ylabel("share of the observations (weighted)")
    bars.set_title("observed (bars) and predicted (dots) shares")
    bars.legend(fontsize="small", ncol=2)
    top = max(observed.max(), predicted.max()) * 1.05
    scatter.plot([0, top], [0, top], "--", color="gray", linewidth=1)
    scatter.set_xlabel("observed share")
    scatter.set_ylabel("predicted share")
    scatter.set_title("every alternative and segment")
    scatter.set_aspect("equal")
    scatter.legend(fontsize="small")
    save(fig, (args.out or args.dir / "plots") / "shares.png")


if __name__ == "__main__":
    run_main(main)
