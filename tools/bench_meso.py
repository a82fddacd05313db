#!/usr/bin/python3
"""SUMO's mesoscopic model against its microscopic one on the same closed-loop days, side by side; and
libtraci against libsumo.

  /usr/bin/python3 tools/bench_meso.py [--scenario city] [--days 1] [--repeat 1]
  /usr/bin/python3 tools/bench_meso.py --compare --days 60 --runs 4     # the meso 60-day compare, timed
  /usr/bin/python3 tools/bench_meso.py --traci --scenario small --repeat 3
  /usr/bin/python3 tools/bench_meso.py --hybrid --scenario city --days 30 --meso-days 25 --runs 2 --out out/hybrid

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
--hybrid validates `plant.meso_days`: `ergopark compare` of the scenario all in micro and with its first
--meso-days in meso, the same seed, runs and window (the micro days), each timed (CPU time of the whole
process tree, and wall time); then `ergopark gate` pairs them run by run. It prints, and writes to
OUT/validation.md, every window metric of every policy (comparison.csv's rows but choices.* and
error.*, as the gate tests): the all-micro mean and 95 % interval, the hybrid mean, the paired difference
with its interval, and whether the hybrid mean lies in the all-micro interval (or within 5 % of the
all-micro mean where the interval is narrower); and both rankings. Exit 1 when any metric lies outside
or the rankings differ. ERGOPARK (environment) names another ergopark binary, e.g. a frozen build.
"""
import argparse
import csv
import json
import os
import re
import resource
import socket
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ERGOPARK = os.environ.get("ERGOPARK", os.path.join(ROOT, "build", "release", "src", "app", "ergopark"))
ENV = dict(os.environ, SUMO_HOME="/usr/share/sumo")
METRICS = ["vehicle_hours", "cbd_vehicle_km", "mean_trip_min", "search_time_h", "overflows", "failed_parkings",
           "cbd_mean_speed_kmh", "co2_kg", "time_loss_h"]


def with_model(scenario, model, directory, meso_days=0):
    """The scenario with `model: MODEL` (and `meso_days: K` if K > 0) in its plant and its network's path
    made absolute; written as DIRECTORY/MODEL.yaml, or DIRECTORY/hybrid.yaml with meso days."""
    text = open(scenario).read()
    text = re.sub(r"^  network: (\S+)$",
                  lambda m: f"  network: {os.path.normpath(os.path.join(os.path.dirname(scenario), m.group(1)))}",
                  text, count=1, flags=re.M)
    text = re.sub(r"^  (model|meso_days): \S+\n", "", text, flags=re.M)
    plant = f"  type: sumo\n  model: {model}" + (f"\n  meso_days: {meso_days}" if meso_days else "")
    text = re.sub(r"^  type: sumo$", plant, text, count=1, flags=re.M)
    out = os.path.join(directory, f"{'hybrid' if meso_days else model}.yaml")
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


# The rows validation.md shows first (every metric follows).
KEY_METRICS = ["rms_error", "to_city", "incentive_paid", "metric.vehicle_hours", "metric.cbd_vehicle_km",
               "metric.search_time_h", "metric.failed_parkings", "metric.co2_kg"]


def cpu_timed(cmd):
    """(CPU seconds of the command's whole process tree, user + system; wall seconds)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    subprocess.run(cmd, check=True, env=ENV)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime, wall


def comparison_rows(directory):
    """(policy, metric) -> (mean, ci_low, ci_high) of a compare directory's comparison.csv, and its
    comparison.json (the ranking and its metric)."""
    rows = {}
    with open(os.path.join(directory, "comparison.csv")) as f:
        for row in csv.DictReader(f):
            if row["metric"].startswith(("choices.", "error.", "window.")):
                continue
            rows[(row["policy"], row["metric"])] = tuple(float(row[k]) for k in ("mean", "ci_low", "ci_high"))
    return rows, json.load(open(os.path.join(directory, "comparison.json")))


def agreement(micro, hybrid):
    """Whether a hybrid mean agrees with the all-micro (mean, low, high): in the interval, or within 5 % of
    the mean where the interval is narrower than that."""
    mean, low, high = micro
    return low <= hybrid <= high or abs(hybrid - mean) <= 0.05 * abs(mean)


def hybrid_validation(scenario, days, meso_days, runs, seed, workers, out, reuse):
    os.makedirs(out, exist_ok=True)
    common = ["--days", str(days), "--runs", str(runs), "--from-step", str(meso_days), "--seed", str(seed), "-q",
              "--overwrite"] + (["--workers", str(workers)] if workers else [])
    cost = {}
    for name, meso in (("micro", 0), ("hybrid", meso_days)):
        f = with_model(scenario, "micro", out, meso)
        cost_file = os.path.join(out, f"{name}.cost.json")
        if reuse and os.path.exists(os.path.join(out, name, "comparison.json")) and os.path.exists(cost_file):
            cost[name] = tuple(json.load(open(cost_file)))  # a study finished before, timed then
        else:
            cost[name] = cpu_timed([ERGOPARK, "compare", f, "--out", os.path.join(out, name)] + common)
            json.dump(cost[name], open(cost_file, "w"))
        print(f"{name}: {cost[name][0]:.0f} s CPU, {cost[name][1]:.0f} s wall", flush=True)
    gate_json = os.path.join(out, "gate.json")
    subprocess.run([ERGOPARK, "gate", os.path.join(out, "micro"), os.path.join(out, "hybrid"), "--json", gate_json],
                   env=ENV, stdout=subprocess.DEVNULL)
    paired = {(m["policy"], m["metric"]): m["difference"] for m in json.load(open(gate_json))["metrics"]}
    micro, micro_summary = comparison_rows(os.path.join(out, "micro"))
    hybrid, hybrid_summary = comparison_rows(os.path.join(out, "hybrid"))
    micro_rank, hybrid_rank = micro_summary["ranking"], hybrid_summary["ranking"]
    name = os.path.splitext(os.path.basename(scenario))[0]
    lines = [f"# {name}: days 0..{meso_days - 1} in meso, then micro, against all micro",
             "",
             f"{runs} runs x {days} days, seed {seed}, window days {meso_days}..{days - 1} (micro in both). "
             f"CPU time (user + system, all processes): all-micro {cost['micro'][0]:.0f} s, hybrid "
             f"{cost['hybrid'][0]:.0f} s ({cost['hybrid'][0] / cost['micro'][0]:.2f}x); wall {cost['micro'][1]:.0f} s "
             f"and {cost['hybrid'][1]:.0f} s.",
             "",
             f"Ranking (by {micro_summary['ranking_metric']}): "
             f"all-micro {', '.join(micro_rank)}; hybrid {', '.join(hybrid_rank)}"
             f" ({'the same' if micro_rank == hybrid_rank else 'DIFFERENT'}).",
             ""]
    header = ["| policy | metric | all-micro [95 %] | hybrid | hybrid - all-micro, paired [95 %] | agrees |",
              "|---|---|---:|---:|---:|---|"]
    # Metrics this scenario does not measure (persons, chargers) are 0 in both and left out.
    measured = [k for k, m in micro.items() if any(m) or hybrid[k][0]]
    outside, differs, rows = [], 0, {}
    for key in measured:
        m, h, d = micro[key], hybrid[key][0], paired.get(key)
        ok = agreement(m, h)
        if not ok:
            outside.append(f"{key[0]}/{key[1]}")
        zero_out = d is not None and not (d["low"] <= 0.0 <= d["high"])
        differs += zero_out
        diff = f"{d['mean']:+.4g} [{d['low']:+.4g}, {d['high']:+.4g}]{' *' if zero_out else ''}" if d else "-"
        rows[key] = (f"| {key[0]} | {key[1]} | {m[0]:.4g} [{m[1]:.4g}, {m[2]:.4g}] | {h:.4g} | {diff} | "
                     f"{'yes' if ok else 'NO'} |")
    key_metrics = [k for k in rows if k[1] in KEY_METRICS or k[1].startswith("occupancy.")]
    lines += header + [rows[k] for k in key_metrics]
    lines += ["", f"{len(measured) - len(outside)} of {len(measured)} window metrics agree (in the all-micro 95 % "
              f"interval, or within 5 % of its mean where that is narrower); {differs} paired differences exclude "
              "zero (*)." + (f" Outside: {', '.join(outside)}." if outside else ""),
              "", "Every metric:", ""]
    lines += header + [rows[k] for k in measured]
    text = "\n".join(lines) + "\n"
    open(os.path.join(out, "validation.md"), "w").write(text)
    print(text)
    return 0 if not outside and micro_rank == hybrid_rank else 1


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", default="city")
    p.add_argument("--days", type=int, default=1)
    p.add_argument("--repeat", type=int, default=1)
    p.add_argument("--compare", action="store_true")
    p.add_argument("--runs", type=int, default=4)
    p.add_argument("--traci", action="store_true")
    p.add_argument("--hybrid", action="store_true")
    p.add_argument("--meso-days", type=int, default=25)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--workers", type=int, default=0, help="--hybrid: worker processes (default: all cores)")
    p.add_argument("--out", default="out/hybrid", help="--hybrid: the directory of both studies and validation.md")
    p.add_argument("--reuse", action="store_true",
                   help="--hybrid: keep a study already finished in OUT (micro/, hybrid/) with its CPU time as timed then")
    a = p.parse_args()
    if not os.path.exists(ERGOPARK):
        sys.exit(f"error: {ERGOPARK} not built (cmake --preset release && cmake --build --preset release)")
    scenario = a.scenario if a.scenario.endswith(".yaml") else os.path.join(ROOT, "scenarios", f"{a.scenario}.yaml")
    if a.hybrid:
        sys.exit(hybrid_validation(scenario, a.days, a.meso_days, a.runs, a.seed, a.workers, a.out, a.reuse))
    if a.traci:
        transports(scenario, a.repeat)
    elif a.compare:
        timed_compare(scenario, a.days, a.runs)
    else:
        side_by_side(scenario, a.days, a.repeat)


if __name__ == "__main__":
    main()
