"""Readers for what LAMMPS and DEMCONCRETE write: log files (thermo tables,
through LAMMPS's lammps.formats),
'dump custom' files (per-DE snapshots), 'dump local' files (per-link snapshots from compute
bond/local, broken-link records of bond_style dem/* breaks/local), time series of fix print
(CSV or blank-separated) and JSON summaries. VTK files for ParaView: demconcrete.vtkxml."""
import glob
import io
import json
import os
import re
import tempfile
import warnings

import numpy as np


def read_log(path_or_text):
    """Thermo tables of a LAMMPS log, in order: a list of (column names, 2-D float array), one
    per run. Read by LAMMPS's own reader (lammps.formats.LogFile: thermo styles one, multi and
    yaml); path_or_text is a file name or the log's text. A table that ends without LAMMPS's
    'Loop time' line (a run that stopped, a log cut short) or has rows of the wrong length is
    returned as far as it goes, with a warning that names the file and line."""
    from lammps.formats import LogFile
    if "\n" in path_or_text:
        name, text = "log text", path_or_text
        with tempfile.NamedTemporaryFile("w", suffix=".lammps", delete=False) as f:
            f.write(path_or_text)
        try:
            runs = LogFile(f.name).runs
        finally:
            os.unlink(f.name)
    else:
        name = path_or_text
        with open(path_or_text) as f:
            text = f.read()
        runs = LogFile(path_or_text).runs
    scanned = _scan_thermo_tables(name, text)
    tables = []
    for run in runs:
        names = list(run)
        rows = min((len(v) for v in run.values()), default=0)
        data = np.array([run[n][:rows] for n in names], dtype=float).T.reshape(rows, len(names))
        tables.append((names, data))
    # LogFile keeps completed runs only: a run cut short is returned as far as it goes
    if scanned and not scanned[-1][2] and len(tables) < len(scanned):
        names, rows, _ = scanned[-1]
        tables.append((names, np.array(rows, dtype=float).reshape(-1, len(names))))
    return tables


def _scan_thermo_tables(name, text):
    """the thermo tables (one-line style) of a log: (names, rows, complete) each; warns of a
    table cut short (no 'Loop time') or with rows of the wrong length, naming file and line"""
    lines = text.splitlines()
    tables, i = [], 0
    while i < len(lines):
        head = lines[i].split()
        if head[:1] != ["Step"]:
            i += 1
            continue
        start, bad, rows = i + 1, [], []
        i += 1
        while i < len(lines) and not lines[i].startswith("Loop time"):
            parts = lines[i].split()
            if parts and _numeric(parts[0]):
                if len(parts) == len(head) and all(_numeric(p) for p in parts):
                    rows.append([float(p) for p in parts])
                else:
                    bad.append(i + 1)
            i += 1
        complete = i < len(lines)
        if not complete:
            warnings.warn(f"{name}: the thermo table of line {start} has no 'Loop time' line: the run "
                          f"stopped or the log is truncated ({len(rows)} rows read)", stacklevel=3)
        if bad:
            warnings.warn(f"{name}: thermo table of line {start}: {len(bad)} rows of the wrong length "
                          f"skipped (first at line {bad[0]})", stacklevel=3)
        tables.append((head, rows, complete))
    return tables


def _numeric(s):
    try:
        float(s)
        return True
    except ValueError:
        return False


_BLOCK_ROWS = 65536     # rows parsed per numpy call (a few MB of text)


def iter_dump(path, columns=None, header=False):
    """Stream the snapshots of a 'dump custom' or 'dump local' file, one at a time: yields
    (timestep, {column name: 1-D float array}). Rows are parsed by numpy (loadtxt) in blocks of
    _BLOCK_ROWS into the snapshot's array, so memory stays at one snapshot's data (plus a block)
    whatever the file's length. columns: only these columns (default all). header: yield
    (timestep, columns, info) instead, info = {"time": the snapshot's physical time (the
    ITEM: TIME that 'dump_modify time yes' writes) or None, "units": the ITEM: UNITS of the
    file or None, "box": the box bounds lines as a (3, 2) or (3, 3) array, or None}."""
    with open(path, "rb") as f:
        lineno = 0
        units = None
        time = None

        def readline():
            nonlocal lineno
            lineno += 1
            return f.readline()

        while True:
            line = readline()
            if not line:
                return
            if line.startswith(b"ITEM: TIME") and not line.startswith(b"ITEM: TIMESTEP"):
                try:
                    time = float(readline())
                except ValueError:
                    raise ValueError(f"{path}: line {lineno}: ITEM: TIME without a number") from None
                continue
            if line.startswith(b"ITEM: UNITS"):
                units = readline().decode().strip()
                continue
            if not line.startswith(b"ITEM: TIMESTEP"):
                continue
            first = lineno
            try:
                step = int(readline())
                readline()                                 # ITEM: NUMBER OF ATOMS / ENTRIES
                n = int(readline())
            except ValueError:
                raise ValueError(f"{path}: line {first}: snapshot header cut short or malformed") from None
            line = readline()
            box = None
            while not (line.startswith(b"ITEM: ATOMS") or line.startswith(b"ITEM: ENTRIES")):
                if not line:
                    raise ValueError(f"{path}: snapshot of timestep {step} (line {first}) has no ITEM: "
                                     "ATOMS/ENTRIES line (file truncated)")
                if line.startswith(b"ITEM: BOX BOUNDS"):   # and its 3 lines
                    try:
                        box = np.array([[float(v) for v in readline().split()] for _ in range(3)])
                    except ValueError:
                        box = None
                line = readline()
            head = line.decode().split()[2:]
            names = head if columns is None else [c for c in head if c in columns]
            keep = [head.index(c) for c in names]
            # one row per column (each column contiguous, no copies), filled block by block
            data = np.empty((len(keep), n))
            for start in range(0, n, _BLOCK_ROWS):
                rows = min(_BLOCK_ROWS, n - start)
                block_line = lineno + 1
                lines = [readline() for _ in range(rows)]
                got = sum(1 for x in lines if x)
                if got < rows:
                    raise ValueError(f"{path}: snapshot of timestep {step} (line {first}) announces {n} "
                                     f"rows but the file ends after {start + got} (file truncated)")
                try:
                    block = np.loadtxt(io.BytesIO(b"".join(lines)), comments=None, ndmin=2, usecols=keep)
                    if block.shape != (rows, len(keep)):
                        raise ValueError("shape")
                except ValueError:
                    # name the first bad line
                    for k, x in enumerate(lines):
                        parts = x.split()
                        if len(parts) != len(head):
                            raise ValueError(f"{path}: line {block_line + k}: {len(parts)} values for "
                                             f"{len(head)} columns (timestep {step})") from None
                        try:
                            [float(p) for p in parts]
                        except ValueError:
                            raise ValueError(f"{path}: line {block_line + k}: not a number (timestep "
                                             f"{step})") from None
                    raise
                data[:, start:start + rows] = block.T
            cols = {name: data[k] for k, name in enumerate(names)}
            if header:
                yield step, cols, {"time": time, "units": units, "box": box}
            else:
                yield step, cols
            time = None


def read_dump(path, columns=None):
    """All snapshots of a 'dump custom' or 'dump local' file: a list of
    (timestep, {column name: 1-D float array}) (see iter_dump to stream them)."""
    return list(iter_dump(path, columns))


def read_snapshot(path, columns=None):
    """The last snapshot of a dump file: (timestep, {column name: array}), read snapshot by
    snapshot (only one is held at a time)."""
    last = None
    for last in iter_dump(path, columns):
        pass
    if last is None:
        raise ValueError(f"{path}: no snapshot")
    return last


def dump_files(folder, prefix):
    """The files folder/prefix.STEP.dump (one snapshot each, as 'dump ... prefix.*.dump'
    writes them), sorted by STEP: a list of (step, path)."""
    found = []
    for p in glob.glob(os.path.join(folder, f"{prefix}.*.dump")):
        m = re.search(r"\.(\d+)\.dump$", p)
        if m:
            found.append((int(m.group(1)), p))
    return sorted(found)


def read_data_atoms(path):
    """The Atoms section of a LAMMPS data file of atom_style bpm/sphere (id molecule type
    diameter density x y z): {'id', 'type', 'radius', 'density', 'x'} arrays (x: N x 3), sorted by
    id."""
    rows, inside = [], False
    with open(path) as f:
        for line in f:
            w = line.split("#")[0].split()
            if not inside:
                inside = line.startswith("Atoms")
                if inside and "bpm/sphere" not in line and "#" in line:
                    raise ValueError(f"{path}: {line.strip()}: not atom_style bpm/sphere")
                continue
            if not w:
                if rows:
                    break
                continue
            if not w[0].lstrip("-").isdigit():
                break
            rows.append([float(v) for v in w[:8]])
    if not rows:
        raise ValueError(f"{path}: no Atoms section")
    a = np.array(rows)
    a = a[np.argsort(a[:, 0])]
    return {"id": a[:, 0].astype(int), "type": a[:, 2].astype(int), "radius": 0.5 * a[:, 3],
            "density": a[:, 4], "x": a[:, 5:8]}


def read_breaks(path):
    """All broken-link records of a breaks/local dump, as one array with columns
    id1 id2 time mode x y z (mode 1 tension, 2 shear, 3 remnant separated); the dump must list
    f_ID[1] .. f_ID[7] (any subset keeps its order)."""
    rows = [np.column_stack(list(cols.values())) for _, cols in iter_dump(path) if len(cols) and
            len(next(iter(cols.values())))]
    return np.vstack(rows) if rows else np.zeros((0, 7))


def read_timeseries(path):
    """A fix print time series whose first line names the columns (comma- or blank-separated;
    a leading '#' is allowed): {column name: 1-D float array}. Rows repeated at the start of a
    later run (the same time printed twice) are kept once."""
    with open(path) as f:
        head = f.readline().lstrip("#").strip()
    sep = "," if "," in head else None
    names = head.split(sep)
    data = np.loadtxt(path, skiprows=1, delimiter=sep, ndmin=2)
    if data.shape[1] != len(names):
        raise ValueError(f"{path}: {len(names)} column names but {data.shape[1]} columns")
    if "time" in names and len(data) > 1:
        t = data[:, names.index("time")]
        keep = np.concatenate([[True], np.diff(t) > 0])
        data = data[keep]
    return {n: data[:, k] for k, n in enumerate(names)}


def read_summary(path):
    """A JSON summary (e.g. results/summary.json of examples/slab-impact) as a dict; path may be
    the results folder."""
    if os.path.isdir(path):
        path = os.path.join(path, "summary.json")
    with open(path) as f:
        return json.load(f)
