#!/usr/bin/python3
"""Build the ergopark SUMO networks and their additional files.

Usage: /usr/bin/python3 tools/build_networks.py [small|city|all]

For each network this writes networks/<name>/: plain XML sources, the netconvert
net, parking.add.xml (parkingAreas, chargingStations, busStops), rerouters.add.xml
(parking search), districts.taz.xml, buses.rou.xml, <name>.sumocfg and layout.json;
plus the shared networks/vtypes.add.xml. Output is deterministic: netconvert's
header comment (date, absolute paths) is stripped so reruns are byte-identical.
"""
import math
import os
import subprocess
import sys

SUMO_HOME = os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")
sys.path.append(os.path.join(SUMO_HOME, "tools"))
import sumolib  # noqa: E402  (needs SUMO_HOME/tools on sys.path)
# one writer for every network folder: the bundled ones and `ergopark network`'s
from make_network import (layout_json, other_suburbs, rerouters_xml, strip_generated_header, sumocfg_xml,  # noqa: E402
                          vtypes_xml, write, xml_doc)

NET_ROOT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "networks")

# id: (lanes, speed m/s, priority). Two-lane CBD streets let traffic pass cars
# that slow down to enter a roadside parkingArea on the right lane.
EDGE_TYPES = {
    "arterial": (2, 22.22, 9),
    "ring": (2, 16.67, 8),
    "cbd": (2, 13.89, 6),
    "residential": (1, 13.89, 3),
    "lot": (1, 8.33, 2),
}
CHARGING_POWER_W = 22000
BUS_PERIOD_S = 600
BUS_STOP_S = 20
BUS_SERVICE_END_S = 86400


class Plan:
    """Nodes and edges of one network plus the roles (CBD, origin, suburb) of edges."""

    def __init__(self, name):
        self.name = name
        self.nodes = {}        # id -> [x, y, signalised]
        self.edges = {}        # id -> (from, to, type)
        self.cbd_edges = []
        self.origins = []
        self.suburbs = {}      # location -> {"lots": [lot edge], "capacity": spaces per lot}
        self.cbd_areas = (0, 0)  # (number of areas, capacity each)
        self.bus_lines = []    # (line, [(edge, busStop or None)]) in driving order

    def node(self, nid, x, y, signalised=False):
        self.nodes[nid] = [round(x, 2), round(y, 2), signalised]
        return nid

    def edge(self, a, b, etype, both=True):
        self.edges[f"{a}_{b}"] = (a, b, etype)
        if both:
            self.edges[f"{b}_{a}"] = (b, a, etype)
        return f"{a}_{b}"

    def pos(self, nid):
        return self.nodes[nid][0], self.nodes[nid][1]


def add_cbd(plan, blocks, spacing):
    """A (blocks x blocks) signalised grid; node cXj = column letter X, row j."""
    cols = "ABCDEFGH"[:blocks + 1]
    for i, c in enumerate(cols):
        for j in range(blocks + 1):
            plan.node(f"c{c}{j}", i * spacing, j * spacing, signalised=True)
    for i, c in enumerate(cols):
        for j in range(blocks + 1):
            if i < blocks:
                plan.cbd_edges += [plan.edge(f"c{c}{j}", f"c{cols[i + 1]}{j}", "cbd"), f"c{cols[i + 1]}{j}_c{c}{j}"]
            if j < blocks:
                plan.cbd_edges += [plan.edge(f"c{c}{j}", f"c{c}{j + 1}", "cbd"), f"c{c}{j + 1}_c{c}{j}"]


def add_suburb(plan, location, inner, outer, lots, capacity):
    """Suburb on the arterial inner<->outer (inner is closer to the CBD).

    Each lot is a one-way service road parallel to the arterial, entered at the
    outer node and left at the inner node, holding one long parkingArea so that
    arriving cars stop at many different positions (high entrance throughput).
    Bus stops sit on the arterial right after/before the inner node.
    """
    (xi, yi), (xo, yo) = plan.pos(inner), plan.pos(outer)
    length = math.hypot(xo - xi, yo - yi)
    ux, uy = (xo - xi) / length, (yo - yi) / length      # outward unit vector
    lot_edges = []
    for k, side in enumerate((1, -1)[:lots]):
        px, py = -uy * side * 150, ux * side * 150           # lateral offset
        a = plan.node(f"{outer}l{k}a", xo - ux * 50 + px, yo - uy * 50 + py)
        b = plan.node(f"{outer}l{k}b", xi + ux * 50 + px, yi + uy * 50 + py)
        plan.edge(outer, a, "lot", both=False)
        lot_edges.append(plan.edge(a, b, "lot", both=False))
        plan.edge(b, inner, "lot", both=False)
    plan.suburbs[location] = {"lots": lot_edges, "capacity": capacity}


def add_homes(plan, hub, name, dx, dy):
    """Residential loop reached from `hub` by a 200 m access street.

    (dx, dy) is the unit direction from the hub into the neighbourhood. Four
    300 m streets of the loop are origin edges (cars depart there in the morning).
    """
    hx, hy = plan.pos(hub)
    px, py = -dy, dx
    a = plan.node(f"{name}a", hx + 200 * dx, hy + 200 * dy)
    ax, ay = plan.pos(a)
    b = plan.node(f"{name}b", ax + 300 * px, ay + 300 * py)
    c = plan.node(f"{name}c", ax + 300 * (px + dx), ay + 300 * (py + dy))
    e = plan.node(f"{name}e", ax + 300 * dx, ay + 300 * dy)
    plan.edge(hub, a, "residential")
    for u, v in ((a, b), (b, c), (c, e), (e, a)):
        plan.edge(u, v, "residential")
    plan.origins += [f"{b}_{a}", f"{e}_{a}", f"{c}_{b}", f"{c}_{e}"]


def chain(plan, nodes, etype):
    for a, b in zip(nodes, nodes[1:]):
        plan.edge(a, b, etype)


def small_plan():
    """3x3-block CBD (600 m), diamond ring, suburb1 west, suburb2 east, 6 home areas."""
    p = Plan("small")
    add_cbd(p, 3, 200)
    # ring nodes sit on CBD grid lines: one connector each keeps every junction 4-armed
    # (5-armed signals get netconvert programs with >2 min all-red phases)
    for ring, x, y, cbd in (("rw", -400, 200, "cA1"), ("rn", 400, 1000, "cC3"),
                            ("re", 1000, 400, "cD2"), ("rs", 200, -400, "cB0")):
        p.node(ring, x, y, signalised=True)
        p.edge(ring, cbd, "cbd")
    chain(p, ["rw", "rn", "re", "rs", "rw"], "ring")
    for nid, x, y in (("hwm", -1700, 200), ("s1i", -2700, 200), ("s1o", -3300, 200), ("hwf", -5000, 200),
                      ("hem", 2300, 400), ("s2i", 3300, 400), ("s2o", 3900, 400), ("hef", 5600, 400),
                      ("hn", 400, 2000), ("hs", 200, -1400)):
        p.node(nid, x, y)
    chain(p, ["rw", "hwm", "s1i", "s1o", "hwf"], "arterial")
    chain(p, ["re", "hem", "s2i", "s2o", "hef"], "arterial")
    p.edge("rn", "hn", "arterial")
    p.edge("rs", "hs", "arterial")
    add_suburb(p, "suburb1", "s1i", "s1o", lots=1, capacity=250)
    add_suburb(p, "suburb2", "s2i", "s2o", lots=1, capacity=250)
    for hub, name, dx, dy in (("hwm", "hw", 0, 1), ("hwf", "hx", -1, 0), ("hem", "he", 0, -1),
                              ("hef", "hy", 1, 0), ("hn", "hn", 0, 1), ("hs", "hs", 0, -1)):
        add_homes(p, hub, name, dx, dy)
    p.cbd_areas = (6, 25)   # 150 CBD spaces for ~250 commuters
    p.bus_lines = [
        ("L12", [("hwf_s1o", None), ("s1i_hwm", "bs_s1_in"), ("cB1_cC1", "bs_cbd_eb"),
                 ("hem_s2i", "bs_s2_out"), ("s2o_hef", None)]),
        ("L21", [("hef_s2o", None), ("s2i_hem", "bs_s2_in"), ("cC2_cB2", "bs_cbd_wb"),
                 ("hwm_s1i", "bs_s1_out"), ("s1o_hwf", None)]),
    ]
    return p


def city_plan():
    """5x5-block CBD (1 km), square ring 600 m outside it, 4 radial suburbs, 12 home areas."""
    p = Plan("city")
    add_cbd(p, 5, 200)
    lo, hi, cols = -600, 1600, "ABCDEF"
    # ring: corners plus one node per inner grid line (1..4) on each side, each with
    # a single connector into the CBD (4-armed junctions, see small_plan)
    sides = {"W": lambda k: ((lo, 200 * k), f"cA{k}"), "N": lambda k: ((200 * k, hi), f"c{cols[k]}5"),
             "E": lambda k: ((hi, 200 * k), f"cF{k}"), "S": lambda k: ((200 * k, lo), f"c{cols[k]}0")}
    corners = {"NW": (lo, hi), "NE": (hi, hi), "SE": (hi, lo), "SW": (lo, lo)}
    for cid, (x, y) in corners.items():
        p.node(f"r{cid}", x, y, signalised=True)
    for side, at in sides.items():
        for k in range(1, 5):
            (x, y), cbd = at(k)
            p.node(f"r{side}{k}", x, y, signalised=True)
            p.edge(f"r{side}{k}", cbd, "cbd")
    ring = (["rSW"] + [f"rW{k}" for k in range(1, 5)] + ["rNW"] + [f"rN{k}" for k in range(1, 5)]
            + ["rNE"] + [f"rE{k}" for k in range(4, 0, -1)] + ["rSE"] + [f"rS{k}" for k in range(4, 0, -1)]
            + ["rSW"])
    chain(p, ring, "ring")
    # radials (suburb, ring node, outward direction); W/S leave from grid line 2, E/N from 3
    radials = (("suburb1", "rW2", (-1, 0)), ("suburb2", "rE3", (1, 0)),
               ("suburb3", "rN3", (0, 1)), ("suburb4", "rS2", (0, -1)))
    for n, (location, rnode, (dx, dy)) in enumerate(radials, start=1):
        rx, ry = p.pos(rnode)
        hm = p.node(f"h{n}m", rx + dx * 1900, ry + dy * 1900)
        si = p.node(f"s{n}i", rx + dx * 3100, ry + dy * 3100)
        so = p.node(f"s{n}o", rx + dx * 3700, ry + dy * 3700)
        hf = p.node(f"h{n}f", rx + dx * 5400, ry + dy * 5400)
        chain(p, [rnode, hm, si, so, hf], "arterial")
        add_suburb(p, location, si, so, lots=2, capacity=400)
        add_homes(p, hm, f"h{n}m", -dy, dx)      # beside the radial, between CBD and suburb
        add_homes(p, hf, f"h{n}f", dx, dy)       # beyond the suburb
    for cid, (x, y) in corners.items():           # diagonal arterials from the ring corners
        sx, sy = (1 if x > 0 else -1), (1 if y > 0 else -1)
        hub = p.node(f"hd{cid}", x + sx * 1500, y + sy * 1500)
        p.edge(f"r{cid}", hub, "arterial")
        add_homes(p, hub, f"hd{cid}", sx / math.sqrt(2), sy / math.sqrt(2))
    p.cbd_areas = (30, 80)  # 2400 CBD spaces for ~4000 commuters
    p.bus_lines = [
        ("L12", [("h1f_s1o", None), ("s1i_h1m", "bs_s1_in"), ("cC2_cD2", "bs_cbd_eb"),
                 ("h2m_s2i", "bs_s2_out"), ("s2o_h2f", None)]),
        ("L21", [("h2f_s2o", None), ("s2i_h2m", "bs_s2_in"), ("cD3_cC3", "bs_cbd_wb"),
                 ("h1m_s1i", "bs_s1_out"), ("s1o_h1f", None)]),
        ("L34", [("h3f_s3o", None), ("s3i_h3m", "bs_s3_in"), ("cD3_cD2", "bs_cbd_sb"),
                 ("h4m_s4i", "bs_s4_out"), ("s4o_h4f", None)]),
        ("L43", [("h4f_s4o", None), ("s4i_h4m", "bs_s4_in"), ("cC2_cC3", "bs_cbd_nb"),
                 ("h3m_s3i", "bs_s3_out"), ("s3o_h3f", None)]),
    ]
    return p


# ---------------------------------------------------------------- writing helpers

def write_plain(plan, out):
    nodes = [f'<node id="{nid}" x="{x:.2f}" y="{y:.2f}" type="{node_type(plan, nid, sig)}"/>'
             for nid, (x, y, sig) in sorted(plan.nodes.items())]
    edges = [f'<edge id="{eid}" from="{a}" to="{b}" type="{t}"/>'
             for eid, (a, b, t) in sorted(plan.edges.items())]
    types = [f'<type id="{tid}" numLanes="{n}" speed="{v}" priority="{pr}"/>'
             for tid, (n, v, pr) in EDGE_TYPES.items()]
    base = os.path.join(out, "plain", plan.name)
    os.makedirs(os.path.dirname(base), exist_ok=True)
    write(base + ".nod.xml", xml_doc("nodes", nodes))
    write(base + ".edg.xml", xml_doc("edges", edges))
    write(base + ".typ.xml", xml_doc("types", types))
    return base


def node_type(plan, nid, signalised):
    """Signals only where at least three roads meet; CBD/ring corners stay priority."""
    neighbours = {b for a, b, _ in plan.edges.values() if a == nid} | {a for a, b, _ in plan.edges.values() if b == nid}
    return "traffic_light" if signalised and len(neighbours) >= 3 else "priority"


def run_netconvert(base, net_file):
    subprocess.run(["netconvert", "--node-files", base + ".nod.xml", "--edge-files", base + ".edg.xml",
                    "--type-files", base + ".typ.xml", "--offset.disable-normalization", "true",
                    "--tls.default-type", "static", "--output-file", net_file, "--no-warnings"],
                   check=True)
    strip_generated_header(net_file)


def spread(items, n):
    """n items evenly spaced through a sorted list (deterministic spatial spread)."""
    return [items[(i * len(items)) // n] for i in range(n)]


def bus_route(net, waypoints):
    edges = [waypoints[0][0]]
    for (_, _), (nxt, _) in zip(waypoints, waypoints[1:]):
        path, _ = net.getShortestPath(net.getEdge(edges[-1]), net.getEdge(nxt))
        if path is None:
            raise RuntimeError(f"no path to {nxt}")
        edges += [e.getID() for e in path[1:]]
    return edges


def build(plan):
    out = os.path.join(NET_ROOT, plan.name)
    base = write_plain(plan, out)
    net_file = os.path.join(out, f"{plan.name}.net.xml")
    run_netconvert(base, net_file)
    net = sumolib.net.readNet(net_file)

    def lane_len(edge):
        return net.getEdge(edge).getLane(0).getLength()

    # bus lines first: CBD parking avoids the bus corridors
    bus_stops, flows, bus_edges = {}, [], set()
    stop_lines = []
    for line, waypoints in plan.bus_lines:
        route = bus_route(net, waypoints)
        bus_edges.update(route)
        stops = []
        for edge, stop in waypoints:
            if stop:
                # suburb "in" stops sit at the start of the edge leaving the suburb,
                # all other stops near the end of their edge
                start = 10 if stop.endswith("_in") else lane_len(edge) - 40
                # "until" = free-flow time to the stop x1.25 plus dwell, relative to the
                # departure (SUMO shifts it per flow vehicle): a rough schedule that makes
                # the line usable for person routing
                ride = sum(net.getEdge(e).getLength() / net.getEdge(e).getSpeed()
                           for e in route[:route.index(edge)]) + start / net.getEdge(edge).getSpeed()
                until = round(1.25 * ride) + BUS_STOP_S * (len(stops) + 1)
                stop_lines.append(f'<busStop id="{stop}" lane="{edge}_0" startPos="{start:.2f}" '
                                  f'endPos="{start + 25:.2f}" lines="{line}"/>')
                stops.append(f'<stop busStop="{stop}" duration="{BUS_STOP_S}" until="{until}"/>')
                loc = "city" if "_cbd_" in stop else "suburb" + stop[4]
                bus_stops.setdefault(loc, []).append(stop)
        flows.append(f'<flow id="bus_{line}" type="bus" line="{line}" begin="0" end="{BUS_SERVICE_END_S}" '
                     f'period="{BUS_PERIOD_S}" departLane="best" departSpeed="max">')
        flows.append(f'    <route edges="{" ".join(route)}"/>')
        flows += ["    " + s for s in stops]
        flows.append("</flow>")

    # parking: CBD areas spread over CBD streets off the bus routes; suburb lots
    n_cbd, cap_cbd = plan.cbd_areas
    cbd_cands = sorted(e for e in plan.cbd_edges if e not in bus_edges)
    locations = {"city": []}
    area_lines, cs_lines, charging = [], [], {}
    area_edges, capacities = {}, {}
    for i, edge in enumerate(spread(cbd_cands, n_cbd)):
        pid = f"pa_cbd_{i}"
        locations["city"].append(pid)
        area_edges[pid], capacities[pid] = edge, cap_cbd
        area_lines.append(f'<parkingArea id="{pid}" lane="{edge}_0" startPos="10.00" '
                          f'endPos="{lane_len(edge) - 10:.2f}" roadsideCapacity="{cap_cbd}"/>')
    for loc, sub in sorted(plan.suburbs.items()):
        tag = "s" + loc[len("suburb"):]
        locations[loc] = []
        for k, edge in enumerate(sub["lots"]):
            pid = f"pa_{tag}" if len(sub["lots"]) == 1 else f"pa_{tag}_{k}"
            cid = "cs" + pid[2:]
            locations[loc].append(pid)
            area_edges[pid], capacities[pid] = edge, sub["capacity"]
            rng = f'lane="{edge}_0" startPos="5.00" endPos="{lane_len(edge) - 5:.2f}"'
            area_lines.append(f'<parkingArea id="{pid}" {rng} roadsideCapacity="{sub["capacity"]}"/>')
            cs_lines.append(f'<chargingStation id="{cid}" {rng} power="{CHARGING_POWER_W}" '
                            f'efficiency="0.95" chargeDelay="0"/>')
            charging.setdefault(loc, []).append(cid)
    write(os.path.join(out, "parking.add.xml"),
          xml_doc("additional", area_lines + cs_lines + sorted(stop_lines)))

    # a full suburb lot sends cars to the other lots of that suburb first, then other suburbs
    write(os.path.join(out, "rerouters.add.xml"), rerouters_xml(locations, area_edges, other_suburbs(locations)))

    write(os.path.join(out, "buses.rou.xml"), xml_doc("routes", flows))
    write(os.path.join(out, "districts.taz.xml"), xml_doc("tazs", [
        f'<taz id="homes" edges="{" ".join(plan.origins)}"/>',
        f'<taz id="cbd" edges="{" ".join(plan.cbd_edges)}"/>']))
    files = {"net": f"{plan.name}.net.xml", "vehicle_types": "../vtypes.add.xml", "parking": "parking.add.xml",
             "additional": ["rerouters.add.xml"], "routes": ["buses.rou.xml"]}
    write(os.path.join(out, f"{plan.name}.sumocfg"), sumocfg_xml(files))
    write(os.path.join(out, "layout.json"), layout_json(files, {
        "locations": locations,
        "capacities": capacities,
        "charging_stations": charging,
        "origins": plan.origins,
        "cbd_edges": plan.cbd_edges,
        "bus_stops": {loc: sorted(ids) for loc, ids in sorted(bus_stops.items())},
        "bus_lines": [line for line, _ in plan.bus_lines],
    }))


PLANS = {"small": small_plan, "city": city_plan}


def main(argv):
    which = argv[1] if len(argv) > 1 else "all"
    if which not in list(PLANS) + ["all"]:
        sys.exit(__doc__)
    os.makedirs(NET_ROOT, exist_ok=True)
    write(os.path.join(NET_ROOT, "vtypes.add.xml"), vtypes_xml())
    for name in (PLANS if which == "all" else [which]):
        build(PLANS[name]())


if __name__ == "__main__":
    main(sys.argv)
