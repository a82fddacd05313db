#!/usr/bin/python3
"""Replays one day of an ergopark SUMO run without ergopark: the day's own SUMO options
(sumo_options.txt) with its commuters (demand.rou.xml: fixed routes and parking stops, and with
`plant.persons` each commuter's person, a personTrip by foot and bus from where and when its car parked) added, in
libsumo, taking out at the same second each commuter that ergopark took out when it gave up searching
(search_limit_s; the vehicle's `ergopark.gave_up_s` param). SUMO's outputs go to floor_*.xml beside
the day's own. Prints the replay's wall time, SUMO's start to its close, in seconds. The floor of
tools/bench_sumo.py; also a way to rerun a day under sumo-gui (--gui). With --step-times it also prints
the CPU time of SUMO's steps (this process's, so other jobs on the machine do not inflate it): median,
99th percentile and the slowest (when, and in medians), to find a step where SUMO crawls (a parking
rerouter with hundreds of alternatives did), and the steps in which a parking rerouter sent a searcher
to another area (each routes to every alternative: the cost of the slowest steps on a large net).

  /usr/bin/python3 tools/replay_day.py OUT/sumo/run0/day1 [--end SECONDS] [--gui] [--step-times]
"""
import argparse
import os
import re
import statistics
import sys
import time
import xml.etree.ElementTree as ET

sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))


def options_of(day_dir, end):
    """The day's options, its demand added to -r, outputs renamed so they do not overwrite the day's."""
    options = open(os.path.join(day_dir, "sumo_options.txt")).read().split("\n")[:-1]
    if "-r" not in options:  # a network without background traffic
        options += ["-r", ""]
    for i, o in enumerate(options[:-1]):
        if o == "-r":
            options[i + 1] = ",".join(filter(None, [options[i + 1], os.path.join(day_dir, "demand.rou.xml")]))
        elif o.endswith("-output"):
            options[i + 1] = os.path.join(day_dir, "floor_" + os.path.basename(options[i + 1]))
    if end is not None:
        options += ["--end", str(end)]
    return options


def day_end(day_dir):
    """The last step the day's own summary recorded, plus one."""
    text = open(os.path.join(day_dir, "summary.xml")).read()
    return max(float(t) for t in re.findall(r'<step time="([0-9.]+)"', text)) + 1


def removals(day_dir):
    """time -> vehicles ergopark took out then."""
    out = {}
    for v in ET.parse(os.path.join(day_dir, "demand.rou.xml")).getroot().iter("vehicle"):
        for p in v.iter("param"):
            if p.get("key") == "ergopark.gave_up_s":
                out.setdefault(float(p.get("value")), []).append(v.get("id"))
    return out


def reroutes(sumo, target):
    """Vehicles whose next parking stop changed since the last call (`target`: vehicle -> area, updated).
    Only parkingArea stops count: a bus moving on to its next busStop is no reroute."""
    changed = 0
    for v in sumo.vehicle.getIDList():
        stops = sumo.vehicle.getStops(v, 1)
        parking = stops and stops[0].stopFlags & sumo.constants.STOP_PARKING_AREA
        area = stops[0].stoppingPlaceID if parking else ""
        changed += target.get(v, area) != area
        target[v] = area
    return changed


def replay(day_dir, end=None, gui=False, steps=None):
    """Seconds from SUMO's start to its close; each step's (time, seconds, parking reroutes) appended to `steps`."""
    end = day_end(day_dir) if end is None else end
    remove_at = removals(day_dir)
    if gui:
        import traci as sumo
    else:
        import libsumo as sumo
    start = time.perf_counter()
    sumo.start(["sumo-gui" if gui else "sumo"] + options_of(day_dir, end))
    target = {}
    while sumo.simulation.getTime() < end - 1 and sumo.simulation.getMinExpectedNumber() > 0:
        before = time.process_time()
        sumo.simulationStep()
        if steps is not None:
            seconds = time.process_time() - before
            steps.append((sumo.simulation.getTime(), seconds, reroutes(sumo, target)))
        for v in remove_at.get(sumo.simulation.getTime(), ()):
            try:
                sumo.vehicle.remove(v, sumo.constants.REMOVE_VAPORIZED)
            except sumo.TraCIException:
                pass  # the replay went another way: this vehicle has already left or parked
    sumo.close()
    return time.perf_counter() - start


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("day_dir")
    p.add_argument("--end", type=float, help="simulation end, s (default: where the day's summary.xml ends)")
    p.add_argument("--gui", action="store_true", help="in sumo-gui over TraCI")
    p.add_argument("--step-times", action="store_true", help="also the CPU time of SUMO's steps")
    a = p.parse_args()
    for f in ("sumo_options.txt", "demand.rou.xml", "summary.xml"):
        if not os.path.exists(os.path.join(a.day_dir, f)):
            sys.exit(f"error: {a.day_dir}: no {f} (the day directory of an `ergopark run` with outputs)")
    steps = [] if a.step_times else None
    print(f"{replay(a.day_dir, a.end, a.gui, steps):.3f}")
    if steps:
        seconds = sorted(s for _, s, _ in steps)
        median, slowest = statistics.median(seconds), max(steps, key=lambda step: step[1])
        print(f"{len(steps)} steps: median {median * 1e3:.2f} ms, 99th percentile "
              f"{seconds[int(0.99 * (len(seconds) - 1))] * 1e3:.2f} ms, slowest {slowest[1] * 1e3:.2f} ms at "
              f"t = {slowest[0]:.0f} s ({slowest[1] / median:.1f} x the median); "
              f"{sum(s > 10 * median for s in seconds)} steps above 10 x the median")
        with_reroute = [s for _, s, n in steps if n]
        if with_reroute:
            print(f"{len(with_reroute)} steps with a parking reroute: mean {statistics.mean(with_reroute) / median:.1f} x "
                  f"the median, slowest {max(with_reroute) / median:.1f} x")
        for t, s, n in steps:
            if s > 10 * median:
                print(f"  t = {t:.0f} s: {s / median:.1f} x the median, {n} parking reroutes")


if __name__ == "__main__":
    main()
