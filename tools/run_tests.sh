#!/usr/bin/env bash
# The whole DEMCONCRETE test suite on a fresh machine: installs what is missing (as root),
# builds the default configuration (MPI, OpenMP, CUDA when nvcc is found) against LAMMPS
# 4Feb2025 and runs every ctest label (unit, lammps, mpi, python, gpu: GPU tests report
# "skipped" without a CUDA device; plugin: a plain LAMMPS of the same release, its objects from
# the compiler cache of the full build, and the plugin built against it, in build/plugin-test),
# then builds and tests the serial, CUDA-free configuration against LAMMPS 4Jul2026
# (-DBUILD_MPI=off -DDEM_ENABLE_CUDA=off -DDEM_LAMMPS_VERSION=4Jul2026): every test but the MPI,
# GPU and plugin ones runs under both releases. The plugin tests under 4Jul2026 (in the serial
# build, or -DDEM_PLUGIN_TEST_RELEASES=4Jul2026 in the default one) are left out to keep the
# command under 45 minutes on 2 cores from a cold cache (doc/developer.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/install_deps.sh"
py=$(command -v python3)
jobs=${DEM_JOBS:-$(nproc)}

bash "$root/tools/build.sh" build -DPython3_EXECUTABLE="$py" -DDEM_PLUGIN_TEST_RELEASES=
(cd "$root/build" && ctest -j "$jobs" --output-on-failure)

bash "$root/tools/build.sh" build-serial -DPython3_EXECUTABLE="$py" -DBUILD_MPI=off -DDEM_ENABLE_CUDA=off \
  -DDEM_LAMMPS_VERSION=4Jul2026 -DDEM_PLUGIN_TESTS=off
(cd "$root/build-serial" && ctest -j "$jobs" --output-on-failure)
