#!/usr/bin/python3
"""Plot an `ergopark diagnose` result directory: does the feedback loop forget where it started, and
does it settle into drivers' ordinary randomness or into herding?

    /usr/bin/python3 tools/plot_diagnose.py DIR [--out PLOTDIR]

Reads DIR/diagnose.json and writes PNGs to PLOTDIR (default DIR/plots):
  convergence.png           (b, d) distance of each start's occupancy distribution to the random start's,
                            per step, against its noise level, with the step where it stays there; and the
                            mean occupancy per location from each start
  averages.png              (a) average over many runs against the average over one long run, with
                            standard errors, and their difference
  stationary_occupancy.png  (c) how often each occupancy occurs in the long run, against what the drivers'
                            own randomness gives at fixed incentives (the binomial floor)
  stationary_incentive.png  (c) how often each incentive is offered in the long run
Exit status 2 on missing or malformed input.
"""
import argparse
import math
import textwrap
from pathlib import Path

import numpy as np

from matplotlib.ticker import FuncFormatter

from plotlib import InputError, colors, plt, read_json, run_main, save

STEP = "step k"


def load(path):
    d = read_json(path)
    if not d:
        raise InputError(f"{path}: file not found (expected the diagnose.json written by `ergopark diagnose`)")
    missing = [k for k in ("verdict", "averages", "stationary", "noise", "initial_distributions", "locations")
               if k not in d]
    if missing:
        raise InputError(f"{path}: not a diagnose.json (lacks {', '.join(missing)})")
    return d


def number(value):
    """A JSON number that may be null (diagnose.json writes non-finite values as null)."""
    return np.nan if value is None else float(value)


def series(values):
    """A JSON list that may hold nulls as a float array."""
    return np.array([number(v) for v in values], dtype=float)


def wrap(text, width=110):
    return "\n".join(textwrap.wrap(text, width))


def plot_convergence(d, out):
    """(b) and (d): smoothed distance per step for each start against the noise, then mean occupancies."""
    steps = d["steps"]
    starts = d["initial_distributions"]
    others = [e for e in starts if "distance" in e]
    mixing = d["mixing"]["step"]
    # The transient is what matters: a few times the mixing step of a loop that converged, else all.
    shown = min(steps, max(60, 3 * mixing)) if d["verdict"]["converges"] else steps
    k = np.arange(steps)[:shown]
    locations = d["locations"]
    cols = colors(len(starts))

    fig, axes = plt.subplots(1 + len(locations), 1, figsize=(9, 3.0 + 2.3 * len(locations)), sharex=True,
                             gridspec_kw={"height_ratios": [1.6] + [1] * len(locations)})
    ax = axes[0]
    noise = series(d["noise"]["distance"]["smoothed"])[:shown]
    threshold = d["noise"]["threshold"]
    ax.plot(k, noise, color="gray", linewidth=1, label="two random starts (noise)")
    ax.axhline(threshold, color="gray", linestyle="--", linewidth=1, label=f"noise level {threshold:.3g}")
    for e, col in zip(starts, cols):
        if "distance" not in e:
            continue
        label = e["name"]
        if e["mixing_step"] is not None:
            ax.axvline(e["mixing_step"], color=col, linestyle=":", linewidth=1.2)
            label += f" (at noise from step {e['mixing_step']})"
        else:
            label += " (never at noise)"
        ax.plot(k, series(e["distance"]["smoothed"])[:shown], color=col, linewidth=1.4, label=label)
    values = np.concatenate([series(e["distance"]["smoothed"])[:shown] for e in others] + [noise])
    values = values[np.isfinite(values)]
    if threshold > 0 and values.size:
        # Log scale, cut well below the noise: runs that all agree exactly (everyone still in the City)
        # have distance 0, which a log axis would send to minus infinity.
        ax.set_yscale("log")
        ax.set_ylim(threshold / 30, 1.5 * max(values.max(), threshold))
        ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    ax.set(ylabel="distance (drivers)",
           title=f"Does the loop forget where it started? Distance of each start's occupancies from the random "
                 f"start's\n(Wasserstein-1 across runs, largest over locations, {d['distance_window']}-step average; "
                 f"dotted: from here on at the noise level)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize="small", loc="upper right")


    for ax, loc in zip(axes[1:], locations):
        # The random start (the reference) last, on top of the others.
        for e, col in reversed(list(zip(starts, cols))):
            traj = e["trajectories"].get(f"occupancy.{loc}")
            if traj:
                ax.plot(k, series(traj["mean"])[:shown], color=col, linewidth=1.1, label=e["name"],
                        alpha=1.0 if "distance" not in e else 0.8)
        if loc in d["references"]:
            ax.axhline(float(d["references"][loc]), color="tab:orange", linestyle="--", linewidth=1.5,
                       label="reference")
        ax.set(ylabel="drivers", title=f"Mean occupancy of {loc} over {d['runs']} runs, by start")
        ax.grid(alpha=0.3)
    handles, labels = axes[1].get_legend_handles_labels()
    order = list(range(len(starts)))[::-1] + list(range(len(starts), len(handles)))  # starts in their own order
    axes[1].legend([handles[i] for i in order], [labels[i] for i in order], fontsize="small", loc="upper right", ncol=2)
    axes[-1].set_xlabel(STEP + ("" if shown == steps else f" (first {shown} of {steps})"))
    memory = d["mixing"]["autocorrelation_memory"]
    note = "Autocorrelation memory of the long run's occupancies (steps): " + ", ".join(
        f"{name.split('.', 1)[1]} {m}" for name, m in memory.items())
    fig.suptitle(wrap("Verdict: " + d["verdict"]["text"]) + "\n" + note, fontsize="medium")
    fig.tight_layout()
    save(fig, out / "convergence.png")


def plot_averages(d, out):
    """(a): ensemble vs time average per signal (occupancy, incentive, error), with +-2 SE, and their
    difference, where agreement shows. Nothing to draw when the loop diverged (no averages exist)."""
    if d["verdict"].get("diverged"):
        return
    kinds = [("occupancy", "drivers"), ("incentive", "incentive"), ("error", "drivers")]
    avg = d["averages"]
    kinds = [(kind, unit, [n for n in avg if n.startswith(kind + ".")]) for kind, unit in kinds]
    kinds = [k for k in kinds if k[2]]
    fig, axes = plt.subplots(2, len(kinds), figsize=(4.2 * len(kinds), 6.5), squeeze=False)
    for col, (kind, unit, names) in enumerate(kinds):
        x = np.arange(len(names))
        ens = series([avg[n]["ensemble"]["mean"] for n in names])
        ens_se = series([avg[n]["ensemble"]["se"] for n in names])
        tim = series([avg[n]["time"]["mean"] for n in names])
        tim_se = series([avg[n]["time"]["se"] for n in names])
        labels = [n.split(".", 1)[1] for n in names]

        ax = axes[0, col]
        ax.errorbar(x - 0.12, ens, yerr=2 * ens_se, fmt="o", color="tab:blue", capsize=4,
                    label=f"over {avg[names[0]]['ensemble']['runs']} runs")
        ax.errorbar(x + 0.12, tim, yerr=2 * tim_se, fmt="s", color="black", capsize=4,
                    label=f"over one run of {d['long_steps']} steps")
        for xi, v in zip(x, tim):
            ax.annotate(f"{v:.3g}", (xi + 0.12, v), textcoords="offset points", xytext=(8, 0), fontsize="small",
                        va="center")
        ax.set(title=f"Average {kind}", ylabel=unit, xticks=x, xticklabels=labels, xlim=(-0.6, len(names) - 0.4))
        ax.grid(alpha=0.3)

        ax = axes[1, col]
        diff = ens - tim
        se = np.hypot(ens_se, tim_se)
        ax.errorbar(x, diff, yerr=2 * se, fmt="o", color="tab:red", capsize=4, label="difference ±2 SE")
        ax.axhline(0, color="gray", linestyle="--", linewidth=1)
        ax.set(title=f"Runs minus long run ({kind})", ylabel=unit, xticks=x, xticklabels=labels,
               xlim=(-0.6, len(names) - 0.4))
        ax.grid(alpha=0.3)
    # One legend for all panels, between the title and the panels, where it hides no point.
    handles = [h for row in axes for h in row[0].get_legend_handles_labels()[0]]
    labels = [lab for row in axes for lab in row[0].get_legend_handles_labels()[1]]
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.955), ncol=len(labels), fontsize="small")
    v = d["verdict"]
    lo, hi = d["late_window"]
    gap = number(v["largest_average_difference_in_se"])
    fig.suptitle(wrap(f"Ergodicity: averages over runs (steps {lo}-{hi}) and over time agree (largest gap {gap:.1f} SE)"
                      if v["averages_agree"] else
                      f"Averages over runs (steps {lo}-{hi}) and over time DIFFER "
                      f"({v['largest_average_difference_signal']} by {gap:.1f} SE): not converged in {d['steps']} steps"),
                 fontsize="medium")
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    save(fig, out / "averages.png")


def binomial_pmf(n, p):
    """Binomial(n, p) probabilities of 0..n, computed in logs (n can be thousands)."""
    k = np.arange(n + 1)
    if p <= 0.0 or p >= 1.0:
        pmf = np.zeros(n + 1)
        pmf[0 if p <= 0.0 else n] = 1.0
        return pmf
    log = (math.lgamma(n + 1) - np.array([math.lgamma(i + 1) + math.lgamma(n - i + 1) for i in k])
           + k * math.log(p) + (n - k) * math.log1p(-p))
    return np.exp(log)


def floor_law(classes):
    """Occupancy law if every driver chose independently at the realised mean shares: the sum of one
    binomial per class (what the drivers' randomness alone gives at fixed incentives)."""
    pmf = np.array([1.0])
    for c in classes.values():
        pmf = np.convolve(pmf, binomial_pmf(int(c["count"]), float(c["share"])))
    return pmf


def histogram_panel(ax, h, color):
    """The share of steps in each bin; returns the bin edges."""
    edges = np.array(h["edges"], dtype=float)
    counts = np.array(h["counts"], dtype=float)
    share = counts / counts.sum()
    ax.bar(edges[:-1], share, width=np.diff(edges), align="edge", color=color, alpha=0.55, linewidth=0,
           label="this design (one long run)")
    ax.set_ylim(0, 1.6 * share.max())  # room for the legend above the bars
    return edges


def in_bins(pmf, edges):
    """A law on 0, 1, 2, ... summed into the histogram's bins."""
    values = np.arange(pmf.size)
    index = np.searchsorted(edges, values, side="right") - 1
    inside = (index >= 0) & (index < edges.size - 1)
    return np.bincount(index[inside], weights=pmf[inside], minlength=edges.size - 1)


def grid(n):
    cols = min(n, 2)
    return math.ceil(n / cols), cols


def plot_stationary_occupancy(d, out):
    """(c): occupancy histograms with the binomial floor's law, mean, reference and +-std / +-floor."""
    locations = [loc for loc in d["locations"] if d["stationary"].get(f"occupancy.{loc}", {}).get("histogram")]
    if not locations:
        return
    rows, cols = grid(len(locations))
    fig, axes = plt.subplots(rows, cols, figsize=(6.2 * cols, 3.8 * rows), squeeze=False)
    for ax, loc, col in zip(axes.flat, locations, colors(len(locations))):
        st = d["stationary"][f"occupancy.{loc}"]
        sp = d["verdict"]["spread"][loc]
        edges = histogram_panel(ax, st["histogram"], col)
        ax.stairs(in_bins(floor_law(sp["classes"]), edges), edges, color="tab:green", linewidth=1.8,
                  label=f"drivers' randomness alone: std {sp['binomial_floor']:.2f} (the floor)")
        mean, std = st["mean"], st["std"]
        ax.axvline(mean, color=col, linewidth=1.2, label=f"mean {mean:.1f}, std {std:.2f}")
        if loc in d["references"]:
            ax.axvline(float(d["references"][loc]), color="tab:orange", linestyle="--", linewidth=1.5,
                       label=f"reference {float(d['references'][loc]):g}")
        q = st["quantiles"]
        ax.set(xlim=(min(edges[0], mean - 4 * sp["binomial_floor"]), max(edges[-1], mean + 4 * sp["binomial_floor"])),
               xlabel="drivers parked", ylabel="share of steps",
               title=f"{loc}: spread {sp['ratio']:.1f}x the binomial floor; 90% of steps in "
                     f"[{q['0.05']:g}, {q['0.95']:g}]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    for ax in list(axes.flat)[len(locations):]:
        ax.set_visible(False)
    v = d["verdict"]
    fig.suptitle(f"Stationary occupancy over {d['long_steps'] - d['burn_in']} steps of one run: "
                 f"{v['design']} (good within {v['ratio_thresholds']['good']:g}x the floor, herding beyond "
                 f"{v['ratio_thresholds']['herding']:g}x)", fontsize="medium")
    fig.tight_layout()
    save(fig, out / "stationary_occupancy.png")


def plot_stationary_incentive(d, out):
    names = [n for n in d["stationary"] if n.startswith("incentive.") and d["stationary"][n].get("histogram")]
    if not names:
        return
    rows, cols = grid(len(names))
    fig, axes = plt.subplots(rows, cols, figsize=(6.2 * cols, 3.6 * rows), squeeze=False)
    for ax, name, col in zip(axes.flat, names, colors(len(names))):
        st = d["stationary"][name]
        histogram_panel(ax, st["histogram"], col)
        q = st["quantiles"]
        ax.axvline(st["mean"], color=col, linewidth=1.2, label=f"mean {st['mean']:.3g}")
        ax.axvspan(q["0.05"], q["0.95"], color="gray", alpha=0.12, label=f"90% of steps in [{q['0.05']:.3g}, {q['0.95']:.3g}]")
        ax.set(xlabel="incentive offered", ylabel="share of steps",
               title=f"Incentive of {name.split('.', 1)[1]} (std {st['std']:.3g})")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    for ax in list(axes.flat)[len(names):]:
        ax.set_visible(False)
    fig.suptitle(f"Stationary incentives over {d['long_steps'] - d['burn_in']} steps of one run", fontsize="medium")
    fig.tight_layout()
    save(fig, out / "stationary_incentive.png")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", type=Path, help="diagnose output directory (diagnose.json)")
    ap.add_argument("--out", type=Path, help="plot directory (default DIR/plots)")
    args = ap.parse_args()
    out = args.out or args.dir / "plots"
    d = load(args.dir / "diagnose.json")
    plot_convergence(d, out)
    plot_averages(d, out)
    plot_stationary_occupancy(d, out)
    plot_stationary_incentive(d, out)


if __name__ == "__main__":
    run_main(main)
