"""The confined-strength relations of demconcrete.triaxial: EN 1992-1-1 3.1.9 (continuous at
its switch, sigma_3 = 0.05 f_c) and Richart's f_c + 4.1 sigma_3, and the series' comparison."""
import pytest

from demconcrete import triaxial as tx


def test_ec2_relation_is_continuous_at_its_switch_and_values():
    fc = 38e6
    s = 0.05 * fc
    assert tx.ec2_confined_strength(fc, s) == pytest.approx(1.25 * fc)
    assert tx.ec2_confined_strength(fc, s * (1 + 1e-9)) == pytest.approx(1.25 * fc, rel=1e-8)
    assert tx.ec2_confined_strength(fc, 0) == fc
    # beyond the switch the gain per MPa of pressure is 2.5
    assert tx.ec2_confined_strength(fc, 8e6) == pytest.approx(1.125 * 38e6 + 2.5 * 8e6)


def test_richart_relation():
    assert tx.richart_confined_strength(30e6, 5e6) == pytest.approx(50.5e6)


@pytest.mark.parametrize("f", [tx.ec2_confined_strength, tx.richart_confined_strength])
def test_a_negative_pressure_is_refused(f):
    with pytest.raises(ValueError, match="lateral pressure >= 0"):
        f(30e6, -1e6)


def _res(confine, peak):
    return {"confine": confine, "peak": peak, "strain_at_peak": 1e-3, "complete": True}


def test_compare_takes_the_unconfined_strength_of_the_series():
    rows = tx.compare([_res(4e6, 60e6), _res(None, 40e6)])
    assert [r["sigma3"] for r in rows] == [0.0, 4e6]
    assert rows[1]["k"] == pytest.approx(5.0)
    assert rows[1]["ratio_richart"] == pytest.approx(60 / 56.4)
    assert "| 4.0 MPa | 60.0 MPa |" in tx.table(rows)
    with pytest.raises(ValueError, match="needs the unconfined test"):
        tx.compare([_res(4e6, 60e6)])


def test_kupfer_tension_falls_with_the_lateral_compression():
    assert tx.kupfer_tension(3e6, 38e6, 0) == 3e6
    assert tx.kupfer_tension(3e6, 38e6, 9.5e6) == pytest.approx(3e6 * 0.8)
    # biaxial tension: the uniaxial strength whatever the second tension
    assert tx.kupfer_tension(3e6, 38e6, -1.5e6) == 3e6
    rows = tx.compare_tension([{"confine": 2e6, "peak": 3.6e6, "complete": True},
                               {"confine": None, "peak": 3e6, "complete": True}], 40e6)
    assert rows[1]["ratio_uniaxial"] == pytest.approx(1.2)
    assert rows[1]["ratio_kupfer"] == pytest.approx(3.6 / (3 * 0.96))
    assert "| 2.0 MPa | 3.60 MPa | 1.20 |" in tx.table_tension(rows)


def test_cli_takes_a_lateral_tension_as_a_negative_pressure(monkeypatch, tmp_path):
    """--confine -5e5 (argparse alone would read it as an option) reaches the series as a
    lateral tension with --load tension, and is refused for the confined compression."""
    seen, real = {}, tx.run_series

    def fake(data, params, confine, workdir, rate, load, faces):
        seen.update(confine=confine, load=load)
        return [{"confine": c or None, "peak": 3e6 - 0.5 * max(-c, 0), "complete": True} for c in confine]

    monkeypatch.setattr(tx, "run_series", fake)
    rows = tx.main(["--data", "d", "--params", "p", "--load", "tension", "--faces", "x",
                    "--confine", "-5e5", "-1e6", "--fc", "38e6", "--out", str(tmp_path / "t.json")])
    assert seen["confine"] == [-1e6, -5e5, 0.0]
    assert rows[0]["ratio_kupfer"] == pytest.approx(2.5 / 3)
    with pytest.raises(ValueError, match="with --load tension only"):
        real("d", "p", [-1e6], str(tmp_path / "w"))


def test_kupfer_gerstle_biaxial_compression():
    """sigma_1 = f_c (1 + 3.65 a) / (1 + a)^2, a = sigma_2 / sigma_1: f_c unconfined, 1.1625 f_c
    at equal biaxial compression (a = 1), and the series' rows against it."""
    fc = 37.5e6
    assert tx.kupfer_biaxial_compression(fc, 0) == pytest.approx(fc)
    s = tx.kupfer_biaxial_compression(fc, 1.1625 * fc * 0.999)
    assert s == pytest.approx(1.1625 * fc, rel=2e-3)
    s4 = tx.kupfer_biaxial_compression(fc, 4e6)
    a = 4e6 / s4
    assert s4 == pytest.approx(fc * (1 + 3.65 * a) / (1 + a) ** 2, rel=1e-9)
    with pytest.raises(ValueError, match="exceeds the strength"):
        tx.kupfer_biaxial_compression(fc, 2 * fc)
    rows = tx.compare_biaxial([_res(None, fc), _res(4e6, 43.2e6)])
    assert rows[1]["ratio_kupfer"] == pytest.approx(43.2e6 / s4)
    assert "| 4.0 MPa | 43.2 MPa |" in tx.table_biaxial(rows)
