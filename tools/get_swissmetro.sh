#!/bin/sh
# The Swissmetro stated-preference survey (Bierlaire, Axhausen and Abay, 2001) as Biogeme distributes it
# (michelbierlaire/biogeme, tests/swissmetro/swissmetro.dat: 10,728 rows, tab separated), for
# `ergopark estimate`'s worked example and tests. It stays out of this repository; the tests read
# ../shared/data/swissmetro.dat beside it, or the copy this script puts there.
#
#   tools/get_swissmetro.sh [FILE]     FILE: where to put it (default ../shared/data/swissmetro.dat)
set -eu
ROOT=$(cd "$(dirname "$0")/.." && pwd)
COMMIT=4a878d7e6312902af3abbfc8a530d6c77a7621fe   # pinned: the copy the tests' expectations were checked on
SHA256=27432693cf052985d79a950b4b888be3efca798fc89b0d3ffefe40608ede00f2
FILE=${1:-$ROOT/../shared/data/swissmetro.dat}
if [ ! -f "$FILE" ]; then
  mkdir -p "$(dirname "$FILE")"
  curl -fL -o "$FILE.part" "https://raw.githubusercontent.com/michelbierlaire/biogeme/$COMMIT/tests/swissmetro/swissmetro.dat"
  mv "$FILE.part" "$FILE"
fi
echo "$SHA256  $FILE" | sha256sum -c -
