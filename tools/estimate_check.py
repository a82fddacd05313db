#!/usr/bin/python3
"""Cross-check `ergopark estimate` on multinomial logits with an independent NumPy/SciPy estimator.

    /usr/bin/python3 tools/estimate_check.py --ergopark BIN --data DATA --out DIR MODEL.yaml ...

For each model file (a logit: no `random:`), runs `ergopark estimate DATA --model MODEL --out DIR/<name>`,
and estimates the same model here: the expressions evaluated by NumPy over the data's columns (so muParser
is not what is checked against itself), the log-likelihood maximised by SciPy's trust-region Newton
(trust-exact) on a vectorised likelihood, the robust errors as the sandwich over the individuals' scores
(clustered by the panel column when there is one) and WESML weights rescaled to sum to the observations.
Tolerances: LL 1e-4, estimates 1e-5 absolute, standard errors 1e-4 relative. Prints one line per model
and the time of each side; exit 1 on a mismatch, 77 (a skip for ctest) when DATA is absent.
"""
import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import yaml
from scipy.optimize import minimize

SKIP = 77
FUNCTIONS = {"log": np.log, "ln": np.log, "exp": np.exp, "sqrt": np.sqrt, "abs": np.abs}


def read_data(path):
    with open(path) as f:
        header = f.readline()
    delimiter = "," if "," in header else None
    names = [n.strip() for n in header.split(delimiter)]
    values = np.loadtxt(path, skiprows=1, delimiter=delimiter, ndmin=2)
    return {n: values[:, i] for i, n in enumerate(names)}


def evaluate(expression, columns, rows):
    value = eval(str(expression), {"__builtins__": {}}, {**FUNCTIONS, **columns})  # noqa: S307 (our own model files)
    return np.broadcast_to(np.asarray(value, dtype=float), (rows,)).astype(float)


def python_estimate(model, columns):
    rows = len(next(iter(columns.values())))
    keep = np.ones(rows, bool)
    if "exclude" in model:
        keep = evaluate(model["exclude"], columns, rows) == 0
    cols = {n: v[keep] for n, v in columns.items()}
    n = int(keep.sum())
    names = list(model["parameters"])
    spec = {k: (v if isinstance(v, dict) else {"start": v}) for k, v in model["parameters"].items()}
    free = [k for k in names if not spec[k].get("fixed", False)]
    alternatives = model["alternatives"]
    x = np.zeros((n, len(alternatives), len(names)))
    available = np.zeros((n, len(alternatives)), bool)
    for j, a in enumerate(alternatives):
        available[:, j] = evaluate(a.get("available", 1), cols, n) != 0
        for p, e in a["utility"].items():
            x[:, j, names.index(p)] += evaluate(e, cols, n)
    chosen = np.array([[a["id"] for a in alternatives].index(c) for c in cols[model["choice"]]])
    weight = np.ones(n)
    if "weight" in model:
        weight = evaluate(model["weight"], cols, n)
        weight *= n / weight.sum()
    fixed = np.array([spec[k].get("start", 0.0) for k in names])
    index = [names.index(k) for k in free]

    def parts(beta):
        theta = fixed.copy()
        theta[index] = beta
        v = np.where(available, x @ theta, -np.inf)
        v -= v.max(axis=1, keepdims=True)
        p = np.exp(v)
        p /= p.sum(axis=1, keepdims=True)
        xf = x[:, :, index]
        xbar = np.einsum("nj,njk->nk", p, xf)
        scores = weight[:, None] * (xf[np.arange(n), chosen] - xbar)
        ll = np.sum(weight * np.log(p[np.arange(n), chosen]))
        d = xf - xbar[:, None, :]
        hessian = -np.einsum("n,nj,njk,njl->kl", weight, p, d, d)
        return ll, scores, hessian

    result = minimize(lambda b: -parts(b)[0], np.zeros(len(free)), jac=lambda b: -parts(b)[1].sum(axis=0),
                      hess=lambda b: -parts(b)[2], method="trust-exact", options={"gtol": 1e-10})
    ll, scores, hessian = parts(result.x)
    if "panel" in model:
        ids = cols[model["panel"]]
        _, group = np.unique(ids, return_inverse=True)
        clustered = np.zeros((group.max() + 1, len(free)))
        np.add.at(clustered, group, scores)
        scores = clustered
    covariance = np.linalg.inv(-hessian)
    robust = covariance @ (scores.T @ scores) @ covariance
    return ll, {k: (result.x[i], np.sqrt(covariance[i, i]), np.sqrt(robust[i, i])) for i, k in enumerate(free)}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--ergopark", required=True)
    parser.add_argument("--data", required=True, type=Path)
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("models", nargs="+", type=Path)
    args = parser.parse_args()
    if not args.data.is_file():
        print(f"skipped: {args.data} is absent (tools/get_swissmetro.sh fetches it)")
        return SKIP
    began = time.perf_counter()
    columns = read_data(args.data)
    read_s = time.perf_counter() - began
    failures = 0
    for path in args.models:
        model = yaml.safe_load(path.read_text())
        out = args.out / path.stem
        began = time.perf_counter()
        subprocess.run([args.ergopark, "estimate", str(args.data), "--model", str(path), "--out", str(out), "--overwrite"],
                       check=True, stdout=subprocess.DEVNULL)
        ergopark_s = time.perf_counter() - began
        ours = json.loads((out / "estimates.json").read_text())
        began = time.perf_counter()
        ll, estimates = python_estimate(model, columns)
        numpy_s = time.perf_counter() - began + read_s
        problems = []
        if abs(ll - ours["final_log_likelihood"]) > 1e-4:
            problems.append(f"LL {ours['final_log_likelihood']:.6f} against {ll:.6f}")
        for name, (value, se, robust) in estimates.items():
            p = ours["parameters"][name]
            if abs(p["estimate"] - value) > 1e-5:
                problems.append(f"{name} {p['estimate']:.7g} against {value:.7g}")
            for key, expected in (("std_err", se), ("robust_std_err", robust)):
                if abs(p[key] - expected) > 1e-4 * expected:
                    problems.append(f"{name} {key} {p[key]:.7g} against {expected:.7g}")
        failures += bool(problems)
        print(f"{path.name}: LL {ll:.4f}; ergopark {ergopark_s:.3f} s (the whole command), NumPy/SciPy {numpy_s:.3f} s: "
              + ("agree" if not problems else "DIFFER: " + "; ".join(problems)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
