"""Uninterrupted tension run vs the same run stopped half way, written to a restart file and
continued by another lmp process."""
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
