"""DiscreteSupportTrack and its moving ModalTrack from Python, against an independent
numpy/scipy assembly of the same rail model (Timoshenko IIE elements written out here
from Friedman & Kosmatka's formulas, pad-sleeper-ballast supports), and in ImpactModel."""

import numpy as np
import pytest
import scipy.linalg as sl

from modalcpp.impact import ImpactModel
from modalcpp.track import (DiscreteSupportTrack, ModalTrack, RailProperties, SupportProperties,
                            TwoLayerTrack, pinned_pinned_frequency_hz)


def numpy_track(bays, epb, d=0.6, E=2.1e11, G=0.81e11, rho=7850.0, A=7.69e-3, I=3.055e-5,
                kappa=0.4, kp=350e6, ms=162.0, kb=50e6):
    """Dense M, K_rail, K_pad, K_ballast of the rail model, independently of modalcpp."""
    L = d / epb
    EI, kGA, rA, rI = E * I, kappa * G * A, rho * A, rho * I
    phi = 12 * EI / (kGA * L * L)
    ke = EI / ((1 + phi) * L ** 3) * np.array([
        [12, 6 * L, -12, 6 * L], [6 * L, (4 + phi) * L * L, -6 * L, (2 - phi) * L * L],
        [-12, -6 * L, 12, -6 * L], [6 * L, (2 - phi) * L * L, -6 * L, (4 + phi) * L * L]])
    xg, wg = np.polynomial.legendre.leggauss(6)
    me = np.zeros((4, 4))
    c = 1 / (1 + phi)
    for xx, ww in zip(xg, wg):
        s = (xx + 1) / 2
        nw = c * np.array([2 * s**3 - 3 * s**2 - phi * s + 1 + phi,
                           L * (s**3 - (2 + phi / 2) * s**2 + (1 + phi / 2) * s),
                           -2 * s**3 + 3 * s**2 + phi * s,
                           L * (s**3 - (1 - phi / 2) * s**2 - phi / 2 * s)])
        nt = c * np.array([6 * (s * s - s) / L, 3 * s * s - (4 + phi) * s + 1 + phi,
                           -6 * (s * s - s) / L, 3 * s * s - (2 - phi) * s])
        me += ww * L / 2 * (rA * np.outer(nw, nw) + rI * np.outer(nt, nt))
    nodes = bays * epb + 1
    n = 2 * nodes + bays + 1
    M, Kr, Kp, Kb = (np.zeros((n, n)) for _ in range(4))
    for e in range(nodes - 1):
        M[2 * e:2 * e + 4, 2 * e:2 * e + 4] += me
        Kr[2 * e:2 * e + 4, 2 * e:2 * e + 4] += ke
    for j in range(bays + 1):
        w, sj = 2 * j * epb, 2 * nodes + j
        M[sj, sj] += ms
        Kp[np.ix_([w, sj], [w, sj])] += kp * np.array([[1, -1], [-1, 1]])
        Kb[sj, sj] += kb
    return M, Kr, Kp, Kb, phi, L


def load_vector(x, n, nodes, L, phi):
    e = min(int(np.floor(x / L)), nodes - 2)
    s = x / L - e
    c = 1 / (1 + phi)
    f = np.zeros(n)
    f[2 * e:2 * e + 4] = c * np.array([2 * s**3 - 3 * s**2 - phi * s + 1 + phi,
                                        L * (s**3 - (2 + phi / 2) * s**2 + (1 + phi / 2) * s),
                                        -2 * s**3 + 3 * s**2 + phi * s,
                                        L * (s**3 - (1 - phi / 2) * s**2 - phi / 2 * s)])
    return f


@pytest.fixture(scope="module")
def small():
    return DiscreteSupportTrack(bays=10, elements_per_bay=6)


def test_matrices_equal_an_independent_assembly(small):
    M, Kr, Kp, Kb, phi, L = numpy_track(10, 6)
    assert small.dof_count == M.shape[0]
    for ours, theirs in ((small.mass, M), (small.rail_stiffness, Kr), (small.pad_stiffness, Kp),
                         (small.ballast_stiffness, Kb)):
        a = ours.toarray()
        assert np.max(np.abs(a - theirs)) <= 1e-12 * np.max(np.abs(theirs))
    assert small.shear_parameter == pytest.approx(phi, rel=1e-14)


def test_receptance_equals_a_dense_scipy_solve(small):
    M, Kr, Kp, Kb, phi, L = numpy_track(10, 6)
    Kc = Kr * (1 + 0.01j) + Kp * (1 + 0.25j) + Kb * (1 + 1.0j)
    f = np.array([0.0, 50.0, 300.0, 1000.0, 2500.0])
    for x in (3.3, 3.0, 3.17):
        nx = load_vector(x, M.shape[0], (M.shape[0] - 11) // 2, L, phi)
        ref = np.array([nx @ np.linalg.solve(Kc - (2 * np.pi * fi) ** 2 * M, nx) for fi in f])
        got = small.receptance(f, x=x)
        assert np.max(np.abs(got - ref) / np.abs(ref)) < 1e-9


def test_modal_track_frequencies_and_damping_equal_scipy_eigh(small):
    M, Kr, Kp, Kb, phi, L = numpy_track(10, 6)
    K = Kr + Kp + Kb
    w2, P = sl.eigh(K, M)
    mt = small.modal_track(3000.0)
    keep = np.sqrt(w2) <= 2 * np.pi * 3000.0
    assert mt.mode_count == keep.sum()
    np.testing.assert_allclose(mt.omega, np.sqrt(w2[keep]), rtol=1e-9)
    P = P[:, keep]
    zeta = (0.01 * np.einsum("ik,ij,jk->k", P, Kr, P) + 0.25 * np.einsum("ik,ij,jk->k", P, Kp, P)
            + 1.0 * np.einsum("ik,ij,jk->k", P, Kb, P)) / (2 * w2[keep])
    np.testing.assert_allclose(mt.damping, zeta, rtol=1e-6)
    # Shapes at a rail point: equal up to sign per mode.
    nx = load_vector(3.17, M.shape[0], (M.shape[0] - 11) // 2, L, phi)
    np.testing.assert_allclose(np.abs(mt.shapes_at(3.17)), np.abs(nx @ P), rtol=1e-6, atol=1e-9)
    assert isinstance(mt, ModalTrack)
    assert mt.excitation_origin == pytest.approx(small.default_excitation_origin)


def test_pinned_pinned_peak_at_mid_span_near_the_estimate():
    t = DiscreteSupportTrack(bays=20, elements_per_bay=6)
    f = np.arange(800.0, 1300.0, 2.0)
    hm = np.abs(t.receptance(f, x=10.5 * 0.6))
    hs = np.abs(t.receptance(f, x=10 * 0.6))
    f_pp = f[np.argmax(hm)]
    assert 0 < np.argmax(hm) < f.size - 1
    # Below the pinned span's closed form (the pads and sleepers are not rigid pins), by
    # 1.6 % on this 20-bay track (1052 Hz; 1066 Hz on the default 60-bay track, which
    # tests/test_cli.py pins against the README), and 16 times the response above a
    # sleeper at that frequency.
    assert -0.025 < f_pp / pinned_pinned_frequency_hz() - 1 < 0, f_pp
    assert hm.max() > 10 * hs[np.argmax(hm)]


@pytest.fixture(scope="module")
def modal20():
    return DiscreteSupportTrack(bays=20, elements_per_bay=12).modal_track(3000.0)


def test_level_rail_shows_the_sleeper_passing_line(modal20):
    for V in (30.0, 40.0):
        model = ImpactModel(track=modal20, speed=V)
        res = model.simulate(0.12, method="rk4", dt=1e-5, output_dt=1e-5)
        freq, amp = res.spectrum()
        band = (freq > 20) & (freq < 1000)
        f_line = freq[band][np.argmax(amp[band])]
        assert abs(f_line - V / 0.6) <= 0.5 * (freq[1] - freq[0])
        assert amp[band].max() > 500.0
    # The continuous equivalent track has no such line.
    res = ImpactModel(track=TwoLayerTrack.uic60_medium(), speed=30.0).simulate(
        0.12, method="rk4", dt=1e-5, output_dt=1e-5)
    assert np.max(np.abs(res.contact_force - 1e5)) < 1e-4


def test_impact_model_accepts_the_modal_track_in_rk4_and_cvode(modal20):
    from modalcpp.excitation import DippedJoint
    model = ImpactModel(track=modal20, excitation=DippedJoint(total_angle=0.02, half_length=0.5,
                                                              position=0.6))
    assert model.state_size == 2 * 13 + 2 * modal20.mode_count
    a = model.simulate(0.025, method="rk4", dt=2e-6, output_dt=1e-5)
    b = model.simulate(0.025, method="cvode", rtol=1e-8, output_dt=1e-5)
    assert a.peak_force > 1.5e5
    assert abs(a.peak_force - b.peak_force) < 1e-4 * b.peak_force
    with pytest.raises(ValueError, match="^t_end:"):
        model.simulate(1.0, method="rk4", dt=1e-4)


def test_bad_input():
    with pytest.raises(TypeError, match="^bays:"):
        DiscreteSupportTrack(bays=10.5)
    with pytest.raises(ValueError, match="^bays:"):
        DiscreteSupportTrack(bays=2)
    with pytest.raises(TypeError, match="^rail:"):
        DiscreteSupportTrack(rail="UIC60")
    s = SupportProperties.medium_pads()
    s.ballast_stiffness = 0.0
    with pytest.raises(ValueError, match="^support.ballast_stiffness:"):
        DiscreteSupportTrack(support=s, bays=10)
    t = DiscreteSupportTrack(bays=6, elements_per_bay=4)
    with pytest.raises(ValueError, match="^x:"):
        t.receptance([100.0], x=-1.0)
    with pytest.raises(TypeError, match="^f_hz:"):
        t.receptance("100", x=1.0)
    with pytest.raises(TypeError):  # the 0.1 order receptance(x, f_hz): x is by keyword now
        t.receptance(1.0, [100.0])
    with pytest.raises(ValueError, match="^max_frequency_hz:"):
        t.modal_track(-1.0)
    with pytest.raises(ValueError, match="^excitation_origin:"):
        t.modal_track(2000.0, excitation_origin=100.0)
    mt = t.modal_track(2000.0)
    with pytest.raises(ValueError, match="^damping:"):
        ModalTrack(mt.omega, [0.1, 0.2], mt.rail_shapes, 0.15, 0.0, 1.0)
    with pytest.raises(ValueError, match="^rail_shapes:"):
        ModalTrack(mt.omega, 0.01, mt.rail_shapes[:, 0], 0.15, 0.0, 1.0)
    assert RailProperties.uic60().mass_per_length == pytest.approx(60.37, rel=1e-3)


def test_modal_static_state_is_ptm_of_the_fe_static_deflection(small):
    M, Kr, Kp, Kb, phi, L = numpy_track(10, 6)
    w2, P = sl.eigh(Kr + Kp + Kb, M)
    mt = small.modal_track(3000.0)
    P = P[:, :mt.mode_count]
    for x in (3.3, 3.0):
        X0 = small.static_deflection(x, 1e5)
        nx = load_vector(x, M.shape[0], (M.shape[0] - 11) // 2, L, phi)
        np.testing.assert_allclose(X0, np.linalg.solve(Kr + Kp + Kb, 1e5 * nx), rtol=1e-9, atol=1e-15)
        q = mt.static_state_at(x, 1e5)[:mt.mode_count]
        np.testing.assert_allclose(np.abs(q), np.abs(P.T @ M @ X0), rtol=1e-7,
                                   atol=1e-9 * np.abs(q).max())
        # Truncation: the modal deflection misses only the (positive) high-mode terms.
        modal, exact = mt.shapes_at(x) @ q, nx @ X0
        assert 0.9 * exact < modal < exact


def test_mesh_default_and_the_automatic_choice():
    assert DiscreteSupportTrack.elements_per_bay_for(5000.0) == 48
    assert DiscreteSupportTrack.elements_per_bay_for(3000.0) == 29
    assert DiscreteSupportTrack.elements_per_bay_for(50.0) == 12
    t = DiscreteSupportTrack(bays=6, max_frequency_hz=3000.0)
    assert t.elements_per_bay == 29
    assert DiscreteSupportTrack(bays=6).elements_per_bay == 48
    assert DiscreteSupportTrack(bays=6, max_omega=2 * np.pi * 3000.0).elements_per_bay == 29
    assert DiscreteSupportTrack.elements_per_bay_for(max_omega=2 * np.pi * 5000.0) == 48
    # The mesh or the band, not both (before 0.2.0 the band was silently ignored).
    with pytest.raises(TypeError, match="^elements_per_bay: give either elements_per_bay or "
                                        "max_frequency_hz"):
        DiscreteSupportTrack(bays=6, elements_per_bay=12, max_frequency_hz=3000.0)
    with pytest.raises(TypeError, match="^elements_per_bay: .* max_omega"):
        DiscreteSupportTrack(bays=6, elements_per_bay=12, max_omega=1e4)
    with pytest.raises(TypeError, match="^max_omega: give either max_omega or max_frequency_hz"):
        DiscreteSupportTrack(bays=6, max_frequency_hz=3000.0, max_omega=1e4)
    with pytest.raises(ValueError, match="^max_frequency_hz"):
        DiscreteSupportTrack.elements_per_bay_for(0.0)
