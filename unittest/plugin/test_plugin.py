"""DEMCONCRETE as a LAMMPS plugin (plugin/, doc/plugin.rst). tools/build_plugin.sh builds a plain
LAMMPS from the same source tree WITHOUT DEMCONCRETE (shared library; packages BPM GRANULAR
MOLECULE PLUGIN; the build's MPI choice, compilers and CUDA setting) into <build>/plugin-test,
and the plugin against it. Then the examples run in that LAMMPS with "plugin load" (or
LAMMPS_PLUGIN_PATH, the inputs unchanged) and give the thermo output of the full build bit for
bit (17 digits): a tension block into the post-peak regime, the rebar pull-out (every link law),
the slab impact at scale 2 (contacts, breaks in tension and shear) on 1 and 2 ranks, and the
main example's slab at scale 1 for a short run. Also: the run style verlet/gpu comes with the
plugin (-sf gpu through LAMMPS_PLUGIN_PATH, run_style), unloading and clear with a run style of
the plugin in place do not crash, and the loader's and the configure step's errors.
With DEMC_PLUGIN_LAMMPS_VERSION=<release> (a supported LAMMPS release other than the full
build's, e.g. 4Jul2026; ctest's plugin_test_plugin_<release>) the plain LAMMPS is that release,
fetched by tools/fetch_lammps_source.sh, built in <build>/plugin-test-<release>, and its runs are
compared with the full build's all the same.
Reported as skipped (SKIPPED_PLUGIN) where something it needs is missing."""
import os
import re
import shutil
import subprocess
import time

import numpy as np
import pytest

from demtest import EXAMPLES, MPIEXEC, TWO_DE_SCENE, thermo_tables

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("DEMC_BUILD", os.path.join(REPO, "build"))
TREE = os.environ.get("DEMC_LAMMPS_TREE", "")
FULL_LMP = os.environ.get("DEMC_LMP", os.path.join(BUILD, "lmp"))
# another LAMMPS release than the full build's (fetched), or the full build's own tree
RELEASE = os.environ.get("DEMC_PLUGIN_LAMMPS_VERSION", "").replace(" ", "")
HOST = os.path.join(BUILD, "plugin-test" + (f"-{RELEASE}" if RELEASE else ""))
GEN = os.path.join(BUILD, "dem_specimen")


def _cache(name):
    try:
        text = open(os.path.join(BUILD, "CMakeCache.txt")).read()
    except OSError:
        return None
    m = re.search(rf"^{re.escape(name)}:[A-Z]+=(.*)$", text, re.M)
    return m.group(1) if m else None


def _on(value):
    return (value or "").upper() in ("ON", "1", "TRUE", "YES")


MONTHS = "Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec".split()


def lammps_version(tree):
    """("4 Jul 2026", 20260704) from a LAMMPS tree's src/version.h."""
    text = open(os.path.join(tree, "src", "version.h")).read()
    d, m, y = re.search(r'LAMMPS_VERSION "(\d+) (\w+) (\d+)"', text).groups()
    return f"{d} {m} {y}", int(y) * 10000 + (MONTHS.index(m) + 1) * 100 + int(d)


@pytest.fixture(scope="module")
def host():
    """The plain LAMMPS and the plugin built against it: (lmp, folder of the plugin)."""
    if not TREE or not os.path.exists(os.path.join(TREE, "src", "version.h")):
        pytest.skip("SKIPPED_PLUGIN: no LAMMPS source tree (DEMC_LAMMPS_TREE, set by ctest)")
    if _cache("CMAKE_CXX_COMPILER") is None:
        pytest.skip(f"SKIPPED_PLUGIN: no CMakeCache.txt in {BUILD} (DEMC_BUILD, set by ctest)")
    if shutil.which("cmake") is None:
        pytest.skip("SKIPPED_PLUGIN: cmake not found")
    mpi = _on(_cache("BUILD_MPI"))
    cuda = _on(_cache("DEM_ENABLE_CUDA"))
    # the full build's compilers and build type: the same objects (compiler cache) and bits
    compilers = [f"-DCMAKE_CXX_COMPILER={_cache('CMAKE_CXX_COMPILER')}",
                 f"-DCMAKE_C_COMPILER={_cache('CMAKE_C_COMPILER')}",
                 f"-DCMAKE_BUILD_TYPE={_cache('CMAKE_BUILD_TYPE') or 'Release'}"]
    env = dict(os.environ, LAMMPS_CMAKE_ARGS=" ".join([f"-DBUILD_MPI={'on' if mpi else 'off'}"] + compilers))
    if RELEASE:    # fetched into the cache (DEM_CACHE_DIR) by tools/fetch_lammps_source.sh
        env.pop("LAMMPS_SOURCE_DIR", None)
        env["DEM_LAMMPS_VERSION"] = RELEASE
    else:
        env["LAMMPS_SOURCE_DIR"] = TREE
    plugin_args = compilers + [f"-DDEM_ENABLE_CUDA={'on' if cuda else 'off'}"]
    if cuda:
        plugin_args += [f"-DDEM_CUDA_ARCH={_cache('DEM_CUDA_ARCH')}",
                        f"-DCMAKE_CUDA_COMPILER={_cache('CMAKE_CUDA_COMPILER')}"]
    os.makedirs(HOST, exist_ok=True)
    log = os.path.join(HOST, "build.log")
    t0 = time.time()
    with open(log, "w") as f:
        p = subprocess.run(["bash", os.path.join(REPO, "tools", "build_plugin.sh"), HOST] + plugin_args,
                           env=env, stdout=f, stderr=subprocess.STDOUT, timeout=3000)
    with open(log, "a") as f:
        f.write(f"\nbuild_plugin.sh: {time.time() - t0:.1f} s\n")
    if p.returncode != 0:
        pytest.fail(f"tools/build_plugin.sh failed ({p.returncode}):\n" + open(log).read()[-5000:])
    lmp = os.path.join(HOST, "lammps", "lmp")
    folder = os.path.join(HOST, "plugin")
    for f in (lmp, os.path.join(folder, "demconcreteplugin.so"), os.path.join(folder, "demconcrete_styles.so")):
        assert os.path.exists(f), f
    return lmp, folder


def host_version():
    """The plain LAMMPS's release: ("4 Jul 2026", 20260704)."""
    text = open(os.path.join(HOST, "lammps", "CMakeCache.txt")).read()
    src = re.search(r"^lammps_SOURCE_DIR:[A-Z]+=(.*)/cmake$", text, re.M).group(1)
    return lammps_version(src)


def _run(lmp, args, cwd, nprocs=1, env=None, stdin=None, check=True, timeout=900):
    cmd = ([] if nprocs == 1 else MPIEXEC + ["-np", str(nprocs)]) + [lmp, "-nocite"] + args
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=timeout, input=stdin,
                       env=dict(os.environ, OMP_NUM_THREADS="1", **(env or {})))
    out = p.stdout + p.stderr
    if check and p.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({p.returncode}):\n{out[-4000:]}")
    return p.returncode, out


def _vars(variables):
    return [a for k, v in variables.items() for a in ("-var", k, str(v))]


def _table(log):
    names, rows = thermo_tables(open(log).read())[-1]
    keep = [k for k, n in enumerate(names) if n != "CPULeft"]    # wall-clock estimate
    return [names[k] for k in keep], rows[:, keep]


# the cases of the restart tests (unittest/pyhelpers/restart_case.py), thermo with 17 digits
CASES = {
    # a tension block of 1,053 DEs into the post-peak regime (links break from step ~250)
    "tension": ("tension", "in.tension", {"nx": 8, "ny": 8, "nz": 12, "steps": 900, "thermo_every": 50}),
    # the pull-out, concrete held at its loaded face: concrete, steel and interface links, bar slip
    "pullout": ("rebar", "in.pullout", {"nx": 6, "ny": 6, "nz": 6, "steps": 600, "hold": 0,
                                        "thermo_every": 50, "thermo_format": "%.17g"}),
    # the slab impact at scale 2 (1,964 DEs), 0.6 ms from 0.5 mm above the slab: contacts,
    # breaks in tension and shear, interface links (800 steps)
    "slab": ("slab-impact", "in.slab", {"scale": 2, "time": 0.0006, "gap": 0.0005, "dump_every": 100000,
                                        "thermo_every": 100, "neigh_every": 50, "thermo_digits": 17}),
}


def _compare(tmp_path, host, case, nprocs=1):
    lmp, folder = host
    sub, infile, variables = CASES[case]
    cwd = os.path.join(EXAMPLES, sub)
    variables = dict(variables, gen=GEN) if case == "slab" else dict(variables)
    wrapper = tmp_path / "in.plugin"
    wrapper.write_text(f"plugin load {folder}/demconcreteplugin.so\ninclude {infile}\n")
    tables = {}
    for name, exe, script in (("full", FULL_LMP, infile), ("plugin", lmp, str(wrapper))):
        v = dict(variables, out=f"{tmp_path}/{name}", results=f"{tmp_path}/{name}")
        log = str(tmp_path / f"log.{name}")
        _, out = _run(exe, ["-in", script, "-log", log, "-screen", "none"] + _vars(v), cwd, nprocs)
        tables[name] = _table(log)
        if name == "plugin":
            text = open(log).read()
            assert "Loading plugin: DEMCONCRETE bond style dem/link" in text
    (names, full), (names2, plug) = tables["full"], tables["plugin"]
    assert names == names2 and full.shape == plug.shape and len(full) > 5
    for a, b in zip(full, plug):
        assert np.array_equal(a, b), f"{case}: step {int(a[0])} differs:\n{a}\n{b}"
    return names, plug


@pytest.mark.parametrize("case", ["tension", "pullout", "slab"])
def test_same_thermo_as_the_full_build(tmp_path, host, case):
    names, rows = _compare(tmp_path, host, case)
    if case in ("tension", "slab"):
        assert rows[-1, names.index("c_links[4]")] > 0    # links broke in tension
    if case == "slab":
        assert rows[-1, names.index("c_links[5]")] > 0    # and in shear
        assert rows[:, names.index("c_links[7]")].max() > 0    # contacts


def test_same_thermo_on_two_ranks(tmp_path, host):
    if not MPIEXEC:
        pytest.skip("serial build: no MPI launcher (the other plugin tests ran)")
    names, rows = _compare(tmp_path, host, "slab", nprocs=2)
    assert rows[-1, names.index("c_links[4]")] > 0


def test_main_example_unchanged_through_plugin_path(tmp_path, host):
    """examples/slab-impact/in.slab as it is (scale 1: 14,202 DEs, 79,585 links), the plugin found
    through LAMMPS_PLUGIN_PATH: 350 steps, the impactor hits the slab from step ~180."""
    lmp, folder = host
    cwd = os.path.join(EXAMPLES, "slab-impact")
    v = {"gen": GEN, "time": 0.00019, "gap": 0.0001, "dump_every": 100000, "thermo_every": 50,
         "thermo_digits": 17}
    tables = {}
    for name, exe, env in (("full", FULL_LMP, {}), ("plugin", lmp, {"LAMMPS_PLUGIN_PATH": folder})):
        log = str(tmp_path / f"log.{name}")
        _run(exe, ["-in", "in.slab", "-log", log, "-screen", "none"] + _vars(dict(v, results=f"{tmp_path}/{name}")),
             cwd, env=env)
        tables[name] = _table(log)
        if name == "plugin":
            assert "Loaded 1 plugins from" in open(log).read()
    (names, full), (_, plug) = tables["full"], tables["plugin"]
    assert full.shape == plug.shape and len(plug) >= 6
    for a, b in zip(full, plug):
        assert np.array_equal(a, b), f"step {int(a[0])} differs:\n{a}\n{b}"
    col = {n: plug[:, k] for k, n in enumerate(names)}
    assert col["c_links[1]"][0] == 79585                     # the example's links
    assert col["c_links[7]"][-1] > 0                         # the impactor is in contact
    assert col["c_links[4]"][-1] > 0 and col["c_links[5]"][-1] > 0    # links broke in tension and shear
    assert -20.0 < col["v_vz"][-1] < -17.0                   # and it is slowed


SMALL = TWO_DE_SCENE + "fix dt all dem/timestep\n"


def _gpu_error(out):
    return ("no CUDA device" in out) or ("built without CUDA" in out)


def test_gpu_run_style_comes_with_the_plugin(host):
    lmp, folder = host
    load = f"plugin load {folder}/demconcreteplugin.so\n"
    _, out = _run(lmp, ["-log", "none"], HOST, stdin=load + "dem/info\n")
    assert f"loaded as a plugin into LAMMPS {host_version()[0]}; run styles: verlet/gpu" in out
    # run_style verlet/gpu after plugin load: the device step's own checks answer, as in the full build
    rc, out = _run(lmp, ["-log", "none"], HOST, stdin=load + SMALL + "run_style verlet/gpu\nrun 10\n", check=False)
    rc_full, out_full = _run(FULL_LMP, ["-log", "none"], HOST, stdin=SMALL + "run_style verlet/gpu\nrun 10\n",
                             check=False)
    m = re.search(r"CUDA devices visible: (\d+)", _run(lmp, ["-log", "none"], HOST, stdin=load + "dem/info\n")[1])
    if m and int(m.group(1)) > 0:
        assert rc == rc_full == 0, out[-2000:]    # a device: both run
        # -sf gpu through LAMMPS_PLUGIN_PATH: the device step, as the full build's -sf gpu
        rc, out = _run(lmp, ["-log", "none", "-sf", "gpu"], HOST, env={"LAMMPS_PLUGIN_PATH": folder},
                       stdin=SMALL + "thermo_modify format float %.17g\nrun 10\n")
        _, out_full = _run(FULL_LMP, ["-log", "none", "-sf", "gpu"], HOST,
                           stdin=SMALL + "thermo_modify format float %.17g\nrun 10\n")
        rows = [re.findall(r"^\s+10\s.*$", o, re.M) for o in (out, out_full)]
        assert rows[0] and rows[0] == rows[1]
    else:
        assert rc != 0 and rc_full != 0 and _gpu_error(out) and _gpu_error(out_full), out[-2000:]
        assert "Segmentation" not in out
        # -sf gpu needs the plugin at start-up (LAMMPS_PLUGIN_PATH): the default run style is then
        # verlet/gpu, as in the full build
        rc, out = _run(lmp, ["-log", "none", "-sf", "gpu"], HOST, env={"LAMMPS_PLUGIN_PATH": folder},
                       stdin=SMALL + "run 10\n", check=False)
        assert rc != 0 and _gpu_error(out), out[-2000:]
        # (a plugin without CUDA stops at the package gpu command the suffix issues first)
        assert "Run style verlet/gpu" in out or "Package gpu: DEMCONCRETE was built without CUDA" in out
    # -sf gpu with the plugin loaded only by the input: LAMMPS's own start-up error
    rc, out = _run(lmp, ["-log", "none", "-sf", "gpu"], HOST, stdin=load + SMALL + "run 10\n", check=False)
    assert rc != 0 and "Using suffix gpu without GPU package installed" in out


def test_unload_and_clear_keep_lammps_whole(host):
    """plugin clear and clear delete the styles' objects; the run style verlet/gpu that LAMMPS
    still holds then (deleted by clear) must still be valid code; the plugin loads again after."""
    lmp, folder = host
    load = f"plugin load {folder}/demconcreteplugin.so\n"
    script = (load + SMALL + "run 20\nplugin unload fix dem/timestep\nrun 10\nplugin list\n"
              "run_style verlet/gpu\nplugin clear\nclear\n" + load + SMALL + "run 20\nprint DONE_OK\n")
    rc, out = _run(lmp, ["-log", "none"], HOST, stdin=script, check=False)
    assert rc == 0 and "DONE_OK" in out, out[-3000:]
    assert "Unloading fix style dem/timestep" in out
    if host_version()[1] >= 20260704:
        # LAMMPS 4Jul2026: verlet/gpu is a plugin run style (listed, unloaded by plugin clear)
        assert "run style plugin verlet/gpu" in out and "Unloading run style verlet/gpu" in out


def test_clear_keeps_the_plugin_from_4jul2026(host):
    """LAMMPS 4Jul2026 keeps plugins through clear (4Feb2025 unloads them: load again)."""
    lmp, folder = host
    if host_version()[1] < 20260704:
        pytest.skip("LAMMPS 4Feb2025 unloads plugins at clear (the other plugin tests ran)")
    script = (f"plugin load {folder}/demconcreteplugin.so\nclear\n" + SMALL +
              "run_style verlet/gpu\nrun_style verlet\nrun 20\nprint DONE_OK\n")
    rc, out = _run(lmp, ["-log", "none"], HOST, stdin=script, check=False)
    assert rc == 0 and "DONE_OK" in out and "Restoring plugin: DEMCONCRETE" in out, out[-3000:]


def test_broken_links_and_the_bond_count(host):
    """The link of two DEs pulled apart breaks; LAMMPS 4Jul2026's BondBPM takes it off the bond
    count (thermo keyword bonds) through its pre_compute/post_compute frame, 4Feb2025 keeps it."""
    lmp, folder = host
    script = (f"plugin load {folder}/demconcreteplugin.so\n" + SMALL + "group right id 2\n"
              "velocity right set 2 0 0\nrun 0\nprint \"BEFORE $(bonds)\"\nrun 3000\n"
              "compute l all dem/links\nrun 0\nprint \"AFTER $(bonds) $(c_l[1]) $(c_l[4])\"\n")
    _, out = _run(lmp, ["-log", "none"], HOST, stdin=script)
    before = int(re.search(r"^BEFORE (\S+)", out, re.M).group(1))
    after, intact, tension = (float(v) for v in re.search(r"^AFTER (\S+) (\S+) (\S+)", out, re.M).groups())
    assert before == 1 and intact == 0 and tension == 1, out[-2000:]
    assert after == (0 if host_version()[1] >= 20260704 else 1), out[-2000:]


def test_loader_errors(tmp_path, host):
    lmp, folder = host
    # into the full build (the PLUGIN package, DEMCONCRETE compiled in): of the same release
    # the loader refuses it for the compiled-in styles, of another one for the release
    rc, out = _run(FULL_LMP, ["-log", "none"], HOST, stdin=f"plugin load {folder}/demconcreteplugin.so\n", check=False)
    if host_version() == lammps_version(TREE):
        assert rc != 0 and "this LAMMPS has the DEMCONCRETE styles compiled in" in out, out[-2000:]
    else:
        flat = " ".join(out.split())
        assert rc != 0 and f"compiled for LAMMPS {host_version()[0]} ({host_version()[1]}), loaded into " \
            f"LAMMPS {lammps_version(TREE)[1]}" in flat and "runs only in the LAMMPS release it was built against" in flat, out[-2000:]
    # the loader without the styles library beside it
    shutil.copy(os.path.join(folder, "demconcreteplugin.so"), tmp_path)
    rc, out = _run(lmp, ["-log", "none"], HOST, stdin=f"plugin load {tmp_path}/demconcreteplugin.so\n", check=False)
    assert rc != 0 and "cannot open" in out and "demconcrete_styles.so" in out, out[-2000:]


def _configure(build, *args):
    p = subprocess.run(["cmake", "-S", os.path.join(REPO, "plugin"), "-B", str(build)] + list(args),
                       capture_output=True, text=True, timeout=600)
    return p.returncode, " ".join((p.stdout + p.stderr).split())


def test_configure_errors(tmp_path, host):
    # against DEMCONCRETE's own build
    rc, out = _configure(tmp_path / "b1", f"-DLAMMPS_BUILD_DIR={BUILD}")
    assert rc != 0 and "is a build of DEMCONCRETE itself" in out, out[-2000:]
    # another LAMMPS version: the error names the supported ones
    fake = tmp_path / "lammps-other"
    for f in ("src/BPM/bond_bpm.h", "src/GRANULAR/pair_gran_hooke_history.h"):
        os.makedirs(os.path.dirname(fake / f), exist_ok=True)
        (fake / f).write_text("")
    (fake / "src" / "version.h").write_text('#define LAMMPS_VERSION "22 Jul 2025"\n')
    rc, out = _configure(tmp_path / "b2", f"-DLAMMPS_SOURCE_DIR={fake}", "-DBUILD_MPI=off")
    assert rc != 0 and "is version '22 Jul 2025'" in out, out[-2000:]
    assert "supports the LAMMPS releases 4 Feb 2025, 4 Jul 2026" in out, out[-2000:]
    # a LAMMPS build without GRANULAR
    lb = tmp_path / "lammps-build"
    lb.mkdir()
    (lb / "CMakeCache.txt").write_text(f"lammps_SOURCE_DIR:STATIC={TREE}/cmake\nPKG_BPM:BOOL=ON\n"
                                       "PKG_GRANULAR:BOOL=OFF\nPKG_PLUGIN:BOOL=ON\nBUILD_MPI:BOOL=OFF\n")
    rc, out = _configure(tmp_path / "b3", f"-DLAMMPS_BUILD_DIR={lb}")
    assert rc != 0 and "lacks the package(s) GRANULAR" in out, out[-2000:]
