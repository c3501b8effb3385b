"""Radiation efficiencies against scipy's Hankel functions, and their limits: sigma -> 1 at
high frequency, the monopole (10 dB/decade) and dipole (30 dB/decade) slopes at low."""

import numpy as np
import pytest
from scipy import special

import modalcpp as mc

ac = mc.acoustics


@pytest.mark.parametrize("n", [0, 1, 2, 5])
def test_cylinder_efficiency_is_the_exact_2d_solution(n):
    kr = np.logspace(-1.5, 2, 30)
    hp = special.h2vp(n, kr)   # d/dx H_n^(2)
    np.testing.assert_allclose(ac.cylinder_radiation_efficiency(kr, n),
                               2 / (np.pi * kr * np.abs(hp) ** 2), rtol=1e-10)


def test_limits_high_frequency_and_low_frequency_slopes():
    for n in (0, 1, 2):
        assert ac.cylinder_radiation_efficiency([2000.0], n)[0] == pytest.approx(1.0, abs=2e-3)
    lo = np.array([1e-3, 1e-2])
    s0 = ac.cylinder_radiation_efficiency(lo, 0)
    s1 = ac.cylinder_radiation_efficiency(lo, 1)
    np.testing.assert_allclose(s0, np.pi * lo / 2, rtol=2e-3)            # monopole
    np.testing.assert_allclose(s1, np.pi * lo**3 / 2, rtol=2e-3)         # dipole
    assert 10 * np.log10(s0[1] / s0[0]) == pytest.approx(10.0, abs=0.05)   # dB per decade
    assert 10 * np.log10(s1[1] / s1[0]) == pytest.approx(30.0, abs=0.05)
    r = ac.rail_radiation_ratio([20.0, 2e5])
    assert r[1] == pytest.approx(0.5, abs=2e-3)
    assert r[0] == pytest.approx(0.25 * np.pi * (2 * np.pi * 20 / 343.2 * 0.68 / (2 * np.pi)) ** 3,
                                 rel=2e-2)
