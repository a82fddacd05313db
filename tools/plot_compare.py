#!/usr/bin/python3
"""Plot an `ergopark compare` result directory: each policy's trajectories side by side and a bar
chart of what the incentives bought.

    /usr/bin/python3 tools/plot_compare.py DIR [--out PLOTDIR]

Reads DIR/<policy>/stats.csv (a policy is any subdirectory holding one), DIR/<policy>/summary.json
(optional: references, plant) and DIR/comparison.csv. Writes to PLOTDIR (default DIR/plots):
compare_occupancy, compare_incentives, compare_congestion (the CBD metrics present) and
compare_summary (metric means relative to the first policy, normally `none`, with their confidence
intervals as whiskers). Exit status 2 on
missing or malformed input.
"""
import argparse
import itertools
import re
from pathlib import Path

import numpy as np
from matplotlib.ticker import MaxNLocator

from plotlib import (InputError, band, floats, names, plt, read_json, read_stats, read_table, reference_line, run_main,
                     save)

KNOWN = ["none", "controlled", "fixed"]
# Fixed colours per policy name, so the same policy looks the same in every figure (and every DIR).
PALETTE = {"none": "black", "controlled": "tab:blue", "fixed": "tab:orange"}
OTHERS = ["tab:green", "tab:purple", "tab:brown", "tab:pink", "tab:olive", "tab:cyan"]
CONGESTION = ["cbd_vehicle_km", "cbd_mean_speed_kmh", "cbd_halting", "search_time_h", "time_loss_h", "overflows"]


def ordered(policies):
    """none, controlled, fixed first (the baseline leads), then any others alphabetically."""
    return sorted(policies, key=lambda p: (KNOWN.index(p), "") if p in KNOWN else (len(KNOWN), p))


def policy_colors(policies):
    others = itertools.cycle(OTHERS)
    return {p: PALETTE.get(p) or next(others) for p in policies}


def step_label(summary):
    """Day-to-day SUMO scenarios advance one morning peak per step (the scenario's default scale)."""
    text = summary.get("scenario", {}).get("text", "")
    day = summary.get("plant") == "sumo" and not re.search(r"time_scale\s*:\s*within_day", text)
    return "day k" if day else "step k"


def panels(n, title, xlabel, runs):
    """n panels sharing the step axis: stacked for a few, two columns beyond three."""
    cols = 1 if n <= 3 else 2
    rows = -(-n // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(7 * cols, 2.6 * rows + 0.8), sharex=True, squeeze=False)
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    for ax in axes.flat[:n]:
        ax.grid(alpha=0.3)
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    for ax in axes[-1] if n % cols == 0 else [axes.flat[n - 1], axes[-2, -1]]:
        ax.set_xlabel(xlabel)  # the lowest visible panel of each column
        ax.xaxis.set_tick_params(labelbottom=True)
    fig.suptitle(f"{title} (mean, band ±1 std across {runs} runs)", y=1 - 0.08 / fig.get_figheight(), va="top")
    return fig, list(axes.flat[:n])


def legend(fig, axes):
    """One legend for the figure: each policy's line once, plus the reference if drawn (band
    entries are left out: the title says what the bands are)."""
    seen = {}
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            if not lab.endswith("std"):
                seen.setdefault(lab, h)
    inch = 1 / fig.get_figheight()  # title and legend get fixed heights, whatever the figure's height
    fig.legend(seen.values(), seen.keys(), loc="upper center", ncol=len(seen), bbox_to_anchor=(0.5, 1 - 0.3 * inch),
               frameon=False)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.55 * inch))


def plot_signals(stats, col, signals, titles, out, title, xlabel, runs, ylabel, events, references=None):
    """A panel per signal with one band per policy that has it; references dashed where given, the
    scenario's events (the steps where something changed) dotted."""
    if not signals:
        return
    fig, axes = panels(len(signals), title, xlabel, runs)
    for ax, sig, name in zip(axes, signals, titles):
        for p, st in stats.items():
            if sig in st:
                band(ax, *st[sig], label=p, color=col[p], alpha=0.15)
        if references and name in references:
            last = max(len(m[0]) for st in stats.values() for m in st.values()) - 1
            reference_line(ax, references[name], last, color="tab:red", linestyle="--", linewidth=1.2, label="reference")
        for i, step in enumerate(events):
            ax.axvline(step, color="gray", linestyle=":", linewidth=1.2, label="event" if i == 0 else None)
        ax.set(title=name, ylabel=ylabel)
    legend(fig, axes)
    save(fig, out)


def read_comparison(path):
    """comparison.csv -> (policies in display order, outcomes to chart in file order,
    {(policy, metric): (mean, half-width of its confidence interval)}, the window's first step, the
    confidence); read before any figure so bad input writes nothing. The outcomes are the metric.* rows,
    or the occupancies where the plant has no metrics (abstract). One run gives no interval (NaN)."""
    t = read_table(path, ["policy", "metric", "mean", "ci_low", "ci_high", "confidence"])
    mean, high = floats(path, t, "mean"), floats(path, t, "ci_high")
    rows = list(dict.fromkeys(t["metric"]))
    metrics = [m for m in rows if m.startswith("metric.")] or [m for m in rows if m.startswith("occupancy.")]
    if not metrics:
        raise InputError(f"{path}: no metric.* or occupancy.* rows to summarise")
    value = {(p, m): (mu, hi - mu) for p, m, mu, hi in zip(t["policy"], t["metric"], mean, high)}
    window = next((int(mu) for m, mu in zip(t["metric"], mean) if m == "window.from_step"), None)
    confidence = next((float(c) for c in t["confidence"] if c.strip()), 0.95)
    return ordered(dict.fromkeys(t["policy"])), metrics, value, window, confidence


def plot_summary(comparison, col, window, out):
    """Grouped horizontal bars, one group per metric, each policy's mean over the summary steps
    divided by the baseline's so different units share one axis; raw means annotated."""
    policies, metrics, value, _, confidence = comparison
    base = policies[0]
    groups, zero = [], []
    for m in metrics:
        raw = np.array([value.get((p, m), (np.nan, np.nan)) for p in policies])
        scale, label = raw[0, 0], m.removeprefix("metric.")
        if not np.any(np.nan_to_num(raw[:, 0])):
            zero.append(label)  # nothing to compare: listed below the chart
            continue
        if not scale:  # a zero baseline (e.g. no incentive paid) cannot be a unit: use the largest mean
            scale = np.nanmax(np.abs(raw[:, 0]))
            label += f"\n({base} = 0; ÷ max)"
        groups.append((label, raw, scale))

    n, h, labelled = len(policies), 0.8 / len(policies), set()
    fig, ax = plt.subplots(figsize=(9, 0.2 * n * len(groups) + 1.2))
    for g, (label, raw, scale) in enumerate(groups):
        for i, p in enumerate(policies):
            mu, half = raw[i]
            if np.isnan(mu):
                continue
            y = g + (i - (n - 1) / 2) * h
            ratio, err = mu / scale, np.nan_to_num(half) / abs(scale)
            ax.barh(y, ratio, height=h, xerr=err, color=col[p], alpha=0.85, label=None if p in labelled else p,
                    error_kw={"elinewidth": 0.8, "ecolor": "gray", "capsize": 2})
            labelled.add(p)
            ax.text(max(ratio, 0) + err + 0.03, y, f"{mu:.4g}", va="center", fontsize=7)
    ax.axvline(1, color="gray", linestyle="--", linewidth=1)
    ax.set_yticks(range(len(groups)), [g[0] for g in groups], fontsize=8)
    ax.set_ylim(len(groups) - 0.5, -0.5)  # first metric on top, as in comparison.md
    ax.set_xlim(0, ax.get_xlim()[1] * 1.08)  # room for the right-most annotation
    ax.set_xlabel(f"mean relative to {base} (= 1), annotated with the raw mean; whiskers: "
                  f"{100 * confidence:g} % confidence interval")
    ax.set_title(f"What the incentives bought: outcomes per policy{window}")
    ax.grid(axis="x", alpha=0.3)
    ax.legend(loc="lower right", fontsize="small")
    if zero:
        fig.text(0.01, 0.005, f"zero under every policy: {', '.join(zero)}", fontsize=7, color="gray")
    fig.tight_layout(rect=(0, 0.02 if zero else 0, 1, 1))
    save(fig, out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", type=Path, help="compare output directory (<policy>/stats.csv, comparison.csv)")
    ap.add_argument("--out", type=Path, help="plot directory (default DIR/plots)")
    args = ap.parse_args()
    out = args.out or args.dir / "plots"

    policies = ordered(d.name for d in args.dir.glob("*/") if (d / "stats.csv").is_file())
    if not policies:
        raise InputError(f"{args.dir}: no policy subdirectories holding a stats.csv (expected `ergopark compare --out DIR`)")
    stats = {p: read_stats(args.dir / p / "stats.csv") for p in policies}
    # The policies share the scenario, runs and steps: any policy's summary.json describes them all.
    summaries = [read_json(args.dir / p / "summary.json") for p in policies]  # all read: each is validated
    summary = next((s for s in summaries if s), {})
    references = summary.get("references", {})
    events = summary.get("event_steps", [])
    xlabel, runs = step_label(summary), summary.get("runs", "the")
    comparison = read_comparison(args.dir / "comparison.csv")
    col = policy_colors(ordered(set(policies) | set(comparison[0])))

    def union(prefix):  # signal suffixes over all policies, in first-appearance order
        return list(dict.fromkeys(n for st in stats.values() for n in names(st, prefix)))

    locations, suburbs, metrics, fees = union("occupancy."), union("incentive."), union("metric."), union("fee.")
    if not locations and not suburbs and not metrics:
        raise InputError(f"{args.dir}: no occupancy.*, incentive.* or metric.* signals in any stats.csv")
    plot_signals(stats, col, [f"occupancy.{l}" for l in locations], locations, out / "compare_occupancy.png",
                 "Occupancy per location", xlabel, runs, "drivers", events, references)
    # A policy that prices the City adds its fee change (fee.<city>) as one more actuator panel.
    plot_signals(stats, col, [f"incentive.{s}" for s in suburbs] + [f"fee.{c}" for c in fees],
                 suburbs + [f"{c} parking fee (change)" for c in fees], out / "compare_incentives.png",
                 "Incentive per suburb" + (", and the City's fee" if fees else ""), xlabel, runs, "money", events)
    congestion = [m for m in CONGESTION if m in metrics]
    plot_signals(stats, col, [f"metric.{m}" for m in congestion], congestion, out / "compare_congestion.png",
                 "CBD congestion", xlabel, runs, "", events)  # the metric names carry the units
    first, last = comparison[3], summary.get("steps", 0) - 1
    window = f"\n(mean over {xlabel.split()[0]}s {first}-{last})" if first is not None else ""
    plot_summary(comparison, col, window, out / "compare_summary.png")


if __name__ == "__main__":
    run_main(main)
