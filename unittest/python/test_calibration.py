"""Calibration: the identification helpers, and the shipped C30/37 parameter set on a
fresh packing (seed 2, not the calibration seed 1) of the same statistics (radii uniform in
[7, 14] mm, gamma 1.35, 0.2 x 0.2 x 0.4 m prism, 1.8k DEs): E, nu, sigma_c, sigma_t within 5 %
and G_f within 15 % of the fib MC2010 targets, sigma_c/sigma_t in [8, 14], and the failure modes
(doc/calibration.rst). One direct tension and one compression run, about 1 minute on one core.
The other shipped strength classes (C20/25) are only read back and compared (a few seconds)."""
import os
import re

import numpy as np
import pytest

from demconcrete import identify as idf
from demconcrete import virtual_tests as vt
from demconcrete.calibrate import failure_checks
from demconcrete.curves import EPS_CU1, compression_response, ec2_compression, trapezoid
from demconcrete.specimen import generate

EXAMPLES = os.environ.get("DEMC_EXAMPLES", os.path.join(os.path.dirname(__file__), "..", "..", "examples"))
BUILD = os.environ.get("DEMC_BUILD")
PARAMS = os.path.join(EXAMPLES, "common", "c30_37.in")


def test_mc2010_targets_match_validation_table():
    # fib MC2010, fck = 30: fcm 38, fctm 2.90, Eci 33.6 GPa, GF 141 N/m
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
                    hentz=(3.0, 2.5, 3.5), gamma=1.3, fcm=45e6)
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
        assert float(lmp.extract_variable("concrete_fcm")) == 45e6
        lmp.close()


def test_shipped_sets_define_the_fcm_of_their_targets():
    # the inputs take the rate law's and the interface's f_cm from the set (concrete_fcm): it
    # must be the compressive strength the set was identified for (its header's target)
    common = os.path.join(EXAMPLES, "common")
    files = [f for f in sorted(os.listdir(common)) if "concrete_coeff string" in open(os.path.join(common, f)).read()]
    assert len(files) >= 4
    for f in files:
        s = open(os.path.join(common, f)).read()
        target = float(re.search(r"targets: .*sigma_c ([0-9.e+]+) Pa", s).group(1))
        fcm = re.findall(r"^variable +concrete_fcm index (\S+)$", s, re.M)
        assert [float(x) for x in fcm] == [target], f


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
    # the crack's links are a part of all the links that did work
    assert 0 < m["Gf_crack"] < m["Gf"]


def test_c30_37_failure_modes(fresh):
    rep, m, t, c = fresh
    ok = failure_checks(t["failure"], c["failure"])
    assert ok["tension_single_crack"], t["failure"]
    assert ok["compression_distributed"], c["failure"]
    # tension breaks links in tension; compression breaks a share of them in shear
    assert t["failure"]["tension"] > 0.9 * t["failure"]["n"]


# the shipped parameter sets of other strength classes (doc/calibration.rst, "Other strength
# classes"): same DE size, gamma and procedure as C30/37; cheap checks only (no virtual test).
# C50/60 converged too but is not shipped: G_f +26 % on the fresh seed 2 (inclined crack).
SHIPPED = {20: "c20_25.in", 30: "c30_37.in"}


def _read_set(path):
    """Include a shipped parameter file in LAMMPS (bond_style dem/concrete); return gamma, the
    coefficient string LAMMPS holds and the achieved values of the file's header."""
    import re
    from lammps import lammps
    lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
    for cmd in ("units si", "atom_style bpm/sphere", "newton on off", "region b block 0 1 0 1 0 1",
                "create_box 1 b bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 10",
                "special_bonds lj 0 1 1 coul 1 1 1", "pair_style dem/contact",
                "bond_style dem/concrete", f"include {path}"):
        lmp.command(cmd)
    gamma = float(lmp.extract_variable("concrete_gamma"))
    coeff = lmp.extract_variable("concrete_coeff").split()
    lmp.close()
    head = open(path).read()
    ach = re.search(r"achieved: E ([\d.]+) GPa .*? nu ([\d.]+) .*? sigma_c ([\d.]+) MPa .*? "
                    r"sigma_t ([\d.]+) MPa .*? Gf ([\d.]+) J", head)
    E, nu, sc, st, gf = (float(v) for v in ach.groups())
    return gamma, coeff, {"E": E * 1e9, "nu": nu, "sigma_c": sc * 1e6, "sigma_t": st * 1e6, "Gf": gf}


def test_strength_class_sets_parse_and_order():
    sets = {fck: _read_set(os.path.join(EXAMPLES, "common", f)) for fck, f in SHIPPED.items()}
    for fck, (gamma, coeff, ach) in sets.items():
        tg = idf.mc2010_targets(fck)
        assert gamma == pytest.approx(1.35)
        assert coeff[0] == "macro" and coeff[8] == "hentz"
        # the identification's own tolerances (2 %, nu 0.006, G_f 5 %) on the calibration seeds
        for k, tol in idf.TOLERANCES.items():
            if k == "nu":
                assert abs(ach[k] - tg[k]) <= tol + 1e-3, (fck, k)
            else:
                assert ach[k] == pytest.approx(tg[k], rel=tol + 5e-3), (fck, k)
        assert 8 <= ach["sigma_c"] / ach["sigma_t"] <= 15
    f = sorted(sets)
    for k in ("E", "sigma_c", "sigma_t"):
        assert all(sets[a][2][k] < sets[b][2][k] for a, b in zip(f, f[1:])), k
    # local strengths T (coeff 3) and C0 (coeff 4) rise with the class; zeta (coeff 7) falls
    # (shorter Hillerborg length l_ch = E G_f / sigma_t^2 of the stronger concretes)
    for i, up in ((3, True), (4, True), (7, False)):
        v = [float(sets[c][1][i]) for c in f]
        assert v == sorted(v, reverse=not up), (i, v)


def test_reference_start_is_the_c30_37_set():
    # the default start of the identification, for the C30/37 targets, is the shipped set
    # corrected by one Newton step on its own (sub-tolerance) misfit
    s = idf.reference_start(idf.C30_37)
    p = dict(E=34.0077e9, nu=0.137133, T=962583, C0=1.21577e7, zeta=27.7529)
    for k in p:
        assert s[k] == pytest.approx(p[k], rel=0.02, abs=0.002), k


def test_report_header_lists_every_calibration_seed():
    import types
    from demconcrete.calibrate import calibration_specimens
    a = types.SimpleNamespace(data=None, seed=[1, 3])
    txt = calibration_specimens(a, [{"n": 1776}, {"n": 1749}])
    assert "seeds 1 (1776 DEs) and 3 (1749 DEs)" in txt and "averages" in txt
    a.seed = [1]
    assert calibration_specimens(a, [{"n": 1776}]) == "seed 1 (1776 DEs)"


def test_report_gives_the_brazilian_of_every_seed_and_their_mean():
    import types
    from demconcrete.calibrate import _brazilian_line
    a = types.SimpleNamespace(disc=(0.3, 0.1))
    out = {"brazilian": {"sigma_sp": 6.0e6, "per_seed": {"1": 5.7e6, "3": 6.3e6}, "strip_width": 0.05},
           "achieved": {"sigma_t": 3.0e6}}
    txt = _brazilian_line(a, out)
    assert "strips 50 mm wide" in txt and "5.70 (seed 1), 6.30 (seed 3) MPa" in txt
    assert "mean 6.000 MPa (range 10 % of it); sigma_t / sigma_sp = 0.50" in txt


def test_brazilian_only_needs_the_parameter_file_and_the_report(tmp_path):
    from demconcrete import calibrate
    args = ["--fck", "30", "--workdir", str(tmp_path / "w"), "--report-dir", str(tmp_path),
            "--report-name", "r.md", "--brazilian-only"]
    with pytest.raises(SystemExit, match="needs the parameter file --out, .*nope.in does not exist"):
        calibrate.main(args + ["--out", str(tmp_path / "nope.in")])
    (tmp_path / "p.in").write_text("# a set\n")
    with pytest.raises(SystemExit, match="updates an existing report, .*r.md does not exist"):
        calibrate.main(args + ["--out", str(tmp_path / "p.in")])


def test_a_crack_energy_below_zero_stops_the_identification_with_the_values():
    # the twin's link work more than twice the prism's: the intercept is negative, and the
    # residuals (logarithms) cannot take it; the message names both link works and the way out
    G, _ = idf.crack_energy(120.0, 0.2, 250.0, 0.4)
    assert G < 0
    m = {"Gf": G, "Gf_prism": 120.0, "Gf_long": 250.0, "gf_measure": "crack"}
    with pytest.raises(idf.IdentificationError, match=r"iteration 2: the crack's fracture energy is -10 J/m2 "
                       r"\(link work per section 120 J/m2 on the prism, 250 J/m2 .*use --gf-measure prism"):
        idf.check_measured(m, 2)
    idf.check_measured(dict(m, Gf=1.0), 2)    # > 0 passes


def test_crack_energy_splits_link_work_into_crack_and_volume(tmp_path):
    """G(L) = G_crack + g_v L: two prism lengths give both parts; the data file's z extent is
    the length the calibration uses."""
    G0, gv = idf.crack_energy(138.8, 0.4, 213.2, 0.8)
    assert G0 == pytest.approx(64.4, abs=1e-9) and gv == pytest.approx(186.0, abs=1e-9)
    G0, gv = idf.crack_energy(100.0 + 50.0 * 0.3, 0.3, 100.0 + 50.0 * 1.1, 1.1)
    assert G0 == pytest.approx(100.0, rel=1e-12) and gv == pytest.approx(50.0, rel=1e-12)
    f = tmp_path / "p.data"
    f.write_text("x\n\n 5 atoms\n0 0.2 xlo xhi\n0 0.2 ylo yhi\n-0.1 0.7 zlo zhi\n")
    assert idf._prism_length(str(f)) == pytest.approx(0.8)


def test_softening_keyword_reaches_the_bond_coeff(tmp_path):
    """--softening goes into the links' coefficients as the bond_coeff keyword; linear adds none."""
    from demconcrete import virtual_tests as vt
    from demconcrete.calibrate import softening_keyword
    assert softening_keyword(["linear"]) == ""
    kw = softening_keyword(["bilinear", "0.2", "5"])
    assert kw == "softening bilinear 0.2 5"
    vt.write_params(tmp_path / "p.in", E=33e9, nu=0.2, T=1e6, C0=9e6, phi_i=20, phi_c=30, zeta=10,
                    extra=kw)
    assert '20 30 10 softening bilinear 0.2 5"' in (tmp_path / "p.in").read_text()


def test_rotation_keyword_reaches_the_bond_coeff_and_the_elastic_runs(tmp_path):
    """--rotation joins --softening in the links' fixed keywords; free adds none. The elastic
    fit's micro coefficients carry the same keywords (the moment springs add stiffness)."""
    import argparse
    from demconcrete.calibrate import link_keywords, rotation_keyword
    assert rotation_keyword(["free"]) == ""
    assert rotation_keyword(["mtl", "0.5", "1", "0.5", "1"]) == "rotation mtl 0.5 1 0.5 1"
    a = argparse.Namespace(softening=["bilinear", "0.2", "5"], rotation=["mtl", "0.5", "1", "0.5", "1"])
    assert link_keywords(a) == "softening bilinear 0.2 5 rotation mtl 0.5 1 0.5 1"
    a = argparse.Namespace(softening=["linear"], rotation=["free"])
    assert link_keywords(a) == ""
    vt.write_micro_params(tmp_path / "e.in", 30e9, 0.2, 1e12, 1e12, 0, 30, 0,
                          extra="rotation mtl 0.5 1 0.5 1")
    assert '"micro 3e+10 0.2 1e+12 1e+12 0 30 0 rotation mtl 0.5 1 0.5 1"' in (tmp_path / "e.in").read_text()
    assert vt.read_coeff(tmp_path / "e.in") == "micro 3e+10 0.2 1e+12 1e+12 0 30 0 rotation mtl 0.5 1 0.5 1"
    vt.write_with_coeff(tmp_path / "e.in", tmp_path / "f.in", "micro 3e+10 0.2 1e+06 1e+07 0 30 5")
    assert vt.read_coeff(tmp_path / "f.in") == "micro 3e+10 0.2 1e+06 1e+07 0 30 5"
    assert (tmp_path / "f.in").read_text().count("\n") == (tmp_path / "e.in").read_text().count("\n")
    with pytest.raises(ValueError, match="no concrete_coeff string"):
        vt.read_coeff(__file__)


@pytest.mark.parametrize("args,msg", [
    (["--fck", "-30"], "--fck -30: the characteristic strength is in MPa, between 5 and 150"),
    (["--fck", "30e6"], "--fck 3e+07: the characteristic strength is in MPa"),
    (["--fck", "30", "--rmin", "0.02", "--rmax", "0.01"], "need 0 < rmin <= rmax"),
    (["--targets", "30e9", "0.2", "38e6", "40e6", "100", "2400"], "SIGMA_T 4e+07 must be below SIGMA_C"),
    (["--fck", "30", "--gamma", "0.9"], "--gamma must be >= 1, got 0.9"),
    (["--fck", "30", "--data", "/nonexistent.data"], "--data /nonexistent.data: no such file"),
    (["--fck", "30", "--softening", "bilinear", "0.2"], "--softening bilinear 0.2: expected linear or bilinear PSI RHO"),
    (["--fck", "30", "--data", __file__, "--gf-measure", "crack"], "--data: give --gf-measure prism"),
    (["--fck", "30", "--softening", "cubic"], "--softening cubic: expected linear or bilinear PSI RHO"),
    (["--fck", "30", "--softening", "bilinear", "0.6", "2"], "need RHO > 1 and 0 < PSI <= (RHO - 1)/RHO"),
    (["--fck", "30", "--rotation", "mtl", "0.5", "0.5"], "--rotation mtl 0.5 0.5: expected free, blocked or mtl"),
    (["--fck", "30", "--rotation", "locked"], "--rotation locked: expected free, blocked or mtl"),
    (["--fck", "30", "--rotation", "mtl", "0.5", "-1", "0.5", "1"], "the moment transfer coefficients must be >= 0"),
])
def test_calibrate_checks_arguments_first(tmp_path, capsys, args, msg):
    """Bad arguments stop the command line at once (argparse error, status 2), before any work."""
    import time
    from demconcrete import calibrate
    t0 = time.time()
    with pytest.raises(SystemExit) as e:
        calibrate.main(args + ["--out", str(tmp_path / "p.in"), "--workdir", str(tmp_path / "w")])
    assert e.value.code == 2
    assert msg in capsys.readouterr().err
    assert time.time() - t0 < 1.0
    assert not (tmp_path / "w").exists()


@pytest.fixture(scope="module")
def slab_prism(tmp_path_factory):
    """A fresh packing (seed 2) at the slab sets' DE size and gamma."""
    d = tmp_path_factory.mktemp("slab_prism")
    data = str(d / "prism_2.data")
    prog = os.path.join(BUILD, "dem_specimen") if BUILD else None
    generate(data, "box", (0.2, 0.2, 0.4), rmin=0.0065, rmax=0.013, seed=2, gamma=1.44,
             bulk_density=2400.0, program=prog)
    return d, data


def _compression(d, data, name):
    """Platen strain and stress of a compression run to a tenth of the peak: the press's work
    per specimen volume (the gauge strain runs ahead of it once the prism localizes)."""
    r = vt.run_test("compression", data, os.path.join(EXAMPLES, "common", name), str(d / name),
                    stop=0.1)
    return np.abs(np.array(r["curve"]["strain"])), np.array(r["curve"]["stress"])


def test_moment_transfer_set_crushes_with_most_of_the_code_work(slab_prism):
    """The set identified with the moment transfer law (c30_37_slab_mtl.in) on a fresh packing:
    sigma_c within 5 %, and at least 60 % of the work of EN 1992-1-1's curve to eps_cu1 (79 %
    measured; the post-peak is not a calibration target, the floor says it is no longer
    brittle). The set without the law, on the same packing, falls to a tenth of its peak before
    eps_cu1 and takes less than half of that work (33 %; doc/calibration.rst)."""
    d, data = slab_prism
    fcm = idf.mc2010_targets(30)["sigma_c"]
    e = np.linspace(0.0, EPS_CU1, 3501)
    code = compression_response(e, ec2_compression(e, fcm)[0])
    eps, s = _compression(d, data, "c30_37_slab_mtl.in")
    r = compression_response(eps, s)
    assert r["peak"] == pytest.approx(fcm, rel=0.05)
    assert r["work"] > 0.6 * code["work"]
    eps, s = _compression(d, data, "c30_37_slab.in")
    assert s.max() == pytest.approx(fcm, rel=0.05)
    # stopped at a tenth of its peak before eps_cu1: the work to the end plus a tenth of the
    # peak held from there to eps_cu1 bounds its work to eps_cu1 from above
    k = int(np.argmax(eps))
    assert eps[k] < EPS_CU1
    bound = trapezoid(s[:k + 1], eps[:k + 1]) + 0.1 * s.max() * (EPS_CU1 - eps[k])
    assert bound < 0.5 * code["work"]
    assert r["work"] > 1.5 * bound      # 2.0 measured (78 against 39 kJ/m3)
