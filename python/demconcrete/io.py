"""Readers for what LAMMPS and DEMCONCRETE write: log files (thermo tables), 'dump local' files
(e.g. broken-link records of bond_style dem/* breaks/local) and 'dump custom' files."""
import numpy as np


def read_log(path_or_text):
    """Thermo tables of a LAMMPS log, in order: a list of (column names, 2-D float array)."""
    text = path_or_text
    if "\n" not in path_or_text:
        with open(path_or_text) as f:
            text = f.read()
    tables, lines, i = [], text.splitlines(), 0
    while i < len(lines):
        if lines[i].split()[:1] == ["Step"]:
            names = lines[i].split()
            rows = []
            i += 1
            while i < len(lines) and not lines[i].startswith("Loop time"):
                parts = lines[i].split()
                if len(parts) == len(names):
                    try:
                        rows.append([float(x) for x in parts])
                    except ValueError:
                        pass
                i += 1
            tables.append((names, np.array(rows).reshape(-1, len(names))))
        i += 1
    return tables


def _snapshots(path):
    """(timestep, item header, rows as lists of strings) of each snapshot of a dump file"""
    snaps = []
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            n = int(lines[i + 3])
            j = i + 4
            while not lines[j].startswith("ITEM: ATOMS") and not lines[j].startswith("ITEM: ENTRIES"):
                j += 1
            header = lines[j].split()[2:]
            rows = [lines[k].split() for k in range(j + 1, j + 1 + n)]
            snaps.append((step, header, rows))
            i = j + 1 + n
        else:
            i += 1
    return snaps


def read_dump(path):
    """Snapshots of a 'dump custom' or 'dump local' file: a list of
    (timestep, {column name: 1-D float array})."""
    out = []
    for step, header, rows in _snapshots(path):
        data = np.array(rows, dtype=float).reshape(-1, len(header))
        out.append((step, {name: data[:, k] for k, name in enumerate(header)}))
    return out


def read_breaks(path):
    """All broken-link records of a breaks/local dump, as one array with columns
    id1 id2 time mode x y z (mode 1 tension, 2 shear, 3 remnant separated); the dump must list
    f_ID[1] .. f_ID[7] (any subset keeps its order)."""
    rows = [np.column_stack(list(cols.values())) for _, cols in read_dump(path) if len(cols) and
            len(next(iter(cols.values())))]
    return np.vstack(rows) if rows else np.zeros((0, 7))
