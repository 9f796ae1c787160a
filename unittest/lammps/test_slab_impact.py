"""The slab-impact scene (examples/slab-impact), reduced: in.slab generates and caches its
specimen itself, runs a few hundred steps with the impactor 1 mm above the slab (about 300 us of
contact), summarize.py writes the summary, pictures, VTK files (with their times) and report. The summary fields
exist and agree with the run (counts by mode equal the thermo counts, energy balance within
1e-2 of the impact energy); every output file exists and parses. Also: the 100k-DE variant
(scale variable) with clamped supports and a drop height on 2 MPI ranks, a bad support keyword;
another scene (slab size, thickness and bars, a flat impactor of a given mass, corner supports)
through in.slab's variables, a few steps at a coarse scale."""
import json
import math
import os
import re
import subprocess
import sys

import numpy as np
import pytest

import demconcrete as dc
from demtest import EXAMPLES, MPIEXEC, run_lmp

CASE = os.path.join(EXAMPLES, "slab-impact")
GEN = os.path.join(os.environ.get("DEMC_BUILD", os.path.join(EXAMPLES, "..", "build")), "dem_specimen")


def _is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n"


def test_reduced_slab_impact(tmp_path):
    res = tmp_path / "results"
    log = run_lmp(os.path.join(CASE, "in.slab"), CASE, 1,
                  {"gen": GEN, "time": 0.0004, "gap": 0.001, "results": str(res), "dump_every": 300,
                   "thermo_every": 100}, log=str(tmp_path / "log"), timeout=900)
    out = subprocess.run([sys.executable, os.path.join(CASE, "summarize.py"), str(res)], check=True,
                         capture_output=True, text=True)
    s = json.load(open(res / "summary.json"))
    assert json.loads(out.stdout) == s == dc.read_summary(str(res))

    # the seed's scene, at the generator's packing density (README)
    c = s["counts"]
    assert c["steel"] == 784 and c["impactor"] == 785 and 12000 < c["concrete"] < 13500
    assert c["des"] == c["concrete"] + c["steel"] + c["impactor"]
    assert 75000 < c["links_initial"] < 83000    # the seed: 79,211
    assert "links created (gamma 1.44), total %d;" % c["links_initial"] in log
    # thermo: time, dt, impactor velocity, broken links by mode, energy terms, remaining time
    names, table = dc.read_log(log)[-1]
    for col in ("Time", "Dt", "v_vz", "v_pen", "c_links[4]", "c_links[5]", "c_en[3]", "c_en[6]", "f_grav",
                "CPULeft"):
        assert col in names, col

    # summary fields
    assert s["impactor_initial_velocity_m_s"] == -20.0
    assert s["equivalent_drop_height_m"] == pytest.approx(20.39, abs=0.01)
    assert s["impactor_initial_ke_J"] == pytest.approx(0.5 * s["impactor_mass_kg"] * 400, rel=1e-6)
    assert 15 < s["impactor_mass_kg"] < 20
    assert -20.0 < s["impactor_residual_velocity_m_s"] < 0.0         # slowed, still moving down
    assert 0.0 < s["max_penetration_m"] < 0.1
    assert s["max_penetration_m"] >= s["final_penetration_m"]
    assert s["links_broken"]["tension"] == s["links_broken_thermo"]["tension"] > 0
    assert s["links_broken"]["shear"] == s["links_broken_thermo"]["shear"]
    assert s["links_broken"]["separated"] == s["links_broken_thermo"]["separated"]
    assert 0 < s["damaged_volume_m3"] < 0.1 and 0 < s["damaged_fraction"] < 1
    assert abs(s["energy_balance_relative"]) < 1e-2 and s["energy_balance_max_relative"] < 1e-2
    assert s["perforation"] is False and s["perforation_time_s"] is None and isinstance(s["scabbing"], bool)
    # 0.3 ms of contact: no hole, the slab in one main body, the impactor still above the face
    assert s["hole"] is False and s["perforated_by"] is None and not s["impactor_through_bottom_face"]
    assert isinstance(s["spalling"], bool) and isinstance(s["plug"], bool)
    assert s["plug_velocity_m_s"] is None if not s["plug"] else s["plug_mass_kg"] > 0
    assert s["main_body_des"] > 0.9 * (c["concrete"] + c["steel"])
    assert 0.000395 < s["time_s"] < 0.00044 and s["steps"] % 50 == 0
    assert s["gravity_work_J"] > 0

    # every output file exists and parses
    ts = dc.read_timeseries(str(res / "timeseries.csv"))
    assert len(ts["time"]) > 10 and np.all(np.diff(ts["time"]) > 0)
    # the supports' reaction: at step 0 only the weight of the support DEs themselves (no link is
    # stretched yet), later the slab's weight and the impact reach them
    w_support = 9.81 * float(re.search(r"support mass ([0-9.eE+-]+) kg", log).group(1))
    assert ts["reaction"][0] == pytest.approx(w_support, rel=1e-6)
    assert s["support_reaction_peak_N"] == pytest.approx(ts["reaction"].max()) and s["support_reaction_peak_N"] > w_support
    assert ts["vz_impactor"][-1] == pytest.approx(s["impactor_residual_velocity_m_s"])
    des = dc.dump_files(str(res), "des")
    links = dc.dump_files(str(res), "links")
    assert [st for st, _ in des] == [st for st, _ in links] and len(des) >= 2 and des[0][0] == 0
    for (st, p), (_, q) in zip(des, links):
        step, d = dc.read_snapshot(p)
        assert step == st and len(d["id"]) == c["des"]
        assert {"id", "type", "radius", "mass", "x", "y", "z", "vx", "damage", "links", "links0"} <= set(d)
        step, lk = dc.read_snapshot(q)
        assert step == st and {"id1", "id2", "type", "length", "energy", "force", "damage", "state"} == set(lk)
        assert set(np.unique(lk["type"]).astype(int)) <= {1, 2, 3, 4}
    assert len(dc.read_snapshot(links[0][1])[1]["id1"]) == c["links_initial"]
    # the links of the last snapshot: those still linked (intact + remnants of the thermo)
    lk = dc.read_snapshot(links[-1][1])[1]
    assert len(lk["id1"]) < c["links_initial"]
    breaks = dc.read_breaks(str(res / "breaks.dump"))
    assert len(breaks) == sum(s["links_broken"].values())
    assert np.all((breaks[:, 3] >= 1) & (breaks[:, 3] <= 3))
    # ParaView: des.pvd and links.pvd list every snapshot with the dumps' physical time, which
    # is the thermo Time of the log at that step (the adaptive step: not step * dt)
    thermo_t = dict(zip(table[:, names.index("Step")].astype(int), table[:, names.index("Time")]))
    for kind, files in (("des", des), ("links", links)):
        pvd = dc.read_pvd(str(res / "vtk" / f"{kind}.pvd"))
        assert [os.path.basename(p) for _, p, _ in pvd] == [f"{kind}_{st}.vtp" for st, _ in files]
        times = [t for t, _, _ in pvd]
        assert all(b > a for a, b in zip(times, times[1:])) and times[0] == 0.0
        assert times[-1] == pytest.approx(s["time_s"], rel=1e-7)
        for (st, _), t in zip(files, times):
            if st in thermo_t:
                assert t == pytest.approx(thermo_t[st], rel=1e-6, abs=1e-12)
    v = dc.read_vtp(str(res / "vtk" / f"des_{des[-1][0]}.vtp"))
    _, d = dc.read_snapshot(des[-1][1])
    assert len(v["points"]) == c["des"] and np.array_equal(v["points"][:, 2], d["z"])
    assert np.array_equal(v["point_data"]["damage"], d["damage"]) and v["point_data"]["velocity"].shape == (c["des"], 3)
    w = dc.read_vtp(str(res / "vtk" / f"links_{links[-1][0]}.vtp"))
    assert len(w["lines"]) == len(lk["id1"]) and np.array_equal(w["cell_data"]["damage"], lk["damage"])
    md = (res / "report.md").read_text()
    html = (res / "report.html").read_text()
    pngs = re.findall(r"\]\(([^)]+\.png)\)", md)
    assert len(pngs) == 9 and sorted(pngs) == sorted(re.findall(r"src='([^']+\.png)'", html))
    for p in pngs:
        assert _is_png(res / p), p
    for p in ("damage_top.png", "damage_bottom.png", "damage_section.png", "cracks_bottom.png", "impactor.png",
              "broken_links.png", "energy.png"):
        assert p in pngs
    assert "maximum penetration" in md and "energy balance" in html


def test_100k_variant_clamped_drop_height(tmp_path):
    """The 100k-DE variant (scale 0.52), generated through in.slab's scale variable (about 16 s
    the first time, then cached), a few steps on 2 ranks, clamped, at the speed of a 5 m fall."""
    if not MPIEXEC:
        pytest.skip("serial build")
    res = tmp_path / "results"
    log = run_lmp(os.path.join(CASE, "in.slab"), CASE, 2,
                  {"gen": GEN, "scale": 0.52, "support": "clamped", "height": 5, "time": 0.00001,
                   "results": str(res), "dump_every": 100000}, log=str(tmp_path / "log"), timeout=600)
    rep = json.load(open(os.path.join(CASE, "cache", "slab_0.52.json")))
    ball = json.load(open(os.path.join(CASE, "cache", "impactor_0.52.json")))
    assert 95000 < rep["n"] + ball["n"] < 110000 and rep["n_steel"] == 16 * 93
    assert "%d atoms in group slab" % rep["n"] in log
    assert "\nfix hold support freeze\n" in log and "\ngroup support region strip\n" in log
    assert "velocity        impactor set 0 0 -9.90 units box" in log
    names, table = dc.read_log(log)[-1]
    assert table[-1, names.index("Step")] >= 20
    ts = dc.read_timeseries(str(res / "timeseries.csv"))
    assert ts["vz_impactor"][0] == pytest.approx(-math.sqrt(2 * 9.81 * 5), abs=0.01)
    assert abs(dc.energy_balance_series(ts)[-1]) < 1e-3
    assert len(dc.read_snapshot(dc.dump_files(str(res), "des")[-1][1])[1]["id"]) == rep["n"] + ball["n"]


def test_generator_keeps_the_slab_dense(tmp_path):
    """Regression (dem_specimen): concrete DEs wedged between fixed rebar DEs once made every
    jam remove 10 % of the spheres; these arguments gave 2,427 DEs (solid fraction 0.10)."""
    bars = []
    for y in (0.1, 0.3, 0.5, 0.7, 0.9):
        bars += ["--rebar", "0.02", str(y), "0.024", "0.98", str(y), "0.024", "0.012",
                 "--rebar", str(y), "0.02", "0.040", str(y), "0.98", "0.040", "0.012",
                 "--rebar", str(y), "0.02", "0.060", str(y), "0.98", "0.060", "0.012",
                 "--rebar", "0.02", str(y), "0.076", "0.98", str(y), "0.076", "0.012"]
    rep = tmp_path / "r.json"
    subprocess.run([GEN, "--shape", "slab", "--size", "1", "1", "0.1", "--rmin", "0.00637", "--rmax", "0.01274",
                    "--seed", "7", *bars, "--rebar-radius", "0.008", "--rebar-spacing", "0.0253",
                    "--out", str(tmp_path / "s.data"), "--report", str(rep), "--quiet"], check=True)
    r = json.load(open(rep))
    assert r["solid_fraction_concrete"] > 0.5 and r["n_concrete"] > 12000
    assert r["overlap"]["max_over_rmean"] <= 0


def test_bad_support_is_refused(tmp_path):
    with pytest.raises(RuntimeError, match="support must be simple, clamped, oneway or corners, not"):
        run_lmp(os.path.join(CASE, "in.slab"), CASE, 1, {"gen": GEN, "support": "pinned", "results": str(tmp_path)},
                log=str(tmp_path / "log"), timeout=120)


def test_other_scene_flat_impactor_corner_supports(tmp_path):
    """A 0.6 m x 0.6 m x 0.12 m slab with 10 mm bars every 0.2 m, held at its corners, struck by a
    rigid 0.15 m square flat impactor of 20 kg at 5 m/s (scale 2: a few thousand DEs, a few steps):
    the scene's files are cached under names of their own, the impactor has the mass asked for, the
    supports hold the DEs near the four corners, and summarize.py reads the scene's dimensions."""
    res = tmp_path / "results"
    v = {"gen": GEN, "scale": 2, "slab_lx": 0.6, "slab_ly": 0.6, "slab_h": 0.12, "bar_pitch": 0.2,
         "bar_d": 0.01, "bar_r": 0.005, "bar_ls": 0.01, "bar_z": 0.025, "bar_dz": 0.01,
         "support": "corners", "support_inset": 0.1, "support_r": 0.08, "impactor": "hard", "impactor_shape": "box",
         "impactor_d": 0.15, "impactor_hz": 0.1, "impactor_mass": 20, "v0": 5, "time": 0.00002,
         "results": str(res), "dump_every": 100000}
    log = run_lmp(os.path.join(CASE, "in.slab"), CASE, 1, v, log=str(tmp_path / "log"), timeout=600)
    name = "slab_0.6x0.6x0.12_0.2_0.01_0.025_0.01_0.005_0.01"
    rep = json.load(open(os.path.join(CASE, "cache", f"{name}_2.json")))
    assert rep["n_steel"] > 0 and len(rep["rebars"]) == 4 * 3
    assert "\ngroup support region points\n" in log
    n_support = int(re.search(r"(\d+) atoms in group support\n", log).group(1))
    assert n_support >= 4
    g = json.load(open(res / "geometry.json"))
    assert g == {"slab_lx": 0.6, "slab_ly": 0.6, "thickness": 0.12, "impactor_d": 0.15,
                 "impactor_half_height": 0.05}
    out = subprocess.run([sys.executable, os.path.join(CASE, "summarize.py"), str(res), "--no-vtk"],
                         check=True, capture_output=True, text=True)
    s = json.loads(out.stdout)
    assert s["impactor_mass_kg"] == pytest.approx(20, rel=1e-3)
    assert s["impactor_initial_velocity_m_s"] == pytest.approx(-5, abs=1e-6)
    assert not s["perforation"]


def test_parameter_file_without_fcm_is_refused(tmp_path):
    # the rate law and the interface take the concrete's f_cm from the parameter file: a set
    # without it is refused, not run with another concrete's strength
    src = open(os.path.join(EXAMPLES, "common", "c30_37_slab.in")).read()
    p = tmp_path / "old_set.in"
    p.write_text("".join(x for x in src.splitlines(True) if "concrete_fcm" not in x))
    with pytest.raises(RuntimeError, match="old_set.in does not define concrete_fcm: add the line variable concrete_fcm index F"):
        run_lmp(os.path.join(CASE, "in.slab"), CASE, 1, {"gen": GEN, "concrete_params": str(p), "results": str(tmp_path)},
                log=str(tmp_path / "log"), timeout=300)
