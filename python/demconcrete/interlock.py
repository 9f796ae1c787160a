"""Shear transfer across a crack (aggregate interlock): the DEM's crack against Walraven and
Reinhardt's relations.

    python3 -m demconcrete.interlock --data prism_1.data --params ../common/c30_37_slab.in \\
        --w 2e-4 5e-4 --fcc 45e6 --workdir il --out interlock.json

runs examples/calibration/in.interlock (a prism without links across its mid-height plane, the
crack opened to the width w, then slid at that width) and tabulates the shear and normal
stresses the crack transmits against

- Walraven and Reinhardt (1981), "Theory and experiments on the mechanical behaviour of cracks
  in plain and reinforced concrete subjected to shear loading", Heron 26(1A); the fit of their
  push-off tests on gravel concrete at constant crack width (also in J. C. Walraven, J. Struct.
  Div. ASCE 107 (1981) 2245-2270):
  tau = -f_cc/30 + [1.8 w^-0.80 + (0.234 w^-0.707 - 0.20) f_cc] delta,
  sigma = -f_cc/20 + [1.35 w^-0.63 + (0.191 w^-0.552 - 0.15) f_cc] delta, both >= 0,
  f_cc the cube strength (MPa), w the crack width and delta the slip (mm).

The links of the two halves get strengths a thousand times the set's (their stiffnesses and
the contacts are the set's): the crack alone is measured, as in the tests, whose push-off
specimens are reinforced to stay intact. Between the clamped platens each half is a short
beam that carries the crack's shear force in bending as well (at tau = 2 MPa about 11 MPa of
bending tension at the platens of the 0.2 m prism): halves of the concrete itself would break
there, not at the crack."""
import json
import os

HOLDER_FACTOR = 1000.0


def walraven(w, delta, fcc):
    """(tau, sigma) in Pa transmitted by a crack of width w [m] at the slip delta [m] in concrete
    of cube strength fcc [Pa] (Walraven and Reinhardt 1981); sigma > 0 is the compression that
    holds the crack at w."""
    if not w > 0:
        raise ValueError(f"the relations need a crack width w > 0, got {w}")
    if delta < 0:
        raise ValueError(f"the slip delta is >= 0, got {delta}")
    wm, dm, f = 1e3 * w, 1e3 * delta, 1e-6 * fcc
    tau = -f / 30 + (1.8 * wm ** -0.80 + (0.234 * wm ** -0.707 - 0.20) * f) * dm
    sig = -f / 20 + (1.35 * wm ** -0.63 + (0.191 * wm ** -0.552 - 0.15) * f) * dm
    return 1e6 * max(tau, 0.0), 1e6 * max(sig, 0.0)


def holder_params(params, path, factor=HOLDER_FACTOR):
    """A copy of the parameter file with the links' T and C0 times factor (elastic holders)."""
    from . import virtual_tests as vt
    c = vt.read_coeff(params).split()
    c[3] = f"{float(c[3]) * factor:.6g}"
    c[4] = f"{float(c[4]) * factor:.6g}"
    vt.write_with_coeff(params, path, " ".join(c))
    return path


def run(data, params, w, out, slip=2e-3, variables=None):
    """One in.interlock run (LAMMPS Python module, this process); the rows of out/load.csv."""
    from .io import read_timeseries
    from .virtual_tests import open_script
    out = os.path.abspath(out)
    var = {"data": os.path.abspath(data), "params": os.path.abspath(params), "w": w, "slip": slip,
           "out": out}
    var.update(variables or {})
    open_script("in.interlock", var, out + ".log").close()
    return read_timeseries(os.path.join(out, "load.csv"))


def compare(ts, w, fcc, slips):
    """Rows {'slip', 'w', 'tau', 'sigma', 'tau_wr', 'sigma_wr'} at the first record past each
    slip [m] (the crack's own width and slip, in.interlock), with the relations at that width."""
    import numpy as np
    s = np.asarray(ts["slip"])
    rows = []
    for d in slips:
        idx = np.nonzero(s >= d)[0]
        if len(idx) == 0:
            continue
        i = int(idx[0])
        wi = float(ts["w"][i])
        t_wr, s_wr = walraven(max(wi, 1e-6), float(s[i]), fcc)
        rows.append({"slip": float(s[i]), "w": wi, "tau": float(ts["tau"][i]),
                     "sigma": float(ts["sigma"][i]), "tau_wr": t_wr, "sigma_wr": s_wr,
                     "links_softening_or_broken": int(ts["links"][0] - ts["links"][i])})
    return rows


def table(rows, w):
    lines = [f"crack opened to {1e3 * w:.2f} mm:", "",
             "| slip | crack width | tau (DEM) | tau (Walraven-Reinhardt) | sigma (DEM) | "
             "sigma (Walraven-Reinhardt) | links no longer intact |",
             "| --- | --- | --- | --- | --- | --- | --- |"]
    for r in rows:
        lines.append(f"| {1e3 * r['slip']:.2f} mm | {1e3 * r['w']:.3f} mm | {r['tau'] / 1e6:.2f} MPa | "
                     f"{r['tau_wr'] / 1e6:.2f} MPa | {r['sigma'] / 1e6:.2f} MPa | {r['sigma_wr'] / 1e6:.2f} MPa | "
                     f"{r['links_softening_or_broken']} |")
    return "\n".join(lines)


def main(argv=None):
    import argparse
    p = argparse.ArgumentParser(prog="python3 -m demconcrete.interlock",
                                description="shear transfer across a crack against Walraven and Reinhardt (1981)")
    p.add_argument("--data", required=True, help="specimen data file (a prism of make_specimen.sh)")
    p.add_argument("--params", required=True, help="parameter file of the concrete")
    p.add_argument("--w", type=float, nargs="+", required=True, help="crack widths (m)")
    p.add_argument("--fcc", type=float, required=True,
                   help="mean cube strength of the concrete (Pa), which the relations take (C30/37: about 45e6)")
    p.add_argument("--slip", type=float, default=2e-3, help="platen slip at the end (m)")
    p.add_argument("--workdir", default="interlock")
    p.add_argument("--out", default="interlock.json")
    a = p.parse_args(argv)
    if not a.fcc > 1e6:
        p.error(f"--fcc is a cube strength in Pa (C30/37: about 45e6), got {a.fcc}")
    os.makedirs(a.workdir, exist_ok=True)
    params = holder_params(a.params, os.path.join(a.workdir, "holders.in"))
    res = {}
    for w in a.w:
        ts = run(a.data, params, w, os.path.join(a.workdir, f"w_{w:g}"), slip=a.slip)
        rows = compare(ts, w, a.fcc, [1e-4 * k for k in range(1, 21)])
        print(table(rows, w) + "\n")
        res[f"{w:g}"] = rows
    with open(a.out, "w") as f:
        json.dump({"params": os.path.abspath(a.params), "fcc": a.fcc, "rows": res}, f, indent=1)
    return res


if __name__ == "__main__":
    main()
