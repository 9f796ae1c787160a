#!/usr/bin/env bash
# The main DEMCONCRETE job on a fresh machine: installs what is missing (as root), builds, then
# runs the seed paper's scene, a rock impact on a reinforced concrete slab (examples/slab-impact:
# the specimen is generated once and cached), and writes results/ (time series, dumps,
# summary.json, damage maps). DEM_NP ranks (default: all cores); SLAB_TIME simulated seconds.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/install_deps.sh"
bash "$root/tools/build.sh" build -DPython3_EXECUTABLE="$(command -v python3)"
case_dir="$root/examples/slab-impact"
bash "$case_dir/make_specimen.sh" "$root/build/dem_specimen"
np=${DEM_NP:-$(nproc)}
if [ "$np" -gt 1 ] && [ -x "$(command -v mpirun)" ]; then
  launch=(mpirun --allow-run-as-root --oversubscribe -np "$np")
else
  launch=()
fi
cd "$case_dir"
"${launch[@]}" "$root/build/lmp" -in in.slab -var results "$root/results" -var time "${SLAB_TIME:-0.004}" \
  -log "$root/results.log"
mv "$root/results.log" "$root/results/log.lammps"
PYTHONPATH="$root/build/python" python3 summarize.py "$root/results"
echo "results in $root/results (summary.json, damage_*.png, timeseries.txt, dumps, log.lammps)"
