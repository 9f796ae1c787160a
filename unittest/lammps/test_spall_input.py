"""The virtual spall test (examples/calibration/in.spall) on a 0.6 m bar of the slab's DEs.
Elastic (links a thousand times stronger): the pulse runs at the bar velocity sqrt(E / rho), the
free end moves at up to twice the particle velocity, and the bar takes exactly the pulse's
impulse. With the slab's concrete: a pulse of 20 MPa spalls the bar within half its length of
the free end, at a strength between the static one and the pulse's amplitude."""
import os
import re

import numpy as np
import pytest

from demconcrete import spall
from demconcrete import virtual_tests as vt
from demconcrete.io import read_snapshot
from demconcrete.specimen import generate
from demtest import BUILD, EXAMPLES, run_lmp

CALIB = os.path.join(EXAMPLES, "calibration")
SET = os.path.join(EXAMPLES, "common", "c30_37_slab.in")


@pytest.fixture(scope="module")
def bar(tmp_path_factory):
    d = tmp_path_factory.mktemp("bar")
    generate(str(d / "bar.data"), "box", (0.2, 0.2, 0.6), rmin=0.0065, rmax=0.013, seed=1, gamma=1.44,
             program=os.path.join(BUILD, "dem_specimen"))
    return str(d / "bar.data")


def _achieved(name):
    head = open(SET).read()
    return float(re.search(rf"achieved:.*?{name} ([0-9.]+)", head).group(1))


def _run(tmp_path, bar, params, **var):
    v = {"data": bar, "params": params, "out": str(tmp_path / "s"), "time": 3.2e-4}
    v.update(var)
    run_lmp(os.path.join(CALIB, "in.spall"), CALIB, 1, v, log=str(tmp_path / "log"), timeout=600)
    return spall.analyse(str(tmp_path / "s"), str(tmp_path / "log"))


def test_elastic_pulse_speed_doubling_and_impulse(tmp_path, bar):
    coeff = vt.read_coeff(SET).split()
    coeff[3], coeff[4] = str(1e3 * float(coeff[3])), str(1e3 * float(coeff[4]))   # T, C0
    p = tmp_path / "elastic.in"
    vt.write_with_coeff(SET, p, " ".join(coeff))
    pmax, tau = 2e6, 1e-4
    r = _run(tmp_path, bar, str(p), pmax=pmax, tau=tau, rate="no")
    E = _achieved("E") * 1e9
    # the rising edge's speed: the bar velocity less the Rayleigh-Love dispersion of a pulse
    # 0.38 m long in a 0.2 m section (about 2 %) and the lattice's own (a DE is 20 mm)
    assert r["c0"] == pytest.approx(np.sqrt(E / r["rho"]), rel=0.05)
    # the free end doubles the particle velocity p / (rho c0); dispersion only lowers the peak
    u = pmax / (r["rho"] * r["c0"])
    assert 0.85 * 2 * u < r["v_max"] < 1.02 * 2 * u
    assert r["softening_end"] == 0 and not r["spalled"]
    # the bar's momentum is the pulse's impulse, 2 pmax A tau / pi (the only external force;
    # the step's sampling of the half-sine errs by about (dt / tau)^2)
    geo = spall.read_geometry(str(tmp_path / "log"))
    _, snap = read_snapshot(str(tmp_path / "s.final.dump"))
    pz = np.sum(snap["mass"] * snap["vz"])
    assert pz == pytest.approx(2 * pmax * geo["lx"] * geo["ly"] * tau / np.pi, rel=2e-3)


def test_concrete_bar_spalls_near_the_free_end(tmp_path, bar):
    pmax, tau = 20e6, 5e-5
    r = _run(tmp_path, bar, SET, pmax=pmax, tau=tau)
    assert r["spalled"]
    # the reflected tension reaches a strength below the pulse's amplitude within half the
    # pulse's length of the free end (one slice of resolution)
    assert r["spall_plane_from_free_end"] < 0.5 * r["c0"] * tau + spall.SLICE
    assert _achieved("sigma_t") * 1e6 < r["sigma_sp"] < pmax


@pytest.mark.parametrize("var,value", [("pmax", 0), ("tau", -1e-5)])
def test_bad_pulse_is_refused(tmp_path, bar, var, value):
    with pytest.raises(RuntimeError, match=f"in.spall: pmax, tau and time must be > 0 .*-var {var} {value}"):
        _run(tmp_path, bar, SET, **{var: value})
