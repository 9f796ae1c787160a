"""Virtual material tests (doc/model.rst) driven through the LAMMPS Python module.

The input scripts are those of examples/calibration (in.compression, in.tension, in.brazilian);
this driver runs them with ``steps 0`` and then advances the run chunk by chunk, recording the
platen stress-strain curve, the strain field of the gauge region (linear regression of the DE
displacements on their reference positions: axial and lateral strains, hence nu), the link
statistics, and stops after the peak. ``analyse`` gives E, nu, the peak stress and strain and,
in tension, the fracture energy G_f; ``failure_mode`` classifies the broken links; ``plot``
writes a PNG of the curve.

    from demconcrete.virtual_tests import run_test, write_params
    write_params("p.in", E=33.6e9, nu=0.2, T=3.5e6, C0=10e6, phi_i=20, phi_c=30, zeta=4)
    res = run_test("tension", "prism_1.data", "p.in", out="t1")
    res["peak"], res["E"], res["nu"], res["Gf"]

Serial only (one MPI rank, in this process): the field regression reads all DEs locally.
"""
import json
import math
import os
import re
import warnings

import numpy as np

from .curves import trapezoid

KINDS = ("compression", "tension", "brazilian", "triaxial")

# Defaults per test: strain rate [1/s], stop when the stress falls below stop * peak after the
# peak, largest loading strain (rate x time) of a test that has not stopped, axis of the load.
# The strain limit, not a step count, so that it holds at every DE size (the time step scales
# with the DEs); these are the strains the earlier limits of 30,000 / 40,000 / 30,000 steps
# reached at the calibration DE size (time step 1.13 us).
DEFAULTS = {
    "compression": dict(rate=0.2, stop=0.6, max_strain=6.8e-3, axis=2),
    "tension": dict(rate=0.02, stop=0.05, max_strain=9.0e-4, axis=2),
    "brazilian": dict(rate=0.05, stop=0.5, max_strain=1.7e-3, axis=1),
    # confined compression peaks later and falls more slowly: stop just after the peak
    "triaxial": dict(rate=0.2, stop=0.85, max_strain=2.0e-2, axis=2),
}


def scripts_dir():
    """Folder of the virtual-test input scripts (examples/calibration)."""
    env = os.environ.get("DEMC_EXAMPLES")
    here = os.path.dirname(os.path.abspath(__file__))
    for cand in ([os.path.join(env, "calibration")] if env else []) + [
            os.path.join(here, "..", "..", "examples", "calibration"),
            os.path.join(here, "..", "..", "..", "examples", "calibration")]:
        if os.path.isfile(os.path.join(cand, "in.tension")):
            return os.path.abspath(cand)
    raise FileNotFoundError("examples/calibration not found: set DEMC_EXAMPLES")


def coeff_string(E, nu, T, C0, phi_i, phi_c, zeta, hentz=None, extra=""):
    """The dem/concrete bond_coeff arguments after the type, macro form."""
    s = f"macro {E:.6g} {nu:.6g} {T:.6g} {C0:.6g} {phi_i:.6g} {phi_c:.6g} {zeta:.6g}"
    if hentz is not None:
        s += " hentz {:.6g} {:.6g} {:.6g}".format(*hentz)
    return (s + " " + extra).strip()


def write_params(path, E, nu, T, C0, phi_i, phi_c, zeta, hentz=None, gamma=1.35, extra="",
                 header="", fcm=None):
    """Write a parameter file in the format of examples/common/c30_37.in.

    The file defines concrete_gamma (the gamma the parameters were identified with),
    concrete_type (default 1) and concrete_style (concrete for bond_style dem/concrete,
    link for bond_style dem/link), sets pair_coeff * * and the bond_coeff of the concrete type.
    With fcm (the mean compressive strength the set was identified for, Pa) it also defines
    concrete_fcm, which the inputs use for the laws that take the concrete's strength (the rate
    law, the steel-concrete interface).
    extra: further bond_coeff keywords of the links (softening shape, rotation mode)."""
    coeff = coeff_string(E, nu, T, C0, phi_i, phi_c, zeta, hentz, extra)
    pair = f"macro {E:.6g} {nu:.6g} {phi_c:.6g}"
    if hentz is not None:
        pair += " hentz {:.6g} {:.6g} {:.6g}".format(*hentz)
    _write_param_file(path, coeff, pair, gamma, header, fcm)


def write_micro_params(path, E_mu, rs, T, C0, phi_i, phi_c, zeta, gamma=1.35, header="", extra=""):
    """Same file with micro coefficients (used by the elastic fit); extra: further keywords."""
    coeff = f"micro {E_mu:.6g} {rs:.6g} {T:.6g} {C0:.6g} {phi_i:.6g} {phi_c:.6g} {zeta:.6g} {extra}".strip()
    _write_param_file(path, coeff, f"micro {E_mu:.6g} {rs:.6g} {phi_c:.6g}", gamma, header)


def _write_param_file(path, coeff, pair, gamma, header, fcm=None):
    lines = [("# " + h).rstrip() for h in header.strip().splitlines()] if header else []
    lines += [
        "# Use: bond_style dem/concrete (or dem/link with: variable concrete_style index link),",
        "# optionally variable concrete_type index N, then include this file before create_links,",
        "# and create the links with gamma ${concrete_gamma}.",
        f"variable        concrete_gamma index {gamma:.6g}",
        *([f"variable        concrete_fcm index {fcm:.6g}"] if fcm is not None else []),
        "variable        concrete_type index 1",
        "variable        concrete_style index concrete",
        f'variable        concrete_coeff string "{coeff}"',
        f"pair_coeff      * * {pair}",
        'if "${concrete_style} == link" then "bond_coeff ${concrete_type} concrete ${concrete_coeff}" &',
        '  else "bond_coeff ${concrete_type} ${concrete_coeff}"',
        ""]
    with open(path, "w") as f:
        f.write("\n".join(lines))


_COEFF = re.compile(r'concrete_coeff string "([^"]+)"')


def _coeff_text(path):
    """A parameter file's text, checked to hold a concrete_coeff string."""
    with open(path) as f:
        text = f.read()
    if _COEFF.search(text) is None:
        raise ValueError(f"{path}: no concrete_coeff string (not a parameter file of write_params)")
    return text


def read_coeff(path):
    """The concrete link's coefficients of a parameter file (its concrete_coeff string)."""
    return _COEFF.search(_coeff_text(path)).group(1)


def write_with_coeff(src, dst, coeff):
    """Copy the parameter file src to dst with its concrete_coeff string replaced by coeff."""
    text = _COEFF.sub(lambda m: f'concrete_coeff string "{coeff}"', _coeff_text(src))
    with open(dst, "w") as f:
        f.write(text)


def _field_strains(x0, x, axis, gauge):
    """Axial and mean lateral strains of the gauge DEs from a linear regression of each
    displacement component on the reference coordinate along the same axis."""
    u = x[gauge] - x0[gauge]
    eps = []
    for d in range(3):
        X = x0[gauge, d]
        A = np.vstack([X - X.mean(), np.ones_like(X)]).T
        eps.append(np.linalg.lstsq(A, u[:, d], rcond=None)[0][0])
    lat = [d for d in range(3) if d != axis]
    return eps[axis], 0.5 * (eps[lat[0]] + eps[lat[1]])


def open_script(script, variables, log):
    """A LAMMPS instance (Python module, this process) that has read the script of
    scripts_dir() with the variables set (-var); the caller closes it."""
    from lammps import lammps
    args = ["-log", log, "-screen", "none", "-nocite"]
    for k, v in variables.items():
        args += ["-var", k, str(v)]
    cwd = os.getcwd()
    lmp = lammps(cmdargs=args)
    try:
        os.chdir(scripts_dir())
        lmp.file(script)
    except Exception:
        lmp.close()
        raise
    finally:
        os.chdir(cwd)
    return lmp


def run_test(kind, data, params, out, rate=None, damping=0.3, lateral="clamped", chunk=100,
             max_steps=None, stop=None, variables=None, keep_log=True, confine=None,
             confine_faces="xy"):
    """Run one virtual test; return a dict with the curve and the analysis (see analyse).

    kind: compression, tension, brazilian or triaxial (compression under the lateral pressure
    confine, Pa, in.triaxial; tension also takes one, and a negative one, a lateral tension);
    confine_faces: xy (all four side faces) or x (the two normal to x: a biaxial state);
    data: generator data file; params: parameter file; out: output prefix (out.log,
    out.breaks, out.json). Stresses are positive in the loading sense (compression for
    compression and brazilian, tension for tension). A test ends when
    the stress has fallen below stop x peak, or at max_steps steps if given, else at the
    loading strain DEFAULTS[kind]["max_strain"] (whatever the rate and the DE size); one
    that ends at its limit is marked not complete, with a warning."""
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS}, got {kind!r}")
    if kind == "triaxial" and confine is None:
        raise ValueError("kind triaxial needs confine (the lateral pressure, Pa)")
    if confine is not None and kind not in ("triaxial", "tension"):
        raise ValueError(f"confine (the lateral pressure, Pa) applies to kinds triaxial and tension, not {kind}")
    if confine_faces not in ("xy", "x"):
        raise ValueError(f"confine_faces must be xy or x, got {confine_faces!r}")
    if confine is not None and not (confine > 0 or (kind == "tension" and confine < 0)):
        raise ValueError(f"confine must be a pressure > 0 (Pa) (for kind tension also < 0: a lateral "
                         f"tension), got {confine}; leave it out for the unconfined test")
    d = DEFAULTS[kind]
    rate = d["rate"] if rate is None else rate
    stop = d["stop"] if stop is None else stop
    # the default limit is a loading time: a slower test or a smaller time step needs more steps
    # to the same strain (a test cut at its limit before it failed would look complete)
    t_max = d["max_strain"] / rate if max_steps is None else math.inf
    if chunk % 100:
        raise ValueError("chunk must be a multiple of 100 (the break records are gathered every 100 steps)")
    out = os.path.abspath(out)
    var = {"data": os.path.abspath(data), "params": os.path.abspath(params), "rate": rate,
           "damping": damping, "lateral": lateral, "steps": 0, "out": out,
           "thermo_every": 1000}
    if confine is not None:
        var["confine"] = confine
        var["confine_faces"] = confine_faces
    var.update(variables or {})
    lmp = open_script("in." + kind, var, out + ".log" if keep_log else "none")
    try:
        for name, expr in (("nlinks", "c_links[1]"), ("ntens", "c_links[4]"),
                           ("nshear", "c_links[5]"), ("wfrac", "c_en[3]"), ("kin", "ke")):
            lmp.command(f"variable demc_{name} equal {expr}")
        axis = d["axis"]
        ids = lmp.numpy.extract_atom("id").copy()
        x0 = lmp.numpy.extract_atom("x").copy()[np.argsort(ids)]
        rad = lmp.numpy.extract_atom("radius").copy()[np.argsort(ids)]
        rmax = rad.max()
        lo, hi = x0.min(axis=0), x0.max(axis=0)
        # gauge region: DEs at least 1.5 rmax inside the lateral faces, in the middle half of
        # the height (prisms); the central disc region (brazilian: not used for E, nu)
        inside = np.ones(len(x0), bool)
        for dd in range(3):
            if dd != axis:
                inside &= (x0[:, dd] > lo[dd] + 1.5 * rmax) & (x0[:, dd] < hi[dd] - 1.5 * rmax)
        h = hi[axis] - lo[axis]
        gauge = inside & (np.abs(x0[:, axis] - 0.5 * (lo[axis] + hi[axis])) < 0.25 * h)
        rows = []
        peak, steps, first, complete = 0.0, 0, True, False
        gap0 = lmp.extract_variable("gap0")
        area = lmp.extract_variable("area")
        # brazilian: the loading strips' width (0: the extreme DEs, no defined width)
        pwidth = float(lmp.extract_variable("pwidth")) if kind == "brazilian" else None
        while (max_steps is None or steps < max_steps) and (not rows or rows[-1][0] < t_max):
            lmp.command(f"run {chunk}" + ("" if first else " pre no post no"))
            first = False
            steps += chunk
            ids = lmp.numpy.extract_atom("id")
            x = lmp.numpy.extract_atom("x")[np.argsort(ids)]
            ea, el = _field_strains(x0, x, axis, gauge) if gauge.sum() > 10 else (np.nan, np.nan)
            s = lmp.extract_variable("stress")
            row = [lmp.get_thermo("time"), lmp.extract_variable("strain"), s, ea, el,
                   lmp.extract_variable("demc_nlinks"), lmp.extract_variable("demc_ntens"),
                   lmp.extract_variable("demc_nshear"), lmp.extract_variable("demc_wfrac"),
                   lmp.extract_variable("demc_kin")]
            rows.append(row)
            peak = max(peak, s)
            if not math.isfinite(s):
                raise RuntimeError(f"{kind}: stress is not finite at step {steps}")
            if peak > 0 and s < stop * peak and len(rows) > 3:
                complete = True
                break
        ids = lmp.numpy.extract_atom("id")
        xfinal = lmp.numpy.extract_atom("x")[np.argsort(ids)].copy()
        # flush the last break records
        lmp.command("run 100 pre no post no")
    finally:
        lmp.close()
    cols = ["time", "strain", "stress", "eps_axial", "eps_lateral", "links", "broken_tension",
            "broken_shear", "w_fracture", "ke"]
    arr = np.array(rows)
    res = {"kind": kind, "data": os.path.abspath(data), "params": os.path.abspath(params),
           "rate": rate, "damping": damping, "lateral": lateral, "steps": steps, "confine": confine,
           "confine_faces": confine_faces if confine is not None else None,
           "gap0": gap0, "area": area, "n_des": int(len(x0)), "n_gauge": int(gauge.sum()),
           "pwidth": pwidth, "curve": {c: arr[:, i].tolist() for i, c in enumerate(cols)},
           "stopped_at": float(arr[-1, 2] / peak) if peak > 0 else None, "complete": complete}
    res["limit"] = (f"{max_steps} steps" if max_steps is not None else
                    f"a loading strain of {d['max_strain']:g} ({steps} steps)")
    if not complete:
        warnings.warn(f"{kind} test {out}: stopped at its limit of {res['limit']} with the stress "
                      f"at {res['stopped_at']} of its peak, above the stop fraction {stop}: the peak and "
                      f"G_f may be those of an unfinished test; pass a larger max_steps")
    res.update(analyse(res))
    brk = out + ".breaks"
    if os.path.exists(brk):
        res["failure"] = failure_mode(brk, x0, xfinal, axis)
    with open(out + ".json", "w") as f:
        json.dump(res, f, indent=1)
    return res


def _fit(x, y):
    A = np.vstack([x, np.ones_like(x)]).T
    return np.linalg.lstsq(A, y, rcond=None)[0][0]


def analyse(res, lo=0.1, hi=0.5):
    """E (from the stress and the gauge axial strain), E_platen (platen strain), nu (gauge
    field), peak stress and platen strain at the peak, over the pre-peak points with
    lo*peak <= stress <= hi*peak; in tension also G_f (J/m^2): the area under stress versus
    crack opening w = elongation - stress*gap0/E_platen (doc/model.rst), and the
    fracture work booked by the links per specimen section."""
    c = res["curve"]
    s = np.array(c["stress"])
    e = np.array(c["strain"])
    if res["kind"] != "tension":
        e = -e
    ea = np.array(c["eps_axial"])
    el = np.array(c["eps_lateral"])
    ip = int(np.argmax(s))
    peak = float(s[ip])
    sel = np.arange(len(s)) <= ip
    sel &= (s >= lo * peak) & (s <= hi * peak)
    if sel.sum() < 3:   # too few points: take the first pre-peak points
        sel = np.zeros(len(s), bool)
        sel[:max(3, ip // 2)] = True
    out = {"peak": peak, "strain_at_peak": float(e[ip]),
           "E_platen": float(_fit(e[sel], s[sel]))}
    sgn = 1.0 if res["kind"] == "tension" else -1.0
    if res["kind"] != "brazilian" and np.isfinite(ea[sel]).all():
        out["E"] = float(_fit(sgn * ea[sel], s[sel]))
        out["nu"] = float(-_fit(ea[sel], el[sel]))
    if res["kind"] == "tension":
        elong = e * res["gap0"]
        w = elong - s * res["gap0"] / out["E_platen"]
        # trapezoidal area under stress(w) (w starts at 0; the tail below the stop level is
        # left out and reported)
        out["Gf"] = trapezoid(s, w)
        out["Gf_tail_stress"] = float(s[-1] / peak)
        out["Gf_links"] = float(c["w_fracture"][-1] / res["area"])
    return out


def failure_mode(breaks_file, x0, xfinal, axis):
    """Where and how the links broke. Returns counts by mode (tension/shear), the mean
    |cos| between the broken links and the load axis (0.5 for isotropic orientations; towards 1
    for a crack normal to the load, towards 0 for splitting parallel to it), the spread of the
    break positions along the axis (standard deviation / specimen length) and, for the largest
    group of breaks, the normal of the best-fit plane (smallest principal axis of the positions)."""
    from .io import read_breaks
    b = read_breaks(breaks_file)
    if b.size == 0:
        return {"n": 0}
    b = np.atleast_2d(b)
    ev = b[:, 3]
    brk = b[ev < 2.5]
    n = len(brk)
    out = {"n": int(n), "tension": int((ev == 1).sum()), "shear": int((ev == 2).sum())}
    if n < 3:
        return out
    i1 = brk[:, 0].astype(int) - 1
    i2 = brk[:, 1].astype(int) - 1
    dx = x0[i2] - x0[i1]
    nrm = dx / np.linalg.norm(dx, axis=1)[:, None]
    out["mean_abs_cos_axis"] = float(np.mean(np.abs(nrm[:, axis])))
    pos = brk[:, 4:7]
    L = x0[:, axis].max() - x0[:, axis].min()
    out["axial_spread"] = float(np.std(pos[:, axis]) / L)
    # localisation: fraction of the breaks in the densest axial band of width L/8
    z = pos[:, axis]
    edges = np.linspace(x0[:, axis].min(), x0[:, axis].max(), 65)
    cnt = np.histogram(z, edges)[0]
    band = np.convolve(cnt, np.ones(8, int), "valid")
    out["band_fraction"] = float(band.max() / n)
    out["band_fraction_L4"] = float(np.convolve(cnt, np.ones(16, int), "valid").max() / n)
    cov = np.cov((pos - pos.mean(axis=0)).T)
    w, v = np.linalg.eigh(cov)
    out["plane_normal"] = [float(t) for t in v[:, 0]]
    out["plane_normal_cos_axis"] = float(abs(v[axis, 0]))
    return out


def plot(results, path, title=None, labels=None):
    """PNG of the stress-strain curves of one or more results (same kind)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    if isinstance(results, dict):
        results = [results]
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for k, r in enumerate(results):
        c = r["curve"]
        e = np.array(c["strain"])
        if r["kind"] != "tension":
            e = -e
        lab = labels[k] if labels else f"{r['kind']} (peak {r['peak'] / 1e6:.2f} MPa)"
        ax.plot(e * 1e3, np.array(c["stress"]) / 1e6, label=lab)
    kind = results[0]["kind"]
    ax.set_xlabel("platen strain (1e-3)" if kind != "brazilian" else "closing / diameter (1e-3)")
    ax.set_ylabel("splitting stress 2P/(pi D t) (MPa)" if kind == "brazilian" else "stress (MPa)")
    ax.set_title(title or kind)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path
