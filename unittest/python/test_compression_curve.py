"""The EN 1992-1-1 compression curve and the response summary of demconcrete.curves, against the
code's own statements and a curve whose answers are known in closed form."""
import numpy as np
import pytest

from demconcrete.curves import EPS_CU1, compression_response, ec2_compression


def test_ec2_curve_peaks_at_fcm_at_eps_c1():
    # eq. 3.14 has its maximum f_cm at eta = 1 whatever k; Table 3.1's eps_c1 for C30/37
    # (f_cm 38 MPa) is 2.2 per mil (0.7 * 38^0.31 = 2.16)
    eps = np.linspace(0.0, EPS_CU1, 35001)
    s, ec1 = ec2_compression(eps, 38e6)
    assert ec1 == pytest.approx(2.16e-3, abs=5e-6)
    assert s.max() == pytest.approx(38e6, rel=1e-7)
    assert eps[np.argmax(s)] == pytest.approx(ec1, abs=2e-7)
    # initial slope k f_cm / eps_c1 = 1.05 E_cm (E_cm 32.8 GPa for f_cm 38 MPa)
    assert (s[1] - s[0]) / (eps[1] - eps[0]) == pytest.approx(1.05 * 22e9 * 3.8 ** 0.3, rel=1e-3)


def test_response_of_a_known_curve():
    # linear to 40 MPa at 1e-3, then linear down to 20 MPa at 3e-3 and flat: the peak, the
    # residual 0.5 at 3.5e-3 and the work 20 + 60 + 10 kJ/m3 follow by hand
    e = np.linspace(0.0, 4e-3, 4001)
    s = np.where(e < 1e-3, 40e9 * e, np.maximum(40e6 - 10e9 * (e - 1e-3), 20e6))
    r = compression_response(e, s)
    assert r["peak"] == pytest.approx(40e6)
    assert r["eps_peak"] == pytest.approx(1e-3)
    assert r["residual"] == pytest.approx(0.5, rel=1e-9)
    assert r["work"] == pytest.approx(20e3 + 60e3 + 10e3, rel=1e-6)
    with pytest.raises(ValueError, match="ends at a strain of 0.002"):
        compression_response(e[:2001], s[:2001])


def test_ec2_work_and_residual_of_c30_37():
    # the numbers doc/calibration.rst quotes for the moment transfer law's target: 59 % of f_cm
    # left at eps_cu1 and 98.5 kJ/m3 of work to it
    eps = np.linspace(0.0, EPS_CU1, 7001)
    s, _ = ec2_compression(eps, 38e6)
    r = compression_response(eps, s)
    assert r["residual"] == pytest.approx(0.591, abs=1e-3)
    assert r["work"] == pytest.approx(98.5e3, rel=2e-3)
