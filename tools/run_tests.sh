#!/usr/bin/env bash
# The whole DEMCONCRETE test suite on a fresh machine: installs what is missing (as root),
# builds the default configuration (MPI, OpenMP, CUDA when nvcc is found) and runs every ctest
# label (unit, lammps, mpi, python, gpu: GPU tests report "skipped" without a CUDA device;
# plugin: a plain LAMMPS and the plugin built against it, in build/plugin-test, and the same
# against each other supported LAMMPS release, fetched, in build/plugin-test-<release>), then
# builds and tests the serial, CUDA-free configuration against the other LAMMPS release
# (-DBUILD_MPI=off -DDEM_ENABLE_CUDA=off -DDEM_LAMMPS_VERSION=4Jul2026: every test runs under
# both releases; the plugin tests run once, in the default configuration, and are reported
# skipped there).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/install_deps.sh"
py=$(command -v python3)
jobs=${DEM_JOBS:-$(nproc)}

bash "$root/tools/build.sh" build -DPython3_EXECUTABLE="$py"
(cd "$root/build" && ctest -j "$jobs" --output-on-failure)

bash "$root/tools/build.sh" build-serial -DPython3_EXECUTABLE="$py" -DBUILD_MPI=off -DDEM_ENABLE_CUDA=off \
  -DDEM_LAMMPS_VERSION=4Jul2026 -DDEM_PLUGIN_TESTS=off
(cd "$root/build-serial" && ctest -j "$jobs" --output-on-failure)
