"""Post-processing of DEMCONCRETE runs: counts of broken links by mode, crack maps (broken-link
positions projected on a plane), damage statistics."""
import numpy as np

MODES = {1: "tension", 2: "shear", 3: "separated"}


def breaks_by_mode(breaks, mode_column=3):
    """Number of broken-link records per mode name."""
    modes = breaks[:, mode_column].astype(int) if len(breaks) else np.zeros(0, int)
    return {name: int(np.sum(modes == m)) for m, name in MODES.items()}


def crack_map(breaks, axis=2, bins=50, extent=None, xyz_columns=(4, 5, 6)):
    """2-D histogram of broken-link midpoints projected along 'axis' (0 x, 1 y, 2 z): returns
    (counts, edges_a, edges_b) for the two other axes."""
    others = [a for a in range(3) if a != axis]
    pa = breaks[:, xyz_columns[others[0]]] if len(breaks) else np.zeros(0)
    pb = breaks[:, xyz_columns[others[1]]] if len(breaks) else np.zeros(0)
    return np.histogram2d(pa, pb, bins=bins, range=extent)


def damaged_volume(radius, damage, threshold=0.5):
    """Volume of the DEs whose damage (compute dem/atom column 1) is at least threshold."""
    radius, damage = np.asarray(radius), np.asarray(damage)
    return float(np.sum(4.0 / 3.0 * np.pi * radius[damage >= threshold] ** 3))


def energy_balance(table, names, total="c_en[9]", external=None):
    """Relative change of the audited total energy (compute dem/energy column 9, plus an optional
    column of external work) between the first and the last thermo row."""
    k = names.index(total)
    e = table[:, k].copy()
    if external:
        e = e - table[:, names.index(external)]
    return float((e[-1] - e[0]) / e[0])
