"""Track decay rates (EN 15461). The FE track's rates (hysteretic pads and ballast)
against an independent semi-analytical track (exact Timoshenko spans between nodes by the
transfer matrix, scipy's expm, assembled as dynamic stiffnesses in numpy); the continuous
rail's wavenumber rate against its own transfer receptances and, at high frequency, the
free rail's rate set by its loss factor; and the discrete track in the continuous limit."""

import numpy as np
import pytest
from scipy.linalg import expm

import modalcpp as mc

ac = mc.acoustics
RAIL = mc.RailProperties.uic60()
SUP = mc.SupportProperties.medium_pads()
BAYS_DEFAULT = [0, .25, .5, .75, 1, 1.25, 1.5, 1.75, 2, 2.25, 2.5, 3, 3.5, 4, 5, 6, 7, 8, 10, 12,
                16, 20, 24, 30, 36, 42, 48, 54, 66]


def test_positions_and_formula():
    np.testing.assert_allclose(ac.en15461_positions(0.6), np.array(BAYS_DEFAULT) * 0.6)
    d = ac.en15461_positions(0.6)
    beta = 0.3
    y = np.exp(-beta * d)[None, :] * (1 + 0.5j)
    mid = (d[1:] + d[:-1]) / 2
    dx = np.r_[mid, d[-1] + (d[-1] - d[-2]) / 2] - np.r_[0, mid]
    ref = 4.343 / np.sum(np.exp(-2 * beta * d) * dx)
    assert ac.en15461_decay_rate(d, y)[0] == pytest.approx(ref, rel=1e-13)
    assert ref == pytest.approx(8.686 * beta, rel=0.05)   # the integral it approximates


def semi_analytical_receptance(f_hz, bays, x_force_node, sub=4):
    """Rail on discrete supports, exact Timoshenko spans of length d / sub between nodes
    (nodes every d / sub, supports every sub-th node, free ends). Returns the w
    receptances of all nodes to a unit force at node x_force_node, (frequencies x nodes)."""
    d = SUP.sleeper_spacing
    L = d / sub
    eta = RAIL.loss_factor
    EI = RAIL.youngs_modulus * RAIL.second_moment * (1 + 1j * eta)
    kGA = RAIL.shear_coefficient * RAIL.shear_modulus * RAIL.area * (1 + 1j * eta)
    rA, rI = RAIL.density * RAIL.area, RAIL.density * RAIL.second_moment
    kp = SUP.pad_stiffness * (1 + 1j * SUP.pad_loss_factor)
    kb = SUP.ballast_stiffness * (1 + 1j * SUP.ballast_loss_factor)
    nodes = bays * sub + 1
    out = np.zeros((len(f_hz), nodes), complex)
    for i, f in enumerate(f_hz):
        w = 2 * np.pi * f
        # d/dx [w, psi, Q, M]: w' = psi + Q / kGA, psi' = M / EI, Q' = -rA w^2 w,
        # M' = -Q - rI w^2 psi; scaled by (1, 1/L, kGA, EI/L) for conditioning
        S = np.diag([1, 1 / L, kGA, EI / L])
        A = np.array([[0, 1, 1 / kGA, 0], [0, 0, 0, 1 / EI], [-rA * w**2, 0, 0, 0],
                      [0, -rI * w**2, -1, 0]], complex)
        As = np.linalg.solve(S, A @ S) * L
        T = S @ expm(As) @ np.linalg.inv(S)
        T11, T12, T21, T22 = T[:2, :2], T[:2, 2:], T[2:, :2], T[2:, 2:]
        iT12 = np.linalg.inv(T12)
        D = np.block([[iT12 @ T11, -iT12], [T21 - T22 @ iT12 @ T11, T22 @ iT12]])
        K = np.zeros((2 * nodes, 2 * nodes), complex)
        for e in range(nodes - 1):
            K[2 * e:2 * e + 4, 2 * e:2 * e + 4] += D
        keq = kp * (kb - SUP.sleeper_mass * w**2) / (kp + kb - SUP.sleeper_mass * w**2)
        for j in range(0, nodes, sub):
            K[2 * j, 2 * j] += keq
        F = np.zeros(2 * nodes, complex)
        F[2 * x_force_node] = 1.0
        out[i] = np.linalg.solve(K, F)[::2]
    return out


def test_discrete_track_decay_rate_against_the_semi_analytical_track():
    bays = 80
    track = mc.DiscreteSupportTrack(bays=bays, elements_per_bay=48)
    f = np.array([100.0, 250.0, 500.0, 800.0, 1250.0, 2000.0])
    got = track.decay_rate(f)
    origin = (np.floor((bays - 67) / 2) + 0.5) * 0.6
    assert np.allclose(ac.decay_rate(track, f, origin=origin), got)
    node0 = int(round(origin / 0.15))
    y = semi_analytical_receptance(f, bays, node0)
    idx = node0 + np.round(ac.en15461_positions(0.6) / 0.15).astype(int)
    ref = ac.en15461_decay_rate(ac.en15461_positions(0.6), y[:, idx])
    err = np.abs(got / ref - 1)
    print("\nf_hz  FE  semi-analytical  rel.err\n" +
          "\n".join(f"{a:7.0f} {b:8.3f} {c:8.3f} {e:9.2e}" for a, b, c, e in zip(f, got, ref, err)))
    assert err.max() < 5e-3


def test_fe_transfer_receptances_converge_to_the_semi_analytical_ones_as_h_squared():
    """Measured: at 2 kHz the largest difference over the 29 positions (relative to the
    largest receptance) is 11.0, 2.9, 0.72 and 0.18 % at 12, 24, 48 and 96 elements per bay."""
    bays, f = 80, np.array([2000.0])
    origin = (np.floor((bays - 67) / 2) + 0.5) * 0.6
    node0 = int(round(origin / 0.15))
    x = ac.en15461_positions(0.6)
    ys = semi_analytical_receptance(f, bays, node0)[:, node0 + np.round(x / 0.15).astype(int)]
    errs = []
    for epb in (12, 24):
        t = mc.DiscreteSupportTrack(bays=bays, elements_per_bay=epb)
        yfe = ac.transfer_receptance(t, f, origin + x, origin)
        errs.append((np.abs(yfe - ys) / np.abs(ys).max()).max())
    assert 3.5 < errs[0] / errs[1] < 4.5    # second order


def test_hysteretic_loss_factors_are_options():
    track = mc.DiscreteSupportTrack(bays=70, elements_per_bay=12)
    f = [400.0, 1500.0]
    s = SUP
    other = mc.DiscreteSupportTrack(
        support=mc.SupportProperties(s.pad_stiffness, 0.05, s.sleeper_mass, s.ballast_stiffness,
                                     0.3, s.sleeper_spacing), bays=70, elements_per_bay=12)
    np.testing.assert_allclose(track.decay_rate(f, pad_loss_factor=0.05, ballast_loss_factor=0.3),
                               other.decay_rate(f), rtol=1e-10)
    # above the pad resonance the pads' damping sets the decay: 0.80 against 0.30 dB/m
    assert track.decay_rate(f)[1] > 2 * other.decay_rate(f)[1]


def test_continuous_rail_wavenumber_rate_against_its_transfer_receptances():
    f = np.array([300.0, 500.0, 1000.0, 2000.0, 3000.0])
    for theory in ("euler_bernoulli", "timoshenko"):
        x = ac.en15461_positions(0.6)
        y = mc._core.continuous_rail_receptance(RAIL, SUP, f, x, theory)
        np.testing.assert_allclose(y[:, 0], mc.infinite_rail_receptance(f, RAIL, SUP, theory),
                                   rtol=1e-10)
        # the propagating wave alone through EN 15461's sum on a fine, long grid: its
        # exponent's rate (the standard's own 29 positions differ from the integral by up
        # to 4 % at 300 Hz, where the decay is 20 dB/m over 0.15 m steps)
        lam = mc._core.continuous_rail_wave_exponents(RAIL, SUP, f, theory)
        fine = np.linspace(0.0, 200.0, 400001)
        prop = np.exp(np.outer(lam[:, 0], fine))
        wave = ac.decay_rate(RAIL, f, theory=theory, near_field=False)
        assert np.abs(ac.en15461_decay_rate(fine, prop) / wave - 1).max() < 1e-3
        # and both waves on the fine grid: the exact integral of near_field=True
        both = mc._core.continuous_rail_receptance(RAIL, SUP, f, fine, theory)
        np.testing.assert_allclose(ac.en15461_decay_rate(fine, both),
                                   ac.decay_rate(RAIL, f, theory=theory), rtol=2e-3)
        # both waves: the 29 positions against the exact integral over x >= 0
        en = ac.en15461_decay_rate(x, y)
        exact = ac.decay_rate(RAIL, f, theory=theory)
        print(f"\n{theory}: EN (29 positions) {np.round(en, 3)}, exact integral "
              f"{np.round(exact, 3)}, propagating wave {np.round(wave, 3)}")
        assert np.abs(en / exact - 1).max() < 0.15
        # far above the support the point response is twice the propagating wave's power
        # (Euler-Bernoulli: |W_near| = |W_prop|), so the near-field rate tends to twice
        if theory == "euler_bernoulli":
            assert 1.8 < exact[-1] / wave[-1] < 2.05


def test_continuous_rate_tends_to_the_free_rail_set_by_its_loss_factor():
    """Euler-Bernoulli: EI (1 + i eta) k^4 = m w^2 far above the support resonances, so
    k = k0 (1 + i eta)^(-1/4) and DR = 8.686 |Im k| -> 8.686 k0 eta / 4."""
    f = np.array([5000.0, 20000.0, 80000.0])
    m, EI = RAIL.density * RAIL.area, RAIL.youngs_modulus * RAIL.second_moment
    k0 = (m * (2 * np.pi * f) ** 2 / EI) ** 0.25
    free = -20 / np.log(10) * np.imag(k0 * (1 + 1j * RAIL.loss_factor) ** -0.25)
    got = ac.decay_rate(RAIL, f, theory="euler_bernoulli", near_field=False)
    err = np.abs(got / free - 1)
    assert err[-1] < 0.01 and err[-1] < err[0]
    assert free[-1] == pytest.approx(8.686 * k0[-1] * RAIL.loss_factor / 4, rel=1e-4)


def test_discrete_track_in_the_continuous_limit():
    """Sleepers at 0.15 m with the per-metre support of the 0.6 m track: the discrete and
    the continuous rail give the same EN 15461 rate on the same positions."""
    d = 0.15
    sup = mc.SupportProperties(SUP.pad_stiffness * d / 0.6, SUP.pad_loss_factor,
                               SUP.sleeper_mass * d / 0.6, SUP.ballast_stiffness * d / 0.6,
                               SUP.ballast_loss_factor, d)
    track = mc.DiscreteSupportTrack(support=sup, bays=400, elements_per_bay=6)
    f = np.array([150.0, 300.0, 600.0])
    x = ac.en15461_positions(0.6)
    origin = 10.125
    yd = ac.transfer_receptance(track, f, origin + x, origin)
    yc = mc._core.continuous_rail_receptance(RAIL, SUP, f, x, "timoshenko")
    a, b = ac.en15461_decay_rate(x, yd), ac.en15461_decay_rate(x, yc)
    print("\ncontinuous limit:", a, b)
    assert np.abs(a / b - 1).max() < 0.05
