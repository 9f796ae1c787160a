"""Bad input gets a clear LAMMPS error that names the keyword or value (never a crash)."""
import pytest
from demtest import EXAMPLES, commands, new_lammps

BASE = f"""
variable nx index 3
variable ny index 3
variable nz index 3
variable a index 0.01
variable seed index 5
include {EXAMPLES}/common/block.in
"""
PAIR = "pair_style dem/contact\npair_coeff * * macro 30e9 0.2 30"
BOND = "bond_style dem/concrete\nbond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4"


def error_of(script):
    lmp = new_lammps()
    try:
        commands(lmp, script)
    except Exception as e:       # LAMMPS raises with the error message
        return str(e)
    finally:
        lmp.close()
    return None


COEFFS = [
    ("bond_coeff 1 macro -30e9 0.2 3.5e6 10e6 20 30 4", "Young modulus must be > 0, got -30e9"),
    ("bond_coeff 1 micro 30e9 -0.1 3.5e6 10e6 20 30 4", "rs = Ks/Kn must be >= 0, got -0.1"),
    ("bond_coeff 1 macro 30e9 0.45 3.5e6 10e6 20 30 4", "nu = 0.45 is outside the admissible range"),
    ("bond_coeff 1 macro 30e9 0.3 3.5e6 10e6 20 30 4 hentz 4 2 2.65", "nu = 0.3 is outside the admissible range"),
    ("bond_coeff 1 macro 30e9 0.2 0 10e6 20 30 4", "T must be > 0, got 0"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 -1 20 30 4", "C0 must be >= 0, got -1"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 -1", "zeta must be >= 0, got -1"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 90 30 4", "phi_i must be a friction angle in degrees in [0, 90), got 90"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 -5 4", "phi_c must be a friction angle in degrees in [0, 90), got -5"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 remnant maybe", "remnant must be none, shear or all, got maybe"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 remnant all 0.5", "open factor must be in (1, 2), got 0.5"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rotation spin", "rotation must be free, blocked or mtl, got spin"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rotation mtl 1 -1 1 1", "rotation mtl coefficients must be >= 0, got -1"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 colour red", "unknown keyword colour"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate 38e6 1e-5", "rate needs fc tau dif_max"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate -1 1e-5 6", "rate fc must be > 0, got -1"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate 38e6 0 6", "rate tau must be > 0, got 0"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate 38e6 1e-5 0.5", "rate dif_max must be >= 1, got 0.5"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate 38e6 1e-5 2 rate_law ngo", "rate_law must be malvar or mc2010, got ngo"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate 38e6 1e-5 2 rate_law", "rate_law needs malvar or mc2010"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate 38e6 1e-5 2 rate_energy 2.5", "rate_energy m must be in [0, 2]"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate 38e6 1e-5 2 rate_energy", "rate_energy needs the exponent m"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate_energy 1", "rate_energy needs the rate keyword"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate_law mc2010", "rate_law needs the rate keyword"),
    # zeta 4, m 0.5: a link at DIF 6 would store more elastic energy than its dynamic G
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate 38e6 1e-5 6", "rate dif_max 6 is above (1 + zeta)^(1/(2 - m)) = 2.92402"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 rate 38e6 1e-5 6 rate_energy 1", "rate dif_max 6 is above (1 + zeta)^(1/(2 - m)) = 5 "),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6", "got 5 coefficients"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 softening", "softening needs linear or bilinear psi rho"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 softening cubic", "softening must be linear or bilinear, got cubic"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 softening bilinear 0.2", "softening bilinear needs psi rho"),
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 softening bilinear 0.2 1", "softening bilinear rho must be > 1, got 1"),
    # psi 0.6 at rho 2: the tail would fall more steeply than the first branch
    ("bond_coeff 1 macro 30e9 0.2 3.5e6 10e6 20 30 4 softening bilinear 0.6 2", "softening bilinear psi 0.6 not in (0, 0.5] = (0, (rho - 1)/rho]"),
]


@pytest.mark.parametrize("line,msg", COEFFS)
def test_bond_coeff_errors(line, msg):
    err = error_of(BASE + PAIR + "\nbond_style dem/concrete\n" + line)
    assert err is not None and msg in err, err


PAIRS = [
    ("pair_coeff * * macro 0 0.2 30", "Young modulus must be > 0, got 0"),
    ("pair_coeff * * macro 30e9 0.5 30", "nu = 0.5 is outside the admissible range"),
    ("pair_coeff * * macro 30e9 0.2 95", "phi_c must be a friction angle in degrees in [0, 90), got 95"),
    ("pair_coeff * * macro 30e9 0.2 30 damping 2", "damping ratio must be in [0, 1], got 2"),
    ("pair_coeff * * macro 30e9 0.2 30 rolling 0.5 0.25 0.5", "rolling needs 4 values beta_r eta_r beta_tw eta_tw, got 3"),
    ("pair_coeff * * macro 30e9 0.2 30 rolling 0.5 -1 0.5 0.25", "rolling coefficients must be finite and >= 0, got -1 for eta_r"),
]


@pytest.mark.parametrize("line,msg", PAIRS)
def test_pair_coeff_errors(line, msg):
    err = error_of(BASE + "pair_style dem/contact\n" + line)
    assert err is not None and msg in err, err


SETUPS = [
    # links need newton bond off (broken links must be seen by both owners)
    ("""units si
atom_style bpm/sphere
newton on on
comm_modify vel yes
region b block -0.05 0.05 -0.05 0.05 -0.05 0.05
create_box 1 b bond/types 1 extra/bond/per/atom 2 extra/special/per/atom 2
create_atoms 1 single 0 0 0
create_atoms 1 single 0.01 0 0
special_bonds lj 0 1 1 coul 1 1 1
""" + PAIR + "\n" + BOND + "\ncreate_links all all gamma 1.3 link * * 1", "create_links requires newton bond off"),
    # missing special_bonds settings
    (BASE + "special_bonds lj 1 1 1 coul 1 1 1\n" + PAIR + "\n" + BOND + "\ncreate_links all all gamma 1.3 link * * 1",
     "use special_bonds lj 0 1 1 coul 1 1 1"),
    # wrong atom style
    ("units si\natom_style sphere\nregion b block 0 1 0 1 0 1\ncreate_box 1 b\n" + "bond_style dem/concrete\n",
     "Bond_style command when no bonds allowed"),
    (BASE + PAIR + "\n" + BOND + "\ncreate_links all all gamma 0.9 link * * 1", "gamma must be >= 1"),
    (BASE + "set type 1 type/fraction 2 0.3 7\n" + PAIR + "\n" + BOND + "\ncreate_links all all gamma 1.3 link 1 1 1",
     "add 'link 1 2 <bond type>'"),
    (BASE + PAIR + "\n" + BOND + "\ncreate_links all all gamma 3.0 link * * 1",
     "raise 'extra/bond/per/atom'"),
    (BASE + PAIR + "\n" + BOND + "\ncreate_links all all gamma 1.3 link * * 2", "link bond type 2 is not in [1, 1]"),
    (BASE + PAIR + "\n" + BOND + "\ncreate_links all all gamma 1.3 link * * 1\nfix t all dem/timestep safety 1.5",
     "safety must be in (0, 1], got 1.5"),
    (BASE + PAIR + "\n" + BOND + "\ncreate_links all all gamma 1.3 link * * 1\nfix d all dem/damping 1.2",
     "lambda must be in [0, 1), got 1.2"),
    (BASE + "pair_style dem/contact 3", "takes no global settings, got 3"),
    (BASE + "comm_modify vel no\n" + PAIR + "\nrun 0",
     "requires ghost velocities: use comm_modify vel yes"),
]


@pytest.mark.parametrize("script,msg", SETUPS)
def test_setup_errors(script, msg):
    err = error_of(script)
    assert err is not None and msg in err, err
