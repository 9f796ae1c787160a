"""demconcrete.ballistic: the Lambert-Jonas fit recovers known parameters from noisy synthetic
residual speeds (and exact ones with p = 2 fixed, or with a given for a single point); the
bisection on a synthetic perforation function (a stand-in runner) brackets the limit within
max-runs, also when the initial bracket must be extended up or down and with runs at once;
the classification of a run's end from its time series; the command line's argument checks;
in.slab refuses an unknown impactor; and one real end-to-end run at scale 2 with the hard
impactor (a perforation at 150 m/s, and at 0.5 m/s an impactor stopped by the slab), whose
ballistic.json agrees with the runs' summaries, then the same two runs at once through a
stand-in lmp that copies them back (the concurrent path, without two real runs)."""
import json
import os
import shutil
import stat
import subprocess
import sys

import numpy as np
import pytest

from demconcrete import ballistic as bl
from demtest import EXAMPLES, LMP, run_lmp

CASE = os.path.join(EXAMPLES, "slab-impact")
INPUT = os.path.join(CASE, "in.slab")
GEN = os.path.join(os.environ.get("DEMC_BUILD", os.path.join(EXAMPLES, "..", "build")), "dem_specimen")
HAVE_SCIPY = True
try:
    import scipy.optimize  # noqa: F401
except ImportError:
    HAVE_SCIPY = False
METHODS = [False, pytest.param(True, marks=pytest.mark.skipif(not HAVE_SCIPY, reason="scipy not installed"))]


# ---------------------------------------------------------------------------------------- fit

@pytest.mark.parametrize("use_scipy", METHODS)
def test_fit_recovers_parameters_from_noisy_data(use_scipy):
    """a 0.7, V_bl 40 m/s, p 2.5, 8 speeds from 45 to 150 m/s, Gaussian noise of 0.3 m/s on v_r:
    V_bl within 1.5 m/s, a within 0.03, p within 0.3; the rms residual is that of the noise."""
    rng = np.random.default_rng(12)
    v = np.array([45, 50, 60, 70, 85, 100, 120, 150.0])
    vr = bl.lambert_jonas(v, 0.7, 40.0, 2.5) + rng.normal(0, 0.3, len(v))
    f = bl.fit_lambert_jonas(v, vr, use_scipy=use_scipy)
    assert f["free"] == ["a", "v_bl", "p"] and f["n"] == 8 and not f["notes"]
    assert f["v_bl_m_s"] == pytest.approx(40.0, abs=1.5)
    assert f["a"] == pytest.approx(0.7, abs=0.03)
    assert f["p"] == pytest.approx(2.5, abs=0.3)
    assert 0.1 < f["rms_m_s"] < 0.5
    assert ("scipy" in f["method"]) == bool(use_scipy)


@pytest.mark.parametrize("use_scipy", METHODS)
def test_fit_recht_ipson_p_given(use_scipy):
    """p = 2 given (Recht-Ipson), a = 17.4/(17.4 + 12) and V_bl 55 m/s, noise 0.2 m/s: a within
    0.01, V_bl within 1 m/s."""
    rng = np.random.default_rng(3)
    a = 17.4 / (17.4 + 12.0)
    v = np.array([60, 70, 90, 120, 160.0])
    vr = bl.lambert_jonas(v, a, 55.0, 2.0) + rng.normal(0, 0.2, len(v))
    f = bl.fit_lambert_jonas(v, vr, p=2.0, use_scipy=use_scipy)
    assert f["free"] == ["a", "v_bl"] and f["p"] == 2.0
    assert f["a"] == pytest.approx(a, abs=0.01) and f["v_bl_m_s"] == pytest.approx(55.0, abs=1.0)


def test_fit_fewer_points_than_parameters_fixes_p():
    """2 perforating runs for a, V_bl, p: p is fixed at 2 and said so, a and V_bl are exact; a
    single run needs a (Recht-Ipson a = m/(m + m_plug)) and gives V_bl exactly."""
    v = np.array([50.0, 100.0])
    f = bl.fit_lambert_jonas(v, bl.lambert_jonas(v, 0.6, 30.0, 2.0))
    assert f["p"] == 2.0 and f["free"] == ["a", "v_bl"]
    assert any("p fixed at 2 (Recht-Ipson)" in n for n in f["notes"])
    assert f["a"] == pytest.approx(0.6, rel=1e-6) and f["v_bl_m_s"] == pytest.approx(30.0, rel=1e-6)
    f = bl.fit_lambert_jonas([80.0], bl.lambert_jonas([80.0], 0.5, 45.0, 2.0), a=0.5)
    assert f["free"] == ["v_bl"] and f["p"] == 2.0 and f["v_bl_m_s"] == pytest.approx(45.0, rel=1e-6)
    with pytest.raises(ValueError, match="give a"):
        bl.fit_lambert_jonas([80.0], [30.0])
    with pytest.raises(ValueError):
        bl.fit_lambert_jonas([80.0, -1.0], [30.0, 1.0])


def test_lambert_jonas_form():
    v = np.array([10.0, 30.0, 50.0])
    np.testing.assert_allclose(bl.lambert_jonas(v, 0.5, 30.0, 2.0), [0, 0, 0.5 * 40.0])


# ---------------------------------------------------------------------------------- bisection

class Fake:
    """A stand-in runner: perforation at v0 >= limit; records the batches it was given."""

    def __init__(self, limit):
        self.limit = limit
        self.batches = []

    def __call__(self, speeds):
        self.batches.append(list(speeds))
        return [{"v0": v, "perforated": v >= self.limit, "decided": True, "residual_settled": True,
                 "residual_speed_m_s": 0.6 * np.sqrt(max(v ** 2 - self.limit ** 2, 0.0)),
                 "recht_ipson_a": 0.6} for v in speeds]


def _check(records, limit, max_runs):
    assert len(records) <= max_runs
    lo, hi, ok = bl.bracket_of(records)
    assert ok and lo < limit <= hi
    return lo, hi


def test_bisection_finds_the_bracket():
    f = Fake(37.3)
    rec = bl.find_ballistic_limit(f, (20, 60), max_runs=6, log=lambda s: None)
    lo, hi = _check(rec, 37.3, 6)
    assert len(rec) == 6 and hi - lo == pytest.approx(40 / 2 ** 4)
    assert f.batches == [[20.0, 60.0], [40.0], [30.0], [35.0], [37.5]]
    res = bl.analyse(rec)
    assert res["v_bl_bracket_m_s"] == [35.0, 37.5] and res["v_bl_m_s"] == pytest.approx(36.25)
    # two perforating runs (37.5, 40, 60: three): the fit recovers the stand-in's limit
    assert res["fit"]["v_bl_m_s"] == pytest.approx(37.3, abs=0.05)


def test_bisection_runs_at_once_and_stops_at_max_runs():
    f = Fake(37.3)
    rec = bl.find_ballistic_limit(f, (20, 60), max_runs=7, parallel=3, log=lambda s: None)
    lo, hi = _check(rec, 37.3, 7)
    assert [len(b) for b in f.batches] == [2, 3, 2]
    assert f.batches[1] == [30.0, 40.0, 50.0] and hi - lo == pytest.approx(10 / 3, rel=1e-5)


def test_bisection_extends_the_bracket():
    f = Fake(100.0)                       # neither end perforates: 40, 80, 160, then bisection
    rec = bl.find_ballistic_limit(f, (10, 20), max_runs=6, log=lambda s: None)
    _check(rec, 100.0, 6)
    assert [b[0] for b in f.batches[:4]] == [10.0, 40.0, 80.0, 160.0]
    f = Fake(5.0)                         # both ends perforate: 10, 5, 2.5, then bisection
    rec = bl.find_ballistic_limit(f, (20, 60), max_runs=6, log=lambda s: None)
    lo, hi = _check(rec, 5.0, 6)
    assert [b[0] for b in f.batches[:4]] == [20.0, 10.0, 5.0, 2.5] and (lo, hi) == (3.75, 5.0)
    f = Fake(1000.0)                      # never reached within max_runs: reported as such
    rec = bl.find_ballistic_limit(f, (10, 20), max_runs=3, log=lambda s: None)
    res = bl.analyse(rec)
    assert len(rec) == 3 and res["v_bl_bracket_m_s"] == [40.0, None] and res["v_bl_m_s"] is None


def test_bisection_tolerance_and_arguments():
    f = Fake(37.3)
    rec = bl.find_ballistic_limit(f, (20, 60), max_runs=20, tol=5.0, log=lambda s: None)
    lo, hi = _check(rec, 37.3, 20)
    assert hi - lo <= 5.0 and len(rec) == 5
    with pytest.raises(ValueError):
        bl.find_ballistic_limit(f, (60, 20), log=lambda s: None)
    with pytest.raises(ValueError):
        bl.find_ballistic_limit(f, (20, 60), max_runs=1, log=lambda s: None)


def test_analyse_reports_undecided_and_non_monotonic_runs():
    rec = [{"v0": 20.0, "perforated": False, "decided": False},
           {"v0": 40.0, "perforated": True, "decided": True, "residual_settled": False,
            "residual_speed_m_s": 10.0, "recht_ipson_a": 0.5},
           {"v0": 50.0, "perforated": False, "decided": True}]
    res = bl.analyse(rec)
    assert res["v_bl_bracket_m_s"] == [20.0, 40.0] and not res["consistent"]
    text = " ".join(res["notes"])
    assert "not monotonic" in text and "undecided runs" in text and "lower end of the bracket" in text
    assert "still slowing down" in text
    # a single perforating run: p = 2 and a from its plug (Recht-Ipson)
    assert res["fit"]["free"] == ["v_bl"] and res["fit"]["v_bl_m_s"] == pytest.approx(np.sqrt(40 ** 2 - 20 ** 2))


def test_classify():
    t = np.linspace(0, 0.01, 201)
    free = {"time": t, "vz_impactor": -50 - 9.81 * t}           # free flight after the exit
    assert bl.classify({"perforation": True}, free, 150.0)[:2] == ("perforation", True)
    slowing = {"time": t, "vz_impactor": -50 + 5000 * t}    # 5 m/s in the last ms
    assert bl.classify({"perforation": True}, slowing, 150.0)[:2] == ("perforation", False)
    assert bl.classify({"perforation": False}, {"time": t, "vz_impactor": 0.5 + 0 * t}, 5.0)[0] == "rebound"
    assert bl.classify({"perforation": False}, {"time": t, "vz_impactor": -0.02 + 0 * t}, 5.0)[0] == "stopped"
    assert bl.classify({"perforation": False}, {"time": t, "vz_impactor": -2 + 0 * t}, 5.0)[0] == "undecided"


# ------------------------------------------------------------------------------ command line

@pytest.mark.parametrize("args,msg", [
    (["--speeds", "60", "20"], "--speeds LO HI needs 0 < LO < HI"),
    (["--max-runs", "1"], "--max-runs must be >= 2"),
    (["--time", "0"], "--time must be > 0"),
    (["--vars", "scale"], "--vars needs name value pairs"),
    (["--vars", "scale 2 v0 30"], "v0 set by the ballistic driver itself"),
    (["--input", "/nonexistent/in.slab"], "--input /nonexistent/in.slab: no such file"),
])
def test_command_line_checks(tmp_path, capsys, args, msg):
    with pytest.raises(SystemExit) as e:
        bl.main(args + ["--input", INPUT] * ("--input" not in args) + ["--out", str(tmp_path / "o")])
    assert e.value.code == 2 and msg in capsys.readouterr().err
    assert not (tmp_path / "o").exists()


def test_bad_impactor_is_refused(tmp_path):
    with pytest.raises(RuntimeError, match="in.slab: impactor must be concrete or hard, not bogus"):
        run_lmp(INPUT, CASE, 1, {"gen": GEN, "impactor": "bogus", "results": str(tmp_path)},
                log=str(tmp_path / "log"), timeout=120)


# ------------------------------------------------------------------------------- end to end

# scale 2 (1,964 DEs), the hard impactor, 3 ms. gap is the clearance of the sphere's nominal
# lowest point above the plane top face; with DEs this big the nearest impactor and slab DEs lie
# further apart, and gap -0.0065 leaves about 0.5 mm: the slow impactor touches at about 1 ms
# and is stopped by 2 ms, the fast one perforates at about 2 ms and flies on (4,100 steps each)
VARS = f"impactor hard scale 2 gap -0.0065 dump_every 100000 gen {GEN}"
LOW, HIGH, TIME = 0.5, 150.0, 0.003


@pytest.fixture(scope="module")
def e2e(tmp_path_factory):
    out = tmp_path_factory.mktemp("ballistic")
    p = subprocess.run([sys.executable, "-m", "demconcrete.ballistic", "--input", INPUT, "--lmp", LMP,
                        "--vars", VARS, "--speeds", str(LOW), str(HIGH), "--max-runs", "2",
                        "--time", str(TIME), "--out", str(out)],
                       capture_output=True, text=True, timeout=900)
    assert p.returncode == 0, p.stdout[-3000:] + p.stderr[-3000:]
    return out, p.stdout, json.load(open(out / "ballistic.json"))


def test_end_to_end_scale2_hard_impactor(e2e):
    out, stdout, doc = e2e
    runs = {r["v0"]: r for r in doc["runs"]}
    assert sorted(runs) == [LOW, HIGH] and doc["vars"]["impactor"] == "hard"
    hi, lo = runs[HIGH], runs[LOW]
    # 150 m/s: the hard sphere perforates and leaves at a lower speed, settled
    assert hi["perforated"] and hi["state"] == "perforation" and hi["decided"]
    assert -HIGH < hi["impactor_residual_velocity_m_s"] < 0 and hi["residual_settled"]
    assert hi["residual_speed_m_s"] == pytest.approx(-hi["impactor_residual_velocity_m_s"])
    assert hi["plug_mass_kg"] > 0 and 0 < hi["recht_ipson_a"] < 1
    # 0.5 m/s: no perforation, the impactor stopped or bounced back by the end
    assert not lo["perforated"] and lo["state"] in ("rebound", "stopped") and lo["decided"]
    assert lo["impactor_residual_velocity_m_s"] > -0.05 and lo["residual_speed_m_s"] == 0.0
    # the bracket, its midpoint, the one-point fit (p = 2, a from the plug: Recht-Ipson)
    assert doc["v_bl_bracket_m_s"] == [LOW, HIGH] and doc["v_bl_m_s"] == pytest.approx((LOW + HIGH) / 2)
    f = doc["fit"]
    assert f["n"] == 1 and f["p"] == 2.0 and f["a"] == pytest.approx(hi["recht_ipson_a"])
    assert 0 <= doc["v_bl_fit_m_s"] < HIGH and any("Recht-Ipson" in n for n in f["notes"])
    # every run's record is its summary (summarize.py), which exists in its own folder
    for r in doc["runs"]:
        s = json.load(open(os.path.join(r["results"], "summary.json")))
        assert os.path.dirname(r["results"]) == str(out / f"v{r['v0']:g}")
        assert s["perforation"] == r["perforated"] and s["plug_mass_kg"] == r["plug_mass_kg"]
        assert s["impactor_residual_velocity_m_s"] == r["impactor_residual_velocity_m_s"]
        assert s["impactor_initial_velocity_m_s"] == pytest.approx(-r["v0"])
        assert r["time_s"] >= TIME * 0.99 and s["counts"]["impactor"] > 50
        assert os.path.exists(os.path.join(os.path.dirname(r["results"]), "log.lammps"))
    assert "V_bl = " in stdout and "bracket [0.5, 150]" in stdout
    if _have_matplotlib():
        with open(out / "ballistic.png", "rb") as fh:
            assert fh.read(8) == b"\x89PNG\r\n\x1a\n"


def _have_matplotlib():
    try:
        import matplotlib  # noqa: F401
        return True
    except ImportError:
        return False


STAND_IN = r'''#!{python}
# a stand-in lmp: copies the result folder of the real run at the same v0; a run of no step
# (time 0) makes an empty folder; records when each run started and ended
import json, os, shutil, sys, time
a = sys.argv[1:]
var = {{a[i + 1]: a[i + 2] for i in range(len(a)) if a[i] == "-var"}}
log = a[a.index("-log") + 1]
with open({events!r}, "a") as f:
    f.write(json.dumps(["start", var["v0"], var["time"], time.time()]) + "\n")
if float(var["time"]) == 0:
    os.makedirs(var["results"], exist_ok=True)
else:
    time.sleep(1.0)
    src = json.load(open({table!r}))[var["v0"]]
    shutil.copytree(src, var["results"])
open(log, "w").write("stand-in\n")
with open({events!r}, "a") as f:
    f.write(json.dumps(["end", var["v0"], var["time"], time.time()]) + "\n")
'''


def _stand_in(tmp_path, doc):
    """The stand-in lmp over the real runs of doc, and the file of its start and end events."""
    table = {f"{r['v0']:g}": r["results"] for r in doc["runs"]}
    (tmp_path / "table.json").write_text(json.dumps(table))
    events = tmp_path / "events"
    fake = tmp_path / "lmp"
    fake.write_text(STAND_IN.format(python=sys.executable, events=str(events), table=str(tmp_path / "table.json")))
    fake.chmod(fake.stat().st_mode | stat.S_IXUSR)
    return fake, events


def test_runs_at_once_through_a_stand_in_lmp(e2e, tmp_path):
    """--parallel 2: the specimen is prepared first by a run of no step, alone, then both runs go
    at once; the record equals that of the real runs."""
    out, _, doc = e2e
    fake, events = _stand_in(tmp_path, doc)
    if (os.cpu_count() or 1) < 2:
        pytest.skip("one core: no runs at once")
    doc2 = bl.main(["--input", INPUT, "--lmp", str(fake), "--vars", VARS, "--speeds", str(LOW), str(HIGH),
                    "--max-runs", "2", "--time", str(TIME), "--parallel", "2", "--out", str(tmp_path / "o")])
    ev = [json.loads(x) for x in events.read_text().splitlines()]
    assert ev[0][:3] == ["start", "1", "0"] and ev[1][:3] == ["end", "1", "0"]
    starts = [e[3] for e in ev[2:] if e[0] == "start"]
    ends = [e[3] for e in ev[2:] if e[0] == "end"]
    assert len(starts) == 2 and max(starts) < min(ends)            # the two runs overlapped
    keys = ("v0", "perforated", "state", "impactor_residual_velocity_m_s", "plug_mass_kg", "plug_velocity_m_s")
    assert [{k: r[k] for k in keys} for r in doc2["runs"]] == [{k: r[k] for k in keys} for r in doc["runs"]]
    assert doc2["v_bl_bracket_m_s"] == doc["v_bl_bracket_m_s"] and doc2["parallel"] == 2
    shutil.rmtree(tmp_path / "o")


def test_resume_reuses_finished_runs_of_the_same_input(e2e, tmp_path):
    """--resume: a speed whose folder holds a finished run (run.json) of the same input and
    variables is read back, not run; another variable value runs again."""
    out, _, doc = e2e
    fake, events = _stand_in(tmp_path, doc)
    o = str(tmp_path / "o")
    args = ["--input", INPUT, "--lmp", str(fake), "--speeds", str(LOW), str(HIGH), "--max-runs", "2",
            "--time", str(TIME), "--out", o]
    first = bl.main(args + ["--vars", VARS])
    started = lambda: sum(1 for x in events.read_text().splitlines() if json.loads(x)[0] == "start")
    assert started() == 2 and not any(r["reused"] for r in first["runs"])
    again = bl.main(args + ["--vars", VARS, "--resume"])
    assert started() == 2 and all(r["reused"] for r in again["runs"])     # nothing ran
    keys = ("v0", "perforated", "state", "impactor_residual_velocity_m_s", "plug_mass_kg", "wall_s")
    assert [{k: r[k] for k in keys} for r in again["runs"]] == [{k: r[k] for k in keys} for r in first["runs"]]
    # a moved folder is still the same run; another variable value is not
    shutil.move(o, o + "_moved")
    moved = bl.main(args[:-1] + [o + "_moved", "--vars", VARS, "--resume"])
    assert started() == 2 and all(r["reused"] for r in moved["runs"])
    other = bl.main(args[:-1] + [o + "_moved", "--vars", VARS.replace("gap -0.0065", "gap -0.0064"), "--resume"])
    assert started() == 4 and not any(r["reused"] for r in other["runs"])


def test_command_carries_the_lmp_arguments(tmp_path):
    # -sf gpu and the like go right after the binary, before the input, in every run's command
    inp = os.path.join(EXAMPLES, "slab-impact", "in.slab")
    r = bl.SlabRunner(inp, "lmp", str(tmp_path), 0.01, [("impactor", "hard")],
                             lmp_args=["-sf", "gpu", "-pk", "gpu", "1"])
    cmd = r.command(30.0, str(tmp_path / "v30" / "results"))
    assert cmd[:7] == ["lmp", "-sf", "gpu", "-pk", "gpu", "1", "-in"]
    assert cmd[cmd.index("v0") - 1:cmd.index("v0") + 2] == ["-var", "v0", "30"]
    assert ["-var", "impactor", "hard"] == cmd[cmd.index("impactor") - 1:cmd.index("impactor") + 2]
