"""The design-code capacity formulas of demconcrete.capacity: each checked against an independent
computation of what it stands for (work balance by quadrature, section equilibrium, the
intersection of the two CSCT curves), and the trends the codes have."""
import math

import numpy as np
import pytest

from demconcrete import capacity as cap


def _trap(y, x):
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def test_moment_capacity_is_the_stress_block_equilibrium():
    # the stress block carries the steel force, and the moment is that force times the lever
    # arm between the bar and the block's centroid (integrated numerically)
    as_, d, fy, fc = 4.524e-4, 0.076, 500e6, 38e6
    T = as_ * fy
    depth = T / fc
    z = np.linspace(0.0, depth, 20001)
    C = _trap(np.full_like(z, fc), z)
    centroid = _trap(fc * z, z) / C
    assert C == pytest.approx(T, rel=1e-9)
    assert cap.moment_capacity(as_, d, fy, fc) == pytest.approx(T * (d - centroid), rel=1e-9)
    with pytest.raises(ValueError, match="over-reinforced"):
        cap.moment_capacity(0.02, 0.05, fy, fc)


def test_yield_line_patch_load_balances_the_work_of_the_pyramid():
    # the diagonal mechanism of a square slab: deflection w = delta (1 - 2 max(|x|,|y|) / L);
    # the external work of a uniform patch load P over c x c is P times the mean w over it
    s = cap.Slab()
    c = 0.1
    n = 801
    x = (np.arange(n) + 0.5) / n * c - 0.5 * c
    X, Y = np.meshgrid(x, x)
    mean_w = np.mean(1.0 - 2.0 * np.maximum(abs(X), abs(Y)) / s.span)
    mx, my = cap.sagging_moments(s)
    internal = 4.0 * (mx + my)             # per unit delta: four segments, rotation 2 delta / L
    assert cap.yield_line_patch(s, c) == pytest.approx(internal / mean_w, rel=1e-5)
    # a point load: 4 (mx + my), the textbook 8 m of an isotropic slab
    assert cap.yield_line_patch(s, 0.0) == pytest.approx(4.0 * (mx + my), rel=1e-12)


def test_oneway_flexure_is_the_beam_formula():
    s = cap.Slab()
    m = cap.sagging_moments(s)[0]
    assert cap.yield_line_oneway(s, 1.0) * s.span / 4.0 == pytest.approx(m, rel=1e-12)
    # without a top mesh: the single-layer moment a_s f_y (d - a / 2)
    bare = cap.Slab(top_asx=0.0, top_asy=0.0)
    m1 = cap.moment_capacity(bare.asx, bare.dx, bare.fy, bare.fc)
    assert cap.yield_line_oneway(bare, 1.0) * bare.span / 4.0 == pytest.approx(m1, rel=1e-9)
    # a strip of width c: the work of the load over the hinge's deflection, by quadrature
    c = 0.1
    x = (np.arange(2001) + 0.5) / 2001 * c - 0.5 * c
    mean_w = np.mean(1.0 - 2.0 * abs(x) / s.span)
    assert cap.yield_line_oneway(s, 1.0, c) == pytest.approx(4.0 * m / s.span / mean_w, rel=1e-6)


def _section_check(layers, fy, fc, Es=200e9, eps_cu=3.5e-3):
    """Independent of section_moment's bisection: at its neutral axis x the strains are linear
    (eps_cu at the top face), the forces balance, and the moment taken about the top face equals
    the one about the block's centroid."""
    m, x = cap.section_moment(layers, fy, fc, Es, eps_cu)
    sig = [float(np.clip(Es * eps_cu * (d - x) / x, -fy, fy)) for _, d in layers]
    steel = sum(a * sg for (a, _), sg in zip(layers, sig))
    assert steel == pytest.approx(0.8 * x * fc, rel=1e-9)
    about_top = sum(a * sg * d for (a, d), sg in zip(layers, sig)) - 0.8 * x * fc * 0.4 * x
    assert m == pytest.approx(about_top, rel=1e-9)
    return m, x, sig


def test_section_moment_single_layer_is_the_stress_block_formula():
    as_, d, fy, fc = 4.524e-4, 0.076, 500e6, 38e6
    m, x, sig = _section_check([(as_, d)], fy, fc)
    assert sig[0] == fy                                   # under-reinforced: the bar yields
    assert m == pytest.approx(cap.moment_capacity(as_, d, fy, fc), rel=1e-9)


def test_top_mesh_of_a_thin_slab_works_in_tension():
    # the y direction of the main slab: bars 60 mm and 40 mm below the compressed face; the
    # neutral axis (about 15 mm) lies above both, so both yield: m = f_y a_s (d1 + d2 - 0.8 x)
    s = cap.Slab()
    m, x, sig = _section_check([(s.asy, s.dy), (s.top_asy, s.top_dy)], s.fy, s.fc)
    assert x < s.top_dy and sig == [s.fy, s.fy]
    assert x == pytest.approx(2 * s.asy * s.fy / (0.8 * s.fc), rel=1e-9)
    assert m == pytest.approx(s.asy * s.fy * (s.dy + s.top_dy - 0.8 * x), rel=1e-9)
    # the x direction: top bars at 24 mm, so close to the neutral axis that they stay elastic,
    # still in tension, and add a fifth to the bottom bars' moment
    m, x, sig = _section_check([(s.asx, s.dx), (s.top_asx, s.top_dx)], s.fy, s.fc)
    assert sig[0] == s.fy and 0.0 < sig[1] < s.fy
    assert 1.1 < m / cap.moment_capacity(s.asx, s.dx, s.fy, s.fc) < 1.3
    # a layer within the compression zone is compressed and still balances
    m, x, sig = _section_check([(s.asy, s.dy), (s.top_asy, 0.005)], s.fy, s.fc)
    assert sig[1] < 0.0
    # over-reinforced: the concrete crushes before the bar yields
    m, x, sig = _section_check([(0.02, 0.05)], s.fy, s.fc)
    assert 0.0 < sig[0] < s.fy


def test_csct_point_is_on_both_curves():
    s = cap.Slab()
    c = 0.1
    v, psi = cap.punching_csct(s, c)
    d = s.d
    b0 = 4 * c + math.pi * d
    resist = 0.75 * b0 * d * math.sqrt(s.fc / 1e6) * 1e6 / (1 + 15 * psi * d / (0.016 + s.dg))
    # V_flex of the load-rotation relation: the bottom (tension) mesh, as MC2010 defines m_R
    mx = cap.moment_capacity(s.asx, s.dx, s.fy, s.fc)
    my = cap.moment_capacity(s.asy, s.dy, s.fy, s.fc)
    vflex = 4.0 * (mx + my) / (1.0 - 2.0 * c / (3.0 * s.span))
    assert cap.flexure_bottom_mesh(s, c) == pytest.approx(vflex, rel=1e-12)
    rot = 1.5 * (0.5 * s.span) / d * s.fy / s.Es * (v / vflex) ** 1.5
    assert v == pytest.approx(resist, rel=1e-9)
    assert cap.csct_criterion(s, c, psi) == pytest.approx(resist, rel=1e-12)
    # at no rotation the criterion is 3/4 b0 d sqrt(f_c)
    assert cap.csct_criterion(s, c, 0.0) == pytest.approx(0.75 * b0 * d * math.sqrt(38) * 1e6, rel=1e-12)
    assert psi == pytest.approx(rot, rel=1e-9)
    # more steel: a stiffer load-rotation curve and a stronger slab; a larger aggregate too
    stronger = cap.Slab(asx=2 * s.asx, asy=2 * s.asy)
    assert cap.punching_csct(stronger, c)[0] > v
    assert cap.punching_csct(cap.Slab(dg=0.032), c)[0] > v


def test_ec2_punching_size_factor_and_minimum():
    s = cap.Slab()
    d = s.d
    u1 = 0.4 + 4 * math.pi * d
    # k is capped at 2 for d < 200 mm, and (100 rho f_c)^(1/3) with rho = sqrt(rho_x rho_y)
    v = 0.18 * 2.0 * (100 * s.rho * 38) ** (1 / 3)
    assert cap.punching_ec2(s, 0.1) == pytest.approx(v * 1e6 * u1 * d, rel=1e-12)
    # a very lightly reinforced slab falls back to v_min = 0.035 k^1.5 sqrt(f_c)
    light = cap.Slab(asx=1e-6, asy=1e-6)
    vmin = 0.035 * 2.0 ** 1.5 * math.sqrt(38)
    assert cap.punching_ec2(light, 0.1) == pytest.approx(vmin * 1e6 * u1 * d, rel=1e-12)


def test_the_main_slab_is_punching_governed_under_a_plate_and_flexure_governed_oneway():
    assert cap.predict("centre").governing == "punching"
    assert cap.predict("line").governing == "flexure"
    with pytest.raises(ValueError, match="load must be"):
        cap.predict("corner")


def test_dem_curve_reads_peak_and_checks(tmp_path):
    # a made-up load.csv in the columns in.slab_static writes: a triangle peaking at 2 mm
    u = np.linspace(0, 0.004, 41)
    P = np.where(u <= 0.002, 50e3 * u / 0.002, 50e3 * (0.004 - u) / 0.002 + 1e3)
    cols = "time,dt,disp,deflection,load,reaction,intact,softening,broken_tension,broken_shear,w_fracture,w_damping,ke,e_links"
    rows = np.column_stack([u / 0.2, np.full_like(u, 6e-7), u, 0.9 * u, P, 0.98 * P, 0 * u + 100, 0 * u,
                            0 * u, 0 * u, 0 * u, 0 * u, 0 * u + 0.5, 0 * u])
    (tmp_path / "load.csv").write_text(cols + "\n" + "\n".join(",".join("%.17g" % x for x in r) for r in rows) + "\n")
    d = cap.dem_curve(str(tmp_path))
    assert d["peak_load"] == pytest.approx(50e3)
    assert d["capacity"] == pytest.approx(0.98 * 50e3)
    assert d["disp_at_peak"] == pytest.approx(0.002)
    assert d["unbalance_at_peak"] == pytest.approx(0.02, rel=1e-6)
    assert d["ke_over_work_at_peak"] == pytest.approx(0.5 / (0.5 * 50e3 * 0.002), rel=1e-6)
