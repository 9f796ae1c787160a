#!/usr/bin/env python3
"""Summary of a slab-impact run (in.slab's results/ folder): results/summary.json with the
impactor's residual velocity and maximum penetration, links broken by mode, damaged volume,
scabbing/perforation flags and the energy balance, PNG maps of the damage on the top and
bottom faces and in the mid-section (matplotlib, from the last per-DE dump), and report.md, a
one-page report showing them together.
  usage: summarize.py [results-dir]"""
import glob
import json
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "python"))
import demconcrete as dc  # noqa: E402


def main(res):
    ts = np.loadtxt(os.path.join(res, "timeseries.txt"), skiprows=1, ndmin=2)
    cols = open(os.path.join(res, "timeseries.txt")).readline().split()
    c = {n: ts[:, k] for k, n in enumerate(cols)}
    breaks = dc.read_breaks(os.path.join(res, "breaks.dump"))
    dumps = sorted(glob.glob(os.path.join(res, "des.*.dump")), key=lambda p: int(re.findall(r"\.(\d+)\.dump$", p)[0]))
    step, last = dc.read_dump(dumps[-1])[-1]
    slab = (last["type"] != 3)
    damage = last["c_A[1]"]
    z = last["z"]
    # the impactor's lowest point against the slab's initial top face (z = 0.1 m)
    # compute dem/energy does not include gravity: fix gravity gives its potential energy
    e0 = c["total"][0] + c["e_gravity"][0]
    e1 = c["total"][-1] + c["e_gravity"][-1]
    summary = {
        "time_s": float(c["time"][-1]),
        "impactor_initial_velocity_m_s": float(c["vz_impactor"][0]),
        "impactor_residual_velocity_m_s": float(c["vz_impactor"][-1]),
        "impactor_centre_drop_m": float(c["z_impactor"][0] - c["z_impactor"].min()),
        "links_broken": dc.breaks_by_mode(breaks),
        "links_broken_thermo": {"tension": int(c["broken_tension"][-1]), "shear": int(c["broken_shear"][-1])},
        "damaged_volume_m3": dc.damaged_volume(last["radius"][slab], damage[slab], 0.5),
        "scabbing": bool(np.any((z[slab] < -0.01))),
        "perforation": bool(c["z_impactor"][-1] < 0.0),
        "energy_balance_relative": float((e1 - e0) / c["ke"][0]),
        "energy_terms_J": {n: float(c[n][-1]) for n in ("e_links", "e_contacts", "w_fracture", "w_friction",
                                                          "w_damping", "ke", "ke_rot", "w_plastic")},
    }
    with open(os.path.join(res, "summary.json"), "w") as f:
        json.dump(summary, f, indent=1)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        x, y = last["x"], last["y"]
        for name, sel, a, b in (("bottom", slab & (z < 0.03), x, y), ("top", slab & (z > 0.07), x, y),
                                ("section", slab & (np.abs(y - 0.5) < 0.03), x, z)):
            fig, ax = plt.subplots(figsize=(6, 6 if name != "section" else 2.5))
            sc = ax.scatter(a[sel], b[sel], c=damage[sel], s=4, cmap="inferno_r", vmin=0, vmax=1)
            fig.colorbar(sc, ax=ax, label="damage")
            ax.set_aspect("equal")
            ax.set_title(f"damage, {name}, t = {summary['time_s'] * 1e3:.2f} ms")
            fig.savefig(os.path.join(res, f"damage_{name}.png"), dpi=100)
            plt.close(fig)
        fig, ax = plt.subplots()
        ax.plot(c["time"] * 1e3, c["vz_impactor"])
        ax.set_xlabel("time (ms)")
        ax.set_ylabel("impactor velocity (m/s)")
        fig.savefig(os.path.join(res, "impactor_velocity.png"), dpi=100)
        plt.close(fig)
    except ImportError:
        pass
    write_report(res, summary)
    return summary


def write_report(res, s):
    b = s["links_broken"]
    lines = [
        "# Slab impact: summary",
        "",
        f"Simulated time {s['time_s'] * 1e3:.2f} ms. Impactor {s['impactor_initial_velocity_m_s']:.1f} m/s -> "
        f"{s['impactor_residual_velocity_m_s']:.2f} m/s; its centre went down {s['impactor_centre_drop_m'] * 1e3:.1f} mm.",
        "",
        "| quantity | value |",
        "| --- | --- |",
        f"| links broken in tension / shear / remnants separated | {b['tension']} / {b['shear']} / {b['separated']} |",
        f"| damaged volume (DEs with damage >= 0.5) | {s['damaged_volume_m3'] * 1e3:.2f} litres |",
        f"| scabbing (DEs below the slab) | {'yes' if s['scabbing'] else 'no'} |",
        f"| perforation | {'yes' if s['perforation'] else 'no'} |",
        f"| energy balance (relative to the impact energy) | {s['energy_balance_relative']:.2e} |",
        "",
        "Energy terms at the end (J): " + ", ".join(f"{k} {v:.1f}" for k, v in s["energy_terms_J"].items()) + ".",
        "",
        "![damage, bottom face](damage_bottom.png) ![damage, top face](damage_top.png)",
        "",
        "![damage, mid-section](damage_section.png)",
        "",
        "![impactor velocity](impactor_velocity.png)",
        "",
    ]
    with open(os.path.join(res, "report.md"), "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    print(json.dumps(main(sys.argv[1] if len(sys.argv) > 1 else "results"), indent=1))
