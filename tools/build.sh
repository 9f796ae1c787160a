#!/usr/bin/env bash
# Configure and build DEMCONCRETE (LAMMPS + our package) into a build directory.
#   usage: build.sh [build-dir] [extra cmake args...]     (default build-dir: build)
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
bdir=${1:-build}; shift || true
case "$bdir" in /*) ;; *) bdir="$root/$bdir" ;; esac
jobs=${DEM_JOBS:-$(nproc)}
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/demconcrete/ccache}
export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-5G}
# same object whatever the checkout path: hash relative paths, so a fresh clone hits the cache
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
export CCACHE_NOHASHDIR=1
cmake -S "$root" -B "$bdir" -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$bdir" -j "$jobs"
