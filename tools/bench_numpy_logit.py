#!/usr/bin/python3
"""Benchmark: Swissmetro's test_01 logit (scenarios/estimation/swissmetro-logit.yaml) by hand in NumPy
against `ergopark estimate`, side by side, each timed from reading the file to the standard errors.

The NumPy side is written vectorised with the analytic gradient and Hessian of the logit and maximised
by scipy.optimize's trust-ncg (a Newton-type method, as ergopark's); it also gives the classical and
robust (sandwich) standard errors, which ergopark computes too. ergopark's time is the whole command
(its process start, the model file, LL at zero and with constants only, shares, three report files).
NumPy is timed in this process (read to standard errors) and as a whole command (its interpreter and
imports included, as ergopark's process start is). Each is run --repeat times, interleaved, and the
median wall and CPU times reported: the machines here are noisy.
Not a test (ctest does not run it): tests/unit/estimate_test.cpp checks the estimates against Biogeme.

  /usr/bin/python3 tools/bench_numpy_logit.py --ergopark build/release/src/app/ergopark
"""
import argparse
import pathlib
import statistics
import resource
import subprocess
import sys
import tempfile
import time

import numpy as np
import scipy.optimize

ROOT = pathlib.Path(__file__).resolve().parent.parent
NAMES = ["ASC_CAR", "ASC_TRAIN", "B_TIME", "B_COST"]  # ASC_SM fixed at 0


def read(path):
    with open(path) as f:
        header = f.readline().split()
    data = np.loadtxt(path, skiprows=1)
    return {name: data[:, k] for k, name in enumerate(header)}


def design(c):
    """Regressors x (N x 3 alternatives x 4 parameters), availability and the chosen index, test_01's."""
    keep = ~((((c["PURPOSE"] != 1) * (c["PURPOSE"] != 3) + (c["CHOICE"] == 0)) > 0))
    c = {k: v[keep] for k, v in c.items()}
    n = len(c["CHOICE"])
    x = np.zeros((n, 3, 4))
    x[:, 2, 0] = 1.0                                   # ASC_CAR
    x[:, 0, 1] = 1.0                                   # ASC_TRAIN
    x[:, :, 2] = np.stack([c["TRAIN_TT"], c["SM_TT"], c["CAR_TT"]], axis=1) / 100.0
    x[:, :, 3] = np.stack([c["TRAIN_CO"] * (c["GA"] == 0), c["SM_CO"] * (c["GA"] == 0), c["CAR_CO"]], axis=1) / 100.0
    available = np.stack([c["TRAIN_AV"] * (c["SP"] != 0), c["SM_AV"], c["CAR_AV"] * (c["SP"] != 0)], axis=1) != 0
    chosen = c["CHOICE"].astype(int) - 1
    return x, available, chosen


def estimate(x, available, chosen):
    rows = np.arange(len(chosen))
    xc = x[rows, chosen]

    def probabilities(beta):
        v = np.where(available, x @ beta, -np.inf)
        v -= v.max(axis=1, keepdims=True)
        e = np.exp(v)
        return e / e.sum(axis=1, keepdims=True)

    def negative_ll(beta):
        return -np.log(probabilities(beta)[rows, chosen]).sum()

    def negative_gradient(beta):
        p = probabilities(beta)
        return -(xc - np.einsum("nj,njk->nk", p, x)).sum(axis=0)

    def negative_hessian(beta):
        p = probabilities(beta)
        dx = x - np.einsum("nj,njk->nk", p, x)[:, None, :]
        return np.einsum("nj,njk,njl->kl", p, dx, dx)

    result = scipy.optimize.minimize(negative_ll, np.zeros(4), jac=negative_gradient, hess=negative_hessian,
                                     method="trust-ncg", options={"gtol": 1e-8})
    beta = result.x
    covariance = np.linalg.inv(negative_hessian(beta))
    scores = xc - np.einsum("nj,njk->nk", probabilities(beta), x)
    robust = covariance @ (scores.T @ scores) @ covariance
    return beta, -result.fun, np.sqrt(np.diag(covariance)), np.sqrt(np.diag(robust)), result.nit


def timed(run):
    """Wall and CPU seconds of run(): this process's CPU and its children's (a command's)."""
    wall, cpu, children = time.perf_counter(), time.process_time(), resource.getrusage(resource.RUSAGE_CHILDREN)
    out = run()
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    child_cpu = after.ru_utime + after.ru_stime - children.ru_utime - children.ru_stime
    return time.perf_counter() - wall, time.process_time() - cpu + child_cpu, out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ergopark", help="the ergopark binary")
    parser.add_argument("--data", default=str(ROOT.parent / "shared/data/swissmetro.dat"))
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--numpy-only", action="store_true", help="estimate with NumPy only (timed as a whole command)")
    args = parser.parse_args()
    if args.numpy_only:
        estimate(*design(read(args.data)))
        return
    if not args.ergopark:
        parser.error("--ergopark is required")
    model = ROOT / "scenarios/estimation/swissmetro-logit.yaml"
    times = {"NumPy/SciPy, read to standard errors": [], "NumPy/SciPy, whole command (imports included)": [],
             "ergopark estimate, whole command (three reports written)": []}
    rows = list(times.values())
    with tempfile.TemporaryDirectory(prefix="bench_numpy_logit_") as tmp:
        for _ in range(args.repeat):  # interleaved, so all see the same load
            wall, cpu, (beta, ll, se, robust, iterations) = timed(lambda: estimate(*design(read(args.data))))
            rows[0].append((wall, cpu))
            rows[1].append(timed(lambda: subprocess.run([sys.executable, __file__, "--numpy-only", "--data", args.data],
                                                        check=True))[:2])
            rows[2].append(timed(lambda: subprocess.run(
                [args.ergopark, "estimate", args.data, "--model", str(model), "--out", str(pathlib.Path(tmp) / "out"),
                 "--overwrite"], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))[:2])
    print(f"NumPy/SciPy trust-ncg: LL {ll:.3f} in {iterations} iterations")
    print(f"{'parameter':<10} {'estimate':>10} {'std err':>9} {'robust':>9}")
    for k, name in enumerate(NAMES):
        print(f"{name:<10} {beta[k]:>10.5f} {se[k]:>9.4f} {robust[k]:>9.4f}")
    print(f"median of {args.repeat} runs, interleaved:")
    medians = {what: (statistics.median(w for w, _ in runs), statistics.median(c for _, c in runs)) for what, runs in times.items()}
    for what, (wall, cpu) in medians.items():
        print(f"  {what:<58} wall {wall:.3f} s, CPU {cpu:.3f} s")
    ergopark_wall, ergopark_cpu = medians["ergopark estimate, whole command (three reports written)"]
    command_wall, command_cpu = medians["NumPy/SciPy, whole command (imports included)"]
    print(f"whole commands, NumPy/SciPy over ergopark: wall {command_wall / ergopark_wall:.1f}x, CPU {command_cpu / ergopark_cpu:.1f}x")


if __name__ == "__main__":
    main()
