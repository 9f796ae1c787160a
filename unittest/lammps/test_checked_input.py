"""Input that used to run silently wrong now stops at once with a message that names the problem
and the fix: non-SI units, bad data files (negative diameter, repeated IDs, coincident DEs),
runaway DEs, a fixed step above the stability limit, the interface strength in MPa, an interface
whose steel type is the concrete's, and bars of molecule 0 (linked as documented)."""
import resource
import subprocess
import time

import pytest
from demtest import EXAMPLES, LMP, commands, new_lammps

BASE = f"""
variable nx index 5
variable ny index 5
variable nz index 5
variable a index 0.01
variable seed index 5
include {EXAMPLES}/common/block.in
"""
PAIR = "pair_style dem/contact\npair_coeff * * macro 30e9 0.2 30"
BOND = "bond_style dem/concrete\nbond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4"
LINKS = "create_links all all gamma 1.3 link * * 1"


def error_of(script):
    """The ERROR line of lmp run on the script (the whole message: the Python module keeps only
    its first 100 characters), or None when it runs through."""
    p = subprocess.run([LMP, "-nocite", "-log", "none"], input=script, capture_output=True, text=True,
                       timeout=120)
    out = p.stdout + p.stderr
    errors = [l for l in out.splitlines() if l.startswith("ERROR")]
    if p.returncode == 0 and not errors:
        return None
    assert errors, out[-2000:]
    assert "Segmentation" not in out
    return errors[0]


def box(units):
    return f"""units {units}
atom_style bpm/sphere
boundary f f f
newton on off
comm_modify vel yes
region b block -0.05 0.05 -0.05 0.05 -0.05 0.05
create_box 1 b bond/types 1 extra/bond/per/atom 4 extra/special/per/atom 8
create_atoms 1 single 0 0 0
create_atoms 1 single 0.01 0 0
set group all diameter 0.01
set group all density 2400
special_bonds lj 0 1 1 coul 1 1 1
"""


@pytest.mark.parametrize("units,script,who", [
    ("metal", PAIR, "Pair dem/contact"),
    ("lj", "bond_style dem/concrete", "Bond dem/concrete"),
])
def test_units_must_be_si(units, script, who):
    err = error_of(box(units) + script)
    assert err is not None and f"{who} requires units si" in err and f"got units {units}" in err, err


def data_file(path, rows):
    """A bpm/sphere data file: rows of (id, mol, type, diameter, density, x, y, z)."""
    with open(path, "w") as f:
        f.write(f"test\n\n{len(rows)} atoms\n1 atom types\n1 bond types\n\n"
                "-0.05 0.05 xlo xhi\n-0.05 0.05 ylo yhi\n-0.05 0.05 zlo zhi\n\nAtoms # bpm/sphere\n\n")
        for r in rows:
            f.write(" ".join(str(v) for v in r) + "\n")
    return path


def read_script(path):
    return f"""units si
atom_style bpm/sphere
boundary f f f
newton on off
comm_modify vel yes
read_data {path} extra/bond/per/atom 4 extra/special/per/atom 8
special_bonds lj 0 1 1 coul 1 1 1
{PAIR}
{BOND}
{LINKS}
"""


@pytest.mark.parametrize("rows,msg", [
    ([(1, 0, 1, 0.01, 2400, 0, 0, 0), (2, 0, 1, -0.01, 2400, 0.01, 0, 0)],
     "DE 2 has radius -0.005 m; every DE needs a radius > 0"),
    # ID 2 twice, ID 3 missing: LAMMPS's own check (largest ID below the atom count) passes
    ([(1, 0, 1, 0.01, 2400, 0, 0, 0), (2, 0, 1, 0.01, 2400, 0.01, 0, 0), (2, 0, 1, 0.01, 2400, 0.02, 0, 0),
      (4, 0, 1, 0.01, 2400, 0.03, 0, 0)],
     "atom IDs are not unique (the 4 DEs do not carry the IDs 1..4 once each)"),
    ([(1, 0, 1, 0.01, 2400, 0, 0, 0), (2, 0, 1, 0.01, 2400, 0.0, 0, 0)],
     "DEs 1 and 2 coincide"),
])
def test_bad_data_file(tmp_path, rows, msg):
    err = error_of(read_script(data_file(str(tmp_path / "bad.data"), rows)))
    assert err is not None and msg in err, err


def test_fixed_step_above_the_stability_limit():
    """timestep 1e-5 s without fix dem/timestep (T_c of this block ~ 1e-7 s) stops at the setup."""
    err = error_of(BASE + PAIR + "\n" + BOND + "\n" + LINKS + "\nfix nve all nve/sphere\ntimestep 1e-5\nrun 10")
    assert err is not None and "is more than twice the critical time" in err and "use fix dem/timestep" in err, err


@pytest.mark.parametrize("speed", [1e4, 1e5])
def test_runaway_de_stops_the_run(speed):
    """A DE (217, 3 cm below the 216-DE block) thrown at the block at 1e4 or 1e5 m/s (it would gain
    energy, or pass through the block without a contact) stops the run at once, named with its
    position and velocity; the run stops within seconds and the memory stays small."""
    t0 = time.time()
    err = error_of(BASE + PAIR + "\n" + BOND + "\n" + LINKS + f"""
change_box all z final -0.04 0.06 boundary s s m units box
create_atoms 1 single 0.02 0.02 -0.03 units box
group bullet id 217
set group bullet diameter 0.008
set group bullet density 7700
velocity bullet set 0 0 {speed} units box
fix nve all nve/sphere
fix dt all dem/timestep
run 100000
""")
    assert time.time() - t0 < 10
    assert resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss < 500 * 1024    # kB, lmp's peak
    assert err is not None and "runaway DE 217 at step 0" in err and "exceeds maxmove 0.2" in err, err
    assert f"velocity (0, 0, {speed:g}) m/s" in err, err


def test_kinetic_energy_bound():
    err = error_of(BASE + PAIR + "\n" + BOND + "\n" + LINKS + """
velocity all set 0 0 1 units box
fix nve all nve/sphere
fix dt all dem/timestep kemax 1e-3
run 10
""")
    assert err is not None and "exceeds kemax 0.001 J" in err, err


def test_guard_keywords():
    err = error_of(BASE + "fix dt all dem/timestep maxmove 2")
    assert err is not None and "maxmove must be in (0, 1]" in err, err
    err = error_of(BASE + "fix dt all dem/timestep colour red")
    assert err is not None and "unknown keyword colour; expected safety, growth" in err, err


REBAR = """
units si
atom_style bpm/sphere
boundary f f f
newton on off
comm_modify vel yes
region box block -0.05 0.05 -0.05 0.05 -0.05 0.05
create_box 2 box bond/types 3 extra/bond/per/atom 8 extra/special/per/atom 16
create_atoms 2 single 0 0 0
create_atoms 2 single 0 0 0.01
create_atoms 2 single 0 0 0.02
create_atoms 1 single 0.011 0 0.01
create_atoms 1 single 0.022 0 0.01
create_atoms 1 single 0.011 0.011 0.01
create_atoms 1 single 0.011 -0.011 0.01
set type 2 diameter 0.01
set type 1 diameter 0.011
set group all density 2400
special_bonds lj 0 1 1 coul 1 1 1
pair_style dem/contact
pair_coeff * * macro 30e9 0.2 30
bond_style dem/link
bond_coeff 1 concrete macro 30e9 0.2 3.5e6 10e6 20 30 4
bond_coeff 2 steel 200e9 0.3 500e6 1.5e9 0.05 0.01
"""


def test_interface_strength_in_mpa_is_refused():
    err = error_of(REBAR + "bond_coeff 3 interface 38 0.01 0.01 28e9 114e6 3.5e6 4 steel 2")
    assert err is not None and "fcm is in Pa" in err and "for 38 MPa write 3.8e+07" in err, err


def test_bar_of_molecule_0_is_linked():
    """DEs left at molecule 0 form one molecule (create_links.rst): the bar's 3 DEs get 2 links."""
    lmp = new_lammps()
    commands(lmp, REBAR + "bond_coeff 3 interface 38e6 0.01 0.01 28e9 114e6 3.5e6 4 steel 2\n"
             "create_links all all gamma 1.3 link 1 1 1 chain 2 2 2 link 1 2 3\n"
             "compute bl all property/local btype\nrun 0")
    import numpy as np
    types = np.array(lmp.numpy.extract_compute("bl", 2, 1))
    lmp.close()
    assert (types == 2).sum() == 2, types


def test_interface_with_the_concrete_as_steel_type():
    err = error_of(REBAR + "bond_coeff 3 interface 38e6 0.01 0.01 28e9 114e6 3.5e6 4 steel 1\n"
                   "set type 2 mol 1\ncreate_links all all gamma 1.3 link 1 1 1 chain 2 2 2 link 1 2 3")
    assert err is not None and "(the interface's steel type) has" in err and "check 'steel 1'" in err, err


def test_number_after_the_coefficients():
    err = error_of(BASE + PAIR + "\nbond_style dem/concrete\nbond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 7")
    assert err is not None and "unexpected number 7 after the coefficients" in err, err


def test_no_link_slots():
    script = box("si").replace(" extra/bond/per/atom 4 extra/special/per/atom 8", "")
    err = error_of(script + PAIR + "\n" + BOND + "\n" + LINKS)
    assert err is not None and "the atoms have no link slots; give create_box" in err, err


@pytest.mark.parametrize("what,value,msg", [
    ("bond E", -1.0, "Bond dem/concrete: the restart file gives bond type 1 E = -31234567890"),
    ("bond zeta", float("nan"), "gives bond type 1 zeta = nan (must be >= 0)"),
    ("pair E", -1.0, "Pair dem/contact: the restart file gives types 1 1 E = -29876543210"),
])
def test_damaged_restart_coefficients(tmp_path, what, value, msg):
    """Coefficients of a restart file that bond_coeff/pair_coeff would refuse stop the run, unless
    given again after read_restart (the file's E, zeta are overwritten here in the binary)."""
    import struct
    E_b, zeta, E_p = 31234567890.0, 4.123456789, 29876543210.0
    lmp = new_lammps()
    commands(lmp, BASE + f"""pair_style dem/contact
pair_coeff * * micro {E_p!r} 0.2 30
bond_style dem/concrete
bond_coeff 1 micro {E_b!r} 0.2 3.5e6 10e6 20 30 {zeta!r}
{LINKS}
fix nve all nve/sphere
fix dt all dem/timestep
run 10
write_restart {tmp_path}/ok.restart
""")
    lmp.close()
    raw = open(tmp_path / "ok.restart", "rb").read()
    old = {"bond E": E_b, "bond zeta": zeta, "pair E": E_p}[what]
    new = old * value if value == value else value
    pattern = struct.pack("<d", old)
    assert raw.count(pattern) >= 1
    open(tmp_path / "bad.restart", "wb").write(raw.replace(pattern, struct.pack("<d", new)))
    run = f"read_restart {tmp_path}/bad.restart\nfix nve all nve/sphere\nfix dt all dem/timestep\nrun 1"
    err = error_of(run)
    assert err is not None and msg in err, err
    # given again after read_restart: the run goes on
    again = (f"bond_coeff 1 micro {E_b!r} 0.2 3.5e6 10e6 20 30 {zeta!r}" if what != "pair E"
             else f"pair_coeff * * micro {E_p!r} 0.2 30")
    assert error_of(run.replace("\nfix nve", f"\n{again}\nfix nve", 1)) is None


def test_missing_pair_coefficients_are_named():
    """A type without pair coefficients is named (LAMMPS's own check says only 'All pair coeffs
    are not set')."""
    script = REBAR.replace("pair_coeff * * macro 30e9 0.2 30", "pair_coeff 1 1 macro 30e9 0.2 30")
    err = error_of(script + "bond_coeff 3 interface 38e6 0.01 0.01 28e9 114e6 3.5e6 4 steel 2\n"
                   "create_links all all gamma 1.3 link 1 1 1 chain 2 2 2 link 1 2 3")
    assert err is not None and "Pair dem/contact: no coefficients for atom type 2 (pair_coeff 2 2" in err, err


@pytest.mark.parametrize("first,after", [("rolling 0.5 0.25 0.5 0.25", ""), ("", "rolling 0.5 0.25 0.5 0.25")])
def test_rolling_must_stay_as_the_restart_file_has_it(tmp_path, first, after):
    """Contacts with rolling keep 7 history values, without it 3: a pair_coeff after read_restart
    that switches rolling on or off would read the file's contact history with the wrong stride,
    so it stops the run with both counts named; keeping the setting, the run goes on."""
    lmp = new_lammps()
    commands(lmp, BASE + f"""pair_style dem/contact
pair_coeff * * macro 30e9 0.2 30 {first}
bond_style dem/concrete
bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4
{LINKS}
fix nve all nve/sphere
fix dt all dem/timestep
run 10
write_restart {tmp_path}/r.restart
""")
    lmp.close()
    run = f"read_restart {tmp_path}/r.restart\n{{coeff}}\nfix nve all nve/sphere\nfix dt all dem/timestep\nrun 1"
    err = error_of(run.format(coeff=f"pair_coeff * * macro 30e9 0.2 30 {after}"))
    n_file, n_new = (7, 3) if first else (3, 7)
    assert err is not None and (f"the restart file's contacts keep {n_file} history values each" in err
                                and ("switch it off" if n_new == 3 else "switch it on") in err), err
    assert error_of(run.format(coeff=f"pair_coeff * * macro 30e9 0.2 30 {first}")) is None
    assert error_of(run.format(coeff="")) is None
