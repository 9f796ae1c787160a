"""The specimen generator from Python: runs the dem_specimen program (tools/specimen) and returns
its JSON report.

    from demconcrete.specimen import generate
    rep = generate("box.data", shape="box", size=(0.1, 0.1, 0.1), rmin=0.004, rmax=0.008,
                   seed=1, gamma=1.3, target_links=12)
    rep["solid_fraction"], rep["n"]
"""
import json
import os
import shutil
import subprocess
import tempfile


def _program(program):
    if program:
        return program
    env = os.environ.get("DEMC_SPECIMEN")
    if env:
        return env
    here = os.path.dirname(os.path.abspath(__file__))
    for cand in (os.path.join(here, "..", "..", "dem_specimen"),       # build/python/demconcrete
                 os.path.join(here, "..", "..", "build", "dem_specimen")):  # python/demconcrete
        if os.path.isfile(cand):
            return os.path.abspath(cand)
    found = shutil.which("dem_specimen")
    if found:
        return found
    raise FileNotFoundError("dem_specimen not found: build the project or set DEMC_SPECIMEN")


def generate(out, shape, size, rmin=None, rmax=None, seed=1, rebars=(), program=None, **options):
    """Write a LAMMPS data file 'out' and return the generator's report (a dict).

    shape: box, slab, cylinder or sphere; size: as the --size option (sequence); rebars: sequence
    of (x0, y0, z0, x1, y1, z1, diameter); other keyword options map to the command-line options
    with '_' for '-' (gamma=1.3, target_links=12, rebar_radius=0.008, types=("concrete", 1), ...).
    Errors of the generator raise RuntimeError with its message."""
    cmd = [_program(program), "--shape", shape, "--size", *map(str, size), "--seed", str(seed),
           "--out", str(out)]
    if rmin is not None:
        cmd += ["--rmin", str(rmin)]
    if rmax is not None:
        cmd += ["--rmax", str(rmax)]
    for bar in rebars:
        cmd += ["--rebar", *map(str, bar)]
    for key, value in options.items():
        flag = "--" + key.replace("_", "-")
        if value is True:
            cmd.append(flag)
        elif isinstance(value, (list, tuple)):
            cmd += [flag, *map(str, value)]
        else:
            cmd += [flag, str(value)]
    with tempfile.TemporaryDirectory() as tmp:
        report = os.path.join(tmp, "report.json")
        p = subprocess.run(cmd + ["--report", report, "--quiet"], capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError(f"dem_specimen failed ({p.returncode}): {p.stderr.strip() or p.stdout.strip()}")
        with open(report) as f:
            return json.load(f)
