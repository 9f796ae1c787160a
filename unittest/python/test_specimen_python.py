"""The generator from Python: a small box packing written and reported, read back by LAMMPS with
the right counts, and a bad option raises with the generator's message."""
import os

import pytest
from demconcrete.specimen import generate
from demtest import new_lammps

GEN = os.path.join(os.environ.get("DEMC_BUILD", ""), "dem_specimen")


def test_generate_and_read_back(tmp_path):
    out = tmp_path / "box.data"
    rep = generate(out, "box", (0.06, 0.06, 0.06), rmin=0.003, rmax=0.006, seed=3, gamma=1.3,
                   program=GEN)
    assert rep["n"] > 200 and rep["solid_fraction"] > 0.5
    lmp = new_lammps()
    lmp.command("units si")
    lmp.command("atom_style bpm/sphere")
    lmp.command(f"read_data {out}")
    assert lmp.get_natoms() == rep["n"]
    lmp.close()


def test_bad_option_raises(tmp_path):
    with pytest.raises(RuntimeError, match="rmin"):
        generate(tmp_path / "x.data", "box", (0.06, 0.06, 0.06), rmin=-1, rmax=0.006, program=GEN)
