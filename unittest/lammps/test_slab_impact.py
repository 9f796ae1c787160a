"""The slab-impact scene (examples/slab-impact) on a reduced run: the specimen is generated and
cached, in.slab runs a few hundred steps past first contact, summarize.py writes summary.json and
the damage maps; the summary fields exist and agree with the run (counts by mode equal the
thermo counts, energy balance within 1e-2 of the impact energy)."""
import json
import os
import subprocess
import sys

from demtest import EXAMPLES, run_lmp

CASE = os.path.join(EXAMPLES, "slab-impact")


def test_reduced_slab_impact(tmp_path):
    gen = os.path.join(os.environ.get("DEMC_BUILD", ""), "dem_specimen")
    subprocess.run(["bash", os.path.join(CASE, "make_specimen.sh"), gen], check=True, capture_output=True)
    res = tmp_path / "results"
    # 0.9 ms: the impactor (1 cm above the slab at 20 m/s) has been in contact for 0.4 ms
    run_lmp(os.path.join(CASE, "in.slab"), CASE, 1, {"time": 0.0009, "results": str(res), "dump_every": 400},
            log=str(tmp_path / "log"), timeout=900)
    out = subprocess.run([sys.executable, os.path.join(CASE, "summarize.py"), str(res)], check=True,
                         capture_output=True, text=True)
    s = json.load(open(res / "summary.json"))
    assert json.loads(out.stdout) == s
    for f in ("timeseries.txt", "breaks.dump", "summary.json", "report.md", "damage_top.png", "damage_bottom.png",
              "damage_section.png", "impactor_velocity.png"):
        assert (res / f).stat().st_size > 0, f
    assert s["impactor_initial_velocity_m_s"] == -20.0
    assert -20.0 < s["impactor_residual_velocity_m_s"] < 0.0         # slowed, still moving down
    assert s["links_broken"]["tension"] == s["links_broken_thermo"]["tension"] > 0
    assert s["links_broken"]["shear"] == s["links_broken_thermo"]["shear"]
    assert abs(s["energy_balance_relative"]) < 1e-2
    assert s["perforation"] is False
