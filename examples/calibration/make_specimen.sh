#!/usr/bin/env bash
# Calibration specimens with the statistics of the slab-impact example (radii uniform in
# [7, 14] mm, mean radius about 10.5 mm, gamma 1.35): a prism for uniaxial compression and
# direct tension, and a disc for the Brazilian test.
#   usage: make_specimen.sh [dem_specimen binary] [seed] [prism lx ly lz] [disc diameter thickness]
# Writes prism_<seed>.data/.json and disc_<seed>.data/.json here (kept if they exist).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
gen=${1:-$here/../../build/dem_specimen}
seed=${2:-1}
lx=${3:-0.2}; ly=${4:-0.2}; lz=${5:-0.4}
dd=${6:-0.3}; dt=${7:-0.1}
cd "$here"
[ -f prism_$seed.data ] || "$gen" --shape box --size "$lx" "$ly" "$lz" --rmin 0.007 --rmax 0.014 \
  --seed "$seed" --out prism_$seed.data --report prism_$seed.json --gamma 1.35 --quiet
[ -f disc_$seed.data ] || "$gen" --shape cylinder --size "$dd" "$dt" --rmin 0.007 --rmax 0.014 \
  --seed "$seed" --out disc_$seed.data --report disc_$seed.json --gamma 1.35 --quiet
echo "prism_$seed.data disc_$seed.data"
