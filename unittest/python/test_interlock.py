"""Walraven and Reinhardt's aggregate-interlock relations of demconcrete.interlock: values
worked by hand, the clamp at zero before the crack faces touch, and the fall with the width."""
import pytest

from demconcrete import interlock as il


def test_values_worked_by_hand():
    # w 0.2 mm, delta 0.5 mm, f_cc 45 MPa: tau = -1.5 + (1.8 * 0.2^-0.8 + (0.234 * 0.2^-0.707
    # - 0.2) * 45) * 0.5 = 13.69 MPa, sigma = -2.25 + (1.35 * 0.2^-0.63 + (0.191 * 0.2^-0.552
    # - 0.15) * 45) * 0.5 = 6.68 MPa
    tau, sig = il.walraven(2e-4, 5e-4, 45e6)
    assert tau == pytest.approx(13.69e6, rel=2e-3)
    assert sig == pytest.approx(6.68e6, rel=2e-3)


def test_nothing_is_transmitted_before_the_faces_touch_and_less_across_a_wider_crack():
    assert il.walraven(5e-4, 1e-5, 45e6) == (0.0, 0.0)
    for d in (3e-4, 6e-4, 1e-3):
        assert il.walraven(5e-4, d, 45e6)[0] < il.walraven(2e-4, d, 45e6)[0]


def test_bad_arguments():
    with pytest.raises(ValueError, match="crack width w > 0"):
        il.walraven(0.0, 1e-4, 45e6)
    with pytest.raises(ValueError, match="slip delta is >= 0"):
        il.walraven(1e-4, -1e-4, 45e6)
