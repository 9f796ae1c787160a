"""Plots of DEMCONCRETE results with matplotlib (imported when a function is called, with the
Agg backend when no display is set): damage maps, crack patterns, time series. Each function
draws on a given matplotlib Axes, or on a new figure saved to 'path' when one is given, and
returns the Axes."""
import os

import numpy as np


def _axes(ax, figsize):
    if ax is not None:
        return ax, None
    import matplotlib
    if not os.environ.get("DISPLAY"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=figsize)
    return ax, fig


def _finish(fig, path, dpi=100):
    if fig is None:
        return
    fig.tight_layout()
    if path:
        fig.savefig(path, dpi=dpi)
    import matplotlib.pyplot as plt
    plt.close(fig)


def damage_map(a, b, damage, ax=None, path=None, title="damage", labels=("x (m)", "y (m)"),
               extent=None, size=None, figsize=(6, 5.2), others=()):
    """Scatter of per-DE damage (0 white to 1 black) at positions (a, b), e.g. the output of
    analysis.damage_map; extent = (amin, amax, bmin, bmax); others: more DEs drawn in one
    colour, a sequence of (a, b, colour, label) (e.g. the impactor in a section)."""
    ax, fig = _axes(ax, figsize)
    order = np.argsort(damage)                       # the damaged DEs on top
    s = size if size is not None else max(1.0, 2.0e4 / max(len(a), 1))
    sc = ax.scatter(np.asarray(a)[order], np.asarray(b)[order], c=np.asarray(damage)[order], s=s,
                    cmap="inferno_r", vmin=0, vmax=1, linewidths=0)
    ax.figure.colorbar(sc, ax=ax, label="damage", shrink=0.8)
    for oa, ob, colour, label in others:
        ax.scatter(oa, ob, s=s, c=colour, label=label, linewidths=0)
    if others:
        ax.legend(loc="lower right", fontsize=8, markerscale=3)
    ax.set_aspect("equal")
    if extent:
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_title(title)
    _finish(fig, path)
    return ax


def crack_pattern(points_by_mode, ax=None, path=None, title="broken links", labels=("x (m)", "y (m)"),
                  extent=None, figsize=(6, 5.2)):
    """Broken-link positions projected on a face: points_by_mode maps a label (e.g. 'tension')
    to (a, b) arrays (analysis.crack_pattern)."""
    ax, fig = _axes(ax, figsize)
    colours = {"tension": "tab:red", "shear": "tab:blue", "separated": "tab:gray"}
    for name, (a, b) in points_by_mode.items():
        ax.scatter(a, b, s=2, c=colours.get(name), label=f"{name} ({len(a)})", linewidths=0)
    ax.set_aspect("equal")
    if extent:
        ax.set_xlim(extent[0], extent[1])
        ax.set_ylim(extent[2], extent[3])
    ax.set_xlabel(labels[0])
    ax.set_ylabel(labels[1])
    ax.set_title(title)
    ax.legend(loc="upper right", fontsize=8, markerscale=4)
    _finish(fig, path)
    return ax


def timeseries(t, curves, ax=None, path=None, xlabel="time (ms)", ylabel="", title="", time_scale=1e3,
               figsize=(6.4, 4)):
    """Curves against time: curves maps a label to an array like t (plotted against
    t * time_scale)."""
    ax, fig = _axes(ax, figsize)
    for label, y in curves.items():
        ax.plot(np.asarray(t) * time_scale, y, label=label)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    if len(curves) > 1:
        ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    _finish(fig, path)
    return ax


def impactor(ts, path=None, figsize=(6.4, 4.4)):
    """Impactor velocity and penetration against time, from a slab-impact time series
    (io.read_timeseries): two y axes."""
    ax, fig = _axes(None, figsize)
    t = ts["time"] * 1e3
    ax.plot(t, ts["vz_impactor"], color="tab:blue")
    ax.set_xlabel("time (ms)")
    ax.set_ylabel("impactor velocity v_z (m/s)", color="tab:blue")
    ax.grid(alpha=0.3)
    ax2 = ax.twinx()
    ax2.plot(t, ts["penetration"] * 1e3, color="tab:red", label="penetration")
    if "deflection" in ts:
        ax2.plot(t, ts["deflection"] * 1e3, color="tab:orange", ls="--", label="bottom-centre displacement")
    ax2.set_ylabel("penetration, displacement (mm)", color="tab:red")
    ax2.legend(loc="lower right", fontsize=8)
    ax.set_title("impactor velocity and penetration")
    _finish(fig, path)
    return ax


def energy(ts, balance, path=None, figsize=(6.4, 5.6)):
    """Energy terms of a slab-impact time series (J, stacked areas of the audit: kinetic,
    elastic, dissipated) and the energy balance (relative, lower panel)."""
    import matplotlib
    if not os.environ.get("DISPLAY"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax, axb) = plt.subplots(2, 1, figsize=figsize, sharex=True, gridspec_kw={"height_ratios": [3, 1.3]})
    t = ts["time"] * 1e3
    terms = [("ke", "kinetic"), ("ke_rot", "rotational"), ("e_links", "elastic, links"),
             ("e_contacts", "elastic, contacts"), ("w_fracture", "fracture"), ("w_friction", "friction"),
             ("w_damping", "damping"), ("w_plastic", "steel plasticity")]
    ax.stackplot(t, *[ts[k] for k, _ in terms], labels=[n for _, n in terms])
    grav = ts["e_gravity"] - ts["e_gravity"][0]
    ax.plot(t, ts["total"] + grav, "k--", lw=1, label="total + gravity potential change")
    ax.set_ylabel("energy (J)")
    ax.legend(fontsize=7, loc="lower left", ncol=2)
    ax.set_title("energy audit")
    ax.grid(alpha=0.3)
    axb.plot(t, 100 * np.asarray(balance), color="k")
    axb.axhline(2, color="tab:red", lw=0.8, ls=":")
    axb.axhline(-2, color="tab:red", lw=0.8, ls=":")
    axb.set_ylabel("balance (% of KE0)")
    axb.set_xlabel("time (ms)")
    axb.grid(alpha=0.3)
    _finish(fig, path)
    return ax
