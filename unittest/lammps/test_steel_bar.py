"""Issue 4 bar tests through LAMMPS: a bar of 20 steel links (21 steel DEs) in tension follows
the bilinear law on the bar section (E_s and f_y within 1 %, hardening slope within 2 %),
unloads with slope E_s leaving the right plastic strain, and ruptures at eps_u; a cantilever
of 20 links deflects F L^3 / (3 E I) within 2 % and forms a plastic hinge at M_p within 5 %."""
import math

import numpy as np
import pytest
from demtest import commands, new_lammps

ES, NU, FY, EH, EPSU, PHI = 200e9, 0.3, 500e6, 1.5e9, 0.05, 0.012
R, LS, N = 0.006, 0.012, 21          # DE radius, spacing (touching DEs), DEs in the bar
A = math.pi * PHI**2 / 4
I = math.pi * PHI**4 / 64


def make_bar(extra=""):
    lmp = new_lammps()
    commands(lmp, f"""
units si
atom_style bpm/sphere
boundary m m m
newton on off
comm_modify vel yes
region box block -0.05 {N*LS+0.05} -0.05 0.05 -0.05 0.05
create_box 2 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 4
""")
    for i in range(N):
        lmp.command(f"create_atoms 2 single {i*LS} 0 0")
    commands(lmp, f"""
set group all mol 1
set group all diameter {2*R}
set group all density 7850
special_bonds lj 0 1 1 coul 1 1 1
pair_style dem/contact
pair_coeff * * micro 200e9 0.4 30
bond_style dem/steel
bond_coeff 1 {ES} {NU} {FY} {EH} {EPSU} {PHI}
create_links all all gamma 1.01 chain 2 2 1
compute links all dem/links
compute en all dem/energy
{extra}
""")
    return lmp


def affine_step(lmp, rate, dt):
    """one step of a uniform axial strain rate (all DEs driven: every link sees the same strain)"""
    lmp.command(f"velocity all set v_vaff 0 0")
    lmp.command("run 1 pre no post no")
    x = lmp.numpy.extract_atom("x")
    strain = (x[N - 1, 0] - x[0, 0]) / ((N - 1) * LS) - 1
    force = -lmp.extract_fix("fend", 0, 1, 0)     # the link pulls the end DE back: tension > 0
    return strain, force / A


def test_bar_tension_bilinear_unload_rupture():
    lmp = make_bar("""
group end id 21
fix integ all nve
fix fend end setforce 0 0 0
fix hold all setforce 0 0 0
timestep 1e-6
run 0
""")
    x0 = 0.0
    def drive(rate, target, stop_on_break=False):
        lmp.command(f"variable vaff atom {rate}*(x-{x0})/(1+0*x)")
        pts = []
        while True:
            e, s = affine_step(lmp, rate, 1e-6)
            pts.append((e, s))
            if stop_on_break and lmp.numpy.extract_compute("links", 0, 1)[3] >= 1:
                return pts, True
            if (rate > 0 and e >= target) or (rate < 0 and e <= target):
                return pts, False
    # strain rate per step: 2e-4 strain per step (rate * dt / 1 m-ish); v = rate * x
    up, _ = drive(200.0, 0.02)
    e, s = np.array(up).T
    el = e < 0.9 * FY / ES
    E_meas = np.polyfit(e[el], s[el], 1)[0]
    assert abs(E_meas / ES - 1) < 0.01
    pl = e > 1.5 * FY / ES
    slope, icept = np.polyfit(e[pl], s[pl], 1)
    assert abs(slope / EH - 1) < 0.02
    ey = icept / (ES - slope)                       # where the hardening line meets sigma = E eps
    assert abs(ES * ey / FY - 1) < 0.01
    # unload to zero stress: slope Es, residual strain = eps - sigma/Es at the turning point
    e_top, s_top = up[-1]
    down, _ = drive(-200.0, e_top - 1.5 * s_top / ES)
    d = np.array(down).T
    unl = d[1] > 0.1 * s_top
    assert abs(np.polyfit(d[0][unl], d[1][unl], 1)[0] / ES - 1) < 0.01
    e_zero = np.interp(0.0, d[1][::-1], d[0][::-1])
    assert abs(e_zero - (e_top - s_top / ES)) < 1e-3 * e_top
    # reload to rupture: the link breaks at eps_u
    rup, broke = drive(200.0, 0.1, stop_on_break=True)
    assert broke
    assert abs(rup[-1][0] / EPSU - 1) < 0.01
    lmp.close()


def cantilever(load, steps):
    lmp = make_bar(f"""
group clamp id 1
group tip id {N}
group free subtract all clamp
fix integ free nve/sphere
fix clampf clamp freeze
fix load tip addforce 0 {-load} 0
fix damp free dem/damping 0.7
fix dt all dem/timestep
compute bl all bond/local b7
compute mmax all reduce max c_bl inputs local
variable ytip equal y[{N}]
thermo_style custom step v_ytip c_mmax
""")
    lmp.command(f"run {steps}")
    y = lmp.extract_variable("ytip")
    m = lmp.numpy.extract_compute("mmax", 0, 0)
    lmp.close()
    return y, m


def test_cantilever_elastic_deflection():
    L = (N - 1) * LS
    load = 5.0                                       # N: tip moment 1.2 N m << M_p = 144 N m
    y, _ = cantilever(load, 40000)
    expected = load * L**3 / (3 * ES * I)
    assert abs(-y / expected - 1) < 0.02, f"{-y} vs {expected}"


def test_cantilever_plastic_hinge():
    L = (N - 1) * LS
    mp = FY * PHI**3 / 6
    # a tip load 20 % above the collapse load M_p / L: the clamp link's moment reaches M_p
    y, m = cantilever(1.2 * mp / L, 20000)
    assert abs(m / mp - 1) < 0.05
    # past collapse the hinge rotates freely: the tip goes well beyond the elastic deflection
    assert -y > 1.5 * (1.2 * mp / L) * L**3 / (3 * ES * I)
