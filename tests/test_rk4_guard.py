"""The RK4 stability guard (limit of the linearised model, refusal of a larger step,
divergence), the rejection of the other method's options, interrupts (Ctrl-C) and the
bound on recorded output."""

import os
import signal
import threading
import time

import numpy as np
import pytest

import modalcpp as mc
from modalcpp.cases import ImpactCase


def rk4_factor(z):
    return 1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24


def numpy_stability_limit(jac):
    """Independent of the C++ code: numpy eigenvalues, then along each eigenvalue's ray
    the first |lambda h| where |R(lambda h)| exceeds 1: bracketed on a grid of 1e-3 in
    |lambda h| and bisected (an eigenvalue with Re >= 0, an undamped mode, is taken on the
    imaginary axis, as documented). Returns (limit, limiting eigenvalue)."""
    lam = np.linalg.eigvals(jac)
    lam = np.where(lam.real >= 0, 1j * lam.imag, lam)
    lam = lam[np.abs(lam) > 0]
    direction = lam / np.abs(lam)

    def unstable(rho):
        return np.abs(rk4_factor(direction * rho)) > 1 + 1e-12

    grid = np.arange(1, 4001) * 1e-3
    bad = np.abs(rk4_factor(np.outer(direction, grid))) > 1 + 1e-12
    assert bad.any(axis=1).all()
    hi = grid[bad.argmax(axis=1)]
    lo = hi - 1e-3
    for _ in range(50):
        mid = 0.5 * (lo + hi)
        u = unstable(mid)
        hi, lo = np.where(u, mid, hi), np.where(u, lo, mid)
    h = lo / np.abs(lam)
    k = np.argmin(h)
    return h[k], lam[k]


@pytest.fixture(scope="module")
def default_model():
    return ImpactCase().model()


def test_limit_matches_numpy_eigenvalues_of_the_jacobian(default_model):
    m = default_model
    lim = m.rk4_stability_limit
    h, lam = numpy_stability_limit(m.jacobian(0.0, m.initial_state()))
    print(f"\ndefault case: RK4 stability limit {lim.dt:.6g} s (numpy {h:.6g} s), set by "
          f"{lim.description}")
    # Eigen's and LAPACK's eigenvalues agree to ~1e-8 here.
    assert lim.dt == pytest.approx(h, rel=1e-7)
    assert lim.frequency_hz == pytest.approx(abs(lam.imag) / (2 * np.pi), rel=1e-7)
    assert "wheel mode" in lim.description and lim.wheel_participation > 0.5
    assert f"the {lim.frequency_hz:.0f} Hz wheel mode" in lim.description
    # Stiffened by the contact: above the wheel's own top mode (4950 Hz), below 5000 Hz.
    assert 4950 < lim.frequency_hz < 5000


def test_limit_of_a_moving_modal_track_uses_its_modes():
    mt = mc.DiscreteSupportTrack(bays=8, elements_per_bay=6).modal_track(12000.0)
    m = mc.ImpactModel(track=mt, speed=30.0)
    lim = m.rk4_stability_limit
    h, _ = numpy_stability_limit(m.jacobian(0.0, m.initial_state()))
    assert lim.dt == pytest.approx(h, rel=1e-7)
    assert "track mode" in lim.description and lim.wheel_participation < 0.5
    # Without the track's high modes the wheel sets a longer limit.
    assert lim.dt < mc.ImpactModel(track=mc.DiscreteSupportTrack(bays=8, elements_per_bay=6)
                                   .modal_track(3000.0), speed=30.0).rk4_stability_limit.dt


def test_the_issues_case_dt_1e4_is_refused(default_model):
    # Before: a peak force of 1.8 MN with no error (the accurate answer is 289.5 kN).
    lim = default_model.rk4_stability_limit
    with pytest.raises(ValueError, match=r"^dt: 0.0001 s exceeds the RK4 stability limit ") as e:
        default_model.simulate(0.03, dt=1e-4)
    msg = str(e.value)
    assert f"{lim.dt:.4g} s set by {lim.description}" in msg
    assert "method='cvode'" in msg
    with pytest.raises(ValueError, match="^dt: 0.0002 s exceeds"):
        default_model.simulate(0.03, dt=2e-4)
    # With the check bypassed, both runs (1.8 MN and 5e209 N before) stop as diverged.
    for dt in (1e-4, 2e-4):
        with pytest.raises(mc.SolverError, match="^RK4 diverged at t = ") as e:
            default_model.simulate(0.03, dt=dt, check_stability=False)
        assert e.value.flag == "RK4_DIVERGED" and 0 < e.value.time < 0.03


def test_just_below_the_limit_runs_bounded_just_above_is_refused_or_diverges():
    m = mc.ImpactModel()  # level rail
    lim = m.rk4_stability_limit.dt
    x0 = m.initial_state()
    n_w = m.wheel.mode_count
    x0[n_w:2 * n_w] += 1e-4  # a small kick to every wheel mode
    below = m.simulate(0.5, dt=0.99 * lim, initial_condition=x0)
    dev = np.abs(below.contact_force - 1e5)
    assert 0 < dev.max() < 1e4
    assert dev[-1000:].max() <= 2 * dev[:1000].max()
    with pytest.raises(ValueError, match="^dt: .* exceeds the RK4 stability limit"):
        m.simulate(0.5, dt=1.01 * lim, initial_condition=x0)
    with pytest.raises(mc.SolverError, match="^RK4 diverged at t = ") as e:
        m.simulate(0.5, dt=1.01 * lim, initial_condition=x0, check_stability=False)
    assert e.value.flag == "RK4_DIVERGED" and 0 < e.value.time < 0.5


def test_an_exploding_initial_state_raises_solver_error(default_model):
    x0 = default_model.initial_state()
    x0[:default_model.wheel.mode_count] *= 200.0  # ~0.2 m compression
    with pytest.raises(mc.SolverError, match="1000 x the static load") as e:
        default_model.simulate(0.01, dt=1e-6, initial_condition=x0)
    assert e.value.flag == "RK4_DIVERGED"


@pytest.mark.parametrize("name, value", [("rtol", 1e-6), ("atol", 1e-9), ("variant", "adams"),
                                         ("max_num_steps", 10), ("max_order", 2)])
def test_rk4_rejects_cvode_options(name, value):
    with pytest.raises(TypeError, match=f"^{name}: applies to method='cvode' only"):
        mc.ImpactModel().simulate(0.001, "rk4", **{name: value})


@pytest.mark.parametrize("name, value", [("dt", 1e-6), ("split_at_breakpoints", False),
                                         ("check_stability", False)])
def test_cvode_rejects_rk4_options(name, value):
    with pytest.raises(TypeError, match=f"^{name}: applies to method='rk4' only"):
        mc.ImpactModel().simulate(0.001, "cvode", **{name: value})


def test_documented_defaults_still_apply():
    m = mc.ImpactModel(excitation=mc.DippedJoint(0.02, 0.5, 0.1))
    assert m.simulate(0.005).peak_force == m.simulate(0.005, dt=1e-6).peak_force
    a = m.simulate(0.005, "cvode")
    b = m.simulate(0.005, "cvode", variant="bdf", rtol=1e-8, atol=None, max_num_steps=100_000,
                   max_order=0)
    np.testing.assert_array_equal(a.contact_force, b.contact_force)


@pytest.mark.parametrize("method, kw", [("rk4", dict(dt=1e-6)), ("cvode", dict(rtol=1e-8))])
def test_ctrl_c_interrupts_a_long_run_quickly(method, kw):
    # A run of many seconds (1e8 RK4 steps; CVODE through a long harmonic rail), hit by
    # SIGINT from a timer thread after 0.3 s: KeyboardInterrupt must arrive within 1 s.
    m = mc.ImpactModel(excitation=mc.Excitation.harmonic(2e-5, 0.05))
    sent = []

    def interrupt():
        sent.append(time.perf_counter())
        os.kill(os.getpid(), signal.SIGINT)

    # Python's own SIGINT handler, whatever this process inherited: a shell that starts a
    # job in the background without job control starts it with SIGINT ignored.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, interrupt)
    t0 = time.perf_counter()
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            m.simulate(100.0, method, output_dt=1e-3, **kw)
        t1 = time.perf_counter()
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    assert sent, "the run ended before the timer fired"
    print(f"\n{method}: KeyboardInterrupt {t1 - sent[0]:.3f} s after SIGINT "
          f"({t1 - t0:.2f} s into the run)")
    assert t1 - sent[0] < 1.0


def test_huge_output_is_refused_up_front():
    m = mc.ImpactModel()
    with pytest.raises(ValueError, match=r"^output_dt: not set, so every step is recorded: the run "
                       r"would record 1e\+10 samples x 48 bytes = 4.8e\+11 bytes"):
        m.simulate(100.0, dt=1e-8)
    with pytest.raises(ValueError, match=r"^output_dt: .*2 GB"):
        m.simulate(100.0, "cvode", output_dt=1e-9)


def test_studies_mark_a_step_beyond_the_limit_as_failed_without_running_it(default_model):
    wp = mc.accuracy.work_precision(default_model, 0.02, dts=[1e-4, 1e-5], rtols=[1e-6],
                                    variants=["bdf"])
    beyond, fine = wp.points[0], wp.points[1]
    assert beyond.failed and "beyond the RK4 stability limit" in beyond.failure
    assert beyond.steps == 0  # refused before running
    assert not fine.failed and fine.peak_force_error < 1e-3
