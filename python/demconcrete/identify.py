"""Identification of the local parameters of the concrete link law from macroscopic targets
(doc/model.rst), on the user's packing, with the virtual tests of virtual_tests.py.

1. Elastic fit: quasi-static compressions with unbreakable links for several r_s = K_s/K_n at a
   fixed E_mu; E and nu from the gauge displacement field; least-squares fit of the Hentz
   constants a, b, c in nu = (1 - r_s)/(a + r_s), E = E_mu (b + c r_s)/(a + r_s).
2. Strength and softening: from the fitted constants, the macro E, nu of the targets; then
   alternate direct tension (sigma_t, G_f) and compression (sigma_c, E, nu) and update
   T (sigma_t roughly proportional to T), C0 (secant in log space on sigma_c),
   zeta (G_f proportional to (1+zeta) T^2 / E_mu, doc/model.rst) and small corrections of
   the input E and nu (the pre-peak damage of the strength tests lowers the secant E and moves
   nu), until every quantity is within its tolerance. phi_i, phi_c and gamma are fixed inputs.
   The iteration (Broyden, on ln E_in, nu_in, ln T, ln(1+zeta), ln(C0/T)) starts from the
   identified C30/37 set (REFERENCE) scaled to the targets and corrected by one Newton step
   (reference_start); doc/calibration.rst, "Other strength classes", gives C20/25 and C50/60.

    from demconcrete.identify import identify, C30_37
    result = identify("prism_1.data", C30_37, workdir="calib")
    result["params"], result["achieved"]

The command-line interface is python -m demconcrete.calibrate (calibrate.py).
"""
import json
import math
import os

import numpy as np

from . import virtual_tests as vt
from .fracture import broken_link_energy


def mc2010_targets(fck, nu=0.2, density=2400.0):
    """fib Model Code 2010 mean values from fck [MPa]: E [Pa], nu,
    sigma_c = fcm, sigma_t = fctm [Pa], G_f [J/m^2], density [kg/m^3]."""
    fcm = fck + 8.0
    fctm = 0.3 * fck ** (2.0 / 3.0) if fck <= 50 else 2.12 * math.log(1 + fcm / 10)
    return {"E": 21.5e9 * (fcm / 10.0) ** (1.0 / 3.0), "nu": nu, "sigma_c": fcm * 1e6,
            "sigma_t": fctm * 1e6, "Gf": 73.0 * fcm ** 0.18, "density": density}


C30_37 = mc2010_targets(30)

# Tolerances of the identification (relative; nu absolute). Tighter than what the C30/37 set
# must show on a fresh packing (5 %, G_f 15 %), to leave room for the packing scatter.
TOLERANCES = {"E": 0.02, "nu": 0.006, "sigma_c": 0.02, "sigma_t": 0.02, "Gf": 0.05}


def fit_hentz(rs, E_over_Emu, nu):
    """Least-squares Hentz constants from measured (r_s, E/E_mu, nu):
    nu (a + r_s) = 1 - r_s  ->  a;   (E/E_mu)(a + r_s) = b + c r_s  ->  b, c."""
    rs = np.asarray(rs, float)
    e = np.asarray(E_over_Emu, float)
    nu = np.asarray(nu, float)
    a = float(np.sum(nu * (1 - rs - nu * rs)) / np.sum(nu * nu))
    A = np.vstack([np.ones_like(rs), rs]).T
    b, c = np.linalg.lstsq(A, e * (a + rs), rcond=None)[0]
    return float(a), float(b), float(c)


def elastic_fit(data, workdir, rs_values=(0.05, 0.2, 0.4, 0.7, 1.0), E_mu=30e9, gamma=1.35,
                steps=1200, log=print, keywords=""):
    """Elastic compressions with unbreakable links; returns the fitted (a, b, c) and the runs.
    keywords: the links' fixed bond_coeff keywords (a rotation mode adds stiffness)."""
    runs = []
    for rs in rs_values:
        p = os.path.join(workdir, f"elastic_rs{rs:g}.in")
        # T and C0 so large that no link softens or breaks at the strains reached
        vt.write_micro_params(p, E_mu, rs, 1e12, 1e12, 0, 30, 0, gamma=gamma,
                              header="elastic fit run (unbreakable links)", extra=keywords)
        r = vt.run_test("compression", data, p, os.path.join(workdir, f"elastic_rs{rs:g}"),
                        max_steps=steps, stop=0.0)
        # fit over the second half of the loading (the first half holds the start-up transient)
        c = r["curve"]
        n = len(c["stress"])
        h = slice(n // 2, n)
        ea = np.array(c["eps_axial"])[h]
        el = np.array(c["eps_lateral"])[h]
        s = np.array(c["stress"])[h]
        E = float(vt._fit(-ea, s))
        nu = float(-vt._fit(ea, el))
        runs.append({"rs": rs, "E": E, "nu": nu, "E_over_Emu": E / E_mu})
        log(f"elastic rs {rs:g}: E/E_mu {E / E_mu:.4f} nu {nu:.4f}")
    a, b, c = fit_hentz([r["rs"] for r in runs], [r["E_over_Emu"] for r in runs],
                        [r["nu"] for r in runs])
    log(f"Hentz constants on this packing: a {a:.4f} b {b:.4f} c {c:.4f}")
    return (a, b, c), runs


def crack_energy(G1, L1, G2, L2):
    """The fracture energy of the crack, (L2 G1 - L1 G2) / (L2 - L1), and the volume term
    (G2 - G1) / (L2 - L1) [J/m3]: the link work per section of direct tension tests on prisms of
    lengths L1 and L2 (same section, DE size and packing rule) split as G(L) = G_crack + g_v L.
    The link work of one prism is not a material property: the links that soften before the
    peak do so all along the prism, so it grows with the length, linearly over 0.4-0.8 m for
    the slab set but not beyond (doc/calibration.rst): the split is an estimate for L2 = 2 L1
    about 0.4 m."""
    g_v = (G2 - G1) / (L2 - L1)
    return G1 - g_v * L1, g_v


class IdentificationError(ValueError):
    """The virtual tests gave a value the identification cannot use (named in the message)."""


def _complete(r):
    """A strength test that ended at its limit before its stress fell to the stop fraction has
    an unknown peak or fracture energy: the identification must not go on with it."""
    if not r["complete"]:
        raise IdentificationError(
            f"the {r['kind']} test on {os.path.basename(r['data'])} ended at its limit of {r['limit']} "
            f"with the stress still at {r['stopped_at']:.2f} of its peak: the lattice did not fail by then "
            f"(parameters {os.path.basename(r['params'])})")
    return r


def check_measured(m, it):
    """Refuse what the residuals cannot take: a fracture energy <= 0, which the crack measure
    gives when the twin prism's link work is more than twice the prism's (the softening spreads
    over the volume faster than the crack takes energy)."""
    if not m["Gf"] > 0:
        if m.get("gf_measure") == "crack":
            raise IdentificationError(
                f"iteration {it}: the crack's fracture energy is {m['Gf']:.4g} J/m2 (link work per "
                f"section {m['Gf_prism']:.4g} J/m2 on the prism, {m['Gf_long']:.4g} J/m2 on its twin "
                f"twice as long): the link work grows faster than the prism's length, so there is no "
                f"crack energy to identify; use --gf-measure prism")
        raise IdentificationError(f"iteration {it}: the link work per section is {m['Gf']:.4g} J/m2, not > 0")


def _prism_length(data):
    """The length (z extent of the box) of a generator data file's prism."""
    with open(data) as f:
        for line in f:
            if line.rstrip().endswith("zlo zhi"):
                lo, hi = (float(v) for v in line.split()[:2])
                return hi - lo
    raise ValueError(f"{data}: no zlo zhi line")


def _measure(data, params, workdir, tag, log, rates=None, long=None):
    """Tension and compression on one packing, or on each of a list of packings (the measured
    values are then the means, the runs those of the first packing). long: a longer prism of
    the same section and packing (or a list, one per packing); with it, Gf is the crack's
    fracture energy (crack_energy of the two tension tests) instead of the link work per
    section of the prism, Gf_prism."""
    if isinstance(data, (list, tuple)):
        longs = long if long is not None else [None] * len(data)
        ms = [_measure(d, params, workdir, f"{tag}_{k}", log, rates, lg)
              for k, (d, lg) in enumerate(zip(data, longs))]
        m = {k: float(np.mean([x[0][k] for x in ms])) for k in ms[0][0] if k != "gf_measure"}
        m["gf_measure"] = ms[0][0]["gf_measure"]
        m["per_packing"] = [x[0] for x in ms]
        return m, ms[0][1], ms[0][2]
    rates = rates or {}
    t = _complete(vt.run_test("tension", data, params, os.path.join(workdir, f"tension_{tag}"),
                              rate=rates.get("tension")))
    c = _complete(vt.run_test("compression", data, params, os.path.join(workdir, f"compression_{tag}"),
                              rate=rates.get("compression")))
    ca = vt.analyse(c, lo=0.1, hi=0.4)    # E, nu: secant range 10-40 % of fc (EN 12390-13 like)
    m = {"E": ca["E"], "nu": ca["nu"], "sigma_c": c["peak"], "sigma_t": t["peak"],
         "Gf": t["Gf_links"], "Gf_prism": t["Gf_links"], "Gf_curve": t["Gf"],
         "E_tension": t["E"], "gf_measure": "prism"}
    # the part of the link work that the crack's links took (those broken in tension), per
    # section: Gf also counts the links that softened and did not break, all over the prism
    coeff = vt.read_coeff(params)
    m["Gf_crack"] = broken_link_energy(data, os.path.join(workdir, f"tension_{tag}.breaks"), coeff)[1] / t["area"]
    if long is not None:
        tl = _complete(vt.run_test("tension", long, params, os.path.join(workdir, f"tension_long_{tag}"),
                                   rate=rates.get("tension")))
        m["Gf_long"] = tl["Gf_links"]
        m["Gf"], m["Gf_volume"] = crack_energy(t["Gf_links"], _prism_length(data), tl["Gf_links"],
                                               _prism_length(long))
        m["sigma_t_long"] = tl["peak"]
        m["gf_measure"] = "crack"
    return m, t, c


def errors(measured, targets):
    out = {}
    for k, tol in TOLERANCES.items():
        if k == "nu":
            out[k] = measured[k] - targets[k]
        else:
            out[k] = measured[k] / targets[k] - 1.0
    return out


def converged(err):
    return all(abs(err[k]) <= TOLERANCES[k] for k in TOLERANCES)


# The identified C30/37 set at R = 7-14 mm, gamma 1.35 (examples/common/c30_37.in): input
# parameters relative to its targets and what it achieved (mean of seeds 1 and 3). The default
# start of identify() extrapolates from it (reference_start). For another DE size or gamma the
# start is farther (zeta and T/sigma_t depend on them) and the iteration needs more steps; pass
# start= to identify() then.
REFERENCE = {"E_in": 1.013626, "nu_in": 0.137133, "T": 0.332330, "C0_T": 12.63025,
             "zeta": 27.7529, "E": 0.996058, "nu": 0.201815, "sigma_t": 0.996845,
             "lch": 0.559402, "ratio": 13.04365}


def initial_jacobian():
    """Guessed d r / d x: rows E, nu, sigma_t, l_ch, sigma_c/sigma_t (residuals, log except nu);
    columns ln E_in, nu_in, ln T, ln(1+zeta), ln(C0/T). At fixed zeta and C0/T the tension and
    compression responses are homogeneous of degree 1 in T (the link laws are), hence the zeros
    in the ln T column. The nu row is the measured sensitivity of the C30/37 identification
    (d nu / d nu_in = 2.3 to 2.9, and about -0.8 on ln E: the lateral links soften early in
    compression, doc/developer.md); with 1 there the first iterations oscillated between the
    step bounds of nu."""
    return np.array([[1.0, -0.8, 0.0, -0.02, 0.0],
                     [0.0, 2.5, 0.0, 0.03, 0.03],
                     [0.0, 0.0, 1.0, 0.33, 0.05],
                     [0.0, 0.0, 0.0, 0.27, 0.5],
                     [0.0, 0.0, 0.0, -0.2, 0.5]])


def reference_start(targets, J=None, ref=REFERENCE):
    """Start of the iteration: the reference set's dimensionless parameters scaled to the
    targets, corrected by one Newton step on the residuals it would have for these targets
    (l_ch and sigma_c/sigma_t differ between strength classes; E, nu, sigma_t by the reference's
    own small misfit). The step is bounded like the iteration's steps (twice)."""
    J = initial_jacobian() if J is None else J
    lch_t = targets["E"] * targets["Gf"] / targets["sigma_t"] ** 2
    r = np.array([math.log(ref["E"]), ref["nu"] - targets["nu"], math.log(ref["sigma_t"]),
                  math.log(ref["lch"] / lch_t),
                  math.log(ref["ratio"] / (targets["sigma_c"] / targets["sigma_t"]))])
    step = -np.linalg.solve(J, r)
    scale = np.max(np.abs(step) / (2 * STEP_LIMITS))
    if scale > 1:
        step /= scale
    E = ref["E_in"] * targets["E"] * math.exp(step[0])
    nu = ref["nu_in"] + (targets["nu"] - 0.2) + step[1]
    T = ref["T"] * targets["sigma_t"] * math.exp(step[2])
    zeta = max((1 + ref["zeta"]) * math.exp(step[3]) - 1, 0.0)
    C0 = T * ref["C0_T"] * math.exp(step[4])
    return {"E": float(E), "nu": float(nu), "T": float(T), "C0": float(C0), "zeta": float(zeta)}


# bounds of one step of the iteration on x (ln E_in, nu_in, ln T, ln(1+zeta), ln(C0/T))
STEP_LIMITS = np.array([0.2, 0.08, 0.7, 0.8, 0.6])


def identify(data, targets, workdir, phi_i=20.0, phi_c=30.0, gamma=1.35, start=None,
             hentz=None, max_iter=12, log=print, keywords="", long=None):
    """Identify (E, nu input with fitted a, b, c; T, C0, zeta) for the targets on a packing.
    keywords: the links' fixed bond_coeff keywords, e.g. "softening bilinear psi rho" (the shape;
    zeta sets the fracture work for either) and "rotation mtl br er btw etw" (the elastic fit
    runs with it too); "" is the law's defaults, linear softening and free rotation.
    long: longer prisms, one per packing of data: G_f is then identified as the crack's
    fracture energy (crack_energy), not as the link work of the prism (_measure).

    Returns a dict: hentz constants, elastic runs, the iteration history, the final parameters
    (keyword arguments of virtual_tests.write_params), achieved values and errors."""
    os.makedirs(workdir, exist_ok=True)
    if hentz is None:
        hentz, elastic = elastic_fit(data[0] if isinstance(data, (list, tuple)) else data,
                                     workdir, gamma=gamma, log=log, keywords=keywords)
    else:
        elastic = []
    a = hentz[0]
    # unknowns x (log space except nu) and residuals r of the targets, Broyden iteration from a
    # physically guessed Jacobian (see the module docstring and doc/calibration.rst)
    lch_t = targets["E"] * targets["Gf"] / targets["sigma_t"] ** 2
    ratio_t = targets["sigma_c"] / targets["sigma_t"]
    p = {"phi_i": phi_i, "phi_c": phi_c, "hentz": tuple(hentz), "gamma": gamma, "extra": keywords}

    def to_x(q):
        return np.array([math.log(q["E"]), q["nu"], math.log(q["T"]), math.log(1 + q["zeta"]),
                         math.log(q["C0"] / q["T"])])

    def from_x(x, q):
        q = dict(q)
        q["E"], q["nu"], q["T"] = math.exp(x[0]), float(x[1]), math.exp(x[2])
        q["zeta"] = max(math.exp(x[3]) - 1.0, 0.0)
        q["C0"] = q["T"] * math.exp(x[4])
        return q

    def resid(m):
        return np.array([math.log(m["E"] / targets["E"]), m["nu"] - targets["nu"],
                         math.log(m["sigma_t"] / targets["sigma_t"]),
                         math.log(m["E"] * m["Gf"] / m["sigma_t"] ** 2 / lch_t),
                         math.log(m["sigma_c"] / m["sigma_t"] / ratio_t)])

    J = initial_jacobian()
    # start: one Newton step with J from the identified C30/37 set (REFERENCE), whose
    # dimensionless parameters (E_in/E, T/sigma_t, zeta, C0/T) give the targets' E, nu and
    # sigma_t but the reference's l_ch and sigma_c/sigma_t
    p.update(reference_start(targets, J))
    if start:
        p.update(start)
    lim = STEP_LIMITS
    history = []
    best = None
    x_prev = r_prev = None
    for it in range(max_iter):
        pf = os.path.join(workdir, f"params_{it}.in")
        vt.write_params(pf, **p)
        m, t, c = _measure(data, pf, workdir, it, log, long=long)
        err = errors(m, targets)
        score = max(abs(err[k]) / TOLERANCES[k] for k in TOLERANCES)
        history.append({"iteration": it, "params": dict(p), "measured": m, "errors": err})
        log(f"iteration {it}: E {p['E']:.4g} nu {p['nu']:.4f} T {p['T']:.4g} C0 {p['C0']:.4g} "
            f"zeta {p['zeta']:.3f} | " + " ".join(
                f"{k} {100 * err[k]:+.1f}%" if k != "nu" else f"nu {err[k]:+.4f}"
                for k in TOLERANCES))
        if best is None or score < best[0]:
            best = (score, it, dict(p), m, err, t, c)
        if converged(err):
            break
        check_measured(m, it)
        x, r = to_x(p), resid(m)
        if x_prev is not None:
            dx, dr = x - x_prev, r - r_prev
            if np.dot(dx, dx) > 0:
                J = J + np.outer(dr - J @ dx, dx) / np.dot(dx, dx)   # Broyden's good update
        step = -np.linalg.solve(J, r)
        scale = np.max(np.abs(step) / lim)
        if scale > 1:
            step /= scale
        x_new = x + step
        x_new[1] = min(max(x_new[1], 0.0), 0.95 / a)
        x_prev, r_prev = x, r
        p = from_x(x_new, p)
    score, it, p, m, err, t, c = best
    result = {"targets": targets, "hentz": list(hentz), "elastic_runs": elastic,
              "history": history, "best_iteration": it, "params": p, "achieved": m,
              "errors": err, "converged": converged(err),
              "tension_run": t["data"], "compression_run": c["data"]}
    with open(os.path.join(workdir, "identification.json"), "w") as f:
        json.dump(result, f, indent=1)
    return result
