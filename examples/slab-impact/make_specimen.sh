#!/usr/bin/env bash
# Build (once, deterministic seeds) the slab-impact specimen into cache/: a 1 m x 1 m x 0.1 m slab
# of concrete DEs (mean radius about 10.5 mm, as in the seed paper) with two orthogonal rebar
# meshes (bars of 12 mm at 0.2 m, covers 25 mm), and a concrete impactor sphere.
#   usage: make_specimen.sh [dem_specimen binary] [scale]   (scale < 1: finer DEs, for benchmarks)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
gen=${1:-$here/../../build/dem_specimen}
scale=${2:-1}
cache=$here/cache
mkdir -p "$cache"
tag=$(echo "$scale" | tr . p)
slab=$cache/slab_$tag.data
ball=$cache/impactor_$tag.data
rmin=$(python3 -c "print(0.007*$scale)")
rmax=$(python3 -c "print(0.014*$scale)")
if [ ! -f "$slab" ]; then
  bars=()
  for y in 0.1 0.3 0.5 0.7 0.9; do
    # bottom mesh: x-bars at z = 24 mm, y-bars above them; top mesh mirrored (cover 18 mm)
    bars+=(--rebar 0.02 $y 0.024 0.98 $y 0.024 0.012 --rebar $y 0.02 0.040 $y 0.98 0.040 0.012)
    bars+=(--rebar $y 0.02 0.060 $y 0.98 0.060 0.012 --rebar 0.02 $y 0.076 0.98 $y 0.076 0.012)
  done
  "$gen" --shape slab --size 1 1 0.1 --rmin "$rmin" --rmax "$rmax" --seed 7 "${bars[@]}" \
    --rebar-radius 0.008 --rebar-spacing 0.016 --types concrete 1 steel 2 --atom-types 3 \
    --out "$slab" --report "$cache/slab_$tag.json" --gamma 1.35 --quiet
fi
if [ ! -f "$ball" ]; then
  "$gen" --shape sphere --size 0.24 --origin 0 0 0 --rmin "$rmin" --rmax "$rmax" --seed 8 \
    --types concrete 3 --atom-types 3 --out "$ball" --report "$cache/impactor_$tag.json" --quiet
fi
echo "$slab $ball"
