"""Uninterrupted tension run vs the same run stopped half way, written to a restart file and
continued by another lmp process; runs with and without restart writes; renumbered runs."""
import glob
import os

from demtest import EXAMPLES, run_lmp, thermo_tables

CASE = os.path.join(EXAMPLES, "tension")


def split_vs_whole(tmp, nprocs, steps=1000, half=500, rate="no"):
    common = {"thermo_every": 250}
    first_vars = {"rate": rate}    # the restart file carries the coefficients
    whole = run_lmp(os.path.join(CASE, "in.tension"), CASE, nprocs,
                    dict(common, steps=steps, out=f"{tmp}/whole", **first_vars), log=f"{tmp}/log.whole")
    first = run_lmp(os.path.join(CASE, "in.tension"), CASE, nprocs,
                    dict(common, steps=half, out=f"{tmp}/first", write_restart=1, **first_vars), log=f"{tmp}/log.first")
    line = [l for l in first.splitlines() if l.startswith("platens:")][0].split()
    second = run_lmp(os.path.join(CASE, "in.tension_restart"), CASE, nprocs,
                     dict(common, steps=steps - half, out=f"{tmp}/second", restart=f"{tmp}/first.restart",
                          gap0=line[2], area=line[4]), log=f"{tmp}/log.second")
    return thermo_tables(whole)[-1], thermo_tables(second)[-1]


# restart files written during a run must leave that run as it is: the same input with and
# without 'restart N', thermo printed with 17 significant digits
PULLOUT = os.path.join(EXAMPLES, "rebar")
SLAB = os.path.join(EXAMPLES, "slab-impact")
WRITE_CASES = {
    # a tension block cut to 1,053 DEs, into the post-peak regime (links break from step ~250)
    "tension": (CASE, "in.tension", {"nx": 8, "ny": 8, "nz": 12, "steps": 900, "thermo_every": 50}),
    # the pull-out with the concrete held at its loaded face: every link law and the bar's slip
    "pullout": (PULLOUT, "in.pullout", {"nx": 6, "ny": 6, "nz": 6, "steps": 600, "hold": 0,
                                        "thermo_every": 50, "thermo_format": "%.17g"}),
    # the slab impact at scale 2 (1,964 DEs, both rebar meshes), 0.6 ms from 0.5 mm above the
    # slab: contacts, broken links in tension and shear, interface links (800 steps)
    "slab": (SLAB, "in.slab", {"scale": 2, "time": 0.0006, "gap": 0.0005, "dump_every": 100000,
                               "thermo_every": 100, "neigh_every": 50, "thermo_digits": 17}),
}
# the same slab with rolling contacts (pair_coeff ... rolling): 7 history values per contact
WRITE_CASES["slab_rolling"] = WRITE_CASES["slab"]


def rolling_params(tmp, rolling="0.5 0.25 0.5 0.25"):
    """The slab's concrete set with rolling resistance on its contacts (a file in tmp)."""
    src = os.path.join(EXAMPLES, "common", "c30_37_slab.in")
    lines = [l.rstrip("\n") + f" rolling {rolling}" if l.startswith("pair_coeff") else l.rstrip("\n")
             for l in open(src)]
    path = os.path.join(tmp, "c30_37_slab_rolling.in")
    open(path, "w").write("\n".join(lines) + "\n")
    return path


def with_and_without_restarts(tmp, nprocs, case, every=100, **extra):
    """Thermo tables (names, rows) of one case run without and with restart files every
    `every` steps (a multiple of the inputs' re-neighbouring period, 50)."""
    cwd, infile, variables = WRITE_CASES[case]
    variables = dict(variables, **extra)
    if case == "slab_rolling":
        variables["concrete_params"] = rolling_params(tmp)
    if case.startswith("slab"):
        variables["gen"] = os.path.join(os.environ.get("DEMC_BUILD", os.path.join(EXAMPLES, "..", "build")),
                                        "dem_specimen")
    runs = []
    for name, rs in (("plain", 0), ("writing", every)):
        log = run_lmp(os.path.join(cwd, infile), cwd, nprocs,
                      dict(variables, out=f"{tmp}/{name}", results=f"{tmp}/{name}", restart_every=rs),
                      log=f"{tmp}/log.{name}")
        runs.append(thermo_tables(log)[-1])
    files = glob.glob(f"{tmp}/writing.*.restart") + glob.glob(f"{tmp}/writing/*.restart")
    last = int(runs[1][1][-1, 0])
    assert len(files) == last // every, files    # also at the last step
    return runs[0], runs[1]


RENUMBER = """
variable        nx index 8
variable        ny index 8
variable        nz index 12
variable        a index 0.01
variable        seed index 4321
variable        v index 0.05
variable        out index {out}
variable        thermo_every index 50
include         ../common/block.in
include         ../common/concrete.in
create_links    all all gamma 1.3 link * * 1
variable        vz equal ${{v}}
include         ../common/platens.in
include         in.tension_outputs
run             {first}
fix             oldid all property/atom i_oldid
variable        id0 atom id
set             group all i_oldid v_id0
{renumber}
variable        moved atom i_oldid!=id
group           moved variable moved
print           "renumbered: $(count(moved)) DEs"
run             {second}
"""


def with_and_without_renumbering(tmp, nprocs, first=300, second=400):
    """Thermo tables of a tension run that renumbers its DEs (reset_atoms id sort yes) between
    two runs, and of the same two runs without it; and the number of DEs whose ID changed."""
    out = []
    for name, renumber in (("plain", ""), ("renumbered", "reset_atoms id sort yes")):
        infile = os.path.join(tmp, f"in.{name}")
        with open(infile, "w") as f:
            f.write(RENUMBER.format(out=f"{tmp}/{name}", first=first, second=second, renumber=renumber))
        out.append(run_lmp(infile, CASE, nprocs, log=f"{tmp}/log.{name}"))
    moved = int(float(out[1].split("renumbered: ")[-1].split()[0]))    # the printed line, not the echo
    return thermo_tables(out[0]), thermo_tables(out[1]), moved
