"""Calibration (issue 5): the identification helpers, and the shipped C30/37 parameter set on a
fresh packing (seed 2, not the calibration seed 1) of the same statistics (radii uniform in
[7, 14] mm, gamma 1.35, 0.2 x 0.2 x 0.4 m prism, 1.8k DEs): E, nu, sigma_c, sigma_t within 5 %
and G_f within 15 % of the fib MC2010 targets, sigma_c/sigma_t in [8, 14], and the failure modes
(doc/calibration.rst). One direct tension and one compression run, about 1 minute on one core."""
import os

import numpy as np
import pytest

from demconcrete import identify as idf
from demconcrete import virtual_tests as vt
from demconcrete.calibrate import failure_checks
from demconcrete.specimen import generate

EXAMPLES = os.environ.get("DEMC_EXAMPLES", os.path.join(os.path.dirname(__file__), "..", "..", "examples"))
BUILD = os.environ.get("DEMC_BUILD")
PARAMS = os.path.join(EXAMPLES, "common", "c30_37.in")


def test_mc2010_targets_match_validation_table():
    # validation.md 1a.1, row fck = 30: fcm 38, fctm 2.90, Eci 33.6 GPa, GF 141 N/m
    t = idf.mc2010_targets(30)
    assert t["sigma_c"] == pytest.approx(38e6)
    assert t["sigma_t"] == pytest.approx(2.90e6, rel=2e-3)
    assert t["E"] == pytest.approx(33.6e9, rel=2e-3)
    assert t["Gf"] == pytest.approx(141, rel=5e-3)
    assert t["nu"] == 0.2 and t["density"] == 2400


def test_fit_hentz_recovers_constants():
    a, b, c = 2.7, 2.1, 2.9
    rs = np.array([0.05, 0.2, 0.4, 0.7, 1.0])
    nu = (1 - rs) / (a + rs)
    e = (b + c * rs) / (a + rs)
    assert idf.fit_hentz(rs, e, nu) == pytest.approx((a, b, c), rel=1e-10)


def test_params_file_sets_both_bond_styles(tmp_path):
    from lammps import lammps
    p = tmp_path / "p.in"
    vt.write_params(str(p), E=30e9, nu=0.2, T=2e6, C0=20e6, phi_i=20, phi_c=30, zeta=10,
                    hentz=(3.0, 2.5, 3.5), gamma=1.3)
    for style, law in (("dem/concrete", "concrete"), ("dem/link", "link")):
        lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
        for cmd in ("units si", "atom_style bpm/sphere", "newton on off",
                    "region b block 0 1 0 1 0 1",
                    "create_box 1 b bond/types 2 extra/bond/per/atom 4 extra/special/per/atom 10",
                    "special_bonds lj 0 1 1 coul 1 1 1", "pair_style dem/contact",
                    f"bond_style {style}", f"variable concrete_style index {law}",
                    "variable concrete_type index 2", f"include {p}"):
            lmp.command(cmd)
        assert float(lmp.extract_variable("concrete_gamma")) == pytest.approx(1.3)
        lmp.close()


@pytest.fixture(scope="module")
def fresh(tmp_path_factory):
    d = tmp_path_factory.mktemp("calib")
    data = str(d / "prism_2.data")
    prog = os.path.join(BUILD, "dem_specimen") if BUILD else None
    rep = generate(data, "box", (0.2, 0.2, 0.4), rmin=0.007, rmax=0.014, seed=2, gamma=1.35,
                   program=prog)
    m, t, c = idf._measure(data, PARAMS, str(d), "seed2", log=lambda s: None)
    return rep, m, t, c


def test_c30_37_on_fresh_packing(fresh):
    rep, m, t, c = fresh
    tg = idf.C30_37
    assert rep["n"] > 1500
    assert m["E"] == pytest.approx(tg["E"], rel=0.05)
    assert m["nu"] == pytest.approx(tg["nu"], rel=0.05)
    assert m["sigma_c"] == pytest.approx(tg["sigma_c"], rel=0.05)
    assert m["sigma_t"] == pytest.approx(tg["sigma_t"], rel=0.05)
    assert m["Gf"] == pytest.approx(tg["Gf"], rel=0.15)
    assert 8 <= m["sigma_c"] / m["sigma_t"] <= 14


def test_c30_37_failure_modes(fresh):
    rep, m, t, c = fresh
    ok = failure_checks(t["failure"], c["failure"])
    assert ok["tension_single_crack"], t["failure"]
    assert ok["compression_distributed"], c["failure"]
    # tension breaks links in tension; compression breaks a share of them in shear
    assert t["failure"]["tension"] > 0.9 * t["failure"]["n"]
