#!/usr/bin/env bash
# Build a plain LAMMPS (WITHOUT DEMCONCRETE: shared library, only the packages DEMCONCRETE's
# styles need, BPM GRANULAR MOLECULE PLUGIN) and the DEMCONCRETE plugin against it.
#   usage: build_plugin.sh [dir] [extra cmake args for the plugin...]
#   (default dir: build-plugin, or build-plugin-<release> when DEM_LAMMPS_VERSION is set; a
#   relative dir is taken in the checkout, as by tools/build.sh)
# Results: <dir>/lammps/lmp and liblammps.so, <dir>/plugin/demconcreteplugin.so and
# demconcrete_styles.so (load with "plugin load <dir>/plugin/demconcreteplugin.so").
# Environment: DEM_LAMMPS_VERSION (the release: 4Feb2025, the default, or 4Jul2026), fetched
# by tools/fetch_lammps_source.sh into DEM_CACHE_DIR (default ~/.cache/demconcrete; it also takes
# DEM_LAMMPS_TARBALL with DEM_LAMMPS_SHA256), or LAMMPS_SOURCE_DIR (a LAMMPS tree of your own);
# LAMMPS_CMAKE_ARGS (more arguments for LAMMPS, e.g. -DBUILD_MPI=off), DEM_JOBS (parallel jobs).
# To build the plugin against a LAMMPS of your own, run only the second cmake below with
# -DLAMMPS_BUILD_DIR=<your LAMMPS build directory> (doc/plugin.rst).
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
default_dir=build-plugin${DEM_LAMMPS_VERSION:+-${DEM_LAMMPS_VERSION// /}}
dir=${1:-$default_dir}; shift || true
case "$dir" in /*) ;; *) dir="$root/$dir" ;; esac
jobs=${DEM_JOBS:-$(nproc)}
# the compiler cache of tools/build.sh: LAMMPS's own objects are shared with the full build's
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/demconcrete/ccache}
export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-5G}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$root}
export CCACHE_NOHASHDIR=1

tree=${LAMMPS_SOURCE_DIR:-}
if [ -z "$tree" ]; then
  cache=${DEM_CACHE_DIR:-${XDG_CACHE_HOME:-$HOME/.cache}/demconcrete}
  tree=$(bash "$root/tools/fetch_lammps_source.sh" "$cache" "${DEM_LAMMPS_VERSION:-}")
fi
[ -f "$tree/src/version.h" ] || tree=$(cd "$tree/.." && pwd)
if [ ! -f "$tree/src/version.h" ] || [ ! -f "$tree/cmake/CMakeLists.txt" ]; then
  echo "build_plugin.sh: LAMMPS_SOURCE_DIR='$tree' is not a LAMMPS source tree (no src/version.h or cmake/CMakeLists.txt); give the top of a LAMMPS tree" >&2
  exit 1
fi
# one build folder, one LAMMPS tree (CMake refuses another source in a configured folder)
old=$(sed -n 's/^lammps_SOURCE_DIR:STATIC=//p' "$dir/lammps/CMakeCache.txt" 2>/dev/null || true)
if [ -n "$old" ] && [ "$old" != "$tree/cmake" ]; then
  echo "build_plugin.sh: $dir/lammps holds a build of the LAMMPS tree ${old%/cmake}, not $tree; give another folder (build_plugin.sh <dir>) or remove that one" >&2
  exit 1
fi
launcher=()
if command -v ccache >/dev/null 2>&1; then
  launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi

# LAMMPS: what the full build configures, less DEMCONCRETE (same objects: compiler cache hits)
cmake -S "$tree/cmake" -B "$dir/lammps" -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=on \
  -DBUILD_OMP=on -DPKG_BPM=on -DPKG_GRANULAR=on -DPKG_MOLECULE=on -DPKG_PLUGIN=on \
  "${launcher[@]}" ${LAMMPS_CMAKE_ARGS:-}
cmake --build "$dir/lammps" -j "$jobs"

cmake -S "$root/plugin" -B "$dir/plugin" -DCMAKE_BUILD_TYPE=Release -DLAMMPS_BUILD_DIR="$dir/lammps" "$@"
cmake --build "$dir/plugin" -j "$jobs"
