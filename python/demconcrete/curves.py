"""Small operations on the load curves of the quasi-static tests (capacity, fracture, the
virtual material tests)."""
import numpy as np


def trapezoid(y, x):
    """The area under y(x) by the trapezoid rule, as a float."""
    return float(np.sum(0.5 * (y[1:] + y[:-1]) * np.diff(x)))


def unbalance_at_peak(load, reaction, k):
    """The largest |load - reaction| / load[k] over the rows up to the peak row k whose load is
    within 10 % of the peak: how far from static equilibrium the test was where it mattered."""
    near = (np.arange(len(load)) <= k) & (load >= 0.9 * load[k])
    return float(np.max(np.abs(load[near] - reaction[near])) / load[k])


EPS_CU1 = 3.5e-3   # EN 1992-1-1 Table 3.1: nominal ultimate strain of the curve, f_ck <= 50 MPa


def ec2_compression(eps, fcm):
    """EN 1992-1-1 3.1.5 (eq. 3.14): the uniaxial stress-strain curve of concrete for structural
    analysis [Pa] at compressive strains eps (> 0), from the mean strength fcm [Pa], with Table
    3.1's E_cm = 22 (f_cm/10)^0.3 GPa and eps_c1 = 0.7 f_cm^0.31 per mil (f_cm in MPa).
    Returns (stress, eps_c1)."""
    f = fcm / 1e6
    ecm = 22e3 * (f / 10.0) ** 0.3
    ec1 = 0.7 * f ** 0.31 * 1e-3
    k = 1.05 * ecm * ec1 / f
    n = np.asarray(eps, dtype=float) / ec1
    return fcm * (k * n - n * n) / (1.0 + (k - 2.0) * n), ec1


def compression_response(eps, stress, eps_u=EPS_CU1):
    """Peak, strain at the peak, stress at eps_u over the peak and work per volume to eps_u
    [J/m3] of a compression curve (strains and stresses positive in compression). Raises
    ValueError if the curve ends before eps_u."""
    e, s = np.asarray(eps, dtype=float), np.asarray(stress, dtype=float)
    if e.max() < eps_u:
        raise ValueError(f"the curve ends at a strain of {e.max():.3g}, before {eps_u:g}: run the "
                         "test further (a lower stop fraction)")
    k = int(np.argmax(s))
    n = int(np.argmax(e >= eps_u))
    s_u = float(np.interp(eps_u, e[:n + 1], s[:n + 1]))
    w = trapezoid(np.append(s[:n], s_u), np.append(e[:n], eps_u))
    return {"peak": float(s[k]), "eps_peak": float(e[k]), "residual": s_u / float(s[k]), "work": w}
