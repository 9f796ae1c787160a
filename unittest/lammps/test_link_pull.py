"""doc/model.rst, through LAMMPS: one concrete link opened at constant rate follows
the analytic elastic + linear-softening curve, unloads along the damage secant, breaks at
(1+zeta) T D0 / E_mu and dissipates exactly G_link = 0.5 T^2/E_mu (1+zeta) S D0."""
import math

import pytest
from demtest import commands, new_lammps

E, RS, T, C0 = 30e9, 0.4, 3.5e6, 10e6
R, D0 = 0.005, 0.0105
S = math.pi * R * R
KN = E * S / D0
DEL_EL = T * S / KN


def envelope(delta, zeta):
    if delta <= DEL_EL:
        return KN * delta
    if zeta == 0:
        return 0.0
    return max(0.0, T * S - KN / zeta * (delta - DEL_EL))


# the set-up and the kinematic drive of every pulled pair: DE 1 held, DE 2 moved by its velocity
HEAD = """
units si
atom_style bpm/sphere
boundary f f f
newton on off
comm_modify vel yes
"""
DRIVE = """
group one id 1
group two id 2
compute en all dem/energy
compute links all dem/links
fix integ all nve
fix f1 one setforce 0 0 0
fix f2 two setforce 0 0 0
velocity all set 0 0 0
timestep 1e-7
"""


def make_pair(zeta):
    lmp = new_lammps()
    commands(lmp, HEAD + f"""
region box block -0.05 0.05 -0.05 0.05 -0.05 0.05
create_box 1 box bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 2
create_atoms 1 single 0 0 0
create_atoms 1 single {D0} 0 0
set group all diameter {2*R}
set group all density 3800
special_bonds lj 0 1 1 coul 1 1 1
pair_style dem/contact
pair_coeff * * micro {E} {RS} 30
bond_style dem/concrete
bond_coeff 1 micro {E} {RS} {T} {C0} 20 30 {zeta}
create_links all all gamma 1.3 link 1 1 1
""" + DRIVE + "run 0\n")
    return lmp


def step_with(lmp, vx):
    """One step with DE 2 moving at vx (kinematic drive: the setforce fixes keep it exact)."""
    lmp.command(f"set atom 2 vx {vx}")
    lmp.command("run 1 pre no post no")
    x = lmp.numpy.extract_atom("x")
    delta = (x[1, 0] - x[0, 0]) - D0
    f1 = lmp.extract_fix("f1", 0, 1, 0)   # force on DE 1 before the fix zeroed it
    return delta, f1


@pytest.mark.parametrize("zeta", [4.0, 0.0])
def test_pull_to_rupture(zeta):
    lmp = make_pair(zeta)
    del_r = DEL_EL * (1 + zeta)
    nsteps = 400
    vx = 1.1 * del_r / (nsteps * 1e-7)
    worst, broke_at = 0.0, None
    for _ in range(nsteps):
        delta, f1 = step_with(lmp, vx)
        nbroken = lmp.numpy.extract_compute("links", 0, 1)[3]
        if nbroken >= 1:
            broke_at = delta
            break
        # tension pulls DE 1 towards DE 2 (+x)
        worst = max(worst, abs(f1 - envelope(delta, zeta)) / (T * S))
    assert worst < 1e-9
    assert broke_at is not None, "the link never broke"
    assert del_r < broke_at <= del_r + vx * 1e-7 * 1.0001
    G = 0.5 * T * T / E * (1 + zeta) * S * D0
    # booked from the exact envelope: the sum telescopes to G up to round-off
    assert lmp.numpy.extract_compute("en", 0, 1)[2] == pytest.approx(G, rel=1e-9)
    lmp.close()


def test_unload_reload_secant():
    zeta = 4.0
    lmp = make_pair(zeta)
    dmax = DEL_EL * 2.5                  # well into softening
    v = dmax / (200 * 1e-7)
    for _ in range(200):
        delta, f1 = step_with(lmp, v)
    fmax = envelope(delta, zeta)
    kd = fmax / delta                    # damage secant through the origin
    # unload through zero into compression, then reload to beyond dmax
    for _ in range(300):
        delta, f1 = step_with(lmp, -v)
        expected = kd * delta if delta >= 0 else KN * delta   # crack closure: full K_n
        assert f1 == pytest.approx(expected, rel=1e-9, abs=1e-9 * T * S)
    for _ in range(400):
        delta, f1 = step_with(lmp, v)
        d = lmp.numpy.extract_compute("links", 0, 1)
        if d[3] >= 1:
            break
        ref = envelope(delta, zeta) if delta > dmax else (kd * delta if delta >= 0 else KN * delta)
        assert f1 == pytest.approx(ref, rel=1e-9, abs=1e-9 * T * S)
    lmp.close()


def test_broken_link_energy_of_a_macro_link(tmp_path):
    # demconcrete.fracture.broken_link_energy takes a parameter file's coefficients (macro with
    # the Hentz constants): for a link pulled to rupture it must give the fracture work the
    # package booked, with the radii and D0 read from the data file and the break from the dump
    from demconcrete.fracture import broken_link_energy, link_constants
    r1, r2, d0 = 0.006, 0.004, 0.0108
    data = tmp_path / "pair.data"
    data.write_text("pair\n\n2 atoms\n1 atom types\n1 bond types\n\n-0.05 0.05 xlo xhi\n-0.05 0.05 ylo yhi\n"
                    "-0.05 0.05 zlo zhi\n\n"
                    f"Atoms # bpm/sphere\n\n2 0 1 {2*r2} 3800 {d0} 0 0\n1 0 1 {2*r1} 3800 0 0 0\n")
    coeff = "macro 36e9 0.15 2.5e6 24e6 20 30 5.8 hentz 3.86 3.19 5.28"
    k = link_constants(coeff)
    # rs = (1 - 3.86 0.15) / 1.15, E_mu = 36e9 (3.86 + rs) / (3.19 + 5.28 rs), by hand
    assert k["rs"] == pytest.approx(0.366087, rel=1e-5) and k["E_mu"] == pytest.approx(29.6976e9, rel=1e-5)
    lmp = new_lammps()
    commands(lmp, HEAD + f"""
read_data {data} extra/bond/per/atom 2 extra/special/per/atom 2
special_bonds lj 0 1 1 coul 1 1 1
pair_style dem/contact
pair_coeff * * macro 36e9 0.15 30 hentz 3.86 3.19 5.28
bond_style dem/concrete breaks/local brk 1
bond_coeff 1 {coeff}
create_links all all gamma 1.3 link 1 1 1
""" + DRIVE + f"""
velocity two set 0.5 0 0
dump b all local 1 {tmp_path}/breaks.dump f_brk[1] f_brk[2] f_brk[3] f_brk[4] f_brk[5] f_brk[6] f_brk[7]
run 400
""")
    w = lmp.numpy.extract_compute("en", 0, 1)[2]
    lmp.close()
    n, G = broken_link_energy(str(data), str(tmp_path / "breaks.dump"), coeff)
    S = math.pi * r2 ** 2
    assert n == 1 and w > 0
    assert G == pytest.approx(0.5 * 2.5e6 ** 2 * 6.8 * S * d0 / k["E_mu"], rel=1e-12)
    assert G == pytest.approx(w, rel=1e-9)
