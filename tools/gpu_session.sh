#!/usr/bin/env bash
# One GPU-host session: build (tools/gpu_host_test.sh with DEMC_GPU_ONLY=1 runs the gpu-labelled
# ctests at the seed size), then the GPU-vs-CPU comparison on a >= 50,000-DE specimen
# (DEMC_GPU_TEST_SCALE), then the GPU step benchmark. Logs and results under $OUT.
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${OUT:-$root/gpu-host-logs}
mkdir -p "$out"
t0=$(date +%s)
DEMC_GPU_ONLY=1 bash "$root/tools/gpu_host_test.sh" > "$out/gpu_tests_summary.txt" 2>&1
echo "build + gpu tests: $(( $(date +%s) - t0 )) s"
grep -E "step 1|restart |gpu |cpu |atomics|vs CPU|bit-identical|tests passed|Failed" "$out/ctest_gpu.log" | head -30
cd /tmp/dem-build
export PYTHONPATH=/tmp/dem-build/python:$root/unittest/pyhelpers LD_LIBRARY_PATH=/tmp/dem-build DEMC_BUILD=/tmp/dem-build \
  DEMC_EXAMPLES=$root/examples DEMC_LMP=/tmp/dem-build/lmp OMP_NUM_THREADS=1
DEMC_GPU_TEST_SCALE=${LARGE_SCALE:-0.6} DEMC_GPU_TEST_STEPS=${LARGE_STEPS:-1000} timeout ${LARGE_TIMEOUT:-200} \
  python3 -m pytest -q -s -p no:cacheprovider "$root/unittest/gpu/test_gpu_step.py" -k "elastic or impact" \
  > "$out/large_scene.log" 2>&1
echo "large scene: $(( $(date +%s) - t0 )) s"
grep -E "step 1|gpu |cpu |atomics|vs CPU|passed|failed" "$out/large_scene.log" | head -12
timeout ${BENCH_TIMEOUT:-200} python3 "$root/bench/gpu_step_bench.py" --build /tmp/dem-build --out "$out/bench" \
  --scales ${BENCH_SCALES:-1,0.52} --cpu-steps ${BENCH_CPU:-100,20} --gpu-steps ${BENCH_GPU:-3000,1000} > "$out/bench.log" 2>&1
echo "bench: $(( $(date +%s) - t0 )) s"
cat "$out/bench/gpu_step_bench.md" 2>/dev/null || tail -5 "$out/bench.log"
