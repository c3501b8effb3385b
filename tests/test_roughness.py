"""mc.roughness_profile: the band spectrum measured independently with numpy's FFT is the
target within 1 dB in every band with at least 20 wavelengths in the length."""

import pickle

import numpy as np
import pytest

import modalcpp as mc

LENGTH, DX = 10.0, 1e-3
WAVELENGTHS = 0.8 * 2.0 ** (-np.arange(21) / 3)      # 0.8 m .. 7.9 mm, one-third octaves
LEVELS = 8.0 - 0.9 * np.arange(21) + 2.0 * np.sin(np.arange(21))  # dB re 1 um


def band_levels(z, length, wavelengths):
    """One-third-octave band levels (dB re 1 um) of a periodic profile by numpy's FFT:
    rms^2 in [2^(-1/6), 2^(1/6)) / lambda from 2 |X_j|^2 / N^2."""
    n = z.size
    X = np.fft.rfft(z)
    f = np.arange(X.size) / length
    power = 2 * np.abs(X) ** 2 / n**2
    power[0] = 0.0
    if n % 2 == 0:
        power[-1] = 0.0
    out = []
    for lam in wavelengths:
        band = (f >= 2 ** (-1 / 6) / lam) & (f < 2 ** (1 / 6) / lam)
        out.append(10 * np.log10(power[band].sum() / 1e-12))
    return np.array(out)


@pytest.mark.parametrize("seed", [0, 12345, 2**63 + 7])
def test_band_spectrum_matches_the_target_within_1_db(seed):
    x, z = mc.roughness_profile(WAVELENGTHS, LEVELS, LENGTH, DX, seed)
    assert x.shape == z.shape == (10001,)
    np.testing.assert_allclose(np.diff(x), DX, rtol=1e-9)
    assert x[0] == 0.0 and x[-1] == LENGTH
    measured = band_levels(z[:-1], LENGTH, WAVELENGTHS)  # one period
    checked = LENGTH / WAVELENGTHS >= 20
    assert checked.sum() == 18  # 0.8, 0.63 and 0.504 m have fewer than 20 wavelengths
    assert np.abs(measured[checked] - LEVELS[checked]).max() < 1.0
    # in fact exact: every component sits on a DFT wavenumber of the length
    assert np.abs(measured[checked] - LEVELS[checked]).max() < 1e-6
    # total r.m.s.: the bands' r.m.s. added in power
    assert np.sqrt(np.mean(z[:-1] ** 2)) == pytest.approx(
        1e-6 * np.sqrt(np.sum(10 ** (LEVELS / 10))), rel=1e-9)


def test_same_seed_same_profile_other_seed_other_profile():
    a = mc.roughness_profile(WAVELENGTHS, LEVELS, LENGTH, DX, 7)[1]
    b = mc.roughness_profile(list(WAVELENGTHS[::-1]), list(LEVELS[::-1]), LENGTH, DX, 7)[1]
    np.testing.assert_array_equal(a, mc.roughness_profile(WAVELENGTHS, LEVELS, LENGTH, DX, 7)[1])
    assert np.abs(a - mc.roughness_profile(WAVELENGTHS, LEVELS, LENGTH, DX, 8)[1]).max() > 1e-6
    np.testing.assert_array_equal(b, a)  # the bands are taken by wavenumber, in any order


def test_the_profile_drives_an_impact_through_the_wheel_envelope():
    x, z = mc.roughness_profile([0.05, 0.04, 0.0315, 0.025], [10.0, 8.0, 6.0, 4.0], 1.0, 1e-4, 3)
    exc = mc.Excitation.from_rail_profile(x, z)
    model = mc.ImpactModel(excitation=exc)
    res = model.simulate(0.02, dt=2e-6)
    assert res.peak_force > 1.05e5
    again = pickle.loads(pickle.dumps(model)).simulate(0.02, dt=2e-6)
    np.testing.assert_array_equal(again.contact_force, res.contact_force)


def test_bad_input():
    with pytest.raises(ValueError, match="^levels_db:"):
        mc.roughness_profile([0.1, 0.05], [1.0], 1.0, 1e-3, 0)
    with pytest.raises(ValueError, match="^wavelengths: the band of .* beyond the Nyquist"):
        mc.roughness_profile([0.1, 0.004], [1.0, 1.0], 1.0, 2e-3, 0)
    with pytest.raises(ValueError, match="^dx:"):
        mc.roughness_profile([0.1], [1.0], 1.0, 3e-4, 0)
    with pytest.raises(ValueError, match="^seed:"):
        mc.roughness_profile([0.1], [1.0], 1.0, 1e-3, -1)
    with pytest.raises(TypeError, match="^seed:"):
        mc.roughness_profile([0.1], [1.0], 1.0, 1e-3, 1.5)
