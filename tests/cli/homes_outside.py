"""Checks a built network folder: no home (layout.json `origins`) is a CBD edge or an edge holding one of
its parking areas. Usage: homes_outside.py FOLDER. Exit 1 naming the offending edges."""
import json
import os
import sys
import xml.etree.ElementTree as ET

folder = sys.argv[1]
layout = json.load(open(os.path.join(folder, "layout.json")))
lots = {el.get("lane").rpartition("_")[0] for el in ET.parse(os.path.join(folder, layout["parking"])).getroot().iter("parkingArea")}
bad = sorted(set(layout["origins"]) & (set(layout["cbd_edges"]) | lots))
if bad:
    sys.exit(f"homes inside the CBD or on a lot's edge: {', '.join(bad)}")
print(f"{len(layout['origins'])} homes, none of them among {len(layout['cbd_edges'])} CBD edges and {len(lots)} lot edges")
