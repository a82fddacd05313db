#!/usr/bin/python3
"""Ensemble throughput on 1 and 2 threads, worker processes and MPI ranks, through the `ergopark` CLI.

  /usr/bin/python3 tools/bench_parallel.py [--repeat 5] [--runs 8000] [--sumo-runs 16] [--only whole|abstract|sumo]
  /usr/bin/python3 tools/bench_parallel.py --scaling 1 2 4 8 16 32 64 [--runs 8000]

Whole process (`--only whole`): the paper scenario as it stands (1000 runs x 1000 steps), from the start of
the command to stats.csv written, by tools/paper_numpy.py (the same model vectorised in NumPy), by ergopark
on --threads 1 and 2 and on `mpirun -n 1/2`; the five run in turn in every repetition. Reported: median
wall times and CPU times (user + system) and their ratios.
Scaling (`--scaling P ...`): the paper ensemble (--runs) on `mpirun -n P` for each P, oversubscribed on this
machine's cores, once each: the ensemble's time as logged and the wall time; and a model of P ranks on P
cores of their own from measured CPU times (which a busy machine does not stretch): a batch's run t_b
(ergopark on one thread, --runs R less --runs 16, over B - 1 batches), rank 0's work per message t_m
(build/release/bench/ergopark_bench's MergeBatchMessage, doubled for MPI's copy of the message). Batches are handed out to whichever rank asks, so
  T(P) = max(ceil(B / P) t_b, B (t_b + t_m) / P, B t_m)
(the last batch's granularity, the work shared, rank 0's communication thread): the ranks stop gaining
where B t_m reaches the shared work, P = t_b / t_m + 1, or where P reaches the batches B.
The two cores of the VMs here sometimes differ in speed by 1.5-2.5x for minutes, which moves a 1 / 2 ratio
by more than most changes do: before every repetition the script times a loop pinned to each core and
waits (up to --alike-wait seconds) until they agree within --alike percent; it says how often it waited and
how many repetitions ran on unlike cores all the same (--alike 0: no check).
Cases: the paper scenario (abstract plant) on --threads 1/2 and `mpirun -n 1/2`; scenarios/small.yaml
(SUMO, 2 days a run) on --workers 1/2 and `mpirun -n 1/2`. Each repetition runs the 1 and the 2 side
by side, so machine noise hits both. One process per rank, so the MPI cases pass --threads 1 / --workers 1
(which a rank of several ignores: a rank is one process). Reported (medians): the ensemble's own time, as ergopark logs it
("N runs in T s", from the first batch to the merged result), its ratio 1 / 2 (the throughput gain),
and the wall time of the whole command, mpirun's start-up included.
"""
import argparse
import json
import os
import re
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ERGOPARK = os.path.join(ROOT, "build", "release", "src", "app", "ergopark")
NUMPY_MODEL = ["/usr/bin/python3", os.path.join(ROOT, "tools", "paper_numpy.py")]
MPIRUN = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-n"]


class Cores:
    """Waits before a repetition until every core runs a pinned loop alike, and counts what that took."""

    def __init__(self, percent, wait_s):
        self.percent, self.wait_s = percent, wait_s
        self.waited, self.waited_s, self.unlike, self.repetitions = 0, 0.0, 0, 0

    @staticmethod
    def speeds():
        mine = os.sched_getaffinity(0)
        times = []
        try:
            for core in sorted(mine):
                os.sched_setaffinity(0, {core})
                start = time.perf_counter()
                x = 0
                for i in range(3_000_000):
                    x += i
                times.append(time.perf_counter() - start)
        finally:
            os.sched_setaffinity(0, mine)
        return times

    def alike(self):
        t = self.speeds()
        return max(t) / min(t) - 1.0 <= self.percent / 100.0

    def before_repetition(self):
        self.repetitions += 1
        if self.percent <= 0 or self.alike():
            return
        self.waited += 1
        start = time.perf_counter()
        while True:
            time.sleep(1.0)
            if self.alike():
                break
            if time.perf_counter() - start >= self.wait_s:
                self.unlike += 1
                break
        self.waited_s += time.perf_counter() - start

    def report(self):
        if self.percent <= 0:
            return "cores not checked"
        return (f"cores alike within {self.percent:g} % before {self.repetitions - self.unlike} of {self.repetitions} "
                f"repetitions ({self.waited} waited, {self.waited_s:.0f} s in all)")


def run(cmd, env):
    """(ensemble seconds as logged, wall seconds) of one command."""
    start = time.perf_counter()
    p = subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    wall = time.perf_counter() - start
    m = re.search(r"\d+ runs in ([0-9.]+) s", p.stderr)
    if not m:
        sys.exit(f"error: no 'runs in' line from {' '.join(cmd)}:\n{p.stderr}")
    return float(m.group(1)), wall


def timed(cmd, env):
    """(wall seconds, CPU seconds of the process and its children) of one command."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return wall, after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime


def whole_process(paper, repeat, env, cores):
    """The paper ensemble from start to stats.csv: NumPy against ergopark on 1 and 2 threads and ranks."""
    cases = {"NumPy": lambda o: NUMPY_MODEL + [os.path.join(ROOT, "scenarios", "paper.yaml"), o],
             "1 thread": lambda o: paper + ["--out", o, "--threads", "1"],
             "2 threads": lambda o: paper + ["--out", o, "--threads", "2"],
             "1 rank": lambda o: MPIRUN + ["1"] + paper + ["--out", o, "--threads", "1"],
             "2 ranks": lambda o: MPIRUN + ["2"] + paper + ["--out", o, "--threads", "1"]}
    wall = {name: [] for name in cases}
    cpu = {name: [] for name in cases}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(repeat):
            cores.before_repetition()
            for name, cmd in cases.items():
                w, c = timed(cmd(os.path.join(tmp, f"{name}{r}".replace(" ", "_"))), env)
                wall[name].append(w)
                cpu[name].append(c)
    m = {name: statistics.median(v) for name, v in wall.items()}
    c = {name: statistics.median(v) for name, v in cpu.items()}
    print("| paper ensemble, whole process | " + " | ".join(cases) + " |")
    print("|---|" + "---:|" * len(cases))
    print("| wall | " + " | ".join(f"{m[n]:.3f} s" for n in cases) + " |")
    print("| CPU (user + system) | " + " | ".join(f"{c[n]:.3f} s" for n in cases) + " |")
    print(f"\nNumPy / 1 thread {m['NumPy'] / m['1 thread']:.2f}, NumPy / 2 threads {m['NumPy'] / m['2 threads']:.2f}, "
          f"1 / 2 threads {m['1 thread'] / m['2 threads']:.2f}, 1 / 2 ranks {m['1 rank'] / m['2 ranks']:.2f} (wall); "
          f"NumPy / 1 thread {c['NumPy'] / c['1 thread']:.2f} (CPU); {cores.report()}\n", flush=True)


def scaling(paper, ranks, runs, env):
    bench = os.path.join(ROOT, "build", "release", "bench", "ergopark_bench")
    p = subprocess.run([bench, "--benchmark_filter=MergeBatchMessage", "--benchmark_format=json"], check=True,
                       capture_output=True, text=True)
    t_m = 2 * next(b for b in json.loads(p.stdout)["benchmarks"] if b["name"] == "MergeBatchMessage")["cpu_time"] * 1e-6
    batches = -(-runs // 16)
    measured = {}
    with tempfile.TemporaryDirectory() as tmp:
        # CPU times, which a busy machine does not stretch: a batch is the difference of R runs and 16 runs.
        one = [ERGOPARK, "ensemble", os.path.join(ROOT, "scenarios", "paper.yaml"), "--quiet", "--threads", "1"]
        cpu_all = timed(one + ["--runs", str(runs), "--out", os.path.join(tmp, "all")], env)[1]
        cpu_one = timed(one + ["--runs", "16", "--out", os.path.join(tmp, "one")], env)[1]
        for n in ranks:
            measured[n] = run(MPIRUN + [str(n)] + paper + ["--out", os.path.join(tmp, str(n)), "--threads", "1"], env)
    t_b = (cpu_all - cpu_one) / (batches - 1)
    t1 = batches * t_b
    print(f"{runs} runs = {batches} batches; t_b = {t_b * 1e3:.2f} ms a batch, t_m = {t_m * 1e3:.3f} ms a message; "
          f"model stops gaining at P = {t_b / t_m + 1:.0f} (or B = {batches})\n")
    print(f"| ranks | ensemble, {os.cpu_count()} cores shared | wall | start-up | model on P cores | model speed-up |")
    print("|---:|---:|---:|---:|---:|---:|")
    for n in ranks:
        ens, wall = measured[n]
        model = max(-(-batches // n) * t_b, batches * (t_b + t_m) / n, batches * t_m)
        print(f"| {n} | {ens:.2f} s | {wall:.2f} s | {wall - ens:.2f} s | {model:.3f} s | {t1 / model:.1f} |", flush=True)


def case(label, one, two, repeat, env, cores):
    ens1, ens2, wall1, wall2 = [], [], [], []
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(repeat):
            cores.before_repetition()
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
    p.add_argument("--only", choices=["whole", "abstract", "sumo"])
    p.add_argument("--scaling", type=int, nargs="+", metavar="P", help="ranks of the scaling table (alone)")
    p.add_argument("--alike", type=float, default=8.0, metavar="PERCENT",
                   help="before each repetition, wait until the cores run a pinned loop within this of each other (0: no check)")
    p.add_argument("--alike-wait", type=float, default=120.0, metavar="S", help="the longest wait for alike cores")
    a = p.parse_args()
    cores = Cores(a.alike, a.alike_wait)
    if not os.path.exists(ERGOPARK):
        sys.exit(f"error: {ERGOPARK} not built (cmake --preset release && cmake --build --preset release)")
    env = dict(os.environ, SUMO_HOME="/usr/share/sumo")
    paper = [ERGOPARK, "ensemble", os.path.join(ROOT, "scenarios", "paper.yaml"), "--runs", str(a.runs), "--quiet"]
    small = [ERGOPARK, "ensemble", os.path.join(ROOT, "scenarios", "small.yaml"), "--runs", str(a.sumo_runs),
             "--steps", "2", "--quiet"]
    if a.scaling:
        scaling(paper, a.scaling, a.runs, env)
        return
    if a.only in (None, "whole"):
        whole_process([ERGOPARK, "ensemble", os.path.join(ROOT, "scenarios", "paper.yaml"), "--quiet"], a.repeat, env, cores)
    if a.only == "whole":
        return
    print("| ensemble | 1 | 2 | ratio | wall, 1 | wall, 2 |")
    print("|---|---:|---:|---:|---:|---:|")
    if a.only != "sumo":
        what = f"paper (abstract), {a.runs} runs x 1000 steps"
        case(f"{what}, threads", lambda o: paper + ["--out", o, "--threads", "1"],
             lambda o: paper + ["--out", o, "--threads", "2"], a.repeat, env, cores)
        case(f"{what}, MPI ranks", lambda o: MPIRUN + ["1"] + paper + ["--out", o, "--threads", "1"],
             lambda o: MPIRUN + ["2"] + paper + ["--out", o, "--threads", "1"], a.repeat, env, cores)
    if a.only != "abstract":
        what = f"small (SUMO), {a.sumo_runs} runs x 2 days"
        case(f"{what}, worker processes", lambda o: small + ["--out", o, "--workers", "1"],
             lambda o: small + ["--out", o, "--workers", "2"], max(1, a.repeat // 2), env, cores)
        case(f"{what}, MPI ranks", lambda o: MPIRUN + ["1"] + small + ["--out", o, "--workers", "1"],
             lambda o: MPIRUN + ["2"] + small + ["--out", o, "--workers", "1"], max(1, a.repeat // 2), env, cores)
    print(f"\n{cores.report()}")


if __name__ == "__main__":
    main()
