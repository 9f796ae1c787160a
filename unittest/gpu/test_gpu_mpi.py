"""MPI + GPU: the slab impact on 2 MPI ranks sharing one device (run style verlet/gpu with the
border DEs exchanged through the host every step) against 1 CPU rank: broken links by mode and
the impactor's velocity within 0.5 %. Skipped (SKIPPED_NO_CUDA_DEVICE) without a CUDA device or
without an MPI build."""
import os
import re
import subprocess

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
BUILD = os.environ.get("DEMC_BUILD", os.path.join(HERE, "..", "..", "build"))
EXAMPLES = os.environ.get("DEMC_EXAMPLES", os.path.join(HERE, "..", "..", "examples"))
MPIEXEC = os.environ.get("DEMC_MPIEXEC", "").split()
LMP = os.path.join(BUILD, "lmp")
STEPS = int(os.environ.get("DEMC_GPU_TEST_STEPS", "1500"))


def _devices():
    p = subprocess.run([LMP, "-nocite", "-log", "none"], input="dem/info\n", capture_output=True, text=True,
                       timeout=120)
    m = re.search(r"CUDA devices visible: (\d+)", p.stdout)
    return int(m.group(1)) if m else 0


if _devices() == 0 or not MPIEXEC:
    pytest.skip("SKIPPED_NO_CUDA_DEVICE: needs a CUDA device and an MPI build", allow_module_level=True)


def _run(tmp_path, nprocs, gpu, tag):
    case = os.path.join(EXAMPLES, "slab-impact")
    subprocess.run(["bash", os.path.join(case, "make_specimen.sh"), os.path.join(BUILD, "dem_specimen"), "1"],
                   cwd=case, check=True, capture_output=True)
    inp = tmp_path / f"in.{tag}"
    inp.write_text(f"include {os.path.join(HERE, 'in.gpu_scene')}\nrun {STEPS}\n"
                   "print \"RESULT $(c_links[4]) $(c_links[5]) $(v_vz:%.12g) $(time:%.12g)\"\n")
    cmd = (MPIEXEC + ["-np", str(nprocs)] if nprocs > 1 else []) + [
        LMP, "-in", str(inp), "-log", str(tmp_path / f"log.{tag}"), "-nocite", "-screen", "none",
        "-var", "slab", os.path.join(case, "cache", "slab_1.data"),
        "-var", "impactor", os.path.join(case, "cache", "impactor_1.data")]
    if gpu:
        cmd += ["-sf", "gpu", "-pk", "gpu", "1"]
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=1200)
    log = (tmp_path / f"log.{tag}").read_text()
    assert p.returncode == 0, (p.stdout + p.stderr + log)[-3000:]
    t, s, vz, time = re.findall(r"^RESULT (\S+) (\S+) (\S+) (\S+)", log, re.M)[-1]
    return float(t), float(s), float(vz), float(time)


def test_two_ranks_one_gpu(tmp_path):
    ref = _run(tmp_path, 1, False, "cpu1")
    got = _run(tmp_path, 2, True, "gpu2")
    print(f"1 CPU rank: tension {ref[0]:.0f} shear {ref[1]:.0f} vz {ref[2]:.9g}; "
          f"2 ranks on 1 GPU: tension {got[0]:.0f} shear {got[1]:.0f} vz {got[2]:.9g}")
    assert ref[0] > 50
    for k in (0, 1):
        assert abs(got[k] - ref[k]) <= 0.005 * ref[k]
    assert abs(got[2] - ref[2]) <= 0.005 * abs(ref[2])
    # one step size for all ranks (the smallest, as fix dem/timestep's MPI_Allreduce): the
    # simulated time of the same number of steps matches up to the breakage differences
    print(f"simulated time: 1 CPU rank {ref[3]:.12g} s, 2 ranks on 1 GPU {got[3]:.12g} s")
    assert abs(got[3] - ref[3]) <= 1e-3 * ref[3]
