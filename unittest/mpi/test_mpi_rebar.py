"""Reinforced concrete on 1, 2 and 4 MPI ranks: the pull-out with the concrete held only at its
loaded face (the block splits, ~160 links break) gives the same broken-link counts by mode and
the same thermo to 1e-9 before cracking (step 300); the bar lies on the subdomain boundaries of
the 2x2 decomposition, so its interface links cross ranks. And a pull-out continued from a
restart repeats the uninterrupted run on one rank bit for bit."""
import os

import numpy as np
from demtest import EXAMPLES, run_lmp, thermo_tables

CASE = os.path.join(EXAMPLES, "rebar")


def pullout(tmp, nprocs, **v):
    log = run_lmp(os.path.join(CASE, "in.pullout"), CASE, nprocs,
                  dict({"hold": 0, "thermo_every": 100, "out": f"{tmp}/p{nprocs}"}, **v),
                  log=f"{tmp}/log{nprocs}")
    return thermo_tables(log)[-1], log


def test_pullout_rank_independence(tmp_path):
    (names, ref), _ = pullout(tmp_path, 1, steps=1500)
    k4, k5 = names.index("c_links[4]"), names.index("c_links[5]")
    assert ref[-1, k4] + ref[-1, k5] > 50      # the block cracked
    for n in (2, 4):
        (_, t), _ = pullout(tmp_path, n, steps=1500)
        pre = ref[:, 0] <= 300
        assert np.allclose(t[pre], ref[pre], rtol=1e-9, atol=1e-12)
        assert t[-1, k4] == ref[-1, k4] and t[-1, k5] == ref[-1, k5]


def test_pullout_restart_bit_for_bit(tmp_path):
    (names, whole), _ = pullout(tmp_path, 1, steps=800)
    _, first = pullout(tmp_path, 1, steps=400, write_restart=1, out=f"{tmp_path}/half")
    z0 = [l.split()[3] for l in first.splitlines() if l.startswith("variable        z0 index")][1]
    second = run_lmp(os.path.join(CASE, "in.pullout_restart"), CASE, 1,
                     {"restart": f"{tmp_path}/half.restart", "z0": z0, "steps": 400,
                      "thermo_every": 100}, log=f"{tmp_path}/log.second")
    names2, cont = thermo_tables(second)[-1]
    rows = {int(r[0]): r for r in whole}
    for r in cont:
        assert np.array_equal(r, rows[int(r[0])]), f"step {int(r[0])} differs"
