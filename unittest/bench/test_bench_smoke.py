"""The benchmark harness (bench/run_bench.py) in its smoke mode: a slab of a few hundred DEs, a few
steps, one repeat. Every case is in the JSON, either run (with the fields of the schema) or skipped
with a reason (the GPU case without a CUDA device, YADE when it is not installed, the all-cores
cases in a serial build); the links are the same in our case, bpm/rotational and YADE; the
Markdown table and the plot are written."""
import json
import os
import shutil
import subprocess
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
BUILD = os.environ.get("DEMC_BUILD", os.path.join(ROOT, "build"))


def test_bench_smoke(tmp_path):
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "run_bench.py"), "--build", BUILD, "--smoke",
                        "--out", str(out), "--work", str(tmp_path / "work")],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    doc = json.load(open(out / "bench.json"))
    assert doc["schema"] == "demconcrete-bench/1"
    for key in ("date", "machine", "build", "dem_info", "gpu", "yade", "settings", "specimens", "results", "ratios"):
        assert key in doc, key
    assert doc["machine"]["cores"] >= 1 and doc["machine"]["hostname"]
    assert doc["build"]["lmp"].endswith("lmp")
    n = doc["settings"]["cores"]
    expected = ["dem-cpu-1", f"dem-cpu-{n}", "dem-gpu", "bpm-1", f"bpm-{n}", "yade-1", f"yade-{n}"]
    expected = list(dict.fromkeys(expected if n > 1 else [c for c in expected if not c.endswith("-1")]))
    res = {r["case"]: r for r in doc["results"] if r["size"] == "smoke"}
    assert sorted(res) == sorted(expected), sorted(res)
    for case, r in res.items():
        assert r["status"] in ("ok", "skipped"), (case, r.get("reason"), r.get("output_tail"))
        if r["status"] == "skipped":
            assert isinstance(r["reason"], str) and r["reason"], case
            continue
        assert r["des"] > 100 and r["links"] > r["des"] and r["steps"] > 0, case
        assert len(r["repeats"]) == 1
        for k in ("loop_s", "wall_s", "particle_steps_per_s", "particle_steps_per_s_per_core", "link_updates_per_s",
                  "peak_host_mem_mb"):
            assert r[k] > 0, (case, k)
        if not case.startswith("yade"):
            assert {"Pair", "Bond", "Neigh", "Comm", "Modify"} <= set(r["timers"]), case
            assert r["contacts"] is not None
    # skipped exactly when the machine lacks the piece, with the reason visible
    assert (res["dem-gpu"]["status"] == "skipped") == (doc["dem_info"].get("cuda_devices", 0) == 0)
    has_yade = bool(shutil.which("yade") or shutil.which("yadedaily"))
    assert (res["yade-1" if n > 1 else f"yade-{n}"]["status"] == "ok") == has_yade
    # the same packing and links in every code
    ok = [r for r in res.values() if r["status"] == "ok"]
    assert len({r["des"] for r in ok}) == 1 and len({r["links"] for r in ok}) == 1, [(r["case"], r["links"]) for r in ok]
    assert any(q["status"] == "ok" and q["ratio"] > 0 for q in doc["ratios"])
    md = (out / "bench.md").read_text()
    for case in expected:
        assert f"| smoke | {case} |" in md, case
    assert (out / "bench.png").stat().st_size > 1000
