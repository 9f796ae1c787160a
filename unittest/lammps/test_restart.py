"""A run continued from a restart file repeats the uninterrupted run (same rank count) to the
last printed digit (thermo printed with 17 significant digits): links, their history, contact
history (with the rate-dependent strength's filtered rate and DIF), damping signs, the adaptive
step and all dissipated-energy accumulators are restored."""
import numpy as np
import pytest
from restart_case import split_vs_whole


@pytest.mark.parametrize("rate", ["no", "yes"])
def test_restart_continues_bit_for_bit(tmp_path, rate):
    (names, whole), (names2, second) = split_vs_whole(str(tmp_path), 1, rate=rate)
    assert names == names2
    # the continued run's rows (steps 500..1000) equal the uninterrupted ones exactly
    rows = {int(r[0]): r for r in whole}
    for r in second:
        assert np.array_equal(r, rows[int(r[0])]), f"step {int(r[0])} differs"
    assert whole[-1, names.index("c_links[4]")] > 0    # links broke after the restart point


@pytest.mark.parametrize("case,sort_every", [("tension", 0), ("tension", 100), ("tension", 150),
                                             ("pullout", 0), ("slab", 0), ("slab_rolling", 0)])
def test_restart_writes_leave_the_run_unchanged(tmp_path, case, sort_every):
    """restart 100 during a run changes nothing in it, bit for bit (also with atom sorting every
    100 or 150 steps). Before the fix, each restart write made the next re-neighbouring reload
    the link states of the restart step (LAMMPS's FixBondHistory skipped its copy)."""
    from restart_case import with_and_without_restarts
    extra = {"sort_every": sort_every} if case == "tension" else {}
    (names, plain), (names2, writing) = with_and_without_restarts(str(tmp_path), 1, case, **extra)
    assert names == names2 and plain.shape == writing.shape
    keep = [k for k, n in enumerate(names) if n != "CPULeft"]    # wall-clock estimate (slab)
    for a, b in zip(plain[:, keep], writing[:, keep]):
        assert np.array_equal(a, b), f"{case}: step {int(a[0])} differs"
    if case in ("tension", "slab", "slab_rolling"):
        assert plain[-1, names.index("c_links[4]")] > 0    # links broke while restarts were written
