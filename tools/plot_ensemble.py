#!/usr/bin/python3
"""Plot an `ergopark ensemble` result directory: the paper's Figs. 3 and 5-10, generalised to any
number of suburbs and driver classes (names are discovered from the files, never hard-coded).

    /usr/bin/python3 tools/plot_ensemble.py DIR [--probabilities FILE] [--class NAME] [--out PLOTDIR]

Reads DIR/stats.csv (required), DIR/summary.json (optional: "references" {location: value} adds
dashed reference lines to occupancy.png) and a probabilities CSV from `ergopark probabilities`
(default DIR/probabilities.csv if present). Writes PNGs to PLOTDIR (default DIR/plots):
choices_<suburb>, incentive_<suburb>, error_<suburb>, occupancy, metrics (if metric.* signals
exist) and fig3_probabilities. Exit status 2 on missing or malformed input.
"""
import argparse
import math
from pathlib import Path

import numpy as np

from plotlib import (InputError, band, colors, floats, plt, read_json, read_stats, read_table, reference_line, run_main,
                     safe, save)

STEP = "step k"


def names(stats, prefix):
    """Suffixes of the signals starting with `prefix`, in file order."""
    return [s[len(prefix):] for s in stats if s.startswith(prefix)]


def figure(title, ylabel):
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.set(title=title, xlabel=STEP, ylabel=ylabel)
    ax.grid(alpha=0.3)
    return fig, ax


def plot_choices(stats, suburbs, out):
    """Figs. 5-6: per suburb, mean drivers of each class choosing it (classes are the middle part
    of choices.<class>.<suburb>, matched against the known suburb so dotted names stay intact)."""
    for j, s in enumerate(suburbs, start=1):
        classes = [c[: -len(s) - 1] for c in names(stats, "choices.") if c.endswith("." + s)]
        if not classes:
            continue
        fig, ax = figure(f"Mean number of drivers choosing Suburb {j} ({s})", "drivers")
        for c, col in zip(classes, colors(len(classes))):
            band(ax, *stats[f"choices.{c}.{s}"], label=c, color=col, alpha=0.15)
        ax.legend()
        save(fig, out / f"choices_{safe(s)}.png")


def plot_controller(stats, suburbs, out, kind):
    """Figs. 7-10: controller output (incentive) or input (error), blue mean and orange band."""
    for j, s in enumerate(suburbs, start=1):
        sig = stats.get(f"{kind}.{s}")
        if sig is None:
            continue
        if kind == "incentive":
            fig, ax = figure(f"Output $\\pi_{{{j}}}$ of controller $C_{{{j}}}$ ({s})", "incentive")
        else:
            fig, ax = figure(f"Input $e_{{{j}}}$ of controller $C_{{{j}}}$ ({s})", "error (drivers)")
            ax.axhline(0, color="gray", linestyle="--", linewidth=1)
        band(ax, *sig, label="mean", color="tab:blue", band_color="tab:orange", alpha=0.35)
        ax.legend()
        save(fig, out / f"{kind}_{safe(s)}.png")


def plot_occupancy(stats, references, out):
    """Overview: one panel per location (overlaid bands would hide each other), with the
    reference as a dashed line where summary.json gives one."""
    locations = names(stats, "occupancy.")
    if not locations:
        return
    fig, axes = plt.subplots(len(locations), 1, figsize=(7, 2.4 * len(locations)), sharex=True, squeeze=False)
    for ax, loc, col in zip(axes[:, 0], locations, colors(len(locations))):
        band(ax, *stats[f"occupancy.{loc}"], label="mean", color=col, alpha=0.2)
        if loc in references:
            reference_line(ax, references[loc], int(stats[f"occupancy.{loc}"][0][-1]), color="tab:orange", linestyle="--",
                           linewidth=1.5, label="reference")
        ax.set(title=f"Occupancy of {loc}", ylabel="drivers")
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small", loc="upper right")
    axes[-1, 0].set_xlabel(STEP)
    fig.suptitle("Mean occupancy per location")
    fig.tight_layout()
    save(fig, out / "occupancy.png")


def plot_metrics(stats, out):
    metrics = names(stats, "metric.")
    if not metrics:
        return
    fig, axes = plt.subplots(len(metrics), 1, figsize=(7, 2.6 * len(metrics)), sharex=True, squeeze=False)
    for ax, m in zip(axes[:, 0], metrics):
        band(ax, *stats[f"metric.{m}"], label="mean")
        ax.set(title=m, ylabel=m)
        ax.grid(alpha=0.3)
        ax.legend(fontsize="small")
    axes[-1, 0].set_xlabel(STEP)
    fig.tight_layout()
    save(fig, out / "metrics.png")


def plot_probabilities(path, cls, out):
    """Fig. 3: one class's choice probabilities (and their sum, which must be 1) vs the incentives:
    3D surfaces over the first two suburbs' incentives, or curves if there is only one."""
    t = read_table(path, ["class"])
    inc = [c for c in t if c.startswith("incentive.")][:2]
    probs = [c for c in t if c.startswith("p.")]
    if not inc or not probs:
        raise InputError(f"{path}: expected columns class,incentive.<suburb>[,incentive.<suburb>],p.<location>...")
    classes = list(dict.fromkeys(t["class"]))
    cls = cls or classes[0]
    if cls not in classes:
        raise InputError(f"{path}: no class {cls!r}; classes are {', '.join(classes)}")
    rows = np.array(t["class"]) == cls
    x = [floats(path, t, c)[rows] for c in inc]
    p = {c[2:]: floats(path, t, c)[rows] for c in probs}
    p["sum"] = np.sum(list(p.values()), axis=0)
    label = [f"$\\pi_{{{j}}}$ ({c[len('incentive.'):]})" for j, c in enumerate(inc, start=1)]
    title = f"Choice probabilities vs incentives (class {cls})"

    if len(inc) == 1:
        fig, ax = plt.subplots(figsize=(7, 4))
        order = np.argsort(x[0])
        for (name, v), col in zip(p.items(), colors(len(p))):
            ax.plot(x[0][order], v[order], color=col, linestyle="--" if name == "sum" else "-", label=name)
        ax.set(title=title, xlabel=label[0], ylabel="probability", ylim=(-0.02, 1.05))
        ax.grid(alpha=0.3)
        ax.legend()
        fig.tight_layout()
    else:
        # Pivot the long-form rows onto the (pi_1, pi_2) grid rather than trusting the row order.
        xs, ix = np.unique(x[0], return_inverse=True)
        ys, iy = np.unique(x[1], return_inverse=True)
        if len(ix) != len(xs) * len(ys) or len(set(zip(ix, iy))) != len(ix):
            raise InputError(f"{path}: class {cls!r} rows do not form a full {inc[0]} x {inc[1]} grid")
        X, Y = np.meshgrid(xs, ys, indexing="ij")
        cols = 2
        fig = plt.figure(figsize=(9, 4 * math.ceil(len(p) / cols)))
        for k, (name, v) in enumerate(p.items(), start=1):
            Z = np.empty(X.shape)
            Z[ix, iy] = v
            ax = fig.add_subplot(math.ceil(len(p) / cols), cols, k, projection="3d")
            # rcount/ccount = grid size: the default 50-point downsampling aliases steep logit edges.
            ax.plot_surface(X, Y, Z, cmap="viridis", vmin=0, vmax=1, linewidth=0, rcount=len(xs), ccount=len(ys))
            ax.set_box_aspect(None, zoom=0.9)  # leaves room for the z label
            ax.set(title="sum of probabilities" if name == "sum" else f"$p$ {name}",
                   xlabel=label[0], ylabel=label[1], zlabel="probability", zlim=(0, 1.05))
        fig.suptitle(title)
        fig.subplots_adjust(left=0, right=0.95, bottom=0.03, top=0.92, wspace=0.1)
    save(fig, out / "fig3_probabilities.png", tight=len(inc) == 1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("dir", type=Path, help="ensemble output directory (stats.csv, summary.json)")
    ap.add_argument("--probabilities", type=Path, help="probabilities CSV (default DIR/probabilities.csv if present)")
    ap.add_argument("--class", dest="cls", help="driver class for the probabilities figure (default: the first)")
    ap.add_argument("--out", type=Path, help="plot directory (default DIR/plots)")
    args = ap.parse_args()
    out = args.out or args.dir / "plots"

    stats = read_stats(args.dir / "stats.csv")
    if not any(s.split(".", 1)[0] in ("incentive", "error", "occupancy", "choices", "metric") for s in stats):
        raise InputError(f"{args.dir / 'stats.csv'}: no incentive.*, error.*, occupancy.*, choices.* or metric.* signals")
    references = read_json(args.dir / "summary.json").get("references", {})
    suburbs = list(dict.fromkeys(names(stats, "incentive.") + names(stats, "error.")))

    probabilities = args.probabilities or args.dir / "probabilities.csv"
    if args.probabilities or probabilities.is_file():
        plot_probabilities(probabilities, args.cls, out)  # first: a bad --class fails before other output
    plot_choices(stats, suburbs, out)
    plot_controller(stats, suburbs, out, "incentive")
    plot_controller(stats, suburbs, out, "error")
    plot_occupancy(stats, references, out)
    plot_metrics(stats, out)


if __name__ == "__main__":
    run_main(main)
