#!/usr/bin/python3
"""The paper ensemble (abstract plant, lag controllers, one-step delay filters) as a vectorised NumPy model:
the baseline that tools/bench_parallel.py times ergopark against, as a whole process each.

  /usr/bin/python3 tools/paper_numpy.py SCENARIO.yaml OUT_DIR [--runs R] [--steps K] [--seed S]
                                       [--runs-csv FILE [--from-step F]]

Reads the scenario (suburbs with lag controllers and delay filters starting at zero, classes without taste
heterogeneity, no events: what scenarios/paper.yaml is) and writes OUT_DIR/stats.csv with ergopark's
columns and signals (mean, sample std, min, max across runs at every step). All runs advance together:
one array operation per step for the controllers, the logit and the multinomial draws of every class
(NumPy's own generator, so the numbers match ergopark's in distribution, not draw for draw).

--runs-csv FILE also writes each run's means over the window of steps F..K-1 (default F = K / 2, rounded
down: the window `ergopark ensemble` takes), in the long form of ergopark's runs.csv: the header
policy,run,signal,value, policy "controlled", run r the r-th run, and the signals incentive.<suburb>,
error.<suburb>, occupancy.<location> and swing.<suburb> named as in stats.csv (ergopark's runs.csv also has
choices.* and square_error.*, which this file leaves out). One row per run is one independent replication:
what tools/cross_check_paper.py compares ergopark's runs.csv with. Bad input: one line on stderr, exit 2.
"""
import argparse
import os
import sys

import numpy as np
import yaml


def fail(message):
    """Bad input: one line on stderr and exit 2 (ergopark's code for it)."""
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def load(path):
    try:
        with open(path) as f:
            s = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        fail(f"{path}: {str(e).splitlines()[0] if str(e) else type(e).__name__}")
    if not isinstance(s, dict):
        fail(f"{path}: expected a scenario (a YAML map)")
    try:
        if s.get("plant", {}).get("type", "abstract") != "abstract" or s.get("events"):
            fail(f"{path}: the NumPy model runs abstract scenarios without events")
        suburbs = s["suburbs"]
        for sub in suburbs:
            c, f = sub["controller"], sub.get("filter", {"type": "delay", "steps": 1})
            if c["type"] != "lag" or f != {"type": "delay", "steps": 1}:
                fail(f"{path}: suburb {sub['name']}: the NumPy model has lag controllers and 1-step delays")
        classes = s["classes"]
        if any("taste" in c for c in classes):
            fail(f"{path}: the NumPy model has homogeneous classes")
        names = [sub["name"] for sub in suburbs] + [s["city"]]
        utility = np.array([[c["utility"][n] for n in names] for c in classes], dtype=float)
        utility[:, -1] += [c.get("bias", 0.0) for c in classes]
        weight = np.array([c["incentive_weight"] for c in classes], dtype=float)
        missing = [key for key in ("runs", "steps", "seed") if key not in s["ensemble"]]
        if missing:
            fail(f"{path}: ensemble: missing {', '.join(missing)}")
    except (KeyError, IndexError, TypeError, ValueError, AttributeError) as e:
        fail(f"{path}: not a scenario the NumPy model reads ({type(e).__name__}: {e})")
    return s, names, utility, weight


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scenario")
    p.add_argument("out")
    p.add_argument("--runs", type=int)
    p.add_argument("--steps", type=int)
    p.add_argument("--seed", type=int)
    p.add_argument("--runs-csv", metavar="FILE", help="also write each run's window means here (ergopark's runs.csv form)")
    p.add_argument("--from-step", type=int, metavar="F", help="the window's first step (default: steps / 2)")
    a = p.parse_args()
    s, names, utility, weight = load(a.scenario)
    runs = a.runs or s["ensemble"]["runs"]
    steps = a.steps or s["ensemble"]["steps"]
    if a.from_step is not None and a.runs_csv is None:
        fail("--from-step: only with --runs-csv")
    window_from = steps // 2 if a.from_step is None else a.from_step
    if not 0 <= window_from < steps:
        fail(f"--from-step: expected 0..{steps - 1} (the window must hold a step), found {window_from}")
    rng = np.random.default_rng(a.seed if a.seed is not None else s["ensemble"]["seed"])
    suburbs = s["suburbs"]
    m, n_classes = len(suburbs), len(s["classes"])
    reference = np.array([sub["reference"] for sub in suburbs], dtype=float)
    ctl = [sub["controller"] for sub in suburbs]
    alpha, beta, kappa = (np.array([c[key] for c in ctl], dtype=float) for key in ("alpha", "beta", "kappa"))
    counts_per_class = np.array([c["count"] for c in s["classes"]])

    # Lag controller as ergopark builds it: x[k+1] = beta x + e, pi = kappa (beta - alpha) x + kappa e.
    x = np.zeros((runs, m))
    filtered = np.zeros((runs, m + 1))  # one-step delay of the occupancy, starting at zero
    previous = None
    rows = np.empty((steps, 4, 2 * m + (m + 1) * (1 + n_classes) + m))
    # runs.csv's columns of a row: incentive, error, occupancy (suburbs and City), then swing (the last m).
    width = rows.shape[2]
    window_columns = np.r_[0:2 * m + m + 1, width - m:width]
    window_sums = np.zeros((runs, window_columns.size))
    for k in range(steps):
        error = reference - filtered[:, :m]
        incentive = kappa * (beta - alpha) * x + kappa * error
        x = beta * x + error
        if k == 0:  # the paper's random initial conditions: Dirichlet(1, ..., 1) per class and run
            prob = rng.dirichlet(np.ones(m + 1), size=(runs, n_classes))
        else:
            u = utility[None, :, :] + np.concatenate(
                [weight[None, :, None] * incentive[:, None, :], np.zeros((runs, n_classes, 1))], axis=2)
            u -= u.max(axis=2, keepdims=True)
            prob = np.exp(u)
            prob /= prob.sum(axis=2, keepdims=True)
        choices = rng.multinomial(counts_per_class[None, :], prob)  # runs x classes x locations
        occupancy = choices.sum(axis=1)
        swing = np.zeros((runs, m)) if previous is None else np.abs(occupancy[:, :m] - previous)
        previous = occupancy[:, :m]
        filtered = occupancy.astype(float)
        row = np.concatenate([incentive, error, occupancy, choices.reshape(runs, -1), swing], axis=1)
        rows[k] = (row.mean(axis=0), row.std(axis=0, ddof=1), row.min(axis=0), row.max(axis=0))
        if k >= window_from:
            window_sums += row[:, window_columns]

    signals = ([f"incentive.{n}" for n in names[:m]] + [f"error.{n}" for n in names[:m]] +
               [f"occupancy.{n}" for n in names] +
               [f"choices.{c['name']}.{n}" for c in s["classes"] for n in names] + [f"swing.{n}" for n in names[:m]])
    os.makedirs(a.out, exist_ok=True)
    with open(os.path.join(a.out, "stats.csv"), "w") as f:
        f.write("step,signal,mean,std,min,max\n")
        for k in range(steps):
            mean, std, lo, hi = rows[k]
            f.writelines(f"{k},{name},{mean[i]!r},{std[i]!r},{lo[i]!r},{hi[i]!r}\n" for i, name in enumerate(signals))
    if a.runs_csv:
        means = window_sums / (steps - window_from)
        columns = [signals[i] for i in window_columns]
        directory = os.path.dirname(a.runs_csv)
        if directory:
            os.makedirs(directory, exist_ok=True)
        with open(a.runs_csv, "w") as f:
            f.write("policy,run,signal,value\n")
            for r in range(runs):
                f.writelines(f"controlled,{r},{name},{float(means[r, i])!r}\n" for i, name in enumerate(columns))


if __name__ == "__main__":
    main()
