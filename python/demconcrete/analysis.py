"""Post-processing of DEMCONCRETE runs: counts of broken links by mode, crack patterns (broken-link
positions projected on a face or plane), damage maps of faces and sections, damage statistics,
the energy balance of a time series."""
import numpy as np

MODES = {1: "tension", 2: "shear", 3: "separated"}
AXES = {"x": 0, "y": 1, "z": 2}


def breaks_by_mode(breaks, mode_column=3):
    """Number of broken-link records per mode name."""
    modes = breaks[:, mode_column].astype(int) if len(breaks) else np.zeros(0, int)
    return {name: int(np.sum(modes == m)) for m, name in MODES.items()}


def breaks_vs_time(breaks, times, time_column=2, mode_column=3):
    """Cumulative number of broken-link records per mode at each of 'times':
    {mode name: array like times}."""
    times = np.asarray(times)
    out = {}
    for m, name in MODES.items():
        t = np.sort(breaks[breaks[:, mode_column].astype(int) == m, time_column]) if len(breaks) else np.zeros(0)
        out[name] = np.searchsorted(t, times, side="right")
    return out


def crack_map(breaks, axis=2, bins=50, extent=None, xyz_columns=(4, 5, 6)):
    """2-D histogram of broken-link midpoints projected along 'axis' (0 x, 1 y, 2 z): returns
    (counts, edges_a, edges_b) for the two other axes."""
    others = [a for a in range(3) if a != axis]
    pa = breaks[:, xyz_columns[others[0]]] if len(breaks) else np.zeros(0)
    pb = breaks[:, xyz_columns[others[1]]] if len(breaks) else np.zeros(0)
    return np.histogram2d(pa, pb, bins=bins, range=extent)


def crack_pattern(breaks, axis=2, band=None, modes=None, xyz_columns=(4, 5, 6), mode_column=3):
    """Broken-link positions projected on a face or plane normal to 'axis' (0/'x', 1/'y',
    2/'z'): the (a, b) coordinates along the two other axes of the records whose coordinate along
    'axis' lies in band = (lo, hi) (None: all), optionally only the given modes (1 tension,
    2 shear, 3 separated). E.g. the cracks of a slab's bottom face:
    crack_pattern(breaks, 'z', band=(0, 0.02))."""
    axis = AXES.get(axis, axis)
    if not len(breaks):
        return np.zeros(0), np.zeros(0)
    sel = np.ones(len(breaks), bool)
    if band is not None:
        c = breaks[:, xyz_columns[axis]]
        sel &= (c >= band[0]) & (c <= band[1])
    if modes is not None:
        sel &= np.isin(breaks[:, mode_column].astype(int), list(modes))
    others = [a for a in range(3) if a != axis]
    return breaks[sel, xyz_columns[others[0]]], breaks[sel, xyz_columns[others[1]]]


def damage_map(des, axis=2, band=None, select=None, damage="damage", xyz=("x", "y", "z")):
    """Per-DE damage on a face or section: the DEs of a snapshot (dict of read_dump) whose
    coordinate along 'axis' lies in band = (lo, hi), and where select (a boolean array, e.g.
    type == 1) holds; returns (a, b, damage) with a, b the coordinates along the two other axes.
    'damage' is the damage column (compute dem/atom column 1)."""
    axis = AXES.get(axis, axis)
    sel = np.ones(len(des[xyz[0]]), bool) if select is None else np.asarray(select, bool).copy()
    if band is not None:
        c = des[xyz[axis]]
        sel &= (c >= band[0]) & (c <= band[1])
    others = [a for a in range(3) if a != axis]
    return des[xyz[others[0]]][sel], des[xyz[others[1]]][sel], des[damage][sel]


def gridded(a, b, values, bins=40, extent=None):
    """Mean of values in the cells of a regular grid over (a, b): (mean (NaN in empty cells),
    edges_a, edges_b), e.g. a damage map as an image."""
    s, ea, eb = np.histogram2d(a, b, bins=bins, range=extent, weights=values)
    n, _, _ = np.histogram2d(a, b, bins=[ea, eb])
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(n > 0, s / np.maximum(n, 1), np.nan), ea, eb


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


def energy_balance_series(ts, total="total", potentials=("e_gravity",), reference="ke"):
    """Energy balance of a time series (dict of read_timeseries): the change of the audited
    total (compute dem/energy column 9) plus the potential energies of the external fields
    (fix gravity's scalar), relative to the initial value of 'reference' (the impactor's kinetic
    energy at impact): an array over the rows, 0 for a closed balance."""
    e = np.asarray(ts[total], float).copy()
    for p in potentials:
        e = e + ts[p]
    return (e - e[0]) / ts[reference][0]
