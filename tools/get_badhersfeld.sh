#!/bin/sh
# The worked example's network: Bad Hersfeld (Hesse, ~30 000 inhabitants) from the OpenStreetMap extract
# that DLR's sumo-scenarios repository ships (BadHersfeld/osm/osm_bbox.osm.xml.gz, 2.2 MB, OSM data (c)
# OpenStreetMap contributors, ODbL). The extract and the 7 MB net built from it stay out of this
# repository (networks/badhersfeld/ is ignored); this script gets the one and builds the other.
#
#   tools/get_badhersfeld.sh [EXTRACT]     EXTRACT: a local copy instead of downloading it
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
COMMIT=629e34cb444db1c7c48c852760af7b4349248837   # pinned: the IDs below are this extract's
SHA256=8ed904669be2d429dafcf381813d2a068591cbee67f15898c82195817dfcc5cc
EXTRACT=${1:-$ROOT/out/badhersfeld/osm_bbox.osm.xml.gz}
if [ ! -f "$EXTRACT" ]; then
  mkdir -p "$(dirname "$EXTRACT")"
  curl -fL -o "$EXTRACT" \
    "https://raw.githubusercontent.com/DLR-TS/sumo-scenarios/$COMMIT/BadHersfeld/osm/osm_bbox.osm.xml.gz"
fi
echo "$SHA256  $EXTRACT" | sha256sum -c -
# City: the old town's car parks (Am Markt, Feuergrube, Ransen, Parkhaus Altstadt, Parkhaus Schilde-Park);
# suburbs: two pairs of large lots out of the centre, east (~2.2 km) and north-east (~1.8 km, by the
# Friedloser Strasse). IDs are OSM way IDs (`ergopark network --osm EXTRACT --list-areas` lists them all).
"$ROOT/build/release/src/app/ergopark" network --osm "$EXTRACT" \
  --city 104709803,104962126,120116161,50463827,371177009 \
  --suburb east=92469479,92469475 --suburb northeast=245858166,246492159 \
  --out "$ROOT/networks/badhersfeld" --overwrite
