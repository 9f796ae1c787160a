#!/usr/bin/env bash
# The main DEMCONCRETE job on a fresh machine: installs what is missing (as root), builds, and
# runs the main example. Until the slab-impact example lands this is the direct-tension test of a
# 2,000-DE bonded block; its log and broken-link records go to results/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/install_deps.sh"
bash "$root/tools/build.sh" build -DPython3_EXECUTABLE="$(command -v python3)"
mkdir -p "$root/results"
cd "$root/examples/tension"
np=${DEM_NP:-$(nproc)}
if [ "$np" -gt 1 ] && [ -x "$(command -v mpirun)" ]; then
  launch=(mpirun --allow-run-as-root --oversubscribe -np "$np")
else
  launch=()
fi
"${launch[@]}" "$root/build/lmp" -in in.tension -var out "$root/results/tension" -log "$root/results/log.tension"
echo "results in $root/results (log.tension, tension.breaks)"
