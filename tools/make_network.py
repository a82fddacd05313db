#!/usr/bin/python3
"""Build an ergopark network folder from an existing SUMO scenario or an OpenStreetMap extract.

Run through `ergopark network ...` (or /usr/bin/python3 tools/make_network.py ...):

  from a SUMO scenario:  --net my.net.xml --additional parking.add.xml[,more.add.xml]   (or --sumocfg my.sumocfg)
  from OSM:              --osm extract.osm[.gz]   (netconvert with SUMO's typemaps; parking from amenity=parking)
  the areas there:       --list-areas [--format table|tsv]   --areas-geojson areas.geojson   (then stop)
  locations:             --city ID,ID --suburb east=ID,ID --suburb west=ID   (parkingArea IDs), or by place:
    --city xy:1670,1230,250           areas whose middle is within 250 m of x,y 1670,1230 (net coordinates, m)
    --city latlon:48.0010,11.0225,250   ... of that point in WGS84 degrees, latitude first (a projected net: OSM)
    --city "polygon:X,Y X,Y X,Y ..."  areas whose middle lies inside (net coordinates; quoted: one word)
    --city name:markt                 areas whose name (OSM: the lot's) or street contains it, any case
    --suburb east=name:ost            (likewise for each suburb; a place that covers no area, or an area in two
                                      locations, is refused, naming the nearest areas or both locations)
  output:                --out networks/mycity [--overwrite]

The folder it writes (networks/README.md, "Network folder format") is complete: the net, parking.add.xml (the
chosen parkingAreas and the chargingStations on their lanes), rerouters.add.xml (one location-aware rerouter per
location), vtypes.add.xml (ergopark's commuter types), <name>.sumocfg (to look at it in sumo-gui), layout.json
and report.md (areas, capacities, homes, unreachable pairs removed, what was guessed).
Bad input: one line `error: <file or option>: <ID>: what was expected`, exit 2; a failing SUMO tool: exit 1.
"""
import argparse
import collections
import gzip
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from xml.sax.saxutils import quoteattr

SUMO_HOME = os.environ.setdefault("SUMO_HOME", "/usr/share/sumo")
sys.path.append(os.path.join(SUMO_HOME, "tools"))
import sumolib  # noqa: E402  (needs SUMO_HOME/tools on sys.path)
from sumolib.net.connection import Connection  # noqa: E402

REROUTER_END_S = 10 ** 6  # rerouters stay active for any simulated horizon
CITY = "city"             # the CBD location's name in layout.json (scenarios say `city: city`)
COMMUTER_CLASS = "passenger"
SECTORS = 8               # homes are spread over this many compass sectors around the City
SPACE_M2 = 25.0           # an OSM parking lot without a capacity tag: one space per this much of its area
NODE_SPACES = 10          # an amenity=parking node without a capacity tag (no area to go by)
CBD_WALK_M = 300.0        # the default CBD: car edges this close to a City area (a walk from a lot)
CBD_MOST = 0.5            # a CBD over this share of the net's car-edge length is warned about
CHARGING_EFFICIENCY = 0.95  # the bundled networks' chargingStations
# The vehicle classes SUMO 1.15 knows (utils/common/SUMOVehicleClass.cpp); newer ones (container, cable_car,
# subway, aircraft, wheelchair, scooter, drone) make it refuse a net.
SUMO_1_15_CLASSES = {
    "ignoring", "private", "emergency", "authority", "army", "vip", "pedestrian", "passenger", "hov", "taxi", "bus",
    "coach", "delivery", "truck", "trailer", "motorcycle", "moped", "bicycle", "evehicle", "tram", "rail_urban",
    "rail", "rail_electric", "rail_fast", "ship", "custom1", "custom2", "all"}
# SUMO's own OSM import (tools/osmBuild.py, osmWebWizard.py) for cars and buses, keeping only the edges they may
# use: ergopark's persons walk on the road lanes (the typemaps let pedestrians use every street but motorways
# and trunk roads), so no sidewalks, footways or crossings; on Bad Hersfeld those made each step 2.5x slower
# and 93 commuters a day teleport (docs/your-own-city.md, "Step times"). The stops and route relations OSM has come
# out as busStops and ptLines (stops 20 m long, room for a bus).
OSM_TYPEMAPS = ("osmNetconvert.typ.xml", "osmNetconvertUrbanDe.typ.xml")
OSM_OPTIONS = ["--geometry.remove", "--roundabouts.guess", "--ramps.guess", "--junctions.join", "--tls.guess-signals",
               "--tls.discard-simple", "--tls.join", "--tls.default-type", "actuated", "--junctions.corner-detail", "5",
               "--output.street-names", "--keep-edges.by-vclass", f"{COMMUTER_CLASS},bus", "--ptline-clean-up",
               "--osm.stop-output.length", "20", "--no-warnings"]
BUS_PERIOD_S = 600        # a bus line OSM gives no interval: one bus every 10 min each way (ptlines2flows' -p)
BUSES_END_S = 86400       # bus flows run all day: any day_end_s a scenario sets
SHUTTLE_DWELL_S = 20      # a generated shuttle's stop, as the bundled lines' and ptlines2flows' stops
SHUTTLE_SLACK = 1.3       # its timetable: free-flow time times this (the intermodal router plans on it)
# --scenario-out: the starting scenario's stated assumptions (written into its comments, each a parameter).
WALK_M_PER_S = 1.2        # walking speed; a walk is 1.3x the straight line
WALK_DETOUR = 1.3
STARTING_WEIGHTS = {      # utils per unit: a value of time of 12 per hour (0.05 / 0.25 per min), walking and
    "car_min": -0.05,     # waiting weighed twice riding (the usual finding of mode-choice studies)
    "walk_min": -0.10,
    "wait_min": -0.10,
    "bus_min": -0.05,
    "money": -0.25,
}
STARTING_CITY_FEE = 4.0   # a day's parking in the City, in the scenario's currency; the suburbs' lots are free
STARTING_FARE = 2.0       # a bus ride from a suburb (0 where its persons walk)
STARTING_CHARGE = 0.75    # utils an electric car's driver sees in a charger (~3 units of money's worth)


class InputError(Exception):
    """Bad input: printed as one line, exit 2."""


# ---------------------------------------------------------------- writing (shared with build_networks.py)

def write(path, text):
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)


def xml_doc(root, lines, attrs=""):
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<{root}{attrs}>\n' + "".join(
        f"    {line}\n" for line in lines) + f"</{root}>\n"


def vtypes_xml():
    """ergopark's vehicle types; battery params use the SUMO 1.15 names."""
    return xml_doc("additional", [
        '<vType id="commuter_combustion" vClass="passenger" emissionClass="HBEFA3/PC_G_EU4"/>',
        '<vType id="commuter_electric" vClass="passenger" emissionClass="Energy/unknown">',
        '    <param key="has.battery.device" value="true"/>',
        '    <param key="maximumBatteryCapacity" value="60000"/>',
        '    <param key="actualBatteryCapacity" value="30000"/>',
        '    <param key="maximumPower" value="150000"/>',
        '    <param key="vehicleMass" value="1800"/>',
        '    <param key="frontSurfaceArea" value="2.2"/>',
        '    <param key="airDragCoefficient" value="0.29"/>',
        '    <param key="constantPowerIntake" value="300"/>',
        '    <param key="propulsionEfficiency" value="0.9"/>',
        '    <param key="recuperationEfficiency" value="0.7"/>',
        "</vType>",
        '<vType id="bus" vClass="bus" emissionClass="HBEFA3/Bus" length="12" personCapacity="70"/>',
    ])


def rerouters_xml(locations, area_edges, fallback):
    """One rerouter per location, on the edges of all its areas (SUMO 1.15 wants every area to have its own).

    A City searcher tries only City areas: a CBD commuter who finds it full keeps searching in the CBD, as
    ergopark's plant expects (search_limit_s ends it). A suburb's searcher tries its own areas first, then
    `fallback[location]`: the areas of the suburbs named there, in that order.
    """
    lines = []
    for loc, areas in locations.items():
        alternatives = areas + [a for other in fallback.get(loc, []) for a in locations[other] if a not in areas]
        edges = list(dict.fromkeys(area_edges[a] for a in areas))
        lines.append(f'<rerouter id="rr_{loc}" edges="{" ".join(edges)}">')
        lines.append(f'    <interval begin="0" end="{REROUTER_END_S}">')
        lines += [f'        <parkingAreaReroute id="{a}" visible="true"/>' for a in alternatives]
        lines += ["    </interval>", "</rerouter>"]
    return xml_doc("additional", lines)


def other_suburbs(locations):
    """The bundled networks' fallback: a full suburb sends its searchers to the other suburbs."""
    suburbs = [loc for loc in locations if loc != CITY]
    return {loc: [s for s in suburbs if s != loc] for loc in suburbs}


def sumocfg_xml(layout):
    return xml_doc("configuration", [
        "<input>",
        f'    <net-file value="{layout["net"]}"/>',
        f'    <additional-files value="{",".join([layout["vehicle_types"], layout["parking"]] + layout["additional"])}"/>',
    ] + ([f'    <route-files value="{",".join(layout["routes"])}"/>'] if layout["routes"] else []) + ["</input>"])


def layout_json(files, ids):
    """layout.json's text: where the files are, then the IDs (networks/README.md documents every key)."""
    return json.dumps({**files, **ids}, indent=1) + "\n"


# ---------------------------------------------------------------- reading the inputs

def split_ids(text, option):
    ids = [i for i in text.split(",") if i]
    if not ids:
        raise InputError(f"{option}: expected a comma-separated list of parkingArea IDs, found '{text}'")
    return ids


PLACES = ("xy:", "latlon:", "polygon:", "name:")
SELECTION = "ID,ID,..., xy:X,Y,R, latlon:LAT,LON,R, polygon:X,Y X,Y X,Y ... or name:TEXT"
NEAREST_SHOWN = 3


class Selection:
    """One location's --city or --suburb NAME=...: parkingArea IDs, or a place that covers areas, found once the
    net is read: a circle in the net's coordinates (xy:X,Y,R, m) or in WGS84 degrees (latlon:LAT,LON,R, R in m;
    latitude first, as maps give it), a polygon in the net's coordinates, or part of a lot's or its street's
    name (case-insensitive). The syntax is checked here, before any SUMO tool runs."""

    def __init__(self, option, typed, text):
        self.option, self.typed, self.text = option, typed, text
        self.kind = next((k[:-1] for k in PLACES if text.startswith(k)), "ids")
        value = text[len(self.kind) + 1:] if self.kind != "ids" else text
        if self.kind == "ids":
            self.ids = [i for i in value.split(",") if i]
            if not self.ids:
                raise InputError(f"{option}: expected {SELECTION}, found '{text}'")
        elif self.kind in ("xy", "latlon"):
            what = ("X,Y,R (a point in the net's coordinates and a radius > 0, m)" if self.kind == "xy" else
                    "LAT,LON,R (WGS84 degrees, latitude first, and a radius > 0 in m)")
            try:
                a, b, self.radius = (float(v) for v in value.split(","))
            except ValueError:
                raise InputError(f"{option}: expected {self.kind}:{what}, found '{text}'")
            if not all(math.isfinite(v) for v in (a, b, self.radius)) or self.radius <= 0 or (
                    self.kind == "latlon" and not (abs(a) <= 90 and abs(b) <= 180)):
                raise InputError(f"{option}: expected {self.kind}:{what}, found '{text}'")
            self.point = (a, b)
        elif self.kind == "polygon":
            self.polygon = parse_polygon([value], option)
        else:
            self.needle = value.strip().casefold()
            if not self.needle:
                raise InputError(f"{option}: expected name:TEXT (part of a lot's or a street's name), found '{text}'")

    def resolve(self, net, parking, places):
        """(ID, note) for each area this selection covers (IDs: as given; a place: in natural ID order); the note,
        for the report, is a circle's distance from its centre."""
        if self.kind == "ids":
            for a in self.ids:
                if a not in parking:
                    where = ", ".join(sorted({os.path.basename(f) for _, f in parking.values()})) or "the source"
                    hint = f"; a place is {', '.join(PLACES)}..." if ":" in self.text else ""
                    raise InputError(f"{self.option}: parking area '{a}' is not defined in {where} "
                                     f"({len(parking)} parkingAreas there{hint})")
            return [(a, "") for a in self.ids]
        located = {a: p.point for a, p in places.items() if p.point}
        if self.kind == "name":
            covered = {a: "" for a, p in places.items()
                       if self.needle in p.name.casefold() or self.needle in p.street.casefold()}
            if not covered:
                raise InputError(f"{self.option}: {self.text}: no parkingArea's name or street name contains "
                                 f"'{self.needle}' (searched {counted(len(places), 'parkingArea')}; --list-areas "
                                 "shows their names and streets)")
        elif self.kind == "polygon":
            covered = {a: "" for a, p in located.items() if sumolib.geomhelper.isWithin(p, self.polygon)}
            if not covered:
                outline = self.polygon + self.polygon[:1]
                raise InputError(f"{self.option}: no parkingArea's middle lies inside the polygon; nearest: " + nearest(
                    located, lambda p: sumolib.geomhelper.distancePointToPolygon(p, outline), "from it"))
        else:
            centre, where = self.point, f"x,y {self.point[0]:g},{self.point[1]:g} (net coordinates)"
            if self.kind == "latlon":
                if not projected(net):
                    raise InputError(f"{self.option}: {self.text}: the net has no geographic projection, so no "
                                     "lon/lat; give xy:X,Y,R in its coordinates (--list-areas shows the areas' x,y)")
                need_pyproj()
                centre = net.convertLonLat2XY(self.point[1], self.point[0])
                where = f"lat,lon {self.point[0]:g},{self.point[1]:g} (x,y {centre[0]:.0f},{centre[1]:.0f} in the net)"
            covered = {a: f"{math.dist(p, centre):.0f} m from the centre" for a, p in located.items()
                       if math.dist(p, centre) <= self.radius}
            if not covered:
                raise InputError(f"{self.option}: {self.text}: no parkingArea's middle lies within {self.radius:g} m "
                                 f"of {where}; nearest: " + nearest(located, lambda p: math.dist(p, centre), "away"))
        return [(a, covered[a]) for a in sorted(covered, key=natural_key)]


def nearest(located, distance, how):
    """'pa_1 120 m away, pa_2 340 m away': the areas closest by `distance`, for a place that covers none."""
    ranked = sorted(located, key=lambda a: (distance(located[a]), natural_key(a)))[:NEAREST_SHOWN]
    return ", ".join(f"{a} {distance(located[a]):.0f} m {how}" for a in ranked) or "none (no parkingArea on the net)"


# The scenario's rule for names (src/scenario/scenario.cpp valid_name): names become file names and CSV
# columns, so nothing that could climb out of a folder ("../x") or split a CSV field.
NAME_RULE = re.compile(r"[A-Za-z][A-Za-z0-9_-]*\Z")


def finite_number(text):
    """argparse's float() takes 'nan' and 'inf'; a length, radius or power must be a finite number."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, found '{text}'") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, found '{text}'")
    return value


def parse_locations(args):
    """Each location's Selection, the City first; a location given twice is refused."""
    selections = {CITY: Selection("--city", f"--city {args.city}", args.city)}
    for spec in args.suburb:
        name, sep, text = spec.partition("=")
        if not sep or not name:
            raise InputError(f"--suburb: expected NAME={SELECTION}, found '{spec}'")
        if not NAME_RULE.match(name):
            raise InputError(f"--suburb: expected a NAME of letters, digits, '_' or '-' starting with a letter "
                             f"(it names files and CSV columns), found '{name}'")
        if name in selections:
            raise InputError(f"--suburb: location '{name}' is given twice (the City is '{CITY}')")
        selections[name] = Selection(f"--suburb {name}", f"--suburb {spec}", text)
    return selections


def resolve_locations(selections, net, parking):
    """Each location's parkingArea IDs, from its selection on this net; an area in two locations is refused,
    naming both. Also, per location, how it was chosen and its areas with their names, for the report."""
    places = area_places(net, parking)
    locations, chosen, owner = {}, [], {}
    for loc, selection in selections.items():
        found = selection.resolve(net, parking, places)
        for a, _ in found:
            if a in owner:
                raise InputError(f"{selection.option}: parking area '{a}' is already in location {owner[a]} "
                                 f"({selections[owner[a]].typed}); an area belongs to one location")
            owner[a] = loc
        locations[loc] = [a for a, _ in found]
        named = [f"`{a}`" + "".join(f" {w}" for w in (places[a].name, places[a].street and f"on {places[a].street}",
                                                       note and f"({note})") if w) for a, note in found]
        chosen.append(f"- {loc}, `{selection.typed}`: {', '.join(named)}")
    return locations, chosen


def parse_fallback(args, locations):
    if args.suburb_fallback == "others":
        return other_suburbs(locations)
    if args.suburb_fallback == "none":
        return {}
    fallback = {}
    for spec in args.suburb_fallback.split(";"):
        loc, sep, rest = spec.partition(":")
        targets = [t for t in rest.split(",") if t]
        for name in [loc] + targets:
            if name not in locations or name == CITY or not sep:
                raise InputError(f"--suburb-fallback: expected others, none or SUBURB:SUBURB,...;..., "
                                 f"found '{spec}' ('{name}' is not a suburb)")
        fallback[loc] = targets
    return fallback


def sumocfg_inputs(path):
    """net-file and additional-files of a .sumocfg, relative to it."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise InputError(f"{path}: cannot read the SUMO configuration ({e})")
    base = os.path.dirname(path)

    def values(tag):
        el = root.find(f".//{tag}")
        return [os.path.join(base, v) for v in el.get("value", "").split(",") if v] if el is not None else []
    nets = values("net-file")
    if not nets:
        raise InputError(f"{path}: net-file: missing (required)")
    return nets[0], values("additional-files")


def read_stops(files):
    """parkingArea and chargingStation elements of the additional files, by ID, with the file of each."""
    parking, charging = {}, {}
    for path in files:
        try:
            root = ET.parse(path).getroot()
        except (OSError, ET.ParseError) as e:
            raise InputError(f"{path}: cannot read the additional file ({e})")
        for el in root.iter("parkingArea"):
            parking[el.get("id")] = (el, path)
        for el in root.iter("chargingStation"):
            charging[el.get("id")] = (el, path)
    return parking, charging


def capacity(element):
    """What SUMO 1.15 gives an area: roadsideCapacity plus its <space> children."""
    return int(element.get("roadsideCapacity", "0")) + len(element.findall("space"))


def sumo_version():
    """The installed SUMO's version as a tuple, e.g. (1, 15, 0), from `sumo --version`."""
    result = subprocess.run(["sumo", "--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    found = re.search(r"Version (\d+(?:\.\d+)*)", result.stdout)
    return tuple(int(v) for v in found.group(1).split(".")) if found else ()


def version_text(version):
    return ".".join(map(str, version))


def fit_vehicle_classes(text, known):
    """The net's text with the vehicle classes an older SUMO does not know taken out of every allow and
    disallow list (a lane that allowed only those then allows nothing), and {class: lists it was in}."""
    removed = {}

    def fit(match):
        attribute, classes = match.group(1), match.group(2).split()
        kept = [c for c in classes if c in known]
        for c in classes:
            if c not in known:
                removed[c] = removed.get(c, 0) + 1
        if len(kept) == len(classes):
            return match.group(0)
        if not kept:  # allowed only classes it does not know: nothing; disallowed only those: nothing disallowed
            return 'disallow="all"' if attribute == "allow" else ""
        return f'{attribute}="{" ".join(kept)}"'
    return re.sub(r'\b(allow|disallow)="([^"]*)"', fit, text), removed


def copy_net(source, target):
    """The net, decompressed (ergopark scans it as text), into the folder; a net written by a newer SUMO
    fitted to the installed one (the vehicle classes it does not know removed), with a note saying what
    changed, or None. The user's file is left as it is."""
    opener = gzip.open if source.endswith(".gz") else open
    try:
        with opener(source, "rb") as src:
            text = src.read().decode("utf-8")
    except (OSError, UnicodeDecodeError) as e:
        raise InputError(f"--net: cannot read '{source}' ({getattr(e, 'strerror', None) or e})")
    found = re.search(r'<net\b[^>]*\bversion="(\d+(?:\.\d+)*)"', text[:4096])
    written_by = tuple(int(v) for v in found.group(1).split(".")) if found else ()
    installed = sumo_version()
    note = None
    if written_by and installed and written_by[:2] > installed[:2]:
        text, removed = fit_vehicle_classes(text, SUMO_1_15_CLASSES)
        what = (f"vehicle classes SUMO {version_text(installed)} does not know removed from the lanes' permissions: "
                + ", ".join(f"{c} ({n} lists)" for c, n in sorted(removed.items()))) if removed else "nothing to change"
        note = (f"the net was written by SUMO {version_text(written_by)}, newer than this SUMO "
                f"({version_text(installed)}): {what}; `{os.path.basename(source)}` itself is unchanged")
    with open(target, "w", encoding="utf-8") as dst:
        dst.write(text)
    return note


def strip_generated_header(path):
    """Drop a SUMO tool's "generated on <date> ... <configuration>" comment: rebuilt files are byte-identical."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    write(path, re.sub(r"<!-- generated on .*?-->\n\n", "", text, count=1, flags=re.S))


def tool_failure(what, command, returncode, output):
    """The message for a SUMO tool that failed: the first of its own error lines (the one that says why),
    a few more error and warning lines without repeats, its last line, the command and where the whole
    log is kept (SUMO's "Quitting (on error)." alone says nothing)."""
    lines = [line.strip() for line in output.splitlines() if line.strip()]
    telling, seen = [], set()
    for line in lines:
        if re.match(r"(Error|Warning)\b", line) and line not in seen:
            seen.add(line)
            telling.append(line)
    shown = [line for line in telling if line.startswith("Error")][:1] or telling[:1] or lines[-1:] or ["(no message)"]
    more = [line for line in telling if line not in shown][:4]
    if lines and lines[-1] not in shown + more:
        more.append(lines[-1])
    fd, log = tempfile.mkstemp(prefix=f"ergopark-{what}-", suffix=".log")
    with os.fdopen(fd, "w") as f:
        f.write(" ".join(command) + "\n" + output)
    message = [f"error: {what} failed (exit {returncode}): {shown[0]}"]
    message += [f"  {line}" for line in more]
    if len(telling) > len(shown) + len(more):
        message.append(f"  ... and {len(telling) - len(shown) - len(more)} more error and warning lines")
    message.append(f"  command: {' '.join(command)}")
    message.append(f"  full log: {log}")
    return "\n".join(message)


def run_tool(command, what, cwd=None):
    result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=cwd)
    if result.returncode != 0:
        sys.exit(tool_failure(what, command, result.returncode, result.stdout))
    return result


def convert_osm(osm, out, name):
    """netconvert with SUMO's OSM typemaps; parkingAreas from amenity=parking, the IDs of ways dropped for want
    of a shape; the bus lines (a Transit, or why there are none)."""
    if not os.path.isfile(osm):
        raise InputError(f"--osm: cannot read '{osm}' (no such file)")
    if osm.endswith(".gz"):  # netconvert 1.15 reads no nodes from a gzipped OSM file
        plain = os.path.join(out, "extract.osm.xml")
        with gzip.open(osm, "rb") as src, open(plain, "wb") as dst:
            shutil.copyfileobj(src, dst)
        osm = plain
    typemaps = ",".join(os.path.join(SUMO_HOME, "data", "typemap", t) for t in OSM_TYPEMAPS)
    net = os.path.join(out, f"{name}.net.xml")
    stops, lines = os.path.join(out, "osm_stops.add.xml"), os.path.join(out, "osm_ptlines.xml")
    run_tool(["netconvert", "--osm-files", osm, "--type-files", typemaps] + OSM_OPTIONS +
             ["--output-file", net, "--ptstop-output", stops, "--ptline-output", lines], "netconvert")
    strip_generated_header(net)
    parking = os.path.join(out, "osm_parking.add.xml")
    areas, estimated, shapeless = osm_parking_areas(osm, net, out)
    write(parking, xml_doc("additional", areas))
    return net, [parking], estimated, shapeless, osm_bus_lines(net, stops, lines, out)


class Transit:
    """An OSM extract's buses: the busStops file and the route file of bus flows that serve them."""

    def __init__(self, stops, flows, found):
        self.stops, self.flows, self.found = stops, flows, found


def osm_bus_lines(net, stops, lines, workdir):
    """Bus flows for the extract's bus route relations (SUMO's tools/ptlines2flows.py: each line's route through
    its stops as netconvert matched them, a bus every BUS_PERIOD_S where OSM gives no interval, and `until` at
    each stop from a trial run, which SUMO's person router needs to use a line). Returns a Transit, or a
    sentence saying why there is none (no bus line with two stops on the net)."""
    bus_lines = sum(1 for line in ET.parse(lines).getroot().iter("ptLine") if line.get("vClass") == "bus")
    found = f"{sum(1 for _ in ET.parse(stops).getroot().iter('busStop'))} busStops and {bus_lines} bus ptLines"
    flows = os.path.join(workdir, "buses.rou.xml")
    if bus_lines:
        run_tool([sys.executable, os.path.join(SUMO_HOME, "tools", "ptlines2flows.py"), "-n", net, "-s", stops,
                  "-l", lines, "-o", flows, "-p", str(BUS_PERIOD_S), "-b", "0", "-e", str(BUSES_END_S),
                  "--types", "bus", "--no-vtypes", "--ignore-errors"], "ptlines2flows.py", cwd=workdir)
        if any(True for _ in ET.parse(flows).getroot().iter("flow")):
            return Transit(stops, flows, found)
    return f"netconvert found {found} in the extract, no bus line with two stops: no buses (`routes: []`)"


def osm_parking_areas(osm, net_file, workdir):
    """parkingArea lines for the OSM extract's amenity=parking lots (ways and nodes), ID = the OSM ID, and
    for each lot without a capacity tag how its capacity was estimated.

    polyconvert projects the lots onto the net (SUMO's own OSM conventions, no pyproj). Capacity: the lot's
    `capacity` tag, else its area at SPACE_M2 per space (a lot's spaces with their aisles), else (a node
    without one) NODE_SPACES. The area sits on the car lane nearest the lot's centre (its access road),
    over the whole lane, so arrivals stop at many positions (one packed stop admits ~700 cars/h).
    """
    typemap = os.path.join(workdir, "parking.typ.xml")
    write(typemap, xml_doc("polygonTypes", ['<polygonType id="amenity.parking" name="parking"/>']))
    polys = os.path.join(workdir, "osm_parking.poly.xml")
    # An extract as downloaded cuts the ways that cross its bounding box: they lose their nodes, and
    # polyconvert would quit on the first ("Polygon '...' has no shape"). They are dropped and counted.
    converted = run_tool(["polyconvert", "--osm-files", osm, "--net-file", net_file, "--type-file", typemap,
                          "--all-attributes", "--output-file", polys, "--no-warnings", "--ignore-errors", "true"],
                         "polyconvert")
    shapeless = sorted(set(re.findall(r"Polygon '([^']+)' has no shape", converted.stdout)))
    net = sumolib.net.readNet(net_file)
    lanes = LaneIndex(net)
    lines, estimated = [], {}
    for el in ET.parse(polys).getroot():
        if el.tag not in ("poly", "poi") or el.get("type") != "parking":  # --all-attributes brings every way
            continue
        tags = {p.get("key"): p.get("value") for p in el.iter("param")}
        if el.tag == "poly":
            shape = [tuple(map(float, xy.split(","))) for xy in el.get("shape").split()]
            centre = (sum(x for x, _ in shape) / len(shape), sum(y for _, y in shape) / len(shape))
            estimate = max(1, round(polygon_area(shape) / SPACE_M2))
            how = f"{polygon_area(shape):.0f} m2 at {SPACE_M2:g} m2 per space"
        else:
            centre, estimate = (float(el.get("x")), float(el.get("y"))), NODE_SPACES
            how = f"a node: {NODE_SPACES} spaces"
        spaces = tags.get("capacity", "")
        if not (spaces.isdigit() and int(spaces) > 0):
            spaces, estimated[el.get("id")] = estimate, how
        lane = lanes.nearest(centre)
        if lane is None:
            continue
        length = lane.getLength()
        margin = min(5.0, length / 4)
        name = f' name={quoteattr(tags["name"])}' if tags.get("name") else ""
        lines.append(f'<parkingArea id="{el.get("id")}" lane="{lane.getID()}" startPos="{margin:.2f}" '
                     f'endPos="{length - margin:.2f}" roadsideCapacity="{spaces}"{name}/>')
    return lines, estimated, shapeless


def polygon_area(shape):
    return abs(sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(shape, shape[1:] + shape[:1]))) / 2


class LaneIndex:
    """Car lanes in square cells, to find the nearest one without rtree (not in Debian's sumo-tools deps)."""
    CELL_M = 200.0

    def __init__(self, net):
        self.cells = {}
        for e in net.getEdges():
            if e.getFunction() != "":
                continue
            for lane in e.getLanes():
                if not lane.allows(COMMUTER_CLASS) or lane.getLength() < 20:
                    continue
                xs, ys = zip(*lane.getShape())
                for cx in range(int(min(xs) // self.CELL_M), int(max(xs) // self.CELL_M) + 1):
                    for cy in range(int(min(ys) // self.CELL_M), int(max(ys) // self.CELL_M) + 1):
                        self.cells.setdefault((cx, cy), []).append(lane)

    def nearest(self, point, rings=3):
        cx, cy = int(point[0] // self.CELL_M), int(point[1] // self.CELL_M)
        near = {lane for dx in range(-rings, rings + 1) for dy in range(-rings, rings + 1)
                for lane in self.cells.get((cx + dx, cy + dy), [])}
        return min(near, key=lambda lane: (sumolib.geomhelper.distancePointToPolygon(point, lane.getShape()),
                                           lane.getID()), default=None)


# ---------------------------------------------------------------- choosing homes and CBD edges

Place = collections.namedtuple("Place", "point street name")


def net_lane(net, lane_id):
    """The net's lane of that ID, or None."""
    edge, _, index = lane_id.rpartition("_")
    if net.hasEdge(edge) and index.isdigit() and int(index) < len(net.getEdge(edge).getLanes()):
        return net.getEdge(edge).getLane(int(index))
    return None


def area_places(net, parking):
    """Where each parkingArea is: its middle (None when its lane is not in the net), its edge's street name and
    its own name ('' where there is none; OSM lots have their `name` tag)."""
    places = {}
    for a, (el, _) in parking.items():
        lane = net_lane(net, el.get("lane", ""))
        places[a] = Place(area_point(net, el) if lane else None, lane.getEdge().getName() or "" if lane else "",
                          el.get("name", ""))
    return places


def projected(net):
    """Whether the net's x,y map to lon/lat: netconvert's OSM import writes a projParameter, a net built from
    plain x,y "!" (sumolib 1.15 has no getter for it)."""
    return net._location.get("projParameter", "!") not in ("!", "")


def need_pyproj():
    """sumolib converts to and from lon/lat with pyproj, which Debian packages apart from sumo-tools."""
    try:
        import pyproj  # noqa: F401
    except ImportError:
        sys.exit("error: lon/lat need pyproj: install Debian's python3-pyproj (tools/setup.sh does)")


def area_point(net, element):
    lane = net.getLane(element.get("lane"))
    start = float(element.get("startPos", "0"))
    end = float(element.get("endPos", str(lane.getLength())))
    offset = (start if start >= 0 else lane.getLength() + start) + (end if end >= 0 else lane.getLength() + end)
    return sumolib.geomhelper.positionAtShapeOffset(lane.getShape(), max(0.0, min(offset / 2, lane.getLength())))


def predecessors(net):
    """For each edge, the edges a car may come from (lane permissions and connections for passenger cars)."""
    before = {e: [] for e in net.getEdges()}
    for e in net.getEdges():
        if e.allows(COMMUTER_CLASS):
            for to in e.getAllowedOutgoing(COMMUTER_CLASS):
                before[to].append(e)
    return before


def reaching(target, before):
    """Every edge from which a car can drive to `target` (reverse breadth-first search)."""
    seen, todo = {target}, [target]
    while todo:
        for e in before[todo.pop()]:
            if e not in seen:
                seen.add(e)
                todo.append(e)
    return seen


def home_candidates(net, min_length_m):
    """Edges where the network begins for a car, and every car edge (the fallback), both long enough.

    Commuters come from outside the modelled area or from its dead ends: an edge a car can only enter by
    turning round at its end (a cut OSM boundary, a cul-de-sac) or not at all is where a real one starts.
    """
    def usable(e):
        return e.allows(COMMUTER_CLASS) and e.getLength() >= min_length_m and e.getFunction() == ""

    def begins(e):
        return all(c.getDirection() == Connection.LINKDIR_TURN for f, cons in e.getIncoming().items()
                   if f.allows(COMMUTER_CLASS) for c in cons)
    every = [e for e in net.getEdges() if usable(e)]
    return [e for e in every if begins(e)], every


def sector_of(point, centre):
    angle = math.atan2(point[1] - centre[1], point[0] - centre[0])
    return int(((angle + math.pi) / (2 * math.pi)) * SECTORS) % SECTORS


def spread_over_directions(edges, centre):
    """Round robin over compass sectors, farthest first in each: homes in every direction the net reaches."""
    def where(e):
        return e.getFromNode().getCoord()
    sectors = {}
    for e in sorted(edges, key=lambda e: (-math.dist(where(e), centre), e.getID())):
        sectors.setdefault(sector_of(where(e), centre), []).append(e)
    order = []
    while any(sectors.values()):
        for s in sorted(sectors):
            if sectors[s]:
                order.append(sectors[s].pop(0))
    return order


def unreachable_by_sumo(net_file, homes, area_edges, workdir):
    """(home, area) pairs SUMO's own router (duarouter, passenger car) finds no route for."""
    trips = os.path.join(workdir, "reach.trips.xml")
    pairs = {}
    lines = []
    for i, home in enumerate(homes):
        for j, (area, edge) in enumerate(sorted(area_edges.items())):
            pairs[f"t{i}_{j}"] = (home, area)
            lines.append(f'<trip id="t{i}_{j}" depart="0" from="{home}" to="{edge}"/>')
    write(trips, xml_doc("routes", lines))
    routes = os.path.join(workdir, "reach.rou.xml")
    run_tool(["duarouter", "-n", net_file, "--route-files", trips, "-o", routes, "--ignore-errors", "true",
              "--no-warnings", "true", "--no-step-log", "true", "--repair", "false"], "duarouter")
    routed = {el.get("id") for el in ET.parse(routes).getroot().iter("vehicle")}
    return [pairs[t] for t in pairs if t not in routed]


def taz_edges(path, taz_id, option):
    """The edges of TAZ `taz_id` in a SUMO TAZ file: its `edges` attribute and its tazSource/tazSink children."""
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        raise InputError(f"--taz: cannot read '{path}' ({e})")
    for taz in root.iter("taz"):
        if taz.get("id") == taz_id:
            edges = taz.get("edges", "").split() + [c.get("id") for c in taz if c.tag in ("tazSource", "tazSink")]
            if not edges:
                raise InputError(f"{option}: TAZ '{taz_id}' in {path} has no edges")
            return ",".join(dict.fromkeys(edges))
    raise InputError(f"{option}: TAZ '{taz_id}' is not in {path} (expected a <taz id=\"{taz_id}\">)")


def parse_polygon(words, option):
    """A polygon `x1,y1 x2,y2 ...` in the net's coordinates (metres, as sumo-gui shows them): 3+ distinct points
    enclosing an area."""
    points = []
    for w in " ".join(words).split():
        try:
            x, y = (float(v) for v in w.split(","))
        except ValueError:
            raise InputError(f"{option}: expected points X,Y in the net's coordinates (m), found '{w}'")
        if not (math.isfinite(x) and math.isfinite(y)):
            raise InputError(f"{option}: expected finite coordinates, found '{w}'")
        points.append((x, y))
    if len(set(points)) < 3 or polygon_area(points) <= 0:
        raise InputError(f"{option}: expected at least 3 points X,Y enclosing an area, found {len(points)} point(s)"
                         + (" on a line" if len(set(points)) >= 3 else ""))
    return points


def edges_in_polygon(net, polygon, option):
    """The car edges whose whole shape lies inside the polygon, comma-separated as --home-edges/--cbd-edges take them."""
    inside = [e.getID() for e in net.getEdges() if e.allows(COMMUTER_CLASS) and e.getFunction() == ""
              and all(sumolib.geomhelper.isWithin(p, polygon) for p in e.getShape())]
    if not inside:
        xs, ys = zip(*(p for e in net.getEdges() for p in e.getShape()))
        raise InputError(f"{option}: no car edge lies wholly inside the polygon (the net spans x {math.floor(min(xs))}..{math.ceil(max(xs))},"
                         f" y {math.floor(min(ys))}..{math.ceil(max(ys))} m)")
    return ",".join(sorted(inside))


def counted(n, noun):
    """'1 pair', '3 pairs'."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


def source_option(args):
    """The option that brought the net in, for messages about it."""
    return "--osm" if args.osm else "--sumocfg" if args.sumocfg else "--net"


def unreachable_areas(removed, homes_tried, shown=5):
    """The areas of unreachable (home, area) pairs, those most homes miss first: 'pa_3 (from 38 of 40 homes
    tried), ... and 4 more areas'. A lot no home reaches is usually on a cut-off or one-way-trapped edge."""
    missed = {}
    for home, area in removed:
        missed.setdefault(area, set()).add(home)
    worst = sorted(missed, key=lambda a: (-len(missed[a]), a))
    named = ", ".join(f"{a} (from {len(missed[a])} of {counted(homes_tried, 'home')} tried)" for a in worst[:shown])
    more = f" and {len(worst) - shown} more areas" if len(worst) > shown else ""
    return f"unreachable areas {named}{more}; choose other areas (--city, --suburb) or mend the net around them"


def choose_homes(net, net_file, area_edges, centre, avoid, args, notes, workdir):
    """Homes: given, or fringe edges spread over directions, never one of `avoid` (a lot's edge, the CBD: a
    commuter does not set out from the car park or the centre she drives to); each must reach every area
    (sumolib, then duarouter)."""
    before = predecessors(net)
    reach = {a: reaching(net.getEdge(e), before) for a, e in area_edges.items()}
    removed = []
    if args.home_edges:
        wanted = split_ids(args.home_edges, args.home_option)
        for h in wanted:
            if not net.hasEdge(h):
                raise InputError(f"{args.home_option}: edge '{h}' is not in the net")
        candidates = [net.getEdge(h) for h in wanted]
    else:
        fringe, every = home_candidates(net, args.home_min_length)
        outside = [e for e in every if e.getID() not in avoid]
        if outside:
            fringe, every = [e for e in fringe if e.getID() not in avoid], outside
        else:
            notes.append("every car edge is in the CBD or holds a lot: homes were drawn from them all")
        if len(fringe) < args.homes:
            notes.append(f"the net has {len(fringe)} edges where cars begin (no way in but turning round) of at least "
                         f"{args.home_min_length:g} m outside the CBD and the lots' edges, fewer than --homes "
                         f"{args.homes}: homes were drawn from all {len(every)} such car edges, farthest from the City "
                         "first")
            fringe = every
        candidates = spread_over_directions(fringe, centre)
    reachable = []
    for e in candidates:
        missing = [a for a in sorted(reach) if e not in reach[a]]
        if missing:
            removed += [(e.getID(), a) for a in missing]
        else:
            reachable.append(e.getID())
    count = len(reachable) if args.home_edges else args.homes
    homes, tried = [], 0
    while len(homes) < count and tried < len(reachable):
        batch = reachable[tried:tried + 2 * (count - len(homes))]
        tried += len(batch)
        bad = unreachable_by_sumo(net_file, batch, area_edges, workdir)
        removed += bad
        homes += [h for h in batch if h not in {b[0] for b in bad}][:count - len(homes)]
    if not homes:
        option = args.home_option if args.home_edges else source_option(args)
        raise InputError(f"{option}: no {'home' if args.home_edges else 'car'} edge reaches every chosen parking area "
                         f"({counted(len(removed), 'pair')} unreachable): {unreachable_areas(removed, len(candidates))}")
    if len(homes) < count:
        notes.append(f"only {len(homes)} of the {count} homes asked for reach every area")
    return homes, removed


def suburb_charging_stations(locations, parking, power_kw):
    """A chargingStation `cs_<area>` over the whole range of each suburb area: an EV parked there charges."""
    stations = {}
    for loc, areas in locations.items():
        if loc == CITY:
            continue
        for a in areas:
            area = parking[a][0]
            stations[f"cs_{a}"] = ET.Element("chargingStation", {
                "id": f"cs_{a}", "lane": area.get("lane"), "startPos": area.get("startPos"),
                "endPos": area.get("endPos"), "power": f"{power_kw * 1000:g}", "efficiency": f"{CHARGING_EFFICIENCY:g}",
                "chargeDelay": "0"})
    return stations


def bus_stops_by_location(net, transit, locations, parking, walk_m):
    """The bus lines, the busStops they serve by location, the lines at each stop, and the report's section on them.

    A served stop belongs to the location whose nearest parkingArea is closest (straight line between the
    middles), if that is within walk_m: there its persons wait (layout.json bus_stops; a stop counted in one
    location only). A location with no such stop is reported with its nearest one: its persons walk on.
    """
    stops = {el.get("id"): el for el in ET.parse(transit.stops).getroot().iter("busStop")}
    routes = ET.parse(transit.flows).getroot()
    stops_of_route = {r.get("id"): [s.get("busStop") for s in r.iter("stop")] for r in routes.iter("route")}
    lines_at = {}
    for flow in routes.iter("flow"):
        for stop in stops_of_route.get(flow.get("route"), []) + [s.get("busStop") for s in flow.iter("stop")]:
            lines_at.setdefault(stop, set()).add(flow.get("line"))
    area_points = {loc: [area_point(net, parking[a][0]) for a in areas] for loc, areas in locations.items()}
    distance = {(loc, stop): min(math.dist(area_point(net, stops[stop]), p) for p in points)
                for stop in lines_at for loc, points in area_points.items()}
    stops_of = {loc: [] for loc in locations}
    for stop in sorted(lines_at):
        loc = min(locations, key=lambda l: (distance[l, stop], l))
        if distance[loc, stop] <= walk_m:
            stops_of[loc].append(stop)
    bus_lines = sorted({line for lines in lines_at.values() for line in lines})
    md = [f"Public transport: netconvert found {transit.found} in the extract; {len(bus_lines)} bus lines "
          f"(one per direction and variant, SUMO's ptlines2flows.py) serve {len(lines_at)} stops. Stops where each location's persons wait "
          f"(within {walk_m:g} m of its areas):", "", "| location | busStop | name | distance (m) | lines |",
          "|---|---|---|---:|---|"]
    for loc in locations:
        stops_of[loc].sort(key=lambda stop: (distance[loc, stop], stop))
        md += [f"| {loc} | `{stop}` | {stops[stop].get('name', '')} | {distance[loc, stop]:.0f} | "
               f"{', '.join(sorted(lines_at[stop]))} |" for stop in stops_of[loc]]
        if not stops_of[loc]:
            nearest = min(lines_at, key=lambda stop: (distance[loc, stop], stop))
            md.append(f"| {loc} | none (nearest `{nearest}` at {distance[loc, nearest]:.0f} m) | | | |")
    return bus_lines, stops_of, lines_at, md


def bus_stop_near(net, point, walk_m, stop_id, line):
    """A 20 m busStop `stop_id` on the bus lane nearest `point` (within walk_m) that has room for one."""
    candidates = []
    for edge, distance in net.getNeighboringEdges(point[0], point[1], r=walk_m, includeJunctions=False):
        for lane in edge.getLanes():
            if lane.allows("bus") and lane.getLength() >= 25.0 and edge.getFunction() == "":
                candidates.append((distance, edge.getID(), lane))
                break
    if not candidates:
        return None
    distance, _, lane = min(candidates, key=lambda c: (c[0], c[1]))
    at = sumolib.geomhelper.polygonOffsetWithMinimumDistanceToPoint(point, lane.getShape())
    start = max(0.0, min(at - 10.0, lane.getLength() - 22.0))
    return ET.Element("busStop", {"id": stop_id, "lane": lane.getID(), "startPos": f"{start:.2f}",
                                  "endPos": f"{start + 20.0:.2f}", "lines": line}), distance


def shuttle_lines(net, locations, parking, centre, walk_m, period_s):
    """A generated bus line from each suburb's lot to the City, for the suburbs no line of the source joins to it.

    Each suburb gets a busStop on the bus lane nearest its first area and the line `shuttle_<suburb>` to one
    City stop (on the bus lane nearest `centre`, the City's areas' centre, within 2 km), every
    period_s s all day by SUMO's fastest bus route, with a timetable (`until`) from the free-flow time times
    SHUTTLE_SLACK, which SUMO's intermodal router plans the persons' rides on. Returns the busStops, the
    flows, the stops per location, the lines, and what could not be served (suburb: why).
    """
    city_stop = bus_stop_near(net, centre, max(walk_m, 2000.0), "bs_shuttle_city", "")
    if city_stop is None:
        return None, {loc: "no bus lane within 2000 m of the City's areas" for loc in locations if loc != CITY}
    stops, flows, stops_of, lines, missing = [city_stop[0]], [], {CITY: ["bs_shuttle_city"]}, [], {}
    city_lane = net.getLane(city_stop[0].get("lane"))
    for loc, areas in locations.items():
        if loc == CITY:
            continue
        line = f"shuttle_{loc}"
        found = bus_stop_near(net, area_point(net, parking[areas[0]][0]), walk_m, f"bs_shuttle_{loc}", line)
        if found is None:
            missing[loc] = f"no bus lane within --stop-walk-m {walk_m:g} m of `{areas[0]}`"
            continue
        stop, _ = found
        lane = net.getLane(stop.get("lane"))
        route, _ = net.getFastestPath(lane.getEdge(), city_lane.getEdge(), vClass="bus")
        if not route:
            missing[loc] = f"no bus route from `{lane.getEdge().getID()}` to the City's stop"
            continue
        to_stop = float(stop.get("endPos")) / lane.getSpeed()
        ride = sum(e.getLength() / e.getSpeed() for e in route[1:-1]) + (lane.getLength() - float(stop.get("endPos"))) / lane.getSpeed() \
            + float(city_stop[0].get("endPos")) / city_lane.getSpeed()
        first = SHUTTLE_SLACK * to_stop + SHUTTLE_DWELL_S
        second = first + SHUTTLE_SLACK * ride + SHUTTLE_DWELL_S
        stops.append(stop)
        flows.append(f'<flow id="bus_{line}" type="bus" line="{line}" begin="0" end="{BUSES_END_S}" period="{period_s:g}" '
                     f'departLane="best" departSpeed="max">\n'
                     f'        <route edges="{" ".join(e.getID() for e in route)}"/>\n'
                     f'        <stop busStop="{stop.get("id")}" duration="{SHUTTLE_DWELL_S}" until="{first:.0f}"/>\n'
                     f'        <stop busStop="bs_shuttle_city" duration="{SHUTTLE_DWELL_S}" until="{second:.0f}"/>\n'
                     "    </flow>")
        stops_of[loc] = [stop.get("id")]
        lines.append(line)
    city_stop[0].set("lines", " ".join(lines))
    return (stops, flows, stops_of, lines), missing


def fastest_min(net, from_edge, to_edge, vclass):
    path, cost = net.getFastestPath(net.getEdge(from_edge), net.getEdge(to_edge), vClass=vclass)
    return cost / 60.0 if path else None


def walk_min(a, b):
    return WALK_DETOUR * math.dist(a, b) / WALK_M_PER_S / 60.0


def trip_legs(net, locations, parking, area_edges, homes, centre, stops, bus_period_s):
    """Per location, the legs of a commuter's trip by the net: car_min, the mean free-flow drive from the homes
    (up to 12 of them) to the location's first area; then City: walk_min from the lot to `centre`, the City's;
    a suburb with a bus stop: walk to it, wait_min (half the period), bus_min (the fastest bus route from its
    stop to the City's stop nearest the centre, times SHUTTLE_SLACK) and the walk from there; a suburb without
    one: the whole walk. `stops`: busStop elements by location (the City's first), or none."""
    sample = homes[:: max(1, len(homes) // 12)][:12]
    legs = {}
    for loc, areas in locations.items():
        times = [t for t in (fastest_min(net, h, area_edges[areas[0]], COMMUTER_CLASS) for h in sample) if t is not None]
        car = sum(times) / len(times) if times else 0.0
        lot = area_point(net, parking[areas[0]][0])
        leg = {"car_min": car, "walk_min": walk_min(lot, centre), "wait_min": 0.0, "bus_min": 0.0, "fare": 0.0}
        if loc != CITY and stops.get(loc) and stops.get(CITY):
            mine, city = stops[loc][0], min(stops[CITY], key=lambda st: math.dist(area_point(net, st), centre))
            ride = fastest_min(net, net.getLane(mine.get("lane")).getEdge().getID(),
                               net.getLane(city.get("lane")).getEdge().getID(), "bus")
            if ride is not None:
                leg.update(walk_min=walk_min(lot, area_point(net, mine)) + walk_min(area_point(net, city), centre),
                           wait_min=bus_period_s / 120.0, bus_min=SHUTTLE_SLACK * ride, fare=STARTING_FARE)
        if loc == CITY:
            leg["fare"] = STARTING_CITY_FEE
        legs[loc] = leg
    return legs


def logit_shares(utilities):
    top = max(utilities.values())
    weights = {loc: math.exp(u - top) for loc, u in utilities.items()}
    total = sum(weights.values())
    return {loc: w / total for loc, w in weights.items()}


def starting_scenario(name, network, locations, caps, legs, chargers, persons, currency):
    """A scenario for the folder, whose utilities come from the net (trip_legs) and stated assumptions; its
    controllers are placeholders that `ergopark network` has `ergopark tune` design right after."""
    capacity = {loc: sum(caps[a] for a in areas) for loc, areas in locations.items()}
    classes = {"electric": 0.2, "combustion": 0.8}  # shares of the commuters, as in the paper
    attributes = {}
    for cls in classes:
        attributes[cls] = {}
        for loc, leg in legs.items():
            a = {k: round(v, 2) for k, v in leg.items()}
            if cls == "electric":
                a["charging"] = 1 if loc in chargers else 0
            attributes[cls][loc] = a
    weights = {**{k: v for k, v in STARTING_WEIGHTS.items() if k != "money"}, "fare": STARTING_WEIGHTS["money"],
               "charging": STARTING_CHARGE}
    share = {loc: 0.0 for loc in locations}  # of all commuters, at no incentive
    for cls, part in classes.items():
        utility = {loc: sum(weights[k] * x for k, x in a.items()) for loc, a in attributes[cls].items()}
        for loc, p in logit_shares(utility).items():
            share[loc] += part * p
    # The references: a fifth of the City's expected demand moved out (at least enough to bring it within 85 % of
    # its spaces), spread over the suburbs by capacity, none above 90 % of its own; the commuters 70 % of the
    # spaces, or fewer where a suburb's share at no incentive would leave it no room for that.
    suburbs = [loc for loc in locations if loc != CITY]
    total_suburb = sum(capacity[loc] for loc in suburbs)
    room = min(0.9 * capacity[loc] / (share[loc] + 0.2 * share[CITY] * capacity[loc] / total_suburb) for loc in suburbs)
    drivers = max(10, round(min(0.7 * sum(capacity.values()), room)))
    counts = {"electric": round(0.2 * drivers), "combustion": drivers - round(0.2 * drivers)}
    expected = {loc: drivers * share[loc] for loc in locations}
    target_city = min(0.85 * capacity[CITY], 0.8 * expected[CITY])
    moved = expected[CITY] - target_city
    references = {loc: max(1, min(round(0.9 * capacity[loc]), round(expected[loc] + moved * capacity[loc] / total_suburb)))
                  for loc in suburbs}
    money = -STARTING_WEIGHTS["money"]
    lines = [
        f"# A starting scenario for the network `{os.path.basename(network)}`, written by `ergopark network --scenario-out`.",
        "# The drivers' utilities come from the net: car_min is the free-flow drive from the homes to each location's",
        "# first lot (the mean over up to 12 homes); walk_min the walk from the lot (or the City's bus stop) to the",
        f"# City's centre at {WALK_M_PER_S:g} m/s over {WALK_DETOUR:g}x the straight line; a suburb with a bus stop adds",
        "# wait_min (half the period), bus_min (the fastest bus route, x1.3) and its fare. What is assumed, each a",
        "# number to replace with your city's (or estimate them: `ergopark estimate ... --scenario`):",
        f"#   value of time 12 {currency} per hour: car_min and bus_min -0.05 utils per min, money -0.25 utils per {currency};",
        "#   walking and waiting weighed twice (-0.10 per min);",
        f"#   the City's parking fee {STARTING_CITY_FEE:g} {currency} a day, the suburbs' lots free, the bus fare "
        f"{STARTING_FARE:g} {currency};",
        f"#   an electric car's driver values a charger at {STARTING_CHARGE:g} utils (~{STARTING_CHARGE / money:g} {currency});",
        f"#   {drivers} commuters ({100 * drivers / sum(capacity.values()):.0f} % of the {sum(capacity.values())} spaces: 70 %, or "
        "fewer where a suburb would have no room for its reference), 20 % electric, as in the paper;",
        "#   each suburb's reference: its expected occupancy at no incentive plus its share (by capacity) of a fifth",
        "#   of the City's demand (at least enough for the City to be within 85 % of its spaces), at most 90 % of its spaces.",
        "# At no incentive the logit expects " + ", ".join(f"{loc} {expected[loc]:.0f}" for loc in locations) + ".",
        f"name: {name}",
        f"description: a starting scenario on {os.path.basename(network)} (utilities from the net; assumptions in the comments)",
        f"currency: {currency}",
        "plant:",
        "  type: sumo",
        f"  network: {network}",
        "  time_scale: day_to_day",
        "  peak_duration_s: 3600",
        "  profile: triangular",
        "  day_end_s: 7200",
        "  search_limit_s: 900",
        f"  persons: {'true' if persons else 'false'}",
        "  vehicle_types: {electric: commuter_electric, combustion: commuter_combustion}",
        "city: city",
        "suburbs:",
    ]
    for loc in suburbs:
        lines.append(f"  - {{name: {loc}, reference: {references[loc]}, capacity: {capacity[loc]}, "
                     "controller: {type: lag, alpha: 0, beta: 0.98, kappa: 0.001}, filter: {type: delay, steps: 1}}")
    lines.append("classes:")
    for cls, n in counts.items():
        lines += [f"  - name: {cls}", f"    count: {n}", "    bias: 0", f"    incentive_weight: {money:g}", "    attributes:"]
        lines += [f"      {loc}: {{{', '.join(f'{k}: {v:g}' for k, v in a.items())}}}" for loc, a in attributes[cls].items()]
        used = {k for a in attributes[cls].values() for k in a}
        lines.append("    weights: {" + ", ".join(f"{k}: {v:g}" for k, v in weights.items() if k in used) + "}")
    lines.append("ensemble: {runs: 4, steps: 20, seed: 1}")
    return "\n".join(lines) + "\n"


def cbd_share(net, cbd):
    """The CBD's share of the net's car-edge length."""
    cbd = set(cbd)
    total = inside = 0.0
    for e in net.getEdges():
        if e.allows(COMMUTER_CLASS) and e.getFunction() == "":
            total += e.getLength()
            inside += e.getLength() if e.getID() in cbd else 0.0
    return inside / total if total else 0.0


def cbd_edges(net, city_points, radius_m):
    """Car edges whose middle lies within radius_m of a City parking area."""
    chosen = []
    for e in net.getEdges():
        if not e.allows(COMMUTER_CLASS) or e.getFunction() != "":
            continue
        shape = e.getShape()
        middle = sumolib.geomhelper.positionAtShapeOffset(shape, sumolib.geomhelper.polyLength(shape) / 2)
        if any(math.dist(middle, p) <= radius_m for p in city_points):
            chosen.append(e.getID())
    return sorted(chosen)


# ---------------------------------------------------------------- the folder

def report_md(name, source, chosen_md, locations, capacities, area_edges, homes, removed, cbd, args, notes, centre,
              net, transit_md):
    lines = [f"# Network `{name}`", "", f"Built by `ergopark network` from {source}.", "",
             "Locations, as chosen (by parkingArea ID or by place: `xy:`, `latlon:`, `polygon:`, `name:`):", ""]
    lines += chosen_md + ["", "| location | parkingArea | edge | capacity |", "|---|---|---|---:|"]
    for loc, areas in locations.items():
        lines += [f"| {loc} | `{a}` | `{area_edges[a]}` | {capacities[a]} |" for a in areas]
        lines.append(f"| **{loc}** | {len(areas)} areas | | **{sum(capacities[a] for a in areas)}** |")
    lines += ["", f"Homes ({len(homes)}; sector 0 is west, counting anticlockwise in {SECTORS} sectors around the "
              "City's areas):", "", "| home edge | sector | distance to the City (m) |", "|---|---:|---:|"]
    for h in homes:
        point = net.getEdge(h).getFromNode().getCoord()
        lines.append(f"| `{h}` | {sector_of(point, centre)} | {math.dist(point, centre):.0f} |")
    lines += ["", f"Unreachable (home candidate, parking area) pairs removed: {len(removed)}"]
    lines += [f"- `{h}` cannot reach `{a}`" for h, a in removed[:20]]
    if len(removed) > 20:
        lines.append(f"- ... and {len(removed) - 20} more")
    lines += ["", f"CBD edges: {len(cbd)}" + ("" if args.cbd_edges else f", every car edge within {args.cbd_radius:g} m "
                                                                      "of a City parking area"), ""]
    lines += transit_md + ([""] if transit_md else [])
    lines += ["What was guessed:"] + [f"- {n}" for n in notes] if notes else ["Nothing was guessed."]
    return "\n".join(lines) + "\n"


def source_files(args):
    """Every file the build reads: the source options' files and those a .sumocfg names."""
    files = [f for f in (args.net, args.sumocfg, args.osm, args.taz) if f]
    files += [f for group in args.additional for f in group.split(",") if f]
    if args.sumocfg and os.path.isfile(args.sumocfg):
        net, additional = sumocfg_inputs(args.sumocfg)
        files += [net] + additional
    return files


def check_outputs(args, out):
    """--out may not hold a source file (--overwrite would delete it, and the folder replaces what it holds), nor
    --scenario-out be one; neither may be a device or other special file."""
    folder = os.path.realpath(out)
    for f in source_files(args):
        source = os.path.realpath(f)
        if source == folder or source.startswith(folder + os.sep):
            raise InputError(f"--out: '{out}' holds {f}, a source of this build: choose another folder")
    if args.scenario_out:
        target = os.path.realpath(args.scenario_out)
        if any(os.path.realpath(f) == target for f in source_files(args)) or target.startswith(folder + os.sep):
            raise InputError(f"--scenario-out: '{args.scenario_out}' is a source of this build or inside --out")
        if os.path.exists(args.scenario_out) and not os.path.isfile(args.scenario_out):
            raise InputError(f"--scenario-out: '{args.scenario_out}' exists and is not a regular file")


def build(args):
    """Build the folder in a staging folder beside --out (same filesystem) and rename it to --out only once it is
    complete: a failing or killed build leaves no half-written --out, and --overwrite keeps the old folder until
    the new one has succeeded."""
    selections = parse_locations(args)
    fallback = parse_fallback(args, selections)
    out = os.path.normpath(args.out)
    if os.path.exists(out) and not os.path.isdir(out):
        raise InputError(f"--out: '{out}' is a file, not a folder")
    check_outputs(args, out)
    if os.path.isdir(out) and os.listdir(out) and not args.overwrite:
        raise InputError(f"--out: '{out}' is not empty (give --overwrite to replace it)")
    parent = os.path.dirname(os.path.abspath(out))
    os.makedirs(parent, exist_ok=True)
    name = os.path.basename(out)
    staging = tempfile.mkdtemp(prefix=f".{name}.building-", dir=parent)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(staging, 0o777 & ~umask)  # mkdtemp's 0700 would become the folder's
    workdir = tempfile.mkdtemp(prefix="ergopark-network-")
    try:
        scenario, chosen, summary = assemble(args, selections, fallback, name, staging, workdir)
        if os.path.isdir(out):  # moved aside, not deleted, until the new folder is in place
            old = tempfile.mkdtemp(prefix=f".{name}.old-", dir=parent)
            os.rename(out, os.path.join(old, name))
            os.rename(staging, out)
            shutil.rmtree(old)
        else:
            os.rename(staging, out)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
        shutil.rmtree(staging, ignore_errors=True)  # gone already when the build succeeded
    for line in chosen:
        print(line)
    print(f"{out}: {summary}; see {os.path.join(out, 'report.md')}")
    if scenario:
        os.makedirs(os.path.dirname(os.path.abspath(args.scenario_out)), exist_ok=True)
        staged = f"{args.scenario_out}.writing"
        try:
            write(staged, scenario)
            os.replace(staged, args.scenario_out)
        finally:
            if os.path.exists(staged):
                os.remove(staged)
        print(f"{args.scenario_out}: a starting scenario on it (utilities from the net, assumptions in its comments)")
    return 0


def open_source(args, workdir, name):
    """The source's net file and additional files, a phrase naming the source for the report, and what an OSM
    extract's conversion found besides (estimated capacities, shapeless ways, transit; else nothing)."""
    if args.osm:
        net_in, additional, estimated, shapeless, transit = convert_osm(args.osm, workdir, name)
        return net_in, additional, f"the OSM extract `{os.path.basename(args.osm)}`", (estimated, shapeless, transit)
    if args.sumocfg:
        net_in, additional = sumocfg_inputs(args.sumocfg)
        source = f"the SUMO configuration `{os.path.basename(args.sumocfg)}`"
    else:
        if not args.net or not args.additional:
            raise InputError("--net: expected --net NET and --additional FILE,... (or --sumocfg FILE, or --osm FILE)")
        net_in, additional = args.net, [a for f in args.additional for a in f.split(",") if a]
        source = f"the SUMO net `{os.path.basename(net_in)}` and `{'`, `'.join(map(os.path.basename, additional))}`"
    if not os.path.isfile(net_in):
        raise InputError(f"--net: cannot read '{net_in}' (no such file)")
    return net_in, additional, source, ({}, [], None)


def assemble(args, selections, fallback, name, folder, workdir):
    """Everything the network folder holds, written to `folder`; returns a line per location chosen by place
    (the areas it covers) and the one-line summary."""
    notes = []
    net_in, additional, source, (estimated, shapeless, transit) = open_source(args, workdir, name)
    if shapeless:
        shown = ", ".join(shapeless[:5]) + (f" and {len(shapeless) - 5} more" if len(shapeless) > 5 else "")
        notes.append(f"{len(shapeless)} OSM ways without a shape (cut by the extract's bounding box: their "
                     f"nodes are outside it) were dropped: {shown}")
    parking, charging = read_stops(additional)
    net_file = os.path.join(folder, f"{name}.net.xml")
    if note := copy_net(net_in, net_file):
        notes.append(note)
        print(f"note: {note}", file=sys.stderr)
    net = sumolib.net.readNet(net_file)
    locations, chosen_md = resolve_locations(selections, net, parking)
    notes += [f"capacity of `{a}` (no capacity tag): {how}" for a, how in sorted(estimated.items())
              if any(a in areas for areas in locations.values())]
    for loc, areas in locations.items():
        for a in areas:
            if capacity(parking[a][0]) < 1:
                raise InputError(f"{parking[a][1]}: parkingArea '{a}': expected at least 1 space "
                                 "(roadsideCapacity or <space>s), found 0")
    chosen = [a for areas in locations.values() for a in areas]
    caps = {a: capacity(parking[a][0]) for a in chosen}
    if len(set(caps.values())) == 1 and len(caps) > 2:
        notes.append(f"every chosen area has {next(iter(caps.values()))} spaces: that looks like a generator's "
                     "default, not a count; check the capacities in the source")
    area_edges = {}
    for a in chosen:
        lane = parking[a][0].get("lane", "")
        if not (net_lane(net, lane) and net_lane(net, lane).allows(COMMUTER_CLASS)):
            raise InputError(f"{parking[a][1]}: parkingArea '{a}': lane '{lane}' is not a lane cars may use in "
                             f"{os.path.basename(net_in)}")
        area_edges[a] = lane.rpartition("_")[0]
    shared = {}
    for loc, areas in locations.items():
        for a in areas:
            shared.setdefault(area_edges[a], set()).add(loc)
    for edge, locs in sorted(shared.items()):
        if len(locs) > 1:
            notes.append(f"edge `{edge}` holds areas of {', '.join(sorted(locs))}: their rerouters overlap there")
    city_points = [area_point(net, parking[a][0]) for a in locations[CITY]]
    centre = (sum(p[0] for p in city_points) / len(city_points), sum(p[1] for p in city_points) / len(city_points))
    for polygon, edges in ((args.home_polygon, "home_edges"), (args.cbd_polygon, "cbd_edges")):
        if polygon:  # only now is the net there (OSM: netconvert has just built it)
            option = f"--{edges.split('_')[0]}-polygon"
            setattr(args, edges, edges_in_polygon(net, polygon, option))
            notes.append(f"{option}: the {args.__dict__[edges].count(',') + 1} car edges wholly inside its "
                         f"{len(polygon)} points")
    if args.cbd_edges:
        cbd = split_ids(args.cbd_edges, args.cbd_option)
        for e in cbd:
            if not net.hasEdge(e):
                raise InputError(f"{args.cbd_option}: edge '{e}' is not in the net")
    else:
        cbd = cbd_edges(net, city_points, args.cbd_radius)
        notes.append(f"CBD edges: car edges within {args.cbd_radius:g} m of a City area (give --cbd-edges or "
                     "--cbd-radius to choose)")
    share = cbd_share(net, cbd)
    notes.append(f"the CBD is {100 * share:.0f} % of the net's car-edge length")
    if share > CBD_MOST:
        warning = (f"the CBD covers {100 * share:.0f} % of the net's car-edge length: congestion 'in the CBD' is then "
                   "most of the net's; give a smaller --cbd-radius, --cbd-edges or --cbd-polygon")
        notes.append(warning)
        print(f"warning: {warning}", file=sys.stderr)
    homes, removed = choose_homes(net, net_file, area_edges, centre, set(area_edges.values()) | set(cbd), args,
                                  notes, workdir)
    if not args.home_edges:
        notes.append(f"homes: {len(homes)} edges spread over {SECTORS} directions, farthest from the City first, "
                     "none in the CBD or on a lot's edge (give --home-edges to choose)")
    if not fallback and len(locations) > 2:
        notes.append("suburb searchers try only their own suburb's areas (--suburb-fallback none)")
    # the chosen areas and the charging stations on their lanes; the scenario's own rerouters are left out
    # (a few nearest areas each, mostly outside ergopark's locations: slow, and they leave the location)
    lanes = {parking[a][0].get("lane") for a in chosen}
    stations = {c: el for c, (el, _) in charging.items() if el.get("lane") in lanes}
    if args.charging_kw > 0:
        charged = {el.get("lane") for el in stations.values()}
        added = {c: el for c, el in suburb_charging_stations(locations, parking, args.charging_kw).items()
                 if el.get("lane") not in charged}
        stations.update(added)
        if added:
            notes.append(f"charging: one {args.charging_kw:g} kW chargingStation over each of {counted(len(added), 'suburb lot')} "
                         f"without one in the source ({', '.join(sorted(added))}; SUMO 1.15 charges every EV parked on "
                         "its range; give --charging-kw 0 for none)")
    elif not stations:
        notes.append("charging: none (--charging-kw 0): energy charged is not measured on this net")
    elements = [ET.tostring(parking[a][0], encoding="unicode").strip() for a in chosen]
    elements += [ET.tostring(el, encoding="unicode").strip() for el in stations.values()]
    write(os.path.join(folder, "parking.add.xml"), xml_doc("additional", elements))
    write(os.path.join(folder, "rerouters.add.xml"), rerouters_xml(locations, area_edges, fallback))
    write(os.path.join(folder, "vtypes.add.xml"), vtypes_xml())
    files = {"net": f"{name}.net.xml", "vehicle_types": "vtypes.add.xml", "parking": "parking.add.xml",
             "additional": ["rerouters.add.xml"], "routes": []}
    transit_md, bus_lines, stops_of, lines_at, stop_elements, bus_period = [], [], {}, {}, {}, BUS_PERIOD_S
    if not isinstance(transit, Transit):
        transit_md = [f"Public transport: {transit or 'none in the source'}."]
    if isinstance(transit, Transit):
        bus_lines, stops_of, lines_at, transit_md = bus_stops_by_location(net, transit, locations, parking, args.stop_walk_m)
        by_id = {el.get("id"): el for el in ET.parse(transit.stops).getroot().iter("busStop")}
        stop_elements = {loc: [by_id[st] for st in ids] for loc, ids in stops_of.items()}
        for source_file, target in ((transit.stops, "bus_stops.add.xml"), (transit.flows, "buses.rou.xml")):
            shutil.copyfile(source_file, os.path.join(folder, target))
            strip_generated_header(os.path.join(folder, target))
        files.update({"additional": ["bus_stops.add.xml", "rerouters.add.xml"], "routes": ["buses.rou.xml"]})
        notes.append(f"bus stops of a location: the busStops a line serves within --stop-walk-m {args.stop_walk_m:g} m "
                     "(straight line) of its areas, each given to the nearest location")
        notes.append(f"buses: every {BUS_PERIOD_S} s on each line OSM tags no interval for "
                     "(plant.bus_lines sets a scenario's service)")
    # Suburbs that no line of the source's joins to the City (none stops both at one of theirs and at one of
    # the City's) get a shuttle of their own.
    def lines_of(loc):
        return {line for stop in stops_of.get(loc, []) for line in lines_at.get(stop, ())}
    unserved = [loc for loc in locations if loc != CITY and not lines_of(loc) & lines_of(CITY)]
    if unserved and args.shuttle_period > 0:
        built, missing = shuttle_lines(net, {loc: locations[loc] for loc in [CITY] + unserved}, parking, centre,
                                       args.stop_walk_m, args.shuttle_period)
        if built:
            shuttle_stops, flows, shuttle_stops_of, new_lines = built
            by_id = {el.get("id"): el for el in shuttle_stops}
            for loc, ids in shuttle_stops_of.items():
                stops_of.setdefault(loc, []).extend(ids)
                stop_elements.setdefault(loc, []).extend(by_id[st] for st in ids)
            if not bus_lines:
                bus_period = args.shuttle_period
            bus_lines = bus_lines + new_lines
            write(os.path.join(folder, "shuttle_stops.add.xml"),
                  xml_doc("additional", [ET.tostring(el, encoding="unicode").strip() for el in shuttle_stops]))
            write(os.path.join(folder, "shuttles.rou.xml"), xml_doc("routes", flows))
            files["additional"] = [f for f in files["additional"] if f != "rerouters.add.xml"] + \
                ["shuttle_stops.add.xml", "rerouters.add.xml"]
            files["routes"] = files["routes"] + ["shuttles.rou.xml"]
            served = [line[len("shuttle_"):] for line in new_lines]
            transit_md += ["", f"A shuttle generated from each suburb's lot to the City where the source has no line "
                               f"between them ({', '.join(served)}), every {args.shuttle_period:g} s all day "
                               f"(--shuttle-period; 0 for none), timetabled at {SHUTTLE_SLACK:g}x the free-flow time:", "",
                           "| line | from | busStop | to |", "|---|---|---|---|"]
            transit_md += [f"| `shuttle_{loc}` | {loc} | `{shuttle_stops_of[loc][0]}` | `bs_shuttle_city` |" for loc in served]
            notes.append(f"buses: {counted(len(new_lines), 'generated shuttle line')} for "
                         f"{', '.join(served)} (no line of the source's to the City)")
        for loc, reason in missing.items():
            note = f"no shuttle for {loc}: {reason} (its persons walk)"
            notes.append(note)
            print(f"warning: {note}", file=sys.stderr)
    station_of = {}
    for c, el in stations.items():
        loc = next(l for l, areas in locations.items() if any(parking[a][0].get("lane") == el.get("lane") for a in areas))
        station_of.setdefault(loc, []).append(c)
    ids = {"locations": locations, "capacities": caps}
    ids.update({"charging_stations": station_of} if station_of else {})
    ids.update({"origins": homes, "cbd_edges": cbd})
    ids.update({"bus_stops": stops_of, "bus_lines": bus_lines} if bus_lines else {})
    write(os.path.join(folder, "layout.json"), layout_json(files, ids))
    write(os.path.join(folder, f"{name}.sumocfg"), sumocfg_xml(files))
    write(os.path.join(folder, "report.md"),
          report_md(name, source, chosen_md, locations, caps, area_edges, homes, removed, cbd, args, notes, centre, net,
                    transit_md))
    by_place = [f"{loc} ({selections[loc].text}): {', '.join(areas)}" for loc, areas in locations.items()
                if selections[loc].kind != "ids"]
    scenario = None
    if args.scenario_out:
        legs = trip_legs(net, locations, parking, area_edges, homes, centre, stop_elements, bus_period)
        network = os.path.relpath(os.path.abspath(args.out), os.path.dirname(os.path.abspath(args.scenario_out)))
        scenario = starting_scenario(name, network, locations, caps, legs, set(station_of), bool(bus_lines), args.currency)
    return scenario, by_place, (f"{len(chosen)} parking areas in {len(locations)} locations "
            f"({', '.join(f'{l} {sum(caps[a] for a in locations[l])}' for l in locations)} spaces), {len(homes)} homes, "
            f"{len(cbd)} CBD edges, {len(removed)} unreachable pairs removed")


LIST_COLUMNS = ("id", "capacity", "lane", "x", "y", "lon", "lat", "street", "name")
RIGHT_ALIGNED = {"capacity", "x", "y", "lon", "lat"}


def natural_key(text):
    """'pa_2' before 'pa_10', OSM ID 999 before 1000."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", text)]


def area_rows(net, parking):
    """Per parkingArea in natural ID order, what --list-areas shows: the LIST_COLUMNS (x, y, lon, lat None where
    unknown: lon/lat without a projection, all four for an area whose lane is not in the net)."""
    places = area_places(net, parking)
    geo = projected(net)
    if geo:
        need_pyproj()
    rows = []
    for a in sorted(parking, key=natural_key):
        point = places[a].point
        x, y = point or (None, None)
        lon, lat = net.convertXY2LonLat(x, y) if geo and point else (None, None)
        rows.append({"id": a, "capacity": capacity(parking[a][0]), "lane": parking[a][0].get("lane", ""), "x": x,
                     "y": y, "lon": lon, "lat": lat, "street": places[a].street, "name": places[a].name})
    return rows


def print_areas(rows, form, geo):
    """The rows as an aligned table with a header and a total (`-`: unknown; no lon, lat columns without a
    projection), or as tab-separated values, every column, with a header line and nothing else (`--format tsv`:
    names have spaces, so a table does not split cleanly)."""
    digits = {"x": 1, "y": 1, "lon": 6, "lat": 6}

    def cell(row, column):
        value = row[column]
        if value is None:
            return ""
        return f"{value:.{digits[column]}f}" if column in digits else " ".join(str(value).split())
    cells = [[cell(r, c) for c in LIST_COLUMNS] for r in rows]
    if form == "tsv":
        for line in [LIST_COLUMNS] + cells:
            print("\t".join(line))
        return
    kept = [i for i, c in enumerate(LIST_COLUMNS) if geo or c not in ("lon", "lat")]  # a table: no empty columns
    shown = [[LIST_COLUMNS[i] for i in kept]] + [[line[i] or "-" for i in kept] for line in cells]
    widths = [max(len(line[k]) for line in shown) for k in range(len(kept))]
    for line in shown:
        print("  ".join(v.rjust(w) if LIST_COLUMNS[i] in RIGHT_ALIGNED else v.ljust(w)
                        for i, v, w in zip(kept, line, widths)).rstrip())
    print(f"{counted(len(rows), 'parkingArea')}, {sum(r['capacity'] for r in rows)} spaces; x, y: the area's middle in "
          "the net's coordinates (m)" + ("; lon, lat: WGS84" if geo else "; no lon, lat: the net has no geographic "
                                         "projection"))


def areas_geojson(rows, geo):
    """A FeatureCollection of the areas as points. GeoJSON (RFC 7946) means WGS84 lon/lat; a net without a
    projection has only its own x,y, which are written instead and the collection says so (a GIS shows them
    at the wrong place, a plot of the layout is right). One feature a line, to read and to grep."""
    def geometry(r):
        if r["x"] is None:
            return None  # GeoJSON's unlocated feature: the area's lane is not in the net
        return {"type": "Point", "coordinates": [round(r["lon"], 7), round(r["lat"], 7)] if geo else
                [round(r["x"], 2), round(r["y"], 2)]}
    features = [{"type": "Feature", "id": r["id"], "geometry": geometry(r),
                 "properties": {**{k: r[k] for k in ("id", "capacity", "lane", "street", "name")},
                                "x": None if r["x"] is None else round(r["x"], 2),
                                "y": None if r["y"] is None else round(r["y"], 2)}} for r in rows]
    system = ("WGS84 lon/lat" if geo else "the net's own x,y in metres, not the WGS84 lon/lat GeoJSON requires: "
              "the net has no geographic projection")
    head = json.dumps({"type": "FeatureCollection", "coordinate_system": system}, ensure_ascii=False)[:-1]
    return head + ', "features": [\n' + ",\n".join(json.dumps(f, ensure_ascii=False) for f in features) + "\n]}\n"


def list_areas(args):
    """--list-areas and --areas-geojson: the parking areas a source offers, where they are and what they are
    called, to pick locations from (OSM: the net is built first, in a scratch folder)."""
    if args.areas_geojson and not os.path.isdir(os.path.dirname(os.path.abspath(args.areas_geojson))):
        raise InputError(f"--areas-geojson: cannot write '{args.areas_geojson}' (its folder does not exist)")
    workdir = tempfile.mkdtemp(prefix="ergopark-list-")
    try:
        net_in, additional, _, _ = open_source(args, workdir, "list")
        parking, _ = read_stops(additional)
        net = sumolib.net.readNet(net_in)
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    rows, geo = area_rows(net, parking), projected(net)
    if args.list_areas:
        print_areas(rows, args.format, geo)
    if args.areas_geojson:
        write(args.areas_geojson, areas_geojson(rows, geo))
        if not args.list_areas:  # with a list, stdout is the list alone
            print(f"{args.areas_geojson}: {counted(len(rows), 'parkingArea')} as GeoJSON points "
                  f"({'WGS84 lon/lat' if geo else 'the net has no projection: its own x,y in m, not lon/lat'})")
    return 0


def interrupted(signum, frame):
    """SIGINT, SIGTERM, SIGHUP: unwind through build's cleanup. Once: a second signal (Ctrl-C reaches the tool
    and ergopark, which passes its own on) must not cut the cleanup short."""
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, signal.SIG_IGN)
    raise KeyboardInterrupt


def main(argv):
    signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `--list-areas | head` ends quietly, as a shell tool does
    for s in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(s, interrupted)
    p = argparse.ArgumentParser(prog="ergopark network", description=__doc__.split("\n\n")[0],
                                formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n", 1)[1])
    src = p.add_argument_group("source (one of)")
    src.add_argument("--net", help="a SUMO net (.net.xml or .net.xml.gz)")
    src.add_argument("--additional", action="append", default=[], help="additional files with the parkingAreas "
                     "(and chargingStations); comma-separated or repeated")
    src.add_argument("--sumocfg", help="a SUMO configuration naming the net and the additional files")
    src.add_argument("--osm", help="an OpenStreetMap extract (.osm, .osm.xml, .gz): netconvert builds the net")
    p.add_argument("--list-areas", action="store_true", help="print the source's parkingAreas and stop: ID, capacity, "
                   "lane, x,y (the area's middle, net coordinates, m), lon,lat (WGS84, where the net has a projection), "
                   "street (its edge's name) and name (the lot's; OSM: its name tag)")
    p.add_argument("--format", choices=("table", "tsv"), default="table", help="--list-areas: an aligned table with a "
                   "header and a total (default), or tab-separated values with a header line, for scripts")
    p.add_argument("--areas-geojson", metavar="FILE", help="write the source's parkingAreas as a GeoJSON "
                   "FeatureCollection of points (properties id, capacity, lane, street, name, x, y) and stop; a net "
                   "without a projection gets its own x,y, and the file says so")
    p.add_argument("--city", metavar="IDS|PLACE", help="the City's (CBD's) parkingAreas: IDs, comma-separated, or a "
                   "place: xy:X,Y,R, latlon:LAT,LON,R, \"polygon:X,Y X,Y X,Y ...\" or name:TEXT (examples below)")
    p.add_argument("--suburb", action="append", default=[], metavar="NAME=IDS|PLACE",
                   help="a suburb and its parkingAreas, by ID or by place as for --city (repeat)")
    p.add_argument("--suburb-fallback", default="others", metavar="others|none|S:T,U;...",
                   help="where a full suburb's searchers go after its own areas: the other suburbs (default), "
                        "nowhere, or per suburb a list of suburbs")
    p.add_argument("--homes", type=int, default=24, help="how many home edges to choose (default 24)")
    p.add_argument("--home-edges", help="the home edges, comma-separated, instead of choosing them")
    p.add_argument("--home-min-length", type=finite_number, default=50.0, help="shortest home edge in m (default 50)")
    p.add_argument("--cbd-radius", type=finite_number, default=CBD_WALK_M, help="CBD: car edges within this many m of a City "
                   f"area (default {CBD_WALK_M:g}: a walk from a lot)")
    p.add_argument("--cbd-edges", help="the CBD edges, comma-separated, instead of a radius")
    p.add_argument("--stop-walk-m", type=finite_number, default=500.0, help="OSM: a location's bus stops are those a line "
                   "serves within this many m of its areas (default 500)")
    p.add_argument("--shuttle-period", type=finite_number, default=600.0, help="a source without bus lines (any but an OSM "
                   "extract with them): a generated shuttle from each suburb's lot to the City every this many s "
                   "(default 600; 0: none)")
    p.add_argument("--charging-kw", type=finite_number, default=22.0, help="a chargingStation of this power (kW) over "
                   "each suburb lot the source has none on (default 22; 0: none)")
    p.add_argument("--taz", help="a SUMO TAZ file (<taz id edges> or tazSource/tazSink) for --home-taz and --cbd-taz")
    p.add_argument("--home-taz", metavar="ID", help="the homes: every edge of this TAZ that reaches every area")
    p.add_argument("--cbd-taz", metavar="ID", help="the CBD edges: the edges of this TAZ")
    p.add_argument("--home-polygon", nargs="+", metavar="X,Y", help="the homes: every car edge wholly inside this "
                   "polygon (3+ points in the net's coordinates, m) that reaches every area")
    p.add_argument("--cbd-polygon", nargs="+", metavar="X,Y", help="the CBD edges: every car edge wholly inside "
                   "this polygon (net coordinates, m)")
    p.add_argument("--out", help="the network folder to write (its name names the net)")
    p.add_argument("--scenario-out", metavar="S.yaml", help="also write a starting scenario on the folder: utilities "
                   "from the net (free-flow drives, walks, the bus legs) and stated assumptions (value of time, fees, "
                   "fares), references and tuned controllers (ergopark tune runs on it)")
    p.add_argument("--currency", default="EUR", help="the starting scenario's money unit (default EUR)")
    p.add_argument("--overwrite", action="store_true", help="replace a non-empty --out")
    def one_line(message):  # ergopark's convention: one line per problem, exit 2
        print(f"error: {message}", file=sys.stderr)
        sys.exit(2)
    p.error = one_line
    args = p.parse_args(argv)
    try:
        if sum(bool(x) for x in (args.net or args.additional, args.sumocfg, args.osm)) != 1:
            raise InputError("--net: expected one source: --net NET --additional FILE, --sumocfg FILE or --osm FILE")
        if args.list_areas or args.areas_geojson:
            return list_areas(args)
        if not args.out or not args.city:
            raise InputError(f"{'--out' if not args.out else '--city'}: missing (required; --list-areas shows the areas)")
        if args.homes < 1 or args.cbd_radius <= 0 or args.home_min_length < 0:
            raise InputError("--homes: expected at least 1 home, a --cbd-radius > 0 and a --home-min-length >= 0")
        # what the home and CBD edges came from, for messages: the edges given, or a TAZ's
        args.home_option, args.cbd_option = "--home-edges", "--cbd-edges"
        for option, taz_id, edges, named in (("--home-taz", args.home_taz, "home_edges", "home_option"),
                                             ("--cbd-taz", args.cbd_taz, "cbd_edges", "cbd_option")):
            if taz_id:
                if not args.taz or getattr(args, edges):
                    raise InputError(f"{option}: expected with --taz FILE and without {getattr(args, named)}")
                setattr(args, edges, taz_edges(args.taz, taz_id, option))
                setattr(args, named, f"{option} {taz_id} ({args.taz})")
        for option, polygon, edges, named in (("--home-polygon", "home_polygon", "home_edges", "home_option"),
                                              ("--cbd-polygon", "cbd_polygon", "cbd_edges", "cbd_option")):
            if getattr(args, polygon):
                if getattr(args, edges):
                    raise InputError(f"{option}: expected without {getattr(args, named)}")
                setattr(args, polygon, parse_polygon(getattr(args, polygon), option))
                setattr(args, named, option)
        if args.stop_walk_m <= 0:
            raise InputError(f"--stop-walk-m: expected a distance > 0 (m), found {args.stop_walk_m:g}")
        if args.shuttle_period < 0:
            raise InputError(f"--shuttle-period: expected a period >= 0 (s), found {args.shuttle_period:g}")
        if args.charging_kw < 0:
            raise InputError(f"--charging-kw: expected a power >= 0 (kW), found {args.charging_kw:g}")
        return build(args)
    except InputError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted: nothing was built (the half-built folder is removed)", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
