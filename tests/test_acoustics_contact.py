"""The Hertz patch against Johnson's equations solved independently with scipy, the
contact filters against numerical averages over the patch, and the comparison with
CNOSSOS-EU's tabulated filter (the differences are printed with -s)."""

import numpy as np
import pytest
from scipy import integrate, optimize, special

import modalcpp as mc

ac = mc.acoustics
E, NU = 2.1e11, 0.3
ESTAR = E / (2 * (1 - NU**2))


def johnson_patch(rx, ry, w):
    """Independent: the Hertz ellipse by brentq on the eccentricity (scipy's ellipk/ellipe
    take m = e^2)."""
    A, B = 0.5 / rx, 0.5 / ry
    small, large = min(A, B), max(A, B)
    g = lambda m: (special.ellipe(m) / (1 - m) - special.ellipk(m)) / (special.ellipk(m) - special.ellipe(m)) - large / small
    m = optimize.brentq(g, 1e-12, 1 - 1e-12, xtol=1e-15)
    K, Ee = special.ellipk(m), special.ellipe(m)
    p = (3 * w * (K - Ee) / (2 * np.pi * ESTAR * small * m)) ** (1 / 3)
    q = p * np.sqrt(1 - m)
    p0 = 3 * w / (2 * np.pi * p * q)
    delta = p0 * q * K / ESTAR
    a, b = (p, q) if A <= B else (q, p)
    return a, b, delta


@pytest.mark.parametrize("rw, rr", [(0.46, 0.30), (0.46, 0.80), (0.30, 0.46)])
def test_hertz_patch_matches_johnsons_equations(rw, rr):
    for w in (25e3, 1e5):
        p = ac.hertz_patch(rw, rr, w)
        a, b, d = johnson_patch(rw, rr, w)
        assert p.a == pytest.approx(a, rel=1e-9) and p.b == pytest.approx(b, rel=1e-9)
        assert p.approach == pytest.approx(d, rel=1e-9)
        assert p.c_h == pytest.approx(w / d**1.5, rel=1e-9)


def test_hertz_patch_circular_limit_and_the_papers_constant():
    p = ac.hertz_patch(0.4, 0.4, 5e4)
    a = (3 * 5e4 * 0.4 / (4 * ESTAR)) ** (1 / 3)
    assert p.a == pytest.approx(a, rel=1e-12) and p.b == pytest.approx(a, rel=1e-12)
    assert p.approach == pytest.approx(a**2 / 0.4, rel=1e-12)
    near = ac.hertz_patch(0.4, 0.4 * (1 + 1e-6), 5e4)   # the elliptic branch next to it
    assert near.a == pytest.approx(a, rel=1e-5)
    # the default Hertz constant of the impact model is this patch's
    assert ac.hertz_patch(0.46, 0.30, 1e5).c_h == pytest.approx(9.41e10, rel=5e-3)


def test_filters_are_the_averages_over_the_patch():
    a, b = 6e-3, 4.5e-3
    for ka in (0.3, 1.0, 2.5, 4.0, 7.0):
        lam = 2 * np.pi * a / ka
        k = 2 * np.pi / lam
        # area average of e^{ikx} over the ellipse (numerical, independent)
        area = integrate.quad(lambda x: np.cos(k * x) * 2 * b * np.sqrt(1 - (x / a) ** 2), -a, a,
                              epsabs=1e-14)[0] / (np.pi * a * b)
        line = integrate.quad(lambda x: np.cos(k * x), -a, a)[0] / (2 * a)
        got_r = ac.contact_filter(lam, bands=False, model="remington")
        # contact_filter builds the patch itself: compare through the closed forms at its a
        p = ac.hertz_patch(0.46, 0.30, 1e5)
        kk = 2 * np.pi / lam * p.a
        assert got_r[0] == pytest.approx(10 * np.log10((2 * special.j1(kk) / kk) ** 2), abs=1e-9)
        assert area == pytest.approx(2 * special.j1(ka) / ka, abs=1e-9)
        assert line == pytest.approx(np.sin(ka) / ka, abs=1e-12)
    lam = np.array([0.1, 0.02, 0.01, 0.005])
    p = ac.hertz_patch(0.46, 0.30, 1e5)
    nb = ac.contact_filter(lam, bands=False)
    np.testing.assert_allclose(nb, 10 * np.log10(np.sinc(2 * p.a / lam) ** 2), atol=1e-9)
    # band average: mean of |H|^2 over the band's wavenumbers, by numpy quadrature
    bnd = ac.contact_filter(lam)
    edges = np.sqrt((1 / lam)[:-1] * (1 / lam)[1:])
    lo = np.r_[(1 / lam[0]) / 2 ** (1 / 6), edges]
    hi = np.r_[edges, (1 / lam[-1]) * 2 ** (1 / 6)]
    for k in range(lam.size):
        nu = np.linspace(lo[k], hi[k], 20001)
        h2 = np.sinc(2 * p.a * nu) ** 2
        ref = integrate.trapezoid(h2, nu) / (hi[k] - lo[k])
        assert bnd[k] == pytest.approx(10 * np.log10(ref), abs=1e-4)


def test_contact_filter_against_cnossos_920_mm_50_kn():
    """State the difference per band (printed); the models must agree at long wavelengths
    and both must attenuate at short ones (CNOSSOS's table levels off near -30 dB where
    the analytical filters keep falling)."""
    t = ac.cnossos_contact_filter(0.92, 50e3)
    ft = ac.contact_filter(t.wavelength, 0.46, 50e3, model="ford_thompson")
    rm = ac.contact_filter(t.wavelength, 0.46, 50e3, model="remington")
    print("\nlambda_mm  CNOSSOS  ford_thompson  remington")
    for lam, c, f, r in zip(t.wavelength, t.level_db, ft, rm):
        print(f"{lam * 1e3:8.2f} {c:8.1f} {f:10.2f} {r:10.2f}")
    long = t.wavelength >= 0.05
    assert np.abs(ft[long] - t.level_db[long]).max() < 1.5
    assert np.abs(rm[long] - t.level_db[long]).max() < 1.5
    assert ft[t.wavelength <= 0.005].max() < -15 and rm[t.wavelength <= 0.005].max() < -15
