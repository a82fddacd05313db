#!/usr/bin/python3
"""Wall time of a closed-loop ergopark day against SUMO replaying the same vehicles on fixed routes and
parking stops (the floor, tools/replay_day.py), side by side, plus ergopark's start-up cost.

  /usr/bin/python3 tools/bench_sumo.py [--scenarios small city] [--repeat 3] [--persons]
  /usr/bin/python3 tools/bench_sumo.py --scenarios city --commuters 100 1000 10000 [--same-load]

For each scenario: `ergopark run SCENARIO --days 3` writes each day's demand (demand.rou.xml: every
commuter with its realised departure, route and parking stop, and when it gave up searching, if it
did) and options (sumo_options.txt); the floor replays days 1 and 2 with the same network, additional
files, seed, outputs and end time, taking out the commuters that gave up at the same second. Per day:
ergopark's time for days 1-2 (a 3-day run minus a 1-day run, which share day 0) over the two floors.
Repetitions alternate the two so that machine noise hits both; the medians and their ratio are printed.
--commuters rescales the scenario's classes (keeping their shares) to time one day against the number
of commuters; with --same-load the peak (and the day's end) stretch with them and a copy of the
network has its parking capacities (and the scenario its references) scaled alike, so that each
commuter meets the scenario's traffic and odds of finding a space, rather than a saturated network.
--persons runs each scenario with `plant.persons: true` (park-and-ride as real trips); the floor then
replays the persons too (each a personTrip from where its car parked, in demand.rou.xml).
"""
import argparse
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ERGOPARK = os.path.join(ROOT, "build", "release", "src", "app", "ergopark")
REPLAY = os.path.join(ROOT, "tools", "replay_day.py")


def timed(cmd, **kw):
    start = time.perf_counter()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, **kw)
    return time.perf_counter() - start


def network_of(scenario):
    """The name of the scenario's network (its folder under networks/)."""
    return re.search(r"^  network: (\S+)$", open(scenario).read(), flags=re.M).group(1).rstrip("/").split("/")[-1]


def same_load_network(network, factor, directory):
    """A copy of networks/<network> with every parking area's capacity scaled by factor."""
    out = os.path.join(directory, "networks", network)
    shutil.copytree(os.path.join(ROOT, "networks", network), out)
    shutil.copy(os.path.join(ROOT, "networks", "vtypes.add.xml"), os.path.join(directory, "networks"))
    scale = lambda n: max(1, round(n * factor))
    parking = os.path.join(out, "parking.add.xml")
    text = re.sub(r'roadsideCapacity="(\d+)"', lambda m: f'roadsideCapacity="{scale(int(m.group(1)))}"', open(parking).read())
    open(parking, "w").write(text)
    layout_file = os.path.join(out, "layout.json")
    layout = json.load(open(layout_file))
    layout["capacities"] = {area: scale(n) for area, n in layout["capacities"].items()}
    json.dump(layout, open(layout_file, "w"), indent=2)
    return out


def scaled_scenario(path, commuters, directory, same_load=False):
    """The scenario with its class counts scaled to `commuters` in total (same shares). With same_load
    the rest scales too, so that each commuter meets what it meets in the scenario: the peak and the
    day's end stretch (the time after the peak kept: the same arrival rate on the same roads), the
    parking areas' capacities and the references scale with the commuters, and the controllers' gains
    against them."""
    text = open(path).read()
    counts = [int(c) for c in re.findall(r"^    count: (\d+)$", text, flags=re.M)]
    total = sum(counts)
    factor = commuters / total
    new = [round(c * factor) for c in counts]
    new[-1] = commuters - sum(new[:-1])
    it = iter(new)
    text = re.sub(r"^    count: \d+$", lambda m: f"    count: {next(it)}", text, flags=re.M)
    # References must stay within N and the suburbs' capacity: scale them down, never up, unless the
    # capacity scales too.
    text = re.sub(r"^    reference: (\d+)$",
                  lambda m: f"    reference: {round(int(m.group(1)) * factor) if same_load else min(int(m.group(1)), int(m.group(1)) * commuters // total)}",
                  text, flags=re.M)
    network = network_of(path)
    if same_load:
        # The same incentive per driver of error: the errors grow with the commuters.
        text = re.sub(r"kappa: ([0-9.e+-]+)", lambda m: f"kappa: {float(m.group(1)) / factor:.6g}", text)
        peak = float(re.search(r"^  peak_duration_s: ([0-9.]+)$", text, flags=re.M).group(1))
        end = float(re.search(r"^  day_end_s: ([0-9.]+)$", text, flags=re.M).group(1))
        scaled = max(1, round(peak * factor))
        text = re.sub(r"^  peak_duration_s: [0-9.]+$", f"  peak_duration_s: {scaled}", text, flags=re.M)
        text = re.sub(r"^  day_end_s: [0-9.]+$", f"  day_end_s: {round(end - peak + scaled)}", text, flags=re.M)
        location = same_load_network(network, factor, os.path.join(directory, str(commuters)))
    else:
        location = os.path.join(ROOT, "networks", network)
    text = re.sub(r"^  network: \S+$", f"  network: {location}", text, flags=re.M)
    out = os.path.join(directory, f"scenario_{commuters}.yaml")
    open(out, "w").write(text)
    return out


def with_persons(path, directory):
    """A copy of the scenario with persons on (its network by absolute path)."""
    text = open(path).read()
    network = re.search(r"^  network: (\S+)$", text, flags=re.M).group(1)
    network = os.path.normpath(os.path.join(os.path.dirname(path), network))
    text = re.sub(r"^  network: \S+$", f"  network: {network}\n  persons: true", text, flags=re.M)
    out = os.path.join(directory, "persons_" + os.path.basename(path))
    open(out, "w").write(text)
    return out


def floor_seconds(day_dir, env):
    """SUMO alone replaying the day (tools/replay_day.py), from SUMO's start to its close: the Python
    interpreter's own start-up is left out, so the floor is if anything low."""
    p = subprocess.run([sys.executable, REPLAY, day_dir], check=True, capture_output=True, text=True, env=env)
    return float(p.stdout.split()[-1])


def bench(scenario, repeat, label):
    """ergopark's marginal cost of days 1 and 2 (a 3-day run minus a 1-day run: the same day 0, since
    runs are deterministic) against SUMO replaying those two days' demand; and the process
    start-up (the 1-day run minus its day's floor)."""
    env = dict(os.environ, SUMO_HOME="/usr/share/sumo")
    with tempfile.TemporaryDirectory() as tmp:
        one, three, floor, startup = [], [], [], []
        for r in range(repeat):
            out1, out3 = os.path.join(tmp, f"one{r}"), os.path.join(tmp, f"three{r}")
            one.append(timed([ERGOPARK, "run", scenario, "--out", out1, "--days", "1", "--seed", "1", "-q"], env=env))
            three.append(timed([ERGOPARK, "run", scenario, "--out", out3, "--days", "3", "--seed", "1", "-q"], env=env))
            days = [os.path.join(out3, "sumo", "run0", f"day{d}") for d in (0, 1, 2)]
            floors = [floor_seconds(d, env) for d in days]
            floor.append(floors[1] + floors[2])
            startup.append(one[-1] - floors[0])
        o = statistics.median(three) - statistics.median(one)
        f = statistics.median(floor)
        s = statistics.median(startup)
        print(f"| {label} | {o / 2:.2f} s | {f / 2:.2f} s | {o / f:.3f} | {s:.2f} s |", flush=True)


def vehicle_steps(day_dir):
    """Moving vehicles (running, less those stopped: parked cars, buses at stops) summed over the day's
    steps in SUMO's summary.xml: the traffic simulated."""
    text = open(os.path.join(day_dir, "summary.xml")).read()
    return sum(int(r) - int(s) for r, s in re.findall(r'running="(\d+)".*?stopped="(\d+)"', text))


def bench_one_day(scenario, repeat, label):
    """One day, start-up included, against SUMO replaying it (for the commuter sweep); medians, and
    each per vehicle-step simulated."""
    env = dict(os.environ, SUMO_HOME="/usr/share/sumo")
    with tempfile.TemporaryDirectory() as tmp:
        ours, floor = [], []
        for r in range(repeat):
            out = os.path.join(tmp, f"one{r}")
            ours.append(timed([ERGOPARK, "run", scenario, "--out", out, "--days", "1", "--seed", "1", "-q"], env=env))
            floor.append(floor_seconds(os.path.join(out, "sumo", "run0", "day0"), env))
        steps = vehicle_steps(os.path.join(tmp, "one0", "sumo", "run0", "day0"))
        o, f = statistics.median(ours), statistics.median(floor)
        print(f"| {label} | {o:.2f} s | {f:.2f} s | {o / f:.3f} | {steps:.3g} | {o / steps * 1e6:.1f} us | {f / steps * 1e6:.1f} us |",
              flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scenarios", nargs="+", default=["small", "city"])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--commuters", type=int, nargs="*", default=[],
                   help="time one day of the first scenario at these numbers of commuters")
    p.add_argument("--persons", action="store_true", help="with persons (plant.persons: true)")
    p.add_argument("--same-load", action="store_true",
                   help="with --commuters: stretch the peak and scale parking capacities and references "
                        "with the commuters, so each meets the scenario's traffic and odds of a space")
    a = p.parse_args()
    if not os.path.exists(ERGOPARK):
        sys.exit(f"error: {ERGOPARK} not built (cmake --preset release && cmake --build --preset release)")
    if a.commuters:
        print("| scenario | ergopark | SUMO alone (floor) | ratio | moving vehicle-steps | ergopark per vehicle-step | floor per vehicle-step |")
        print("|---|---:|---:|---:|---:|---:|---:|")
        with tempfile.TemporaryDirectory() as tmp:
            for n in a.commuters:
                scenario = scaled_scenario(os.path.join(ROOT, "scenarios", f"{a.scenarios[0]}.yaml"), n, tmp, a.same_load)
                if a.persons:
                    scenario = with_persons(scenario, tmp)
                rate = (", same load" if a.same_load else "") + (", with persons" if a.persons else "")
                bench_one_day(scenario, a.repeat, f"{a.scenarios[0]}, {n} commuters{rate}, one day")
        return
    print("| scenario | ergopark, per day | SUMO alone (floor), per day | ratio | ergopark start-up |")
    print("|---|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for name in a.scenarios:
            scenario = os.path.join(ROOT, "scenarios", f"{name}.yaml")
            if a.persons:
                scenario = with_persons(scenario, tmp)
            bench(scenario, a.repeat, name + (", with persons" if a.persons else ""))


if __name__ == "__main__":
    main()
