#!/usr/bin/env python3
"""Summary of a slab-impact run (in.slab's results/ folder), made with the demconcrete package:
  summary.json   residual velocities of the impactor and of the plug, maximum penetration, links
                 broken by mode, damaged volume, perforation (a hole through the slab), scabbing
                 and spalling, energy balance, DE and link counts
  pictures       damage on the top and bottom faces and in the mid-section, crack patterns
                 (broken links projected on the bottom and top faces and on the mid-section),
                 impactor velocity and penetration, broken links, energy audit and balance (PNG)
  vtk/           the DE and link snapshots as binary VTK XML files with their physical times:
                 des.pvd (DEs as points) and links.pvd (links as lines), for ParaView
  report.md, report.html   one page with all of them
  usage: summarize.py [results-dir] [--no-vtk]"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import demconcrete as dc  # noqa: E402

THICKNESS = 0.1        # slab thickness (m); its faces are z = 0 and z = 0.1
R_IMPACTOR = 0.12      # impactor radius (m)
G = 9.81
CONCRETE, STEEL, IMPACTOR = 1, 2, 3


def geometry(res):
    """The scene's dimensions: results/geometry.json, which in.slab writes (slab plan size and
    thickness, the impactor's width and half height), else the default scene."""
    g = {"slab_lx": 1.0, "slab_ly": 1.0, "thickness": THICKNESS, "impactor_d": 2 * R_IMPACTOR,
         "impactor_half_height": R_IMPACTOR}
    path = os.path.join(res, "geometry.json") if res else None
    if path and os.path.exists(path):
        g.update(json.load(open(path)))
    return g


def outcome(first, last, links, g=None):
    """Perforation, residual velocities, plug, scabbing and spalling of one snapshot (g: the
    scene's dimensions, default the default scene)."""
    g = g or geometry(None)
    return dc.impact_outcome(first, last, links, g["thickness"], (0.5 * g["slab_lx"], 0.5 * g["slab_ly"]),
                             0.5 * g["impactor_d"], impactor_types=[IMPACTOR], slab_types=[CONCRETE, STEEL],
                             concrete_types=[CONCRETE], impactor_half_height=g["impactor_half_height"])


def summarize(res):
    g = geometry(res)
    ts = dc.read_timeseries(os.path.join(res, "timeseries.csv"))
    breaks = dc.read_breaks(os.path.join(res, "breaks.dump"))
    des_files = dc.dump_files(res, "des")
    link_files = dc.dump_files(res, "links")
    _, first = dc.read_snapshot(des_files[0][1])
    step, last = dc.read_snapshot(des_files[-1][1])
    _, links0 = dc.read_snapshot(link_files[0][1])
    typ = last["type"].astype(int)
    conc = typ == CONCRETE
    damage = last["damage"]
    mass = last["mass"] if "mass" in last else np.full(len(last["id"]), np.nan)

    ke0 = float(ts["ke"][0])
    balance = dc.energy_balance_series(ts)
    imax = int(np.argmax(ts["penetration"]))
    # the supports' summed upward force on the slab (time series written before it lack it)
    ipeak = int(np.argmax(ts["reaction"])) if "reaction" in ts else None
    dmax = float(np.max(ts["deflection"]))
    modes = dc.breaks_by_mode(breaks)
    # perforation, plug, scabbing and spalling from the fragments (demconcrete.impact): the last
    # snapshot, and the first snapshot at which the slab was perforated
    links_at = dict(link_files)
    out = outcome(first, last, dc.read_snapshot(links_at[step])[1], g)
    perf_step = None
    if out["perforation"]:
        for st, path in des_files:
            if st in links_at and outcome(first, dc.read_snapshot(path)[1],
                                          dc.read_snapshot(links_at[st])[1], g)["perforation"]:
                perf_step = st
                break
    s = {
        "time_s": float(ts["time"][-1]),
        "steps": int(step),
        "counts": {"des": int(len(typ)), "concrete": int(conc.sum()), "steel": int((typ == STEEL).sum()),
                   "impactor": int((typ == IMPACTOR).sum()), "links_initial": int(len(links0["id1"]))},
        "impactor_mass_kg": float(mass[typ == IMPACTOR].sum()),
        "impactor_initial_velocity_m_s": float(ts["vz_impactor"][0]),
        "impactor_initial_ke_J": ke0,
        "equivalent_drop_height_m": float(ts["vz_impactor"][0] ** 2 / (2 * G)),
        "impactor_centre_drop_m": float(ts["z_impactor"][0] - ts["z_impactor"].min()),
        "max_penetration_m": float(ts["penetration"][imax]),
        "max_penetration_time_s": float(ts["time"][imax]),
        "final_penetration_m": float(ts["penetration"][-1]),
        "max_bottom_centre_displacement_m": dmax,
        "links_broken": modes,
        "links_broken_thermo": {"tension": int(ts["broken_tension"][-1]), "shear": int(ts["broken_shear"][-1]),
                                "separated": int(ts["separated"][-1])},
        "damaged_volume_m3": dc.damaged_volume(last["radius"][conc], damage[conc], 0.5),
        "damaged_fraction": float(dc.damaged_volume(last["radius"][conc], damage[conc], 0.5) /
                                  dc.damaged_volume(last["radius"][conc], np.ones(conc.sum()), 0.5)),
        **out,
        "impactor_residual_velocity_m_s": float(ts["vz_impactor"][-1]),    # vcm, full precision
        # the first snapshot (every dump_every steps) that shows the perforation; the time
        # series has a row every 50 steps from step 0
        "perforation_step": perf_step,
        "perforation_time_s": (float(ts["time"][min(perf_step // 50, len(ts["time"]) - 1)])
                               if perf_step is not None else None),
        "energy_balance_relative": float(balance[-1]),
        "energy_balance_max_relative": float(np.max(np.abs(balance))),
        "energy_terms_J": {n: float(ts[n][-1]) for n in ("e_links", "e_contacts", "w_fracture", "w_friction",
                                                          "w_damping", "ke", "ke_rot", "w_plastic")},
        "gravity_work_J": float(ts["e_gravity"][0] - ts["e_gravity"][-1]),
        "support_reaction_peak_N": float(ts["reaction"][ipeak]) if ipeak is not None else None,
        "support_reaction_peak_time_s": float(ts["time"][ipeak]) if ipeak is not None else None,
    }
    return s, ts, breaks, balance, last, des_files, link_files


def pictures(res, s, ts, breaks, balance, last):
    from demconcrete import plot
    t_ms = f"t = {s['time_s'] * 1e3:.2f} ms"
    typ = last["type"].astype(int)
    conc = typ == CONCRETE
    g = geometry(res)
    lx, ly, h = g["slab_lx"], g["slab_ly"], g["thickness"]
    face = (0, lx, 0, ly)
    top = (h - 0.025, h + 0.9)                        # the outer 25 mm of the faces
    midband = (0.5 * ly - 0.03, 0.5 * ly + 0.03)       # the mid-section
    sect = (0, lx, -0.3, max(0.3, h + 0.2))
    mid = f"(y = {0.5 * ly:g} m)"
    # the faces and the mid-section, for the damage maps and the crack patterns alike
    views = (("bottom", "z", (-1.0, 0.025), ("x (m)", "y (m)"), face),
             ("top", "z", top, ("x (m)", "y (m)"), face),
             ("section", "y", midband, ("x (m)", "z (m)"), sect))
    pics = {}
    for name, axis, band, labels, ext in views:
        a, b, d = dc.damage_map(last, axis, band, select=conc)
        others = []
        if name == "section":
            ia, ib, _ = dc.damage_map(last, axis, band, select=typ == IMPACTOR)
            sa, sb, _ = dc.damage_map(last, axis, band, select=typ == STEEL)
            others = [(ia, ib, "tab:blue", "impactor"), (sa, sb, "tab:green", "steel")]
        path = os.path.join(res, f"damage_{name}.png")
        plot.damage_map(a, b, d, path=path, labels=labels, extent=ext, others=others,
                        title=f"damage, {name} {'face' if name != 'section' else mid}, {t_ms}",
                        figsize=(6, 5.2) if name != "section" else (9, 5),
                        size=None if name != "section" else 6)
        pics[f"damage_{name}"] = path
    for name, axis, band, labels, ext in views:
        pts = {m: dc.crack_pattern(breaks, axis, band, modes=[k]) for k, m in dc.MODES.items()}
        path = os.path.join(res, f"cracks_{name}.png")
        plot.crack_pattern(pts, path=path, labels=labels, extent=ext,
                           title=f"broken links, {name} {'face' if name != 'section' else mid}",
                           figsize=(6, 5.2) if name != "section" else (9, 5))
        pics[f"cracks_{name}"] = path
    path = os.path.join(res, "impactor.png")
    plot.impactor(ts, path=path)
    pics["impactor"] = path
    path = os.path.join(res, "broken_links.png")
    plot.timeseries(ts["time"], {"tension": ts["broken_tension"], "shear": ts["broken_shear"],
                                 "remnants separated": ts["separated"],
                                 "softening (intact)": ts["softening"]},
                    path=path, ylabel="links", title="broken links")
    pics["broken_links"] = path
    path = os.path.join(res, "energy.png")
    plot.energy(ts, balance, path=path)
    pics["energy"] = path
    return pics


def write_vtk(res, des_files, link_files):
    """vtk/des_STEP.vtp, vtk/links_STEP.vtp, vtk/des.pvd and vtk/links.pvd; the times are the
    dumps' (in.slab writes them), else those of the thermo output in log.lammps"""
    out = os.path.join(res, "vtk")
    log = next((p for p in (os.path.join(res, "log.lammps"), os.path.join(res, "..", "log.lammps"))
                if os.path.exists(p)), None)
    return dc.write_vtk_series(out, [p for _, p in des_files], [p for _, p in link_files], log=log)


def rows(s):
    b, c = s["links_broken"], s["counts"]
    return [
        ("DEs (concrete / steel / impactor), initial links",
         f"{c['des']:,} ({c['concrete']:,} / {c['steel']:,} / {c['impactor']:,}), {c['links_initial']:,}"),
        ("impactor", f"{s['impactor_mass_kg']:.1f} kg at {-s['impactor_initial_velocity_m_s']:.1f} m/s "
                     f"(fall of {s['equivalent_drop_height_m']:.1f} m), {s['impactor_initial_ke_J']:.0f} J"),
        ("impactor residual velocity", f"{s['impactor_residual_velocity_m_s']:.2f} m/s"),
        ("plug (the heaviest fragment punched through more than half the thickness)",
         f"{s['plug_mass_kg']:.2f} kg at {s['plug_velocity_m_s']:.2f} m/s" if s["plug"] else "none"),
        ("maximum penetration (at)", f"{s['max_penetration_m'] * 1e3:.1f} mm ({s['max_penetration_time_s'] * 1e3:.2f} ms)"),
        ("max bottom-centre displacement", f"{s['max_bottom_centre_displacement_m'] * 1e3:.1f} mm"),
        ("links broken in tension / shear / remnants separated", f"{b['tension']:,} / {b['shear']:,} / {b['separated']:,}"),
        ("damaged volume (concrete DEs with damage >= 0.5)",
         f"{s['damaged_volume_m3'] * 1e3:.2f} litres ({100 * s['damaged_fraction']:.1f} % of the slab's concrete DE volume)"),
        ("scabbing (fragments ejected from the bottom face, the plug aside)",
         f"{'yes' if s['scabbing'] else 'no'} ({s['scabbed_mass_kg']:.2f} kg"
         + (f", fastest {s['scabbed_max_speed_m_s']:.1f} m/s)" if s["scabbing"] else ")")),
        ("spalling (fragments ejected from the top face)",
         f"{'yes' if s['spalling'] else 'no'} ({s['spalled_mass_kg']:.2f} kg)"),
        ("perforation (a hole through the slab, left by the impactor or the plug)",
         (f"yes, by the {s['perforated_by']}, seen at {s['perforation_time_s'] * 1e3:.2f} ms"
          if s["perforation"] else "no") + f"; hole: {'yes' if s['hole'] else 'no'}"),
        ("energy balance (relative to the impact energy): end / largest",
         f"{s['energy_balance_relative']:.2e} / {s['energy_balance_max_relative']:.2e}"),
    ]


IMAGES = [("damage_top", "damage, top face"), ("damage_bottom", "damage, bottom face"),
          ("cracks_top", "broken links, top face"), ("cracks_bottom", "broken links, bottom face"),
          ("damage_section", "damage, mid-section"), ("cracks_section", "broken links, mid-section"),
          ("impactor", "impactor velocity and penetration"), ("broken_links", "broken links against time"),
          ("energy", "energy audit and balance")]


def write_report(res, s, pics):
    title = f"Slab impact: {s['time_s'] * 1e3:.2f} ms after a {-s['impactor_initial_velocity_m_s']:.1f} m/s impact"
    terms = ", ".join(f"{k} {v:.1f}" for k, v in s["energy_terms_J"].items())
    md = [f"# {title}", "", "| quantity | value |", "| --- | --- |"]
    md += [f"| {k} | {v} |" for k, v in rows(s)]
    md += ["", f"Energy terms at the end (J): {terms}; work of gravity {s['gravity_work_J']:.1f} J.", ""]
    html = ["<!DOCTYPE html><html><head><meta charset='utf-8'><title>Slab impact</title>",
            "<style>body{font-family:sans-serif;max-width:1400px;margin:auto}img{width:32%;margin:0.3%}"
            "table{border-collapse:collapse}td{border:1px solid #ccc;padding:2px 8px}</style></head><body>",
            f"<h1>{title}</h1><table>"]
    html += [f"<tr><td>{k}</td><td>{v}</td></tr>" for k, v in rows(s)]
    html += ["</table>", f"<p>Energy terms at the end (J): {terms}; work of gravity {s['gravity_work_J']:.1f} J.</p><div>"]
    line = []
    for key, alt in IMAGES:
        if key in pics:
            line.append(f"![{alt}]({os.path.basename(pics[key])})")
            html.append(f"<img src='{os.path.basename(pics[key])}' alt='{alt}' title='{alt}'>")
        if len(line) == 2 or key == IMAGES[-1][0]:
            md += [" ".join(line), ""]
            line = []
    html += ["</div></body></html>"]
    with open(os.path.join(res, "report.md"), "w") as f:
        f.write("\n".join(md))
    with open(os.path.join(res, "report.html"), "w") as f:
        f.write("\n".join(html))


def main(res, vtk=True):
    s, ts, breaks, balance, last, des_files, link_files = summarize(res)
    with open(os.path.join(res, "summary.json"), "w") as f:
        json.dump(s, f, indent=1)
    try:
        pics = pictures(res, s, ts, breaks, balance, last)
    except ImportError:           # no matplotlib: summary and report without pictures
        pics = {}
    if vtk:
        write_vtk(res, des_files, link_files)
    write_report(res, s, pics)
    return s


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    print(json.dumps(main(args[0] if args else "results", vtk="--no-vtk" not in sys.argv), indent=1))
