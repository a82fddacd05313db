#!/usr/bin/python3
"""SUMO's mesoscopic model against its microscopic one on the same closed-loop days, side by side.

  /usr/bin/python3 tools/bench_meso.py [--scenario city] [--days 1] [--repeat 1]
  /usr/bin/python3 tools/bench_meso.py --compare --days 60 --runs 4     # the meso 60-day compare, timed

For each model, `ergopark run SCENARIO --days D --seed 1` on a copy of the scenario with `model:` set
(the same seed: the same commuters, departures and choices on day 0). Prints, per day, the wall time of
the whole process (start-up included; medians over --repeat, the two models run alternately so that
the machine's noise hits both), their ratio, and the realised occupancies and congestion metrics of
both from stats.csv, with meso's relative difference.
--compare times `ergopark compare` in meso instead (every policy of the scenario and `none`).
"""
import argparse
import csv
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ERGOPARK = os.path.join(ROOT, "build", "release", "src", "app", "ergopark")
ENV = dict(os.environ, SUMO_HOME="/usr/share/sumo")
METRICS = ["vehicle_hours", "cbd_vehicle_km", "mean_trip_min", "search_time_h", "overflows", "failed_parkings",
           "cbd_mean_speed_kmh", "co2_kg", "time_loss_h"]


def with_model(scenario, model, directory):
    """The scenario with `model: MODEL` in its plant and its network's path made absolute."""
    text = open(scenario).read()
    text = re.sub(r"^  network: (\S+)$",
                  lambda m: f"  network: {os.path.normpath(os.path.join(os.path.dirname(scenario), m.group(1)))}",
                  text, count=1, flags=re.M)
    text = re.sub(r"^  model: \S+\n", "", text, flags=re.M)
    text = re.sub(r"^  type: sumo$", f"  type: sumo\n  model: {model}", text, count=1, flags=re.M)
    out = os.path.join(directory, f"{model}.yaml")
    open(out, "w").write(text)
    return out


def timed(cmd):
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV)
    return time.perf_counter() - start


def step_values(out):
    """signal -> [value per step] from a one-run stats.csv (the mean of one run is its value)."""
    values = {}
    with open(os.path.join(out, "stats.csv")) as f:
        for row in csv.DictReader(f):
            values.setdefault(row["signal"], []).append(float(row["mean"]))
    return values


def side_by_side(scenario, days, repeat):
    with tempfile.TemporaryDirectory() as tmp:
        files = {m: with_model(scenario, m, tmp) for m in ("micro", "meso")}
        wall = {"micro": [], "meso": []}
        for r in range(repeat):
            for m, f in files.items():
                wall[m].append(timed([ERGOPARK, "run", f, "--out", os.path.join(tmp, f"{m}{r}"), "--days", str(days),
                                      "--seed", "1", "-q"]))
        micro, meso = (step_values(os.path.join(tmp, f"{m}0")) for m in ("micro", "meso"))
    t_micro, t_meso = statistics.median(wall["micro"]) / days, statistics.median(wall["meso"]) / days
    print(f"wall time per day (process start-up included): micro {t_micro:.2f} s, meso {t_meso:.2f} s, "
          f"ratio {t_micro / t_meso:.1f}x\n")
    print("| signal | day | micro | meso | meso vs micro |")
    print("|---|---:|---:|---:|---:|")
    signals = [s for s in micro if s.startswith("occupancy.")] + [f"metric.{m}" for m in METRICS]
    for s in signals:
        for k, (a, b) in enumerate(zip(micro[s], meso[s])):
            diff = f"{(b - a) / a * 100:+.1f} %" if a else ("=" if a == b else "n/a")
            print(f"| {s} | {k} | {a:.4g} | {b:.4g} | {diff} |")


def timed_compare(scenario, days, runs):
    with tempfile.TemporaryDirectory() as tmp:
        f = with_model(scenario, "meso", tmp)
        out = os.path.join(tmp, "compare")
        wall = timed([ERGOPARK, "compare", f, "--out", out, "--days", str(days), "--runs", str(runs), "--seed", "1", "-q"])
        policies = sorted(d for d in os.listdir(out) if os.path.isdir(os.path.join(out, d)))
        print(f"meso compare, {len(policies)} policies ({', '.join(policies)}) x {runs} runs x {days} days: "
              f"{wall:.0f} s ({wall / 60:.1f} min)")
        print(open(os.path.join(out, "comparison.md")).read())


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", default="city")
    p.add_argument("--days", type=int, default=1)
    p.add_argument("--repeat", type=int, default=1)
    p.add_argument("--compare", action="store_true")
    p.add_argument("--runs", type=int, default=4)
    a = p.parse_args()
    if not os.path.exists(ERGOPARK):
        sys.exit(f"error: {ERGOPARK} not built (cmake --preset release && cmake --build --preset release)")
    scenario = os.path.join(ROOT, "scenarios", f"{a.scenario}.yaml")
    if a.compare:
        timed_compare(scenario, a.days, a.runs)
    else:
        side_by_side(scenario, a.days, a.repeat)


if __name__ == "__main__":
    main()
