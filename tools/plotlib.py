"""Shared helpers for ergopark's plotting scripts: reading the C++ program's outputs and drawing
mean +/- std bands consistently. Run the scripts with Debian's /usr/bin/python3 (numpy, matplotlib)."""
import csv
import json
import re
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # headless: never needs a display
import matplotlib.pyplot as plt  # noqa: E402  (must follow the backend choice)
import numpy as np  # noqa: E402

DPI = 120


class InputError(Exception):
    """A missing or malformed input file; the scripts report it and exit with status 2."""


def run_main(main):
    """Call main(), turning InputError into a one-line message and exit status 2."""
    try:
        main()
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        sys.exit(2)


def read_table(path, required):
    """Read a CSV into {column: list of strings}; `required` columns must be present (others are
    kept too, so new columns added by the C++ side never break a script)."""
    path = Path(path)
    expected = f"a CSV with header columns {','.join(required)},..."
    if not path.is_file():
        raise InputError(f"{path}: file not found (expected {expected})")
    with path.open(newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise InputError(f"{path}: empty file (expected {expected})")
    header = [h.strip() for h in rows[0]]
    missing = [c for c in required if c not in header]
    if missing:
        raise InputError(f"{path}: header {','.join(header)!r} lacks column(s) {','.join(missing)}")
    body = [r for r in rows[1:] if r]
    for n, r in enumerate(body, start=2):
        if len(r) != len(header):
            raise InputError(f"{path}:{n}: {len(r)} fields, expected {len(header)} as in the header")
    if not body:
        raise InputError(f"{path}: no data rows")
    return {h: [r[i] for r in body] for i, h in enumerate(header)}


def floats(path, table, column):
    """A column as a float array; empty cells become NaN (e.g. the std of a single run)."""
    try:
        return np.array([float(v) if v.strip() else np.nan for v in table[column]])
    except ValueError as e:
        raise InputError(f"{path}: column {column!r} is not numeric ({e})") from None


def read_stats(path):
    """stats.csv (long form step,signal,mean,std,...) -> {signal: (steps, mean, std)} in file order,
    each sorted by step."""
    t = read_table(path, ["step", "signal", "mean", "std"])
    step, mean, std = (floats(path, t, c) for c in ("step", "mean", "std"))
    signal = np.array(t["signal"])
    out = {}
    for name in dict.fromkeys(t["signal"]):  # dict keeps first-appearance order
        idx = np.flatnonzero(signal == name)
        idx = idx[np.argsort(step[idx], kind="stable")]
        out[name] = (step[idx], mean[idx], std[idx])
    return out


def read_json(path):
    """A JSON file, or {} if it does not exist (summary.json is optional for plotting)."""
    path = Path(path)
    if not path.is_file():
        return {}
    try:
        return json.loads(path.read_text())
    except json.JSONDecodeError as e:
        raise InputError(f"{path}: invalid JSON ({e})") from None


def band(ax, x, mean, std, label=None, color="tab:blue", band_color=None, alpha=0.25):
    """Mean line with a shaded one-standard-deviation band (band in the line's colour by default)."""
    # Line first (listed first in legends) but drawn above every band of the axes.
    ax.plot(x, mean, color=color, linewidth=1.2, label=label, zorder=3)
    ax.fill_between(x, mean - std, mean + std, color=band_color or color, alpha=alpha, linewidth=0,
                    label=None if label is None else f"{label} ±1 std", zorder=1)


def reference_line(ax, reference, last_step, **style):
    """A location's reference from summary.json: one number, or [[step, value], ...] (each value in force
    from its step on, as events and profiles change it), drawn up to last_step."""
    if isinstance(reference, list):
        steps = [int(step) for step, _ in reference] + [last_step]
        values = [float(value) for _, value in reference]
        ax.step(steps, values + values[-1:], where="post", **style)
    else:
        ax.axhline(float(reference), **style)


def colors(n):
    """n distinct line colours, starting as the paper does: class 1 blue, class 2 black."""
    base = ["tab:blue", "black", "tab:red", "tab:green", "tab:purple", "tab:brown", "tab:pink",
            "tab:olive", "tab:cyan", "tab:gray"]
    return [base[i % len(base)] for i in range(n)]


def safe(name):
    """A signal part usable in a file name."""
    return re.sub(r"[^\w.-]+", "_", name)


def save(fig, path, tight=True):
    """Write the figure, close it and print the path (one line per file). tight=False for 3D axes,
    whose label extents bbox_inches="tight" underestimates (it crops the z labels)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=DPI, bbox_inches="tight" if tight else None)
    plt.close(fig)
    print(path)


def names(stats, prefix):
    """Suffixes of the signals starting with `prefix`, in file order."""
    return [s[len(prefix):] for s in stats if s.startswith(prefix)]
