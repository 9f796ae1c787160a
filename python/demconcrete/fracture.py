"""Fracture energy from the notched-beam test (examples/calibration/in.notched_beam), as RILEM
TC 50-FMC (1985) defines it: G_F = W / A_lig, W the work of the load over the load-point
displacement until the beam is broken, A_lig = b (d - a0) the ligament's area. The DEM test
has no gravity, so RILEM's weight term (m g delta_0) is zero and W is the whole work.

A run stops at a finite displacement delta_end with a small load left on the tail; its work
beyond delta_end is estimated with the tail P ~ A / delta^2 of a softening beam (Elices, Guinea
and Planas 1992, "Measurement of the fracture energy using three-point bend tests: Part 3 -
influence of cutting the P-delta tail", Mater. Struct. 25:327-334): W_tail = A / delta_end,
A fitted on the last part of the curve."""
import os

import numpy as np

from .curves import trapezoid, unbalance_at_peak


def notched_beam(folder_or_csv, ligament_area, tail_from=0.5):
    """{'peak_load', 'disp_at_peak', 'W_measured', 'W_tail', 'G_F', 'G_F_measured', 'tail_load_ratio',
    'unbalance_at_peak'} from a run's load.csv. tail_from: the tail fit uses the points beyond
    this fraction of the final displacement where the load has fallen below 1/3 of the peak."""
    from .io import read_timeseries
    path = folder_or_csv
    if os.path.isdir(path):
        path = os.path.join(path, "load.csv")
    ts = read_timeseries(path)
    u, P = ts["disp"], ts["load"]
    k = int(np.argmax(P))
    W = trapezoid(P, u)
    # the tail P = A / u^2 by least squares on the last points past the peak
    sel = (np.arange(len(u)) > k) & (u >= tail_from * u[-1]) & (P < P[k] / 3.0) & (P > 0)
    W_tail = 0.0
    A = None
    if sel.sum() >= 3:
        g = 1.0 / u[sel] ** 2
        A = float(np.dot(g, P[sel]) / np.dot(g, g))
        W_tail = A / u[-1]
    unbalance = unbalance_at_peak(P, ts["reaction"], k) if "reaction" in ts else None
    return {"peak_load": float(P[k]), "disp_at_peak": float(u[k]), "final_disp": float(u[-1]),
            "tail_load_ratio": float(P[-1] / P[k]), "W_measured": W, "W_tail": W_tail,
            "tail_A": A, "G_F_measured": W / ligament_area, "G_F": (W + W_tail) / ligament_area,
            "ligament_area": ligament_area, "unbalance_at_peak": unbalance,
            "w_fracture_links": float(ts["w_fracture"][-1]) if "w_fracture" in ts else None,
            # the local damping's share of the load's work (a numerical dissipation of the
            # quasi-static method, not fracture): G_F without it
            "w_damping": float(ts["w_damping"][-1]) if "w_damping" in ts else None,
            "G_F_without_damping": ((W + W_tail - float(ts["w_damping"][-1])) / ligament_area
                                    if "w_damping" in ts else None)}


def link_constants(coeff):
    """{'E_mu', 'rs', 'T', 'zeta'} of a concrete link's coefficients (the concrete_coeff string
    of a parameter file: 'micro E_mu rs T C0 phi_i phi_c zeta ...' or 'macro E nu T C0 phi_i
    phi_c zeta [hentz a b c] ...'); macro is converted with the inverted Hentz relations of
    bond_style dem/concrete (rs = (1 - a nu)/(1 + nu), E_mu = E (a + rs)/(b + c rs), defaults
    a, b, c = 2.5, 2.0, 2.65)."""
    w = coeff.split()
    E, x, T, zeta = float(w[1]), float(w[2]), float(w[3]), float(w[7])
    if w[0] == "micro":
        return {"E_mu": E, "rs": x, "T": T, "zeta": zeta}
    if w[0] != "macro":
        raise ValueError(f"{coeff!r}: neither micro nor macro")
    a, b, c = (float(v) for v in w[w.index("hentz") + 1:w.index("hentz") + 4]) if "hentz" in w else (2.5, 2.0, 2.65)
    rs = (1 - a * x) / (1 + x)
    return {"E_mu": E * (a + rs) / (b + c * rs), "rs": rs, "T": T, "zeta": zeta}


def broken_link_energy(data, breaks, coeff, mode=1, surface="min"):
    """The energy the links broken in one mode (default 1, tension) took to break, each its
    whole envelope G_link = 0.5 T S (1 + zeta) T D0 / E_mu (bond_style dem/concrete without the
    rate option; S = pi min(R)^2, or pi ((Ri+Rj)/2)^2 with surface='mean'; D0 the distance in
    the data file, where create_links made the links). data: the data file; breaks: the
    breaks/local dump; coeff: the concrete_coeff string. Returns (number of links, J). Set
    against the test's link fracture work (compute dem/energy), it separates the energy of the
    crack, the links that broke, from that of the links that softened and did not break."""
    from .io import read_breaks, read_data_atoms
    k = link_constants(coeff)
    at = read_data_atoms(data)
    b = read_breaks(breaks)
    b = b[b[:, 3] == mode]
    i = np.searchsorted(at["id"], b[:, 0].astype(int))
    j = np.searchsorted(at["id"], b[:, 1].astype(int))
    ri, rj = at["radius"][i], at["radius"][j]
    r = np.minimum(ri, rj) if surface == "min" else 0.5 * (ri + rj)
    D0 = np.linalg.norm(at["x"][i] - at["x"][j], axis=1)
    G = 0.5 * k["T"] ** 2 * (1 + k["zeta"]) * np.pi * r ** 2 * D0 / k["E_mu"]
    return int(len(b)), float(G.sum())


def ligament_area_from_log(log):
    """The ligament area in.notched_beam prints ('in.notched_beam: ligament_area A m2')."""
    with open(log) as f:
        for line in f:
            if line.startswith("in.notched_beam: ligament_area"):
                return float(line.split()[2])
    raise ValueError(f"{log}: no 'in.notched_beam: ligament_area' line (not an in.notched_beam log?)")


def main(argv=None):
    import argparse
    import json
    p = argparse.ArgumentParser(prog="python3 -m demconcrete.fracture",
                                description="G_F of a notched-beam run (in.notched_beam)")
    p.add_argument("folder", help="the run's output folder (load.csv)")
    p.add_argument("--log", help="its LAMMPS log (for the ligament area); default FOLDER/../log.lammps")
    p.add_argument("--ligament-area", type=float)
    p.add_argument("--target", type=float, help="target G_F (J/m2), for the ratio")
    a = p.parse_args(argv)
    area = a.ligament_area or ligament_area_from_log(a.log or os.path.join(a.folder, "log.lammps"))
    r = notched_beam(a.folder, area)
    print(f"peak load {r['peak_load']:.1f} N at {1e6 * r['disp_at_peak']:.1f} um; load left at the end "
          f"{100 * r['tail_load_ratio']:.1f} % of the peak at {1e3 * r['final_disp']:.3f} mm")
    print(f"G_F = {r['G_F']:.1f} J/m2 (measured part {r['G_F_measured']:.1f}, tail {r['W_tail'] / area:.1f}); "
          f"link fracture work / ligament {r['w_fracture_links'] / area:.1f} J/m2")
    if r["w_damping"] is not None:
        print(f"local damping took {r['w_damping'] / area:.1f} J/m2 of the work: G_F without it "
              f"{r['G_F_without_damping']:.1f} J/m2")
    if a.target:
        print(f"G_F / target = {r['G_F'] / a.target:.3f}")
    with open(os.path.join(a.folder, "fracture.json"), "w") as f:
        json.dump(r, f, indent=1)
    return r


if __name__ == "__main__":
    main()
