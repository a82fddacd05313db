#!/usr/bin/python3
"""SUMO's mesoscopic model against its microscopic one on the same closed-loop days, side by side; and
libtraci against libsumo.

  /usr/bin/python3 tools/bench_meso.py [--scenario city] [--days 1] [--repeat 1]
  /usr/bin/python3 tools/bench_meso.py --compare --days 60 --runs 4     # the meso 60-day compare, timed
  /usr/bin/python3 tools/bench_meso.py --traci --scenario small --repeat 3

For each model, `ergopark run SCENARIO --days D --seed 1` on a copy of the scenario with `model:` set
(the same seed: the same commuters, departures and choices on day 0). Prints, per day, the wall time of
the whole process (start-up included; medians over --repeat, the two models run alternately so that
the machine's noise hits both), their ratio, and the realised occupancies and congestion metrics of
both from stats.csv, with meso's relative difference.
--compare times `ergopark compare` in meso instead (every policy of the scenario and `none`).
--traci runs the scenario (micro) through libsumo and through libtraci: `--connect 127.0.0.1:PORT` to a
`sumo --remote-port PORT` started here on the scenario's net (ergopark loads each day into it, as with
--gui; the server starts while ergopark does). Per day: a 3-day run minus a 1-day run, over 2 (the same
day 0: runs are deterministic), medians over --repeat with the transports alternating, their ratio, and
whether the two stats.csv are identical (the transport must change nothing but the cost).
"""
import argparse
import csv
import os
import re
import socket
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


def timed(cmd, server=None):
    """Wall time of a command; `server` (a sumo --remote-port process) is waited for after it."""
    start = time.perf_counter()
    try:
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV)
    finally:
        if server:
            server.wait(timeout=60)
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


def traci_run(scenario, days, out):
    """`ergopark run` through libtraci, against a sumo server of its own on loopback."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    network = re.search(r"^  network: (\S+)$", open(scenario).read(), flags=re.M).group(1)
    network = os.path.normpath(os.path.join(os.path.dirname(scenario), network))
    net = os.path.join(network, os.path.basename(network) + ".net.xml")
    server = subprocess.Popen(["sumo", "-n", net, "--remote-port", str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV)
    return timed([ERGOPARK, "run", scenario, "--out", out, "--days", str(days), "--seed", "1", "-q",
                  "--connect", f"127.0.0.1:{port}"], server)


def transports(scenario, repeat):
    per_day = {"libsumo": [], "libtraci": []}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(repeat):
            for name in per_day:
                def one_run(days):
                    out = os.path.join(tmp, f"{name}{r}_{days}")
                    if name == "libtraci":
                        return traci_run(scenario, days, out)
                    return timed([ERGOPARK, "run", scenario, "--out", out, "--days", str(days), "--seed", "1", "-q"])
                per_day[name].append((one_run(3) - one_run(1)) / 2)
        same = all(open(os.path.join(tmp, f"{n}0_3", "stats.csv")).read() ==
                   open(os.path.join(tmp, "libsumo0_3", "stats.csv")).read() for n in per_day)
    libsumo, libtraci = (statistics.median(per_day[n]) for n in ("libsumo", "libtraci"))
    print("| scenario | libsumo, per day | libtraci, per day | ratio | stats.csv |")
    print("|---|---:|---:|---:|---|")
    name = os.path.splitext(os.path.basename(scenario))[0]
    print(f"| {name} | {libsumo:.2f} s | {libtraci:.2f} s | {libtraci / libsumo:.2f} | {'identical' if same else 'DIFFER'} |")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", default="city")
    p.add_argument("--days", type=int, default=1)
    p.add_argument("--repeat", type=int, default=1)
    p.add_argument("--compare", action="store_true")
    p.add_argument("--runs", type=int, default=4)
    p.add_argument("--traci", action="store_true")
    a = p.parse_args()
    if not os.path.exists(ERGOPARK):
        sys.exit(f"error: {ERGOPARK} not built (cmake --preset release && cmake --build --preset release)")
    scenario = os.path.join(ROOT, "scenarios", f"{a.scenario}.yaml")
    if a.traci:
        transports(scenario, a.repeat)
    elif a.compare:
        timed_compare(scenario, a.days, a.runs)
    else:
        side_by_side(scenario, a.days, a.repeat)


if __name__ == "__main__":
    main()
