#!/usr/bin/python3
"""libtraci against libsumo: the same closed-loop days of a scenario through both transports.

  /usr/bin/python3 tools/bench_traci.py [--scenario small] [--repeat 3]

libsumo: `ergopark run SCENARIO --days D --seed 1`. libtraci: the same with `--connect 127.0.0.1:PORT`
to a `sumo --remote-port PORT` started here on the scenario's net (ergopark loads each day into it, as
with --gui; the server's own start is not counted, it runs while ergopark starts). Per day: a 3-day run
minus a 1-day run, over 2 (the same day 0, since runs are deterministic), medians over --repeat with the
two transports alternating, and their ratio. The runs' stats.csv must agree: the transport changes
nothing but the cost.
"""
import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ERGOPARK = os.path.join(ROOT, "build", "release", "src", "app", "ergopark")
ENV = dict(os.environ, SUMO_HOME="/usr/share/sumo")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run(scenario, days, out, traci):
    """Wall time of one `ergopark run`; with traci through a sumo server of its own on loopback."""
    cmd = [ERGOPARK, "run", scenario, "--out", out, "--days", str(days), "--seed", "1", "-q"]
    server = None
    if traci:
        port = free_port()
        net = json.load(open(os.path.join(network_dir(scenario), "layout.json")))["net"]
        server = subprocess.Popen(["sumo", "-n", os.path.join(network_dir(scenario), net), "--remote-port", str(port)],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV)
        cmd += ["--connect", f"127.0.0.1:{port}"]
    start = time.perf_counter()
    try:
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=ENV)
    finally:
        if server:
            server.wait(timeout=60)
    return time.perf_counter() - start


def network_dir(scenario):
    for line in open(scenario):
        if line.startswith("  network: "):
            return os.path.normpath(os.path.join(os.path.dirname(scenario), line.split()[1]))
    sys.exit(f"error: {scenario}: no plant network")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenario", default="small")
    p.add_argument("--repeat", type=int, default=3)
    a = p.parse_args()
    if not os.path.exists(ERGOPARK):
        sys.exit(f"error: {ERGOPARK} not built (cmake --preset release && cmake --build --preset release)")
    scenario = os.path.join(ROOT, "scenarios", f"{a.scenario}.yaml")
    per_day = {False: [], True: []}
    with tempfile.TemporaryDirectory() as tmp:
        for r in range(a.repeat):
            for traci in (False, True):
                name = f"{'traci' if traci else 'sumo'}{r}"
                one = run(scenario, 1, os.path.join(tmp, name + "_1"), traci)
                three = run(scenario, 3, os.path.join(tmp, name + "_3"), traci)
                per_day[traci].append((three - one) / 2)
        same = open(os.path.join(tmp, "sumo0_3", "stats.csv")).read() == open(os.path.join(tmp, "traci0_3", "stats.csv")).read()
    libsumo, libtraci = statistics.median(per_day[False]), statistics.median(per_day[True])
    print(f"| {a.scenario} | {libsumo:.2f} s | {libtraci:.2f} s | {libtraci / libsumo:.2f} | {'identical' if same else 'DIFFER'} |")


if __name__ == "__main__":
    main()
