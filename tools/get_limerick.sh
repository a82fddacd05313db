#!/bin/sh
# A real town the tests never see: the north side of Limerick (Ireland: Caherdavin, the Ennis Road), the
# OpenStreetMap extract an osmWebWizard build in the public SmartParkSim repository ships
# (osm_bbox.osm.xml.gz, 0.7 MB, SUMO 1.25's wizard; OSM data (c) OpenStreetMap contributors, ODbL). Neither
# the extract nor the net built from it is in this repository (networks/limerick/ and out/ are ignored);
# this script gets the one and builds the other, with a starting scenario (docs/your-own-city.md, "A real town from zero").
#
#   tools/get_limerick.sh [EXTRACT]     EXTRACT: a local copy instead of downloading it
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
COMMIT=57dad691c35e983e2bcbcb91692b72a3c1ea31c1   # pinned: the places below are this extract's
SHA256=3d878133f3a758882aa431f73d767c24cb341802b24d0db019236fae4d6c0e75
EXTRACT=${1:-$ROOT/out/limerick/osm_bbox.osm.xml.gz}
if [ ! -f "$EXTRACT" ]; then
  mkdir -p "$(dirname "$EXTRACT")"
  curl -fL -o "$EXTRACT" "https://raw.githubusercontent.com/Finneas98/SmartParkSim/$COMMIT/osm_bbox.osm.xml.gz"
fi
echo "$SHA256  $EXTRACT" | sha256sum -c -
# City: the lots within 400 m of the Ennis Road's end towards the city centre; suburbs: the JetLand
# shopping centre's car parks (west, by name) and the lots around Shanabooly and Dooneen (north, by a
# point). `ergopark network --osm EXTRACT --list-areas` lists them all with their positions and names.
"$ROOT/build/release/src/app/ergopark" network --osm "$EXTRACT" \
  --city xy:1700,250,400 --suburb west=name:JetLand --suburb north=xy:1250,1240,300 \
  --out "$ROOT/networks/limerick" --overwrite --scenario-out "$ROOT/out/limerick/limerick.yaml"
