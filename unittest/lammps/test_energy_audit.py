"""The energy audit closes in a dissipative run (validation.md 1c.3): a bonded block given a
violent random velocity field softens and breaks links, slides remnants and contacts and is
locally damped; kinetic + elastic + dissipated (fracture, friction, damping) energy stays equal
to the initial kinetic energy within 3e-3 (measured 1e-3 with about 900 broken links, a third
of the energy dissipated by fracture; window means remove the integrator's step-to-step
oscillation, see test_energy_conservation)."""
import numpy as np
from demtest import EXAMPLES, commands, new_lammps


def test_audit_closes_with_fracture_friction_damping():
    lmp = new_lammps()
    commands(lmp, f"""
variable nx index 7
variable ny index 7
variable nz index 7
variable a index 0.01
variable seed index 17
include {EXAMPLES}/common/block.in
include {EXAMPLES}/common/concrete.in
create_links all all gamma 1.3 link * * 1
variable vx atom 2.0*normal(0,1,21)
variable vy atom 2.0*normal(0,1,22)
variable vz atom 2.0*normal(0,1,23)
velocity all set v_vx v_vy v_vz
fix integ all nve/sphere
fix damp all dem/damping 0.05
fix dt all dem/timestep safety 0.3
compute en all dem/energy
compute links all dem/links
run 0
""")
    series = []
    for _ in range(400):
        lmp.command("run 10 pre no post no")
        series.append(lmp.numpy.extract_compute("en", 0, 1).copy())
    e = np.array(series)
    links = lmp.numpy.extract_compute("links", 0, 1).copy()   # a view dies with close()
    lmp.close()
    e0 = e[:20, 8].mean()
    # every dissipation channel worked
    assert links[3] > 100 and links[4] > 50   # links broke in tension and in shear
    assert e[-1, 2] > 0.05 * e0 and e[-1, 3] > 0 and e[-1, 4] > 0.05 * e0
    assert abs(e[-20:, 8].mean() - e0) / e0 < 3e-3
