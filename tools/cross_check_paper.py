#!/usr/bin/python3
"""Cross-check ergopark's paper loop against tools/paper_numpy.py, an independent NumPy model, in distribution.

  /usr/bin/python3 tools/cross_check_paper.py --ergopark BIN --scenario S.yaml [--numpy-scenario P.yaml]
                                              --out DIR [--runs N] [--steps K] [--seed SEED]
  /usr/bin/python3 tools/cross_check_paper.py --self-test --ergopark BIN --scenario scenarios/paper.yaml --out DIR

The regression test pins ergopark's numbers draw for draw, but its one check against the paper (long-run
occupancy within 3 vehicles) lets wrong loops through. This script asks a stronger question: could
ergopark's runs and the NumPy model's runs come from one distribution? The two programs share no code and
no random numbers (ergopark draws from its own generators, the NumPy model from NumPy's, with another
seed), so their runs are independent replications of whatever loop each one implements. It runs

  BIN ensemble S --out DIR/ergopark --runs N --steps K --seed SEED -q --overwrite
  paper_numpy.py P DIR/numpy --runs N --steps K --seed SEED+1 --runs-csv DIR/numpy/runs.csv   (P: default S)

and compares two families of statistics, every one a z that is about standard normal when the loops agree:

(a) runs: each run's mean over steps K/2..K-1 (runs.csv on both sides) of every occupancy.* and
    incentive.* signal, 5 signals, one independent observation a run. Their means by Welch's t,
    (m1 - m2) / sqrt(s1^2/n1 + s2^2/n2), read as a normal z (at N >= 100 a side its degrees of freedom
    exceed 150); their spreads by z = ln(s1 / s2) / sqrt(v1 + v2), v = (2/(n-1) + kurt/n) / 4 the large-sample
    variance of ln s, kurt the pooled excess kurtosis of the two samples (taken as 0 when below: never
    narrower than normal theory; the window means measure -0.7..0.2).
(b) steps: at every step 0..K-1 the ensemble mean and std of every occupancy.* signal (stats.csv on both
    sides; std the sample std across runs), 3 signals. Means: z = (m1 - m2) / sqrt(s1^2/n1 + s2^2/n2).
    Stds: z = (s1 - s2) / sqrt(se1^2 + se2^2), se = s sqrt(2/(n-1) + kurt/n) / 2, which is normal theory's
    s / sqrt(2(n-1)) at kurt = 0. It must not be taken at 0 here: the paper's logit is so sharp that at a
    step nearly everyone parks in one place, so a step's occupancy across runs sits near 0 and 100, and
    where 100 is rare (suburb1 at step 4: mean 6.5) the excess kurtosis reaches 11, making normal theory's
    se 2.5 times too small (with it the correct loop failed at 2 of 40 seeds, 2000 runs x 400 steps). stats.csv has no fourth moments,
    but its min and max bound them: with D = max(mean - min, max - mean), sum (x - m)^4 <= D^2 sum (x - m)^2,
    so kurt <= D^2 / m2 - 3, exact for two-point samples. kurt is the larger of the two sides' bounds, at
    least 0.

Thresholds: each family's |z| must stay below Bonferroni's two-sided threshold at ALPHA / 2 over its count
of tests, so a correct loop fails the whole check with probability at most ALPHA = 1e-3. At the defaults
(N = 4000, K = 1000): (a) 10 tests, |z| < 4.06; (b) 6000 tests (3 signals x 2 x 1000 steps), |z| < 5.36.
Steps a few apart are nearly independent here (the oscillation decorrelates fast), so Bonferroni is close
to exact: over 15 seeds of the correct loop the largest step |z| had median 3.7 and maximum 4.6.

Prints the worst discrepancies (largest |z| / threshold first) and a verdict. Exit 0 consistent, 1 not,
2 on bad input (missing files, a program that fails, outputs of the wrong shape).

--self-test runs the correct loop (S against the NumPy model of P = S) and four wrong loops the script
writes into DIR/scenarios from S, each against the same NumPy result: 2-step delay filters on both suburbs,
alpha of opposite sign on both, suburb2's beta 0.9 instead of 0.99, 2-step moving average filters on both.
All four land within 3 vehicles of the paper's long-run occupancy. Exit 0 only if the correct loop passes
and all four fail.
"""
import argparse
import copy
import csv
import math
import os
import statistics
import subprocess
import sys
import time

import numpy as np
import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from runs_csv import InputError, read_runs  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The interpreter running this script (it imports NumPy and PyYAML too) runs the model.
NUMPY_MODEL = [sys.executable, os.path.join(ROOT, "tools", "paper_numpy.py")]

# A correct loop fails the check (either family) with probability at most ALPHA, split evenly between
# families (a) and (b). The seeds are fixed, so the check is deterministic: ALPHA bounds the chance that
# they are seeds at which a correct loop fails. 1e-3 costs little power: the weakest wrong loop still
# fails at 18 times (a)'s threshold.
ALPHA = 1e-3
# Below this many runs a side Welch's t is not close enough to normal at these thresholds: at 100 runs
# its degrees of freedom exceed 150, where t's quantile is 4.18 against the normal's 4.06 (at 4000: 4.06).
MIN_RUNS = 100
# Defaults, the self-test's: chosen so the weakest wrong loop (alpha flipped) fails with a wide margin, its
# (a) |z| about 70 against 4.06, the strongest correct-loop |z| staying near 3, and the whole self-test
# (NumPy 4000 x 1000 once, ergopark five times) taking 8-10 s wall, 7.5 s CPU, on this 2-core machine at load 3.5-5.
DEFAULT_RUNS = 4000
DEFAULT_STEPS = 1000




def threshold(tests, alpha):
    """Bonferroni's two-sided |z| threshold for `tests` tests at family-wise level `alpha`."""
    return statistics.NormalDist().inv_cdf(1.0 - alpha / (2.0 * tests))


def controlled_runs(path, runs):
    """runs.csv -> {signal: array by run} of policy controlled; checks runs 0..runs-1 are all there."""
    signals = read_runs(path).get("controlled", {})
    for signal, x in signals.items():
        if len(x) != runs:
            raise InputError(f"{path}: {signal}: expected runs 0..{runs - 1} of policy controlled, found {len(x)}")
    if not signals:
        raise InputError(f"{path}: no rows of policy controlled")
    return {signal: np.array(x) for signal, x in signals.items()}


def read_stats(path, steps):
    """stats.csv -> {signal: (mean, std, min, max) arrays by step}; checks steps 0..steps-1 are all there."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: file not found (expected a stats.csv)")
    values = {}
    with open(path, newline="") as f:
        rows = csv.reader(f)
        header = next(rows, None)
        if header != ["step", "signal", "mean", "std", "min", "max"]:
            raise InputError(f"{path}:1: expected the header step,signal,mean,std,min,max, found {header}")
        for n, row in enumerate(rows, start=2):
            try:
                values.setdefault(row[1], {})[int(row[0])] = tuple(float(v) for v in row[2:6])
            except (ValueError, IndexError):
                raise InputError(f"{path}:{n}: expected step,signal,mean,std,min,max with a whole step and numbers") from None
    out = {}
    for signal, by_step in values.items():
        if sorted(by_step) != list(range(steps)):
            raise InputError(f"{path}: {signal}: expected steps 0..{steps - 1}, found {len(by_step)}")
        out[signal] = tuple(np.array([by_step[k][i] for k in range(steps)]) for i in range(4))
    return out


def run(cmd, what):
    """Runs a command; its failure is bad input (exit 2), told in one line with its last line on stderr."""
    try:
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    except OSError as e:
        raise InputError(f"{what}: {e}") from None
    if p.returncode != 0:
        last = (p.stderr.strip().splitlines() or ["(no message)"])[-1]
        raise InputError(f"{what} exited {p.returncode}: {last}")


def run_ergopark(binary, scenario, out, runs, steps, seed):
    # --overwrite: DIR/<case>/ergopark is this script's own directory, rewritten by every check.
    run([binary, "ensemble", scenario, "--out", out, "--runs", str(runs), "--steps", str(steps), "--seed", str(seed),
         "-q", "--overwrite"], f"ergopark ensemble {scenario}")
    return out


def run_numpy(scenario, out, runs, steps, seed):
    run(NUMPY_MODEL + [scenario, out, "--runs", str(runs), "--steps", str(steps), "--seed", str(seed),
                       "--runs-csv", os.path.join(out, "runs.csv")], f"paper_numpy.py {scenario}")
    return out


def excess_kurtosis(x):
    d = x - x.mean()
    return float((d ** 4).mean() / (d ** 2).mean() ** 2 - 3.0) if d.any() else 0.0


def kurtosis_bound(mean, std, lo, hi, n):
    """The most a sample's excess kurtosis can be, given its mean, std, min and max (what stats.csv holds).

    With D = max |x - mean| = max(mean - min, max - mean), sum (x - mean)^4 <= D^2 sum (x - mean)^2, so
    m4 / m2^2 <= D^2 / m2 (m2 = std^2 (n-1)/n, the biased variance). Equality for a sample on two points,
    which a step of the paper's all-or-nothing loop nearly is; far below 0 where mass sits at both ends.
    """
    m2 = std ** 2 * (n - 1) / n
    d = np.maximum(mean - lo, hi - mean)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(m2 > 0, d ** 2 / np.where(m2 > 0, m2, 1.0) - 3.0, 0.0)


def z_of(difference, se):
    """difference / se; no difference at no spread is 0, a difference at no spread infinite."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(se > 0, difference / np.where(se > 0, se, 1.0), np.where(difference == 0, 0.0, np.inf))


class Comparison:
    """Every z of one ergopark result against one NumPy result of as many runs and steps, and the verdict."""

    def __init__(self, ergopark_dir, numpy_dir, runs, steps):
        e_runs, p_runs = (controlled_runs(os.path.join(d, "runs.csv"), runs) for d in (ergopark_dir, numpy_dir))
        e_stats, p_stats = (read_stats(os.path.join(d, "stats.csv"), steps) for d in (ergopark_dir, numpy_dir))
        occupancy = [s for s in p_runs if s.startswith("occupancy.")]
        window_signals = occupancy + [s for s in p_runs if s.startswith("incentive.")]
        missing = [s for s in window_signals if s not in e_runs or s not in e_stats or s not in p_stats]
        if not occupancy or missing:
            raise InputError(f"{ergopark_dir}: expected the NumPy model's signals ({', '.join(window_signals) or 'occupancy.*'}), "
                             f"missing {', '.join(missing) or 'occupancy.*'}")
        window = f"{steps // 2}..{steps - 1}"
        self.rows = []  # (family, test, signal, step or window, ergopark, NumPy, z)
        n = float(runs)
        # (a) Each run's window mean, one independent observation a run on either side.
        for s in window_signals:
            x, y = e_runs[s], p_runs[s]
            s1, s2 = x.std(ddof=1), y.std(ddof=1)
            z = float(z_of(np.float64(x.mean() - y.mean()), np.float64(math.sqrt((s1 ** 2 + s2 ** 2) / n))))
            self.rows.append(("runs", "mean", s, window, x.mean(), y.mean(), z))
            kurt = max(0.0, excess_kurtosis(np.concatenate([x - x.mean(), y - y.mean()])))
            v = 2 * (2.0 / (n - 1) + kurt / n) / 4.0
            z = math.log(s1 / s2) / math.sqrt(v) if s1 > 0 and s2 > 0 else (0.0 if s1 == s2 else math.inf)
            self.rows.append(("runs", "sd", s, window, s1, s2, z))
        # (b) Every step's ensemble mean and std of each occupancy, across the runs.
        for s in occupancy:
            (m1, s1, lo1, hi1), (m2, s2, lo2, hi2) = e_stats[s], p_stats[s]
            z_mean = z_of(m1 - m2, np.sqrt((s1 ** 2 + s2 ** 2) / n))
            # Var(s^2) = sigma^4 (2/(n-1) + kurt/n), so se(s) = s sqrt(2/(n-1) + kurt/n) / 2 (delta method).
            kurt = np.maximum(0.0, np.maximum(kurtosis_bound(m1, s1, lo1, hi1, n), kurtosis_bound(m2, s2, lo2, hi2, n)))
            z_std = z_of(s1 - s2, np.sqrt((s1 ** 2 + s2 ** 2) * (2 / (n - 1) + kurt / n)) / 2)
            for k in range(steps):
                self.rows.append(("steps", "mean", s, k, m1[k], m2[k], float(z_mean[k])))
                self.rows.append(("steps", "std", s, k, s1[k], s2[k], float(z_std[k])))
        self.count = {f: sum(1 for r in self.rows if r[0] == f) for f in ("runs", "steps")}
        self.threshold = {f: threshold(c, ALPHA / 2) for f, c in self.count.items()}
        # NaN (a NaN in either output) counts as the largest discrepancy there is.
        self.max_z = {f: max(math.inf if math.isnan(r[6]) else abs(r[6]) for r in self.rows if r[0] == f) for f in self.count}
        self.worst = sorted(self.rows, key=lambda r: -(math.inf if math.isnan(r[6]) else abs(r[6])) / self.threshold[r[0]])
        self.consistent = all(self.max_z[f] < self.threshold[f] for f in self.count)

    def score(self):
        """The largest |z| / threshold of both families: below 1 is consistent."""
        return max(self.max_z[f] / self.threshold[f] for f in self.max_z)

    def table(self, rows=10):
        lines = ["| family | test | signal | step | ergopark | NumPy | z | threshold |",
                 "|---|---|---|---:|---:|---:|---:|---:|"]
        for family, test, signal, where, a, b, z in self.worst[:rows]:
            lines.append(f"| {family} | {test} | {signal} | {where} | {a:.4g} | {b:.4g} | {z:+.2f} | {self.threshold[family]:.2f} |")
        return "\n".join(lines)

    def verdict(self):
        parts = [f"{f}: max |z| {self.max_z[f]:.2f} {'<' if self.max_z[f] < self.threshold[f] else '>='} "
                 f"{self.threshold[f]:.2f} over {self.count[f]} tests" for f in ("runs", "steps")]
        return f"{'consistent' if self.consistent else 'INCONSISTENT'} ({'; '.join(parts)}; family-wise alpha {ALPHA:g})"


def wrong_scenarios(scenario, directory):
    """The four wrong loops: copies of `scenario` with one change each, written into `directory`."""
    try:
        with open(scenario) as f:
            base = yaml.safe_load(f)
        paper_shape = len(base["suburbs"]) == 2 and all(
            sub["controller"]["type"] == "lag" and "alpha" in sub["controller"] and "beta" in sub["controller"]
            for sub in base["suburbs"])
    except (OSError, yaml.YAMLError, KeyError, IndexError, TypeError):
        paper_shape = False
    if not paper_shape:
        raise InputError(f"{scenario}: --self-test expects the paper's shape, two suburbs with lag controllers")

    def delay2(s):
        for sub in s["suburbs"]:
            sub["filter"] = {"type": "delay", "steps": 2}

    def alpha_flipped(s):
        for sub in s["suburbs"]:
            sub["controller"]["alpha"] = -sub["controller"]["alpha"]

    def beta2_low(s):
        s["suburbs"][1]["controller"]["beta"] = 0.9

    def moving_average2(s):
        for sub in s["suburbs"]:
            sub["filter"] = {"type": "moving_average", "steps": 2}

    out = {}
    os.makedirs(directory, exist_ok=True)
    for name, change, what in (("delay2", delay2, "2-step delay filters on both suburbs"),
                               ("alpha_flipped", alpha_flipped, "alpha of opposite sign on both suburbs"),
                               ("beta2_low", beta2_low, "suburb2's beta 0.9 instead of 0.99"),
                               ("moving_average2", moving_average2, "2-step moving average filters on both suburbs")):
        s = copy.deepcopy(base)
        change(s)
        s["name"] = f"{base.get('name', 'paper')}-{name.replace('_', '-')}"
        s["description"] = f"A wrong loop for tools/cross_check_paper.py --self-test: {what}."
        path = os.path.join(directory, f"{name}.yaml")
        with open(path, "w") as f:
            f.write(f"# Written by tools/cross_check_paper.py --self-test from {scenario}: {what}.\n"
                    "# A wrong loop: the cross-check against the NumPy model must fail it.\n")
            yaml.safe_dump(s, f, sort_keys=False)
        out[name] = (path, what)
    return out


def plant_of(scenario):
    """The scenario's plant type ("abstract" when it names none), or an InputError if it is no YAML map."""
    try:
        with open(scenario) as f:
            s = yaml.safe_load(f)
        plant = s.get("plant", {})
        return plant.get("type", "abstract") if isinstance(plant, dict) else plant
    except (OSError, yaml.YAMLError, AttributeError) as e:
        raise InputError(f"{scenario}: expected a scenario file, a YAML map ({type(e).__name__})") from None


def self_test(a):
    numpy_dir = run_numpy(a.numpy_scenario or a.scenario, os.path.join(a.out, "numpy"), a.runs, a.steps, a.seed + 1)
    cases = {"correct": (a.scenario, "the scenario itself")} | wrong_scenarios(a.scenario, os.path.join(a.out, "scenarios"))
    results = {}
    for name, (scenario, what) in cases.items():
        c = Comparison(run_ergopark(a.ergopark, scenario, os.path.join(a.out, name, "ergopark"), a.runs, a.steps, a.seed),
                       numpy_dir, a.runs, a.steps)
        results[name] = c
        print(f"## {name}: {what}\n\n{c.table(5)}\n\n{c.verdict()}\n", flush=True)
    print("| loop | expected | runs: max abs z | steps: max abs z | max z / threshold | verdict |")
    print("|---|---|---:|---:|---:|---|")
    ok = True
    for name, c in results.items():
        good = c.consistent == (name == "correct")
        ok &= good
        print(f"| {name} | {'pass' if name == 'correct' else 'fail'} | {c.max_z['runs']:.2f} | {c.max_z['steps']:.2f} | "
              f"{c.score():.2f} | {'passes' if c.consistent else 'fails'}{'' if good else ' (WRONG)'} |")
    t = results["correct"].threshold
    print(f"\nself-test {'passed' if ok else 'FAILED'}: {a.runs} runs x {a.steps} steps, seed {a.seed} (NumPy {a.seed + 1}); "
          f"thresholds |z| < {t['runs']:.2f} (runs), {t['steps']:.2f} (steps)")
    return 0 if ok else 1


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--ergopark", required=True, metavar="BIN", help="the ergopark binary")
    p.add_argument("--scenario", required=True, metavar="S.yaml", help="the scenario ergopark runs")
    p.add_argument("--numpy-scenario", metavar="P.yaml", help="the scenario the NumPy model runs (default: --scenario)")
    p.add_argument("--out", required=True, metavar="DIR", help="written: DIR/ergopark and DIR/numpy (--self-test: DIR/<loop>/...)")
    p.add_argument("--runs", type=int, default=DEFAULT_RUNS, metavar="N", help=f"runs a side (default {DEFAULT_RUNS}, at least {MIN_RUNS})")
    p.add_argument("--steps", type=int, default=DEFAULT_STEPS, metavar="K", help=f"steps a run (default {DEFAULT_STEPS}, at least 2)")
    p.add_argument("--seed", type=int, default=1, help="ergopark's seed; the NumPy model's is SEED + 1 (default 1)")
    p.add_argument("--self-test", action="store_true", help="the correct loop must pass and four wrong loops fail")
    a = p.parse_args()
    try:
        if a.runs < MIN_RUNS:
            raise InputError(f"--runs: expected at least {MIN_RUNS} (Welch's t is read as a normal z), found {a.runs}")
        if a.steps < 2:
            raise InputError(f"--steps: expected at least 2 (the window is steps K/2..K-1), found {a.steps}")
        if a.seed < 0:
            raise InputError(f"--seed: expected a seed of 0 or more, found {a.seed}")
        for path, option in ((a.ergopark, "--ergopark"), (a.scenario, "--scenario"), (a.numpy_scenario, "--numpy-scenario")):
            if path is not None and not os.path.isfile(path):
                raise InputError(f"{option}: {path}: file not found")
        # The NumPy model is the abstract plant; a SUMO scenario would also keep ergopark busy for hours.
        if (plant := plant_of(a.scenario)) != "abstract":
            raise InputError(f"--scenario: {a.scenario}: expected an abstract plant (what the NumPy model is), found {plant}")
        os.makedirs(a.out, exist_ok=True)
        start = time.perf_counter()
        if a.self_test:
            code = self_test(a)
        else:
            numpy_dir = run_numpy(a.numpy_scenario or a.scenario, os.path.join(a.out, "numpy"), a.runs, a.steps, a.seed + 1)
            c = Comparison(run_ergopark(a.ergopark, a.scenario, os.path.join(a.out, "ergopark"), a.runs, a.steps, a.seed),
                           numpy_dir, a.runs, a.steps)
            print(f"{a.runs} runs x {a.steps} steps: ergopark on {a.scenario} (seed {a.seed}) against the NumPy model on "
                  f"{a.numpy_scenario or a.scenario} (seed {a.seed + 1})\n\n{c.table()}\n\n{c.verdict()}")
            code = 0 if c.consistent else 1
        print(f"({time.perf_counter() - start:.1f} s)")
        return code
    except (InputError, OSError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
