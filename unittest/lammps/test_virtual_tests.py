"""The virtual material test scripts of examples/calibration (issue 5): they run with lmp as
they are, and the quasi-static check of doc/model.rst (halving the loading rate changes
the compressive peak by less than 3 %) holds for the C30/37 set at the calibration rate."""
import os
import shutil

import pytest
from demtest import EXAMPLES, run_lmp, thermo_tables

from demconcrete import interlock as il
from demconcrete import triaxial as tx
from demconcrete import virtual_tests as vt
from demconcrete.specimen import generate

BUILD = os.environ.get("DEMC_BUILD")
PROG = os.path.join(BUILD, "dem_specimen") if BUILD else None
PARAMS = os.path.join(EXAMPLES, "common", "c30_37.in")


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    d = tmp_path_factory.mktemp("vt")
    for f in ("specimen.in", "platens.in", "outputs.in", "confinement.in", "in.compression",
              "in.tension", "in.brazilian", "in.triaxial"):
        shutil.copy(os.path.join(EXAMPLES, "calibration", f), d)
    generate(str(d / "disc_1.data"), "cylinder", (0.3, 0.1), rmin=0.007, rmax=0.014, seed=1,
             gamma=1.35, program=PROG)
    generate(str(d / "prism_1.data"), "box", (0.2, 0.2, 0.4), rmin=0.007, rmax=0.014, seed=1,
             gamma=1.35, program=PROG)
    return d


def test_brazilian_script_runs_with_lmp(workdir):
    log = run_lmp("in.brazilian", str(workdir), variables={"params": PARAMS, "steps": 1200,
                                                           "thermo_every": 200})
    names, t = thermo_tables(log)[-1]
    s = t[:, names.index("v_stress")]
    # elastic loading of the disc: the splitting stress rises monotonically, no link broken yet
    # at 1200 steps (closing 1200 * 1.3 us * 0.05/s = 8e-5 of the diameter; a contact-strip
    # loaded disc gives sigma_sp of order E * closing / (10 D) = 0.27 MPa, measured 0.28)
    assert s[-1] > 0.15e6
    assert all(b > a for a, b in zip(s[1:-1], s[2:]))


@pytest.mark.parametrize("kind", ["compression", "tension"])
def test_scripts_start_with_lmp(workdir, kind):
    log = run_lmp(f"in.{kind}", str(workdir), variables={"params": PARAMS, "steps": 200},
                  log=f"{kind}.log")
    names, t = thermo_tables(log)[-1]
    assert t[-1, names.index("v_stress")] > 0        # loading sense: compression > 0, tension > 0
    assert "mean links per DE" in log


def test_compression_peak_independent_of_rate(workdir):
    p = str(workdir / "prism_1.data")
    r1 = vt.run_test("compression", p, PARAMS, str(workdir / "c_rate1"))
    r2 = vt.run_test("compression", p, PARAMS, str(workdir / "c_rate2"), rate=0.5 * r1["rate"])
    assert r2["peak"] == pytest.approx(r1["peak"], rel=0.03)
    assert r2["E"] == pytest.approx(r1["E"], rel=0.03)


def test_brazilian_is_quasi_static_and_slow_tests_run_to_failure(workdir):
    """Halving the Brazilian test's rate changes sigma_sp by less than 5 % (the slab set gave
    5.12, 5.28 and 5.04 MPa at 0.05, 0.025 and 0.0125/s); the slower test needs about twice the
    steps, which the default limit (a loading strain, not a step count) grants, so it ends by
    its stop criterion, not at the limit as an unfinished test."""
    d = str(workdir / "disc_1.data")
    r1 = vt.run_test("brazilian", d, PARAMS, str(workdir / "b_rate1"))
    r2 = vt.run_test("brazilian", d, PARAMS, str(workdir / "b_rate2"), rate=0.5 * r1["rate"])
    assert r1["complete"] and r2["complete"]
    assert r2["steps"] > 1.5 * r1["steps"]
    assert r2["peak"] == pytest.approx(r1["peak"], rel=0.05)
    # a test cut at a step limit before its failure says so
    with pytest.warns(UserWarning, match="stopped at its limit of 1000 steps"):
        r3 = vt.run_test("brazilian", d, PARAMS, str(workdir / "b_cut"), max_steps=1000)
    assert not r3["complete"]


def test_the_default_limit_holds_at_half_the_de_size(workdir):
    """The default limit is a loading strain: on the same disc scaled by one half (half the DE
    radii, the same packing rule and DE count), whose time step is half as long, the Brazilian
    test still ends by its stop criterion, in about twice the steps, and the lattice, the same
    in DE units, splits at the same stress (5 %: the packings differ by the generator's
    rounding only). A step limit made for the calibration's DE size cut such tests short and
    the identification used their peaks and link work."""
    half = str(workdir / "disc_half.data")
    generate(half, "cylinder", (0.15, 0.05), rmin=0.0035, rmax=0.007, seed=1, gamma=1.35, program=PROG)
    r1 = vt.run_test("brazilian", str(workdir / "disc_1.data"), PARAMS, str(workdir / "b_full"))
    r2 = vt.run_test("brazilian", half, PARAMS, str(workdir / "b_half"))
    assert r1["complete"] and r2["complete"]
    assert 1.6 * r1["steps"] < r2["steps"] < 2.5 * r1["steps"]
    assert r2["peak"] == pytest.approx(r1["peak"], rel=0.05)


def test_loading_strips_make_the_splitting_stress_repeatable(workdir):
    """The disc is loaded through two rigid strips D/6 wide (ASTM C496's ratio): the platen DEs
    lie within half that width of the vertical diameter, and three packings split within 15 %
    of their mean (measured for C30/37: 6.07-6.28 MPa, 3 %). Without a strip width the platens
    are the few extreme DEs, as few as one, and the same three packings gave 3.03, 4.96 and
    5.64 MPa (56 %): a point load of random width, which fails locally under it."""
    peaks = []
    for seed in (1, 2, 3):
        d = workdir / f"disc_{seed}.data"
        if not d.exists():
            generate(str(d), "cylinder", (0.3, 0.1), rmin=0.007, rmax=0.014, seed=seed,
                     gamma=1.35, program=PROG)
        r = vt.run_test("brazilian", str(d), PARAMS, str(workdir / f"b_strip{seed}"))
        assert r["complete"]
        assert r["pwidth"] == pytest.approx(0.3 / 6, rel=0.05)
        peaks.append(r["peak"])
    mean = sum(peaks) / 3
    assert (max(peaks) - min(peaks)) / mean < 0.15
    log = run_lmp("in.brazilian", str(workdir), variables={"params": PARAMS, "steps": 0},
                  log="b_groups.log")
    n_top = int(log.split(" atoms in group top")[0].split()[-1])
    assert 5 <= n_top <= 30          # a strip 2.5 DE diameters wide, one DE deep, 5 DEs thick
    with pytest.raises(RuntimeError, match=r"pwidth must be >= 0 \(m\), got -0.01"):
        run_lmp("in.brazilian", str(workdir), variables={"params": PARAMS, "pwidth": -0.01},
                log="b_bad.log")
    with pytest.raises(RuntimeError, match=r"pwidth \(a loading strip along x\) is for axis y only"):
        run_lmp("in.compression", str(workdir), variables={"params": PARAMS, "pwidth": 0.05,
                                                           "steps": 0}, log="c_bad.log")


def test_lateral_pressure_gives_the_elastic_lateral_strain(workdir):
    """in.triaxial with the platens at rest: 2 MPa on the side faces compress the gauge region
    laterally as an elastic prism with the platens' axial restraint would, eps_lat =
    -p (1 - 2 nu)(1 + nu) / E with E, nu of the compression test (about -4.1e-5 for the slab
    set; the set's prism gives 15 % more: the clamped ends and a cross-section of ten DEs
    depart from the uniform state, hence 25 %). A pressure not applied, or applied twice,
    fails."""
    p = str(workdir / "prism_1.data")
    c = vt.run_test("compression", p, PARAMS, str(workdir / "tx_el_c"))
    with pytest.warns(UserWarning, match="stopped at its limit of 2500 steps"):
        r = vt.run_test("triaxial", p, PARAMS, str(workdir / "tx_el"), rate=1e-12, confine=2e6,
                        max_steps=2500)
    lat = r["curve"]["eps_lateral"][-1]
    print("lateral strain", lat, "elastic", -2e6 * (1 - 2 * c["nu"]) * (1 + c["nu"]) / c["E"])
    assert lat == pytest.approx(-2e6 * (1 - 2 * c["nu"]) * (1 + c["nu"]) / c["E"], rel=0.25)


def test_confined_strength_at_low_pressure_follows_the_codes(workdir):
    """At sigma_3 = 0.05 f_c the peak axial stress lies within 10 % of both EN 1992-1-1 3.1.9
    (1.25 f_c) and Richart's f_c + 4.1 sigma_3 (1.21 f_c): the confinement gain of the lattice
    at the low pressures of a slab under a missile (doc/validation.md gives the series)."""
    p = str(workdir / "prism_1.data")
    c = vt.run_test("compression", p, PARAMS, str(workdir / "tx_c"))
    r = vt.run_test("triaxial", p, PARAMS, str(workdir / "tx_5"), confine=0.05 * c["peak"])
    assert r["complete"]
    rows = tx.compare([c, r])
    print(tx.table(rows))
    assert rows[1]["ratio_ec2"] == pytest.approx(1.0, abs=0.10)
    assert rows[1]["ratio_richart"] == pytest.approx(1.0, abs=0.10)


def test_triaxial_input_refuses_a_pressure_that_is_not_one(workdir):
    with pytest.raises(RuntimeError, match=r"confine must be a pressure > 0 \(Pa\), got 0"):
        run_lmp("in.triaxial", str(workdir), variables={"params": PARAMS, "confine": 0}, log="tx_bad.log")
    with pytest.raises(ValueError, match="applies to kinds triaxial and tension, not compression"):
        vt.run_test("compression", str(workdir / "prism_1.data"), PARAMS, str(workdir / "x"), confine=1e6)
    with pytest.raises(ValueError, match="confine must be a pressure > 0"):
        vt.run_test("triaxial", str(workdir / "prism_1.data"), PARAMS, str(workdir / "x"), confine=-1e6)


def test_crack_transmits_shear_as_walraven_reinhardt_once_its_faces_touch(workdir):
    """in.interlock with unbreakable halves (the crack alone): at a width of 0.5 mm almost
    nothing passes until the slip brings the faces together (below 0.3 MPa at 0.1 mm), and at
    0.4 mm of slip the shear stress lies within a factor of two of Walraven and Reinhardt's
    relation for f_cc 45 MPa (2.9 MPa; measured 4.3 MPa on this prism, 3.0 on the slab set's:
    the lattice's crack faces are spheres, which interlock more stiffly once they touch and
    never crush, so the ratio grows with the slip); a crack of 0.2 mm transmits more at the
    same slip."""
    p = str(workdir / "prism_1.data")
    hold = il.holder_params(PARAMS, str(workdir / "holders.in"))
    rows = {}
    for w in (2e-4, 5e-4):
        ts = il.run(p, hold, w, str(workdir / f"il_{w:g}"), slip=1.2e-3)
        rows[w] = il.compare(ts, w, 45e6, [1e-4, 4e-4])
        print(il.table(rows[w], w))
    assert rows[5e-4][0]["tau"] < 0.3e6
    r = rows[5e-4][1]
    assert 0.5 < r["tau"] / r["tau_wr"] < 2.0
    assert rows[2e-4][1]["tau"] > r["tau"]


@pytest.mark.parametrize("p", [1e6, -1e6])
def test_tension_under_a_lateral_pressure_starts_from_its_axial_preload(workdir, p):
    """in.tension with 1 MPa on the two faces normal to x and the platens at rest: the clamped
    platens hold the prism's length, so the pressure leaves an axial compression of order
    nu p (an elastic prism: 0.2 MPa; measured 0.11 MPa), and a lateral tension of 1 MPa
    (confine -1e6) an axial tension of the same size; the biaxial runs of doc/validation.md
    pull the prism apart from there."""
    path = str(workdir / "prism_1.data")
    with pytest.warns(UserWarning, match="stopped at its limit of 2000 steps"):
        r = vt.run_test("tension", path, PARAMS, str(workdir / f"t_lat{p:g}"), rate=1e-12, confine=p,
                        confine_faces="x", max_steps=2000)
    s = r["curve"]["stress"][-1]
    print("axial stress under", p, "Pa on the x faces", s)
    assert 0.05 * p < -s < 0.5 * p if p > 0 else 0.05 * -p < s < 0.5 * -p
