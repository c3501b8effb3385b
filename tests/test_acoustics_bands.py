"""mc.acoustics bands and levels: IEC 61260-1 mid-bands and edges computed independently,
the IEC 61672-1 A-weighting table, a 1 kHz sine to 0.01 dB, Parseval to 1e-10 for white
noise, and roughness levels that return what mc.roughness_profile was asked for."""

import numpy as np
import pytest

import modalcpp as mc

ac = mc.acoustics
R10 = [1.0, 1.25, 1.6, 2.0, 2.5, 3.15, 4.0, 5.0, 6.3, 8.0]


def test_third_octave_mid_bands_are_exact_base_ten():
    b = ac.third_octave_bands(20, 20000)
    n = np.arange(-17, 14)
    np.testing.assert_array_equal(b.index, n)
    np.testing.assert_allclose(b.centre_hz, 1000.0 * 10.0 ** (n / 10), rtol=1e-15)
    np.testing.assert_allclose(b.lower_hz, b.centre_hz * 10 ** (-1 / 20), rtol=1e-15)
    np.testing.assert_allclose(b.upper_hz, b.centre_hz * 10 ** (1 / 20), rtol=1e-15)
    np.testing.assert_allclose(b.upper_hz[:-1], b.lower_hz[1:], rtol=1e-14)  # contiguous
    labels = [R10[k % 10] * 10.0 ** (k // 10) * 1000 for k in n]
    np.testing.assert_allclose(b.nominal_hz, labels, rtol=1e-12)
    assert b.nominal_hz[list(n).index(1)] == 1250.0 and b.centre_hz[list(n).index(1)] == pytest.approx(1258.925, abs=1e-3)
    o = ac.octave_bands(31.5, 16000)
    np.testing.assert_allclose(o.nominal_hz, [31.5, 63, 125, 250, 500, 1000, 2000, 4000, 8000, 16000])
    np.testing.assert_allclose(o.upper_hz / o.centre_hz, 10 ** (3 / 20), rtol=1e-15)


def test_a_weighting_matches_the_iec_61672_table():
    # IEC 61672-1:2013 Table 3 (rounded to 0.1 dB) at the exact base-10 frequencies
    n = np.array([-15, -12, -9, -6, -3, 0, 3, 6, 9, 12])
    table = np.array([-39.4, -26.2, -16.1, -8.6, -3.2, 0.0, 1.2, 1.0, -1.1, -6.6])
    a = ac.a_weighting(1000 * 10.0 ** (n / 10))
    assert np.abs(a - table).max() <= 0.05
    assert abs(ac.a_weighting(1000.0)[0]) < 2e-3


@pytest.mark.parametrize("fs_hz, n", [(48000.0, 48000), (44100.0, 40000)])
def test_a_1_khz_sine_gives_its_rms_level_in_its_band(fs_hz, n):
    amp, ref = 3.7, 2e-5
    t = np.arange(n) / fs_hz
    lv = ac.band_levels(amp * np.sin(2 * np.pi * 1000.0 * t + 0.3), fs_hz, reference=ref)
    k = list(lv.nominal_hz).index(1000.0)
    assert lv.level_db[k] == pytest.approx(20 * np.log10(amp / np.sqrt(2) / ref), abs=0.01)


def test_white_noise_band_energies_sum_to_its_energy():
    rng = np.random.default_rng(3)
    bands = ac.third_octave_bands(100, 8000)
    fs_hz, n = 2.0 * bands.upper_hz[-1], 2**16
    f = np.fft.rfftfreq(n, 1 / fs_hz)
    spec = rng.normal(size=f.size) + 1j * rng.normal(size=f.size)
    spec[(f < bands.lower_hz[0]) | (f >= bands.upper_hz[-1])] = 0.0   # band-limited white noise
    x = np.fft.irfft(spec, n)
    lv = ac.band_levels(x, fs_hz, bands=bands)
    assert lv.mean_square.sum() == pytest.approx(np.mean((x - x.mean()) ** 2), rel=1e-10)
    # and each band against an independent periodogram
    p = 2 * np.abs(np.fft.rfft(x)) ** 2 / n**2
    p[-1] /= 2
    for k in range(bands.size):
        sel = (f >= bands.lower_hz[k]) & (f < bands.upper_hz[k])
        assert lv.mean_square[k] == pytest.approx(p[sel].sum(), rel=1e-10)


def test_spectrum_band_levels_sum_lines():
    b = ac.third_octave_bands(900, 1100)
    lv = ac.spectrum_band_levels([950.0, 1000.0, 1050.0, 2000.0], [1.0, 2.0, 3.0, 4.0], bands=b)
    np.testing.assert_allclose(lv.mean_square, [6.0])


def test_roughness_levels_return_what_roughness_profile_was_asked():
    lam = 10.0 ** (-np.arange(7, 22) / 10)            # exact base-10 centres, 0.2 m .. 6.3 mm
    levels = 5.0 - 0.8 * np.arange(lam.size) + np.cos(np.arange(lam.size))
    x, z = mc.roughness_profile(lam, levels, 5.0, 5e-4, 11)
    got = ac.roughness_levels(x, z, lam)
    np.testing.assert_allclose(got.wavelength, np.sort(lam)[::-1], rtol=1e-12)
    np.testing.assert_allclose(got.level_db, levels, atol=1e-6)
    # the IEC default bands: the same edges inside, 10^(1/20) against 2^(1/6) at the ends
    d = ac.roughness_levels(x, z)
    for k, w in enumerate(lam[1:-1], start=1):
        j = int(np.argmin(np.abs(d.wavelength - w)))
        assert d.level_db[j] == pytest.approx(levels[k], abs=1e-6)
    assert d.nominal_wavelength[np.argmin(np.abs(d.wavelength - 10 ** -1.1))] == pytest.approx(0.08)
