"""Calibration command: packing, identification, parameter file and report in one command.

    python -m demconcrete.calibrate --fck 30 --rmin 0.007 --rmax 0.014 --gamma 1.35 \
        --size 0.2 0.2 0.4 --seed 1 --check-seeds 2 3 --out c30_37.in --report-dir report

Steps: (1) generate the prism (and, for the report, a disc and prisms of the check seeds) with
dem_specimen at the target density; (2) identify the local parameters (identify.py); (3) write
the parameter file (format of examples/common/c30_37.in); (4) with --report-dir, check the set
on fresh packings (other seeds), run the quasi-static checks (half loading rate, half damping)
and a Brazilian test, classify the failure modes, and write report.md, report.json and PNG
figures. Targets: --fck (fib MC2010 mean values) or --targets E nu sigma_c sigma_t Gf density.
"""
import argparse
import json
import os
import sys
import time

import numpy as np

from . import identify as idf
from . import virtual_tests as vt
from .io import read_data_atoms
from .specimen import generate


def _prism(workdir, seed, a, program=None, long=False):
    """The calibration prism of a seed; long: the same section and seed, twice the length (the
    second tension test of --gf-measure crack)."""
    size = (a.size[0], a.size[1], 2 * a.size[2]) if long else a.size
    path = os.path.join(workdir, f"prism_{seed}{'_long' if long else ''}.data")
    rep = generate(path, "box", size, rmin=a.rmin, rmax=a.rmax, seed=seed, gamma=a.gamma,
                   bulk_density=a.density, program=program)
    return path, rep


def _long_prisms(workdir, seeds, a, program=None):
    """The long prisms of the seeds for --gf-measure crack, else None."""
    if a.gf_measure != "crack":
        return None
    return [_prism(workdir, s, a, program, long=True)[0] for s in seeds]


def _disc(workdir, seed, a, program=None):
    path = os.path.join(workdir, f"disc_{seed}.data")
    rep = generate(path, "cylinder", a.disc, rmin=a.rmin, rmax=a.rmax, seed=seed,
                   gamma=a.gamma, bulk_density=a.density, program=program)
    return path, rep


def data_density(path, volume):
    """Mass of the DEs of a generator data file over the container volume."""
    a = read_data_atoms(path)
    return float(np.sum(a["density"] * 4.0 / 3.0 * np.pi * a["radius"] ** 3)) / volume


def check_packing(data, params, workdir, tag, targets, log, long=None):
    m, t, c = idf._measure(data, params, workdir, tag, log, long=long)
    err = idf.errors(m, targets)
    return {"data": data, "measured": m, "errors": err,
            "failure_tension": t.get("failure"), "failure_compression": c.get("failure"),
            "tension": t, "compression": c}


def failure_checks(t_fail, c_fail):
    """The criteria stated in doc/calibration.rst: tension = one crack normal to the load
    (at least 70 % of the broken links in one axial band of L/4 and a best-fit crack plane
    within 35 degrees of normal to the load); compression = splitting or shear bands (broken
    links oriented more across than along the load, mean |cos| < 0.5, and spread over the
    height, axial spread > 0.15 L)."""
    ok_t = t_fail["band_fraction_L4"] >= 0.7 and t_fail["plane_normal_cos_axis"] >= np.cos(np.radians(35))
    ok_c = c_fail["mean_abs_cos_axis"] < 0.5 and c_fail["axial_spread"] > 0.15
    return {"tension_single_crack": bool(ok_t), "compression_distributed": bool(ok_c)}


def _fmt_err(k, e):
    return f"{e:+.4f}" if k == "nu" else f"{100 * e:+.1f} %"


def _unit(k, v):
    if k == "E":
        return f"{v / 1e9:.2f} GPa"
    if k in ("sigma_c", "sigma_t"):
        return f"{v / 1e6:.2f} MPa"
    if k in ("Gf", "Gf_curve"):
        return f"{v:.1f} J/m²"
    if k == "density":
        return f"{v:.0f} kg/m³"
    return f"{v:.3f}"


def gf_measure_text(a):
    """What G_f was identified on, for the parameter file's header and the report."""
    if a.gf_measure == "crack":
        return (f"the crack's fracture energy, the tension tests' link work per section on the "
                f"{a.size[2]:g} m prism and its {2 * a.size[2]:g} m twin extrapolated to zero length")
    return f"the link work per section of the {a.size[2]:g} m prism's tension test"


def softening_keyword(words):
    """The bond_coeff keyword of --softening: "" for linear (the law's default)."""
    return "" if words == ["linear"] else "softening " + " ".join(words)


def rotation_keyword(words):
    """The bond_coeff keyword of --rotation: "" for free (the law's default)."""
    return "" if words == ["free"] else "rotation " + " ".join(words)


def link_keywords(a):
    """The links' fixed keywords (softening shape, rotation mode) that the identification keeps."""
    return " ".join(k for k in (softening_keyword(a.softening), rotation_keyword(a.rotation)) if k)


def check_arguments(ap, a):
    """Every argument checked before any work (ap.error exits with status 2 and the message)."""
    if a.fck is not None and not (5.0 <= a.fck <= 150.0):
        ap.error(f"--fck {a.fck:g}: the characteristic strength is in MPa, between 5 and 150 "
                 "(e.g. --fck 30 for C30/37)")
    if a.targets is not None:
        E, nu, sc, st, gf, rho = a.targets
        for name, v in (("E", E), ("SIGMA_C", sc), ("SIGMA_T", st), ("GF", gf), ("DENSITY", rho)):
            if not v > 0:
                ap.error(f"--targets {name} must be > 0, got {v:g}")
        if not -1.0 < nu < 0.5:
            ap.error(f"--targets NU must be in (-1, 0.5), got {nu:g}")
        if not st < sc:
            ap.error(f"--targets SIGMA_T {st:g} must be below SIGMA_C {sc:g} (both in Pa)")
    if not (0 < a.rmin <= a.rmax):
        ap.error(f"--rmin {a.rmin:g} and --rmax {a.rmax:g}: need 0 < rmin <= rmax (m)")
    if not a.gamma >= 1.0:
        ap.error(f"--gamma must be >= 1, got {a.gamma:g}")
    if not all(v > 0 for v in a.size) or not all(v > 0 for v in a.disc):
        ap.error("--size and --disc must be > 0 (m)")
    if min(a.size) < 4 * a.rmax:
        ap.error(f"--size {' '.join(f'{v:g}' for v in a.size)}: the prism must be at least 4 rmax "
                 f"= {4 * a.rmax:g} m across")
    if a.density is not None and not a.density > 0:
        ap.error(f"--density must be > 0 (kg/m3), got {a.density:g}")
    for name, v in (("--phi-i", a.phi_i), ("--phi-c", a.phi_c)):
        if not 0 <= v < 90:
            ap.error(f"{name} must be a friction angle in degrees in [0, 90), got {v:g}")
    if a.hentz is not None and not all(v > 0 for v in a.hentz):
        ap.error("--hentz a b c must be > 0")
    if a.max_iter < 1:
        ap.error(f"--max-iter must be >= 1, got {a.max_iter}")
    if a.data and not os.path.isfile(a.data):
        ap.error(f"--data {a.data}: no such file")
    if a.data and a.gf_measure == "crack":
        ap.error("--data: give --gf-measure prism (--gf-measure crack needs the prism's twin twice "
                 "as long, which a single data file does not have)")
    w = a.softening
    if w != ["linear"]:
        try:
            psi, rho = (float(v) for v in w[1:]) if w[0] == "bilinear" and len(w) == 3 else (None, None)
        except ValueError:
            psi = rho = None
        if psi is None:
            ap.error(f"--softening {' '.join(w)}: expected linear or bilinear PSI RHO (e.g. bilinear 0.2 5)")
        if not (rho > 1 and 0 < psi <= (rho - 1) / rho):
            ap.error(f"--softening bilinear {psi:g} {rho:g}: need RHO > 1 and 0 < PSI <= (RHO - 1)/RHO")
    w = a.rotation
    if w not in (["free"], ["blocked"]):
        try:
            coef = [float(v) for v in w[1:]] if w[0] == "mtl" and len(w) == 5 else None
        except ValueError:
            coef = None
        if coef is None:
            ap.error(f"--rotation {' '.join(w)}: expected free, blocked or mtl BETA_R ETA_R BETA_TW "
                     "ETA_TW (e.g. mtl 0.5 0.5 0.5 0.5)")
        if not all(v >= 0 for v in coef):
            ap.error(f"--rotation {' '.join(w)}: the moment transfer coefficients must be >= 0")


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m demconcrete.calibrate", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument("--fck", type=float, help="characteristic strength [MPa]: MC2010 targets")
    g.add_argument("--targets", type=float, nargs=6,
                   metavar=("E", "NU", "SIGMA_C", "SIGMA_T", "GF", "DENSITY"),
                   help="E [Pa] nu sigma_c [Pa] sigma_t [Pa] G_f [J/m2] density [kg/m3]")
    ap.add_argument("--data", help="use this prism data file instead of generating one")
    ap.add_argument("--rmin", type=float, default=0.007)
    ap.add_argument("--rmax", type=float, default=0.014)
    ap.add_argument("--gamma", type=float, default=1.35)
    ap.add_argument("--size", type=float, nargs=3, default=(0.2, 0.2, 0.4))
    ap.add_argument("--disc", type=float, nargs=2, default=(0.3, 0.1),
                    help="Brazilian disc diameter and thickness [m]")
    ap.add_argument("--seed", type=int, nargs="+", default=[1],
                    help="seeds of the calibration packings (the measured values are averaged)")
    ap.add_argument("--density", type=float, default=None, help="(with --fck) default 2400")
    ap.add_argument("--phi-i", type=float, default=20.0)
    ap.add_argument("--phi-c", type=float, default=30.0)
    ap.add_argument("--hentz", type=float, nargs=3, help="skip the elastic fit: a b c")
    ap.add_argument("--max-iter", type=int, default=12)
    ap.add_argument("--workdir", default="calibration_work")
    ap.add_argument("--out", required=True, help="parameter file to write")
    ap.add_argument("--name", default=None, help="name of the concrete in the file header")
    ap.add_argument("--report-dir", help="write the report (report.md, report.json, figures)")
    ap.add_argument("--report-name", default="report.md", help="file name of the report (figures get its stem as prefix)")
    ap.add_argument("--brazilian-only", action="store_true",
                    help="run only the Brazilian tests of the parameter file --out (its seeds and "
                         "check seeds, its packing arguments) and update them in the existing report")
    ap.add_argument("--check-seeds", type=int, nargs="*", default=[2])
    ap.add_argument("--program", help="dem_specimen binary")
    ap.add_argument("--gf-measure", choices=("prism", "crack"), default="prism",
                    help="what G_f is identified on: prism (default), the link work per section of "
                    "the prism's tension test; crack, that work extrapolated to zero length from "
                    "the prism and one twice as long, an estimate (linear in the length over "
                    "0.4-0.8 m only for the slab set; doc/calibration.rst)")
    ap.add_argument("--softening", nargs="+", default=["linear"], metavar="SHAPE",
                    help="the links' tensile softening: linear (default) or bilinear PSI RHO "
                    "(fib MC2010's crack law: bilinear 0.2 5); zeta is identified for it")
    ap.add_argument("--rotation", nargs="+", default=["free"], metavar="MODE",
                    help="the links' rotation mode: free (default), blocked or mtl BETA_R ETA_R "
                    "BETA_TW ETA_TW (the moment transfer law, bond_style dem/concrete); the elastic "
                    "fit and the identification run with it")
    a = ap.parse_args(argv)
    check_arguments(ap, a)
    if a.fck is not None:
        targets = idf.mc2010_targets(a.fck, density=a.density or 2400.0)
        name = a.name or f"C{a.fck:g} (fib MC2010 mean values)"
    else:
        E, nu, sc, st, gf, rho = a.targets
        targets = {"E": E, "nu": nu, "sigma_c": sc, "sigma_t": st, "Gf": gf, "density": rho}
        name = a.name or "user targets"
    a.density = targets["density"]
    os.makedirs(a.workdir, exist_ok=True)
    t0 = time.time()

    def log(s):
        print(f"[{time.time() - t0:6.0f} s] {s}", flush=True)

    if a.brazilian_only:
        return _brazilian_only(a, log)
    if a.data:
        data, rep, reps = a.data, None, []
    else:
        data, reps = [], []
        for sd in a.seed:
            d, rep = _prism(a.workdir, sd, a, a.program)
            data.append(d)
            reps.append(rep)
            log(f"prism seed {sd}: {rep['n']} DEs, solid fraction {rep['solid_fraction']:.3f}, "
                f"links per DE (bulk) {rep['links']['mean_links_bulk']:.2f}")
        rep = reps[0]
    long = None if a.data else _long_prisms(a.workdir, a.seed, a, a.program)
    try:
        res = idf.identify(data, targets, a.workdir, phi_i=a.phi_i, phi_c=a.phi_c, gamma=a.gamma,
                           hentz=a.hentz, max_iter=a.max_iter, log=log,
                           keywords=link_keywords(a), long=long)
    except idf.IdentificationError as e:
        sys.exit(f"calibrate: {e}")
    p = res["params"]
    ach = res["achieved"]
    rows = " ".join(f"{k} {_unit(k, ach[k])} ({_fmt_err(k, res['errors'][k])})"
                    for k in idf.TOLERANCES)
    header = (f"{name}: local parameters of the DEMCONCRETE concrete link\n"
              f"identified by python -m demconcrete.calibrate (doc/calibration.rst) on a "
              f"{a.size[0]:g} x {a.size[1]:g} x {a.size[2]:g} m prism,\n"
              f"radii uniform in [{a.rmin:g}, {a.rmax:g}] m, gamma {a.gamma:g}, seeds {' '.join(map(str, a.seed))} (mean), "
              f"DE density = {targets['density']:g} / solid fraction.\n"
              f"targets: E {targets['E']:.4g} Pa, nu {targets['nu']:g}, sigma_c "
              f"{targets['sigma_c']:.4g} Pa, sigma_t {targets['sigma_t']:.4g} Pa, G_f "
              f"{targets['Gf']:.4g} J/m2\nachieved: {rows}\n"
              f"G_f: {gf_measure_text(a)}.\n"
              f"links: {link_keywords(a) or 'the law defaults (linear softening, free rotation)'}, "
              f"kept fixed in the identification.\n"
              f"Valid for this DE size and gamma only (zeta and T depend on them).")
    vt.write_params(a.out, **p, header=header, fcm=targets["sigma_c"])
    log(f"wrote {a.out} (converged: {res['converged']})")
    if not a.report_dir:
        return 0 if res["converged"] else 1
    write_report(a, targets, name, data, reps, res, log)
    return 0 if res["converged"] else 1


# the report header's note that the Brazilian test, unlike the curves, has a disc per seed
BRAZILIAN_SEEDS = "(the Brazilian test: a disc of every seed)"


def calibration_specimens(a, reps):
    """The calibration packings for the report header: every seed with its DE count."""
    if a.data:
        return f"data file {a.data}"
    seeds = [f"{s} ({r['n']} DEs)" for s, r in zip(a.seed, reps)]
    if len(seeds) == 1:
        return f"seed {seeds[0]}"
    return (f"seeds {', '.join(seeds[:-1])} and {seeds[-1]}: the identification averages the "
            f"measured values of the {len(seeds)} packings; the calibration curves, failure "
            f"records and quasi-static checks below are those of seed {a.seed[0]} {BRAZILIAN_SEEDS}")


def write_report(a, targets, name, data, reps, res, log):
    rep = reps[0] if reps else None
    os.makedirs(a.report_dir, exist_ok=True)
    fig = os.path.join(a.report_dir, "figures")
    pre = os.path.splitext(a.report_name)[0] + "_"
    os.makedirs(fig, exist_ok=True)
    wd = a.workdir
    params = a.out
    it = res["best_iteration"]
    sfx = "_0" if isinstance(data, list) else ""
    t_cal = json.load(open(os.path.join(wd, f"tension_{it}{sfx}.json")))
    c_cal = json.load(open(os.path.join(wd, f"compression_{it}{sfx}.json")))
    seed0 = a.seed[0]
    data = data[0] if isinstance(data, list) else data
    checks = []
    for s in a.check_seeds:
        d, r = _prism(wd, s, a, a.program)
        log(f"check seed {s}: {r['n']} DEs")
        lg = _long_prisms(wd, [s], a, a.program)
        ck = check_packing(d, params, wd, f"seed{s}", targets, log, long=lg[0] if lg else None)
        ck["seed"] = s
        ck["n"] = r["n"]
        ck["modes"] = failure_checks(ck["failure_tension"], ck["failure_compression"])
        log(f"check seed {s}: " + " ".join(f"{k} {_fmt_err(k, e)}" for k, e in ck["errors"].items()))
        checks.append(ck)
    # quasi-static checks on the calibration packing: half rate, half damping
    qs = {}
    for label, kw in (("half rate", {"rate": 0.5}), ("half damping", {"damping": 0.5})):
        for kind in ("tension", "compression"):
            base = t_cal if kind == "tension" else c_cal
            kw2 = {"rate": base["rate"] * kw.get("rate", 1.0),
                   "damping": base["damping"] * kw.get("damping", 1.0)}
            r = vt.run_test(kind, data, params, os.path.join(wd, f"qs_{kind}_{label.replace(' ', '_')}"),
                            **kw2)
            qs[(label, kind)] = r
            log(f"quasi-static {label} {kind}: peak {r['peak'] / 1e6:.3f} MPa (reference "
                f"{base['peak'] / 1e6:.3f})")
    braz_all = _brazilian_discs(a, params, wd, log)
    braz, drep = braz_all[0][1], braz_all[0][2]
    # figures
    vt.plot([c_cal] + [c["compression"] for c in checks] + [qs[("half rate", "compression")]],
            os.path.join(fig, pre + "compression.png"), "Uniaxial compression",
            [f"seed {a.seed[0]} (calibration)"] + [f"seed {c['seed']} (check)" for c in checks]
            + [f"seed {a.seed[0]}, half rate"])
    vt.plot([t_cal] + [c["tension"] for c in checks] + [qs[("half rate", "tension")]],
            os.path.join(fig, pre + "tension.png"), "Direct tension",
            [f"seed {a.seed[0]} (calibration)"] + [f"seed {c['seed']} (check)" for c in checks]
            + [f"seed {a.seed[0]}, half rate"])
    vt.plot(braz, os.path.join(fig, pre + "brazilian.png"), "Brazilian splitting")
    _plot_elastic(res, os.path.join(fig, pre + "elastic_fit.png"))
    _plot_history(res, targets, os.path.join(fig, pre + "identification.png"))
    cal_modes = failure_checks(t_cal["failure"], c_cal["failure"])
    density = data_density(data, float(np.prod(a.size)))
    out = {"targets": targets, "params": res["params"], "hentz": res["hentz"],
           "achieved": res["achieved"], "errors": res["errors"], "converged": res["converged"],
           "iterations": len(res["history"]), "density": density,
           "ratio_c_t": res["achieved"]["sigma_c"] / res["achieved"]["sigma_t"],
           "failure_calibration": {"tension": t_cal["failure"], "compression": c_cal["failure"],
                                   "checks": cal_modes},
           "checks": [{k: v for k, v in c.items() if k not in ("tension", "compression")}
                      for c in checks],
           "quasi_static": {f"{k[0]} {k[1]}": {"peak": v["peak"], "Gf_links": v.get("Gf_links")}
                            for k, v in qs.items()},
           "brazilian": _brazilian_summary(braz_all),
           "specimen": rep, "specimens": [dict(r, seed=s) for s, r in zip(a.seed, reps)],
           "disc": drep}
    with open(os.path.join(a.report_dir, pre + "report.json"), "w") as f:
        json.dump(out, f, indent=1, default=str)
    _write_markdown(a, name, out, res, t_cal, c_cal, checks, qs, braz, os.path.join(a.report_dir, a.report_name), pre,
                    calibration_specimens(a, reps))
    log(f"wrote {os.path.join(a.report_dir, a.report_name)}")


def _brazilian_discs(a, params, wd, log):
    """(seed, result, disc report) of the Brazilian disc of every packing seed (calibration
    and check seeds): one disc scatters with its packing."""
    out = []
    for s in dict.fromkeys(list(a.seed) + list(a.check_seeds or [])):
        disc, drep = _disc(wd, s, a, a.program)
        r = vt.run_test("brazilian", disc, params, os.path.join(wd, f"brazilian_{s}"))
        out.append((s, r, drep))
        log(f"brazilian seed {s}: sigma_sp {r['peak'] / 1e6:.3f} MPa")
    return out


def _brazilian_summary(braz_all):
    first = braz_all[0][1]
    return {"sigma_sp": float(np.mean([r["peak"] for _, r, _ in braz_all])),
            "per_seed": {str(sd): r["peak"] for sd, r, _ in braz_all},
            "strip_width": first.get("pwidth"), "failure": first.get("failure")}


def _brazilian_only(a, log):
    """--brazilian-only: the Brazilian tests of an existing report's parameter file (--out),
    its section, figure and json entry replaced; nothing identified again."""
    if not os.path.isfile(a.out):
        sys.exit(f"calibrate: --brazilian-only needs the parameter file --out, {a.out} does not exist")
    pre = os.path.splitext(a.report_name)[0] + "_"
    md, js = os.path.join(a.report_dir, a.report_name), os.path.join(a.report_dir, pre + "report.json")
    for f in (md, js):
        if not os.path.isfile(f):
            sys.exit(f"calibrate: --brazilian-only updates an existing report, {f} does not exist")
    braz_all = _brazilian_discs(a, a.out, a.workdir, log)
    with open(js) as f:
        out = json.load(f)
    out["brazilian"] = _brazilian_summary(braz_all)
    with open(js, "w") as f:
        json.dump(out, f, indent=1, default=str)
    text = open(md).read()
    i = text.index("## Brazilian splitting")
    j = text.index("## ", i + 3)
    text = text[:i] + "## Brazilian splitting\n\n" + _brazilian_line(a, out) + "\n\n" + text[j:]
    # a report written before the Brazilian test had a disc per seed says it has one
    text = text.replace(f"records, quasi-static checks and Brazilian disc below are those of seed {a.seed[0]};",
                        f"records and quasi-static checks below are those of seed {a.seed[0]} {BRAZILIAN_SEEDS};", 1)
    with open(md, "w") as f:
        f.write(text)
    vt.plot(braz_all[0][1], os.path.join(a.report_dir, "figures", pre + "brazilian.png"), "Brazilian splitting")
    log(f"updated the Brazilian section of {md}")


def _brazilian_line(a, out):
    b = out["brazilian"]
    per = ", ".join(f"{v / 1e6:.2f} (seed {k})" for k, v in b["per_seed"].items())
    vals = np.array(list(b["per_seed"].values()))
    strip = (f"two rigid loading strips {b['strip_width'] * 1e3:.0f} mm wide"
             if b.get("strip_width") else "platens of the extreme DEs (no strip width)")
    return (f"Disc {a.disc[0]:g} m x {a.disc[1]:g} m, {strip}: sigma_sp = 2P/(pi D t) = {per} MPa, "
            f"mean {b['sigma_sp'] / 1e6:.3f} MPa (range {(vals.max() - vals.min()) / vals.mean() * 100:.0f} % of it); "
            f"sigma_t / sigma_sp = {out['achieved']['sigma_t'] / b['sigma_sp']:.2f} "
            "(CEB-FIP MC90: 0.9, fib MC2010 5.1.5.1: 1.0). The figure is the first seed's.")


def _plot_elastic(res, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    runs = res["elastic_runs"]
    if not runs:
        return
    a, b, c = res["hentz"]
    rs = np.array([r["rs"] for r in runs])
    x = np.linspace(0, max(rs.max(), 1.0), 100)
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.6))
    ax[0].plot(rs, [r["nu"] for r in runs], "o", label="virtual tests")
    ax[0].plot(x, (1 - x) / (a + x), "-", label=f"Hentz fit a={a:.3f}")
    ax[0].set_xlabel("rs = Ks/Kn")
    ax[0].set_ylabel("nu")
    ax[1].plot(rs, [r["E_over_Emu"] for r in runs], "o", label="virtual tests")
    ax[1].plot(x, (b + c * x) / (a + x), "-", label=f"fit b={b:.3f} c={c:.3f}")
    ax[1].set_xlabel("rs = Ks/Kn")
    ax[1].set_ylabel("E / E_mu")
    for q in ax:
        q.grid(alpha=0.3)
        q.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _plot_history(res, targets, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    h = res["history"]
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    for k in idf.TOLERANCES:
        if k == "nu":
            y = [e["measured"][k] / targets[k] - 1 for e in h]
        else:
            y = [e["errors"][k] for e in h]
        ax.plot(range(len(h)), np.array(y) * 100, "o-", label=k)
    ax.axhspan(-2, 2, color="0.9")
    ax.set_xlabel("iteration")
    ax.set_ylabel("achieved / target - 1 (%)")
    ax.set_ylim(-60, 60)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _write_markdown(a, name, out, res, t_cal, c_cal, checks, qs, braz, path, pre, specimens):
    tg = out["targets"]
    keys = ["E", "nu", "sigma_c", "sigma_t", "Gf"]
    L = [f"# Calibration report: {name}", "",
         f"Generated by `python -m demconcrete.calibrate` (doc/calibration.rst). Specimen: prism "
         f"{a.size[0]:g} x {a.size[1]:g} x {a.size[2]:g} m, radii uniform in [{a.rmin:g}, "
         f"{a.rmax:g}] m, gamma {a.gamma:g}, {specimens}; "
         f"tension at strain rate {t_cal['rate']:g}/s, compression at {c_cal['rate']:g}/s, "
         f"local damping {t_cal['damping']:g}, platens {t_cal['lateral']}.", "",
         "## Parameters", "", "| parameter | value |", "|---|---|"]
    p = res["params"]
    L += [f"| E (input of the Hentz relations) | {p['E'] / 1e9:.3f} GPa |",
          f"| nu (input) | {p['nu']:.4f} |",
          f"| Hentz a, b, c (fitted on the packing) | {p['hentz'][0]:.4f}, {p['hentz'][1]:.4f}, {p['hentz'][2]:.4f} |",
          f"| T | {p['T'] / 1e6:.3f} MPa |", f"| C0 | {p['C0'] / 1e6:.3f} MPa |",
          f"| phi_i, phi_c | {p['phi_i']:g}, {p['phi_c']:g} deg |", f"| zeta | {p['zeta']:.3f} |",
          f"| gamma | {p['gamma']:g} |"]
    a_, b_, c_ = p["hentz"]
    rs = (1 - a_ * p["nu"]) / (1 + p["nu"])
    emu = p["E"] * (a_ + rs) / (b_ + c_ * rs)
    L += [f"| resulting E_mu, Ks/Kn | {emu / 1e9:.3f} GPa, {rs:.4f} |", ""]
    L += ["## Target vs achieved", "",
          "| quantity | target | calibration packings (mean) | " +
          " | ".join(f"fresh packing seed {c['seed']}" for c in checks) + " |",
          "|---|---|---|" + "---|" * len(checks)]
    for k in keys:
        L.append(f"| {k} | {_unit(k, tg[k])} | {_unit(k, out['achieved'][k])} "
                 f"({_fmt_err(k, out['errors'][k])}) | " +
                 " | ".join(f"{_unit(k, c['measured'][k])} ({_fmt_err(k, c['errors'][k])})"
                            for c in checks) + " |")
    L.append(f"| G_f from the curve (upper bound, see below) | | {_unit('Gf', out['achieved']['Gf_curve'])} | " +
             " | ".join(_unit('Gf', c['measured']['Gf_curve']) for c in checks) + " |")
    L.append(f"| G_f of the links broken in tension | | {_unit('Gf', out['achieved']['Gf_crack'])} | " +
             " | ".join(_unit('Gf', c['measured']['Gf_crack']) for c in checks) + " |")
    if a.gf_measure == "crack":
        L.append(f"| link work per section, {a.size[2]:g} m prism | | {_unit('Gf', out['achieved']['Gf_prism'])} | " +
                 " | ".join(_unit('Gf', c['measured']['Gf_prism']) for c in checks) + " |")
        L.append(f"| link work per section, {2 * a.size[2]:g} m prism | | {_unit('Gf', out['achieved']['Gf_long'])} | " +
                 " | ".join(_unit('Gf', c['measured']['Gf_long']) for c in checks) + " |")
        L.append(f"| volume term of the link work | | {out['achieved']['Gf_volume']:.0f} J/m³ | " +
                 " | ".join(f"{c['measured']['Gf_volume']:.0f} J/m³" for c in checks) + " |")
    L.append(f"| sigma_c / sigma_t | {tg['sigma_c'] / tg['sigma_t']:.2f} | {out['ratio_c_t']:.2f} | " +
             " | ".join(f"{c['measured']['sigma_c'] / c['measured']['sigma_t']:.2f}" for c in checks) + " |")
    L.append(f"| density | {tg['density']:.0f} kg/m³ | {out['density']:.0f} kg/m³ | | ")
    L += ["", "E and nu are measured in compression between 10 and 40 % of the peak, from a "
          "linear regression of the DE displacements of the gauge region (middle half of the "
          "height, 1.5 Rmax inside the faces). G_f is " + gf_measure_text(a) + " (the link work: "
          "the fracture work dissipated by the links, softening and rupture, per cross-section in "
          "direct tension); the links broken in tension took the part given in its own row (demconcrete.fracture.broken_link_energy); the area under the "
          "platen stress versus crack-opening curve is larger because the unstable part of the "
          "post-peak (the specimen's elastic energy released faster than the crack can absorb it "
          "under platen control) is dissipated by the local damping (doc/developer.md).", ""]
    L += ["## Quasi-static checks (calibration packing)", "",
          "| run | tension peak | compression peak |", "|---|---|---|",
          f"| reference | {t_cal['peak'] / 1e6:.3f} MPa | {c_cal['peak'] / 1e6:.3f} MPa |"]
    for label in ("half rate", "half damping"):
        t, c = qs[(label, "tension")], qs[(label, "compression")]
        L.append(f"| {label} | {t['peak'] / 1e6:.3f} MPa ({100 * (t['peak'] / t_cal['peak'] - 1):+.1f} %) "
                 f"| {c['peak'] / 1e6:.3f} MPa ({100 * (c['peak'] / c_cal['peak'] - 1):+.1f} %) |")
    L += ["", "G_f (links) at half rate: "
          f"{qs[('half rate', 'tension')]['Gf_links']:.1f} J/m² (reference {t_cal['Gf_links']:.1f}).", ""]
    L += ["## Failure modes", "",
          "| run | broken links (tension / shear) | mean abs cos(link, load) | fraction in the densest L/8, L/4 band | crack-plane normal cos to the load | axial spread / L | verdict |",
          "|---|---|---|---|---|---|---|"]

    def frow(label, f, verdict):
        return (f"| {label} | {f['tension']} / {f['shear']} | {f['mean_abs_cos_axis']:.2f} | "
                f"{f['band_fraction']:.2f}, {f['band_fraction_L4']:.2f} | {f['plane_normal_cos_axis']:.2f} | {f['axial_spread']:.2f} | {verdict} |")
    m = out["failure_calibration"]["checks"]
    L.append(frow(f"tension seed {a.seed[0]}", t_cal["failure"], "one crack normal to the load" if m["tension_single_crack"] else "NOT a single normal crack"))
    L.append(frow(f"compression seed {a.seed[0]}", c_cal["failure"], "distributed splitting / shear" if m["compression_distributed"] else "NOT distributed"))
    for c in checks:
        L.append(frow(f"tension seed {c['seed']}", c["failure_tension"], "one crack normal to the load" if c["modes"]["tension_single_crack"] else "NOT a single normal crack"))
        L.append(frow(f"compression seed {c['seed']}", c["failure_compression"], "distributed splitting / shear" if c["modes"]["compression_distributed"] else "NOT distributed"))
    L += ["", "Criteria: tension = at least 70 % of the broken links within one axial band of "
          "L/4 (5 DE diameters) and a best-fit plane of the break positions within 35 degrees of "
          "normal to the load; compression = broken links more across than along the load (mean |cos| < 0.5, "
          "0.5 for isotropic orientations: splitting cracks parallel to the load) and spread "
          "over the height (axial standard deviation > 0.15 L; 0.29 for uniform).", "",
          "## Brazilian splitting", "",
          _brazilian_line(a, out), "",
          "## Figures", "", f"![compression](figures/{pre}compression.png)",
          f"![tension](figures/{pre}tension.png)", f"![brazilian](figures/{pre}brazilian.png)",
          f"![elastic fit](figures/{pre}elastic_fit.png)", f"![identification](figures/{pre}identification.png)", ""]
    L += ["## Identification history", "", "| it | E in (GPa) | nu in | T (MPa) | C0 (MPa) | zeta | E | nu | sigma_c | sigma_t | G_f |",
          "|---|---|---|---|---|---|---|---|---|---|---|"]
    for h in res["history"]:
        q, e = h["params"], h["errors"]
        L.append(f"| {h['iteration']} | {q['E'] / 1e9:.3f} | {q['nu']:.4f} | {q['T'] / 1e6:.3f} | "
                 f"{q['C0'] / 1e6:.3f} | {q['zeta']:.3f} | " +
                 " | ".join(_fmt_err(k, e[k]) for k in keys) + " |")
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")


if __name__ == "__main__":
    sys.exit(main())
