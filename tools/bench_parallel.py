#!/usr/bin/python3
"""Ensemble throughput on 1 and 2 threads, worker processes and MPI ranks, through the `ergopark` CLI.

  /usr/bin/python3 tools/bench_parallel.py [--repeat 5] [--runs 8000] [--sumo-runs 16] [--only abstract|sumo]

Cases: the paper scenario (abstract plant) on --threads 1/2 and `mpirun -n 1/2`; scenarios/small.yaml
(SUMO, 2 days a run) on --workers 1/2 and `mpirun -n 1/2`. Each repetition runs the 1 and the 2 side
by side, so machine noise hits both. One process per rank, so the MPI cases pass --threads 1 / --workers 1
(which a rank of several ignores: a rank is one process). Reported (medians): the ensemble's own time, as ergopark logs it
("N runs in T s", from the first batch to the merged result), its ratio 1 / 2 (the throughput gain),
and the wall time of the whole command, mpirun's start-up included.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ERGOPARK = os.path.join(ROOT, "build", "release", "src", "app", "ergopark")
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n"]


def run(cmd, env):
    """(ensemble seconds as logged, wall seconds) of one command."""
    start = time.perf_counter()
    p = subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    wall = time.perf_counter() - start
    m = re.search(r"\d+ runs in ([0-9.]+) s", p.stderr)
    if not m:
        sys.exit(f"error: no 'runs in' line from {' '.join(cmd)}:\n{p.stderr}")
    return float(m.group(1)), wall


def case(label, one, two, repeat, env):
    ens1, ens2, wall1, wall2 = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(repeat):
            for cmd, ens, wall, name in ((one, ens1, wall1, "one"), (two, ens2, wall2, "two")):
                e, w = run(cmd(os.path.join(tmp, f"{name}{r}")), env)
                ens.append(e)
                wall.append(w)
    m = statistics.median
    print(f"| {label} | {m(ens1):.2f} s | {m(ens2):.2f} s | {m(ens1) / m(ens2):.2f} | {m(wall1):.2f} s | {m(wall2):.2f} s |",
          flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--runs", type=int, default=8000, help="runs of the abstract (paper) ensemble")
    p.add_argument("--sumo-runs", type=int, default=16, help="runs of the SUMO (small) ensemble, 2 days each")
    p.add_argument("--only", choices=["abstract", "sumo"])
    a = p.parse_args()
    if not os.path.exists(ERGOPARK):
        sys.exit(f"error: {ERGOPARK} not built (cmake --preset release && cmake --build --preset release)")
    env = dict(os.environ, SUMO_HOME="/usr/share/sumo")
    paper = [ERGOPARK, "ensemble", os.path.join(ROOT, "scenarios", "paper.yaml"), "--runs", str(a.runs), "--quiet"]
    small = [ERGOPARK, "ensemble", os.path.join(ROOT, "scenarios", "small.yaml"), "--runs", str(a.sumo_runs),
             "--steps", "2", "--quiet"]
    print("| ensemble | 1 | 2 | ratio | wall, 1 | wall, 2 |")
    print("|---|---:|---:|---:|---:|---:|")
    if a.only != "sumo":
        what = f"paper (abstract), {a.runs} runs x 1000 steps"
        case(f"{what}, threads", lambda o: paper + ["--out", o, "--threads", "1"],
             lambda o: paper + ["--out", o, "--threads", "2"], a.repeat, env)
        case(f"{what}, MPI ranks", lambda o: MPIRUN + ["1"] + paper + ["--out", o, "--threads", "1"],
             lambda o: MPIRUN + ["2"] + paper + ["--out", o, "--threads", "1"], a.repeat, env)
    if a.only != "abstract":
        what = f"small (SUMO), {a.sumo_runs} runs x 2 days"
        case(f"{what}, worker processes", lambda o: small + ["--out", o, "--workers", "1"],
             lambda o: small + ["--out", o, "--workers", "2"], max(1, a.repeat // 2), env)
        case(f"{what}, MPI ranks", lambda o: MPIRUN + ["1"] + small + ["--out", o, "--workers", "1"],
             lambda o: MPIRUN + ["2"] + small + ["--out", o, "--workers", "1"], max(1, a.repeat // 2), env)


if __name__ == "__main__":
    main()
