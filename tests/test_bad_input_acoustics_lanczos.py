"""Bad input to the modules merged in this round (issue 24's standard: a clear error naming
the argument, never a crash, a hang, a NaN or a silent wrong answer): the acoustics
functions and the block-Lanczos options of the sparse band solver (``block_size``,
``sturm_factorization``). The independent truths: the formulas' limits (A-weighting's
high-frequency asymptote, the cylinder's efficiency -> 0 as kr -> 0 and -> 1 as kr grows)
and scipy's dense eigenvalues."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg
import scipy.sparse as sp

import modalcpp as mc
from modalcpp import acoustics as ac
from modalcpp.sparse_modes import solve_sparse_modes

NONFINITE = (math.nan, math.inf, -math.inf)


def raises(fn, exc, name):
    with pytest.raises(exc) as info:
        fn()
    msg = str(info.value)
    assert msg.startswith(name + ":"), msg
    return msg


# ------------------------------------------------------------------ acoustics: bands
@pytest.mark.parametrize("args, name", [
    ((-1.0, 1e4), "f_min_hz"), ((math.nan, 1e4), "f_min_hz"), ((100.0, 50.0), "f_max_hz"),
    ((50.0, math.inf), "f_max_hz"), ((0.0, 1e4), "f_min_hz"),
])
def test_band_limits(args, name):
    raises(lambda: ac.third_octave_bands(*args), ValueError, name)
    raises(lambda: ac.octave_bands(*args), ValueError, name)


def test_a_weighting_refuses_non_positive_and_stays_finite_at_extremes():
    for bad in (0.0, -1.0) + NONFINITE:
        raises(lambda b=bad: ac.a_weighting([b]), ValueError, "f_hz")
    # Before: NaN at 1e300 Hz (f^4 overflowed, inf / inf). The truth: the formula's
    # asymptotes, 20 log10(f4^2 / f^2) + 2 above f4 and 20 log10(f^4 / (f1^2 f2 f3)) + 2
    # far below f1 (IEC 61672-1, Annex E).
    f1, f2, f3, f4 = 20.598997, 107.65265, 737.86223, 12194.217
    hi = np.array([1e10, 1e100, 1e300])
    assert np.allclose(ac.a_weighting(hi), 40 * (np.log10(f4) - np.log10(hi)) + 2.0, atol=1e-6)
    lo = np.array([1e-10, 1e-100, 1e-300])
    assert np.allclose(ac.a_weighting(lo), 80 * np.log10(lo) - 20 * np.log10(f1**2 * f2 * f3)
                       + 2.0, atol=1e-6)
    # And the standard's 1 kHz normalisation.
    assert ac.a_weighting([1000.0])[0] == pytest.approx(0.0, abs=1e-3)


@pytest.mark.parametrize("call, name", [
    (lambda: ac.band_levels(np.ones(100), 0.0), "fs_hz"),
    (lambda: ac.band_levels(np.ones(100), math.nan), "fs_hz"),
    (lambda: ac.band_levels(np.ones(0), 1000.0), "x"),
    (lambda: ac.band_levels(np.full(100, math.nan), 1000.0), "x"),
    (lambda: ac.band_levels(np.ones(100), 1000.0, reference=0.0), "reference"),
    (lambda: ac.band_levels(np.ones(100), 1000.0, bands="decade"), "bands"),
    (lambda: ac.spectrum_band_levels([100.0, 200.0], [-1.0, 1.0]), "power"),
    (lambda: ac.spectrum_band_levels([100.0, 200.0], [1.0]), "power"),
    (lambda: ac.roughness_levels([0.0], [0.0]), "x"),
    (lambda: ac.roughness_levels(np.linspace(0, 1, 100), np.full(100, math.nan)), "z"),
    (lambda: ac.roughness_levels(np.linspace(0, 1, 100), np.zeros(100), [-0.1]),
     "wavelengths"),
    (lambda: ac.cnossos_rail_roughness("X"), "roughness_class"),
    (lambda: ac.cnossos_wheel_roughness("wood"), "brake"),
    (lambda: ac.cnossos_contact_filter(0.0), "wheel_diameter"),
    (lambda: ac.cnossos_contact_filter(0.92, -1.0), "load"),
    (lambda: ac.cnossos_impact_roughness(-1.0), "joints_per_100m"),
    (lambda: ac.en15461_positions(0.0), "spacing"),
    (lambda: ac.en15461_decay_rate([1.0, 2.0], [1.0]), "distances"),
])
def test_acoustics_bad_input_names_the_argument(call, name):
    raises(call, ValueError, name)


# ------------------------------------------------------------------ acoustics: contact patch
@pytest.mark.parametrize("kw, name, text", [
    ({"wheel_radius": 1e300}, "wheel_radius", "[0.05, 2] m"),
    ({"wheel_radius": 0.0}, "wheel_radius", "[0.05, 2] m"),
    ({"rail_radius": 1e-300}, "rail_radius", "[0.01, 100] m"),
    ({"load": 1e300}, "load", "[1, 1e+06] N"),
    ({"load": math.nan}, "load", ""),
    ({"youngs_modulus": 1e30}, "youngs_modulus", "[1e+09, 1e+12] Pa"),
    ({"poisson_ratio": 0.5}, "poisson_ratio", "[0, 0.5)"),
    ({"wheel_transverse_radius": 0.0}, "wheel_transverse_radius", ""),
])
def test_hertz_patch_ranges(kw, name, text):
    """Before: a 1e300 m wheel, a 1e-300 m rail head and a 1e300 N load were accepted."""
    msg = raises(lambda: ac.hertz_patch(**kw), ValueError, name)
    assert text in msg, msg
    # The same checks reach contact_filter, which builds the patch.
    if name in ("wheel_radius", "load"):
        raises(lambda: ac.contact_filter([0.01, 0.1], **kw), ValueError, name)


def test_hertz_patch_at_the_defaults_gives_the_papers_constant():
    assert ac.hertz_patch().c_h == pytest.approx(9.41e10, rel=5e-3)


def test_contact_filter_wavelengths():
    for bad in (0.0, -1.0) + NONFINITE:
        raises(lambda b=bad: ac.contact_filter([b]), ValueError, "wavelengths")
    raises(lambda: ac.contact_filter([0.1], model="other"), ValueError, "model")


# ------------------------------------------------------------------ acoustics: radiation
def test_cylinder_radiation_efficiency_limits_instead_of_nan():
    """Before: NaN at kr = 1e-300 (Y_n overflowed, inf - inf). The truth: the efficiency
    tends to 0 as kr -> 0 and to 1 as kr -> infinity (Junger & Feit 1986)."""
    for n in (0, 1, 3, 10):
        small = ac.cylinder_radiation_efficiency([1e-300, 1e-100, 1e-10], n)
        assert np.isfinite(small).all() and (small >= 0).all() and (small < 1e-9).all()
        big = ac.cylinder_radiation_efficiency([1e4, 1e6], n)
        assert np.allclose(big, 1.0, atol=1e-3), big
    msg = raises(lambda: ac.cylinder_radiation_efficiency([1e7], 1), ValueError, "kr")
    assert "1e+06" in msg
    for bad in (0.0, -1.0) + NONFINITE:
        raises(lambda b=bad: ac.cylinder_radiation_efficiency([b], 0), ValueError, "kr")
    raises(lambda: ac.cylinder_radiation_efficiency([1.0], -1), ValueError, "n")
    raises(lambda: ac.cylinder_radiation_efficiency([1.0], 61), ValueError, "n")
    raises(lambda: ac.cylinder_radiation_efficiency([1.0], 1.5), TypeError, "n")


@pytest.mark.parametrize("call, name", [
    (lambda: ac.rail_radiation_ratio([1e300]), "f_hz"),      # before: inf
    (lambda: ac.rail_radiation_ratio([-1.0]), "f_hz"),
    (lambda: ac.rail_radiation_ratio([100.0], 1e300), "perimeter"),  # before: inf
    (lambda: ac.rail_radiation_ratio([100.0], 0.0), "perimeter"),
    (lambda: ac.rail_radiation_ratio([100.0], air_density=-1.0), "air_density"),  # before: accepted
    (lambda: ac.rail_radiation_ratio([100.0], speed_of_sound=0.0), "speed_of_sound"),
    (lambda: ac.rail_radiation_ratio([100.0], speed_of_sound=1e9), "speed_of_sound"),
])
def test_rail_radiation_ratio_ranges(call, name):
    raises(call, ValueError, name)


def test_rail_radiation_ratio_high_frequency_limit():
    # sigma_1 -> 1, the ratio -> 1/2 (the docstring's limit).
    assert ac.rail_radiation_ratio([1e5])[0] == pytest.approx(0.5, abs=1e-3)


def test_decay_rate_bad_input():
    short = mc.DiscreteSupportTrack(bays=12, elements_per_bay=4)
    raises(lambda: ac.decay_rate(short, [100.0]), ValueError, "track")


# ------------------------------------------------------------------ block Lanczos options
N = 120
K = (sp.diags([-np.ones(N - 1), 2 * np.ones(N), -np.ones(N - 1)], [-1, 0, 1]) * 1e6).tocsc()
M = sp.identity(N, format="csc")
EXACT = np.sqrt(scipy.linalg.eigh(K.toarray(), M.toarray(), eigvals_only=True))


@pytest.mark.parametrize("bs", [0, 1, 2, 8])
def test_block_sizes_give_scipys_modes(bs):
    modes = solve_sparse_modes(M, K, count=6, block_size=bs)
    assert np.allclose(modes.omega, EXACT[:6], rtol=1e-9)


@pytest.mark.parametrize("bs, exc", [(-1, ValueError), (65, ValueError), (10**9, ValueError),
                                     (1.5, TypeError), ("2", TypeError), (True, TypeError)])
def test_block_size_out_of_range_or_not_an_integer(bs, exc):
    raises(lambda: solve_sparse_modes(M, K, count=6, block_size=bs), exc, "block_size")


@pytest.mark.parametrize("sf, exc", [("MUMPS", ValueError), ("", ValueError),
                                     (None, TypeError), (3, TypeError)])
def test_sturm_factorization_values(sf, exc):
    raises(lambda: solve_sparse_modes(M, K, count=6, sturm_factorization=sf), exc,
           "sturm_factorization")
    raises(lambda: mc.count_eigenvalues_below(M, K, 1e3, sf), exc, "sturm_factorization")


def test_sturm_factorization_choices_count_the_same():
    lam = 0.5 * (EXACT[9] ** 2 + EXACT[10] ** 2)  # between the 10th and 11th eigenvalue
    choices = ["auto", "simplicial"] + (["mumps"] if mc.build_info()["mumps"] else [])
    for sf in choices:
        assert mc.count_eigenvalues_below(M, K, lam, sf) == 10
        modes = solve_sparse_modes(M, K, count=6, sturm_factorization=sf)
        assert np.allclose(modes.omega, EXACT[:6], rtol=1e-9)
    if not mc.build_info()["mumps"]:
        raises(lambda: mc.count_eigenvalues_below(M, K, lam, "mumps"), ValueError,
               "sturm_factorization")


def test_count_eigenvalues_below_names_lam():
    """Before: the error named the C++ parameter ``lambda``; the Python argument is lam."""
    for bad in NONFINITE:
        raises(lambda b=bad: mc.count_eigenvalues_below(M, K, b), ValueError, "lam")
    assert mc.count_eigenvalues_below(M, K, -1.0) == 0


# ------------------------------------------------------------------ switches
@pytest.mark.parametrize("call, name", [
    (lambda: mc.WheelFlat(0.05, 0.0, rounded="no"), "rounded"),
    (lambda: mc.WheelFlat(0.05, 0.0, repeat=1), "repeat"),
    (lambda: ac.contact_filter([0.1], bands="no"), "bands"),
])
def test_switches_are_bools_not_truthy_values(call, name):
    """Like issue 24's ``split_at_breakpoints='no'``: a string ran as True."""
    raises(call, TypeError, name)
