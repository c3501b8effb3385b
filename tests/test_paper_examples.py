"""The paper's Examples 1 and 2 (3-dof chain, first mode only, Eq. 12)."""

import numpy as np
import pytest

import modalcpp as mc
from modalcpp import paper
from quoted import assert_quoted, rounds_to, table_row


def test_example1_one_mode_matches_independent_numpy():
    M, K = mc.examples.three_dof()
    v0 = mc.examples.EXAMPLE1_V0
    t = np.linspace(0, 40, 801)
    approx = mc.solve_modes(M, K, count=1).free_response(t, v0=v0)
    # Independent: numpy's symmetric solver on the Cholesky-reduced problem.
    L = np.linalg.cholesky(M)
    Li = np.linalg.inv(L)
    w2, U = np.linalg.eigh(Li @ K @ Li.T)
    P1 = (Li.T @ U)[:, :1]
    w1 = np.sqrt(w2[0])
    ref = P1 @ (P1.T @ M @ v0)[:, None] * np.sin(w1 * t)[None, :] / w1
    np.testing.assert_allclose(approx, ref, atol=1e-12)


def test_example1_summary_numbers():
    s = paper.three_dof_study(damping=0.0)
    np.testing.assert_allclose(s["omega"], [0.66, 1.73, 2.14], atol=5e-3)
    # With all modes the response is exact at t = 0: velocity [1, 1, 0].
    exact_v0 = s["modes"].free_response([0.0], v0=mc.examples.EXAMPLE1_V0, quantity="velocity")[:, 0]
    np.testing.assert_allclose(exact_v0, [1, 1, 0], atol=1e-12)
    # The paper: the approximation is closest at m2.
    err = s["rms_error"]
    assert err[1] < err[0] and err[1] < err[2]


def _numpy_rms_errors(damping: float, t_end: float = 50.0, samples: int = 2001):
    """The README's table computed without modalcpp: numpy's eigh of the Cholesky-reduced
    chain, closed-form damped modal free responses to Xdot0 = [1, 1, 0] m/s, the first
    mode alone against all three; RMS per mass over the first and the last period of mode
    1 of the 50 s run (the sample grid of paper.three_dof_study)."""
    M, K = mc.examples.three_dof()
    v0 = np.array(mc.examples.EXAMPLE1_V0, dtype=float)
    L = np.linalg.cholesky(M)
    Li = np.linalg.inv(L)
    w2, U = np.linalg.eigh(Li @ K @ Li.T)
    P = Li.T @ U                           # P^T M P = I
    w = np.sqrt(w2)
    wd = w * np.sqrt(1 - damping ** 2)
    t = np.linspace(0.0, t_end, samples)
    y = (P.T @ M @ v0)[:, None] / wd[:, None] * np.exp(-damping * w[:, None] * t) \
        * np.sin(wd[:, None] * t)
    exact = P @ y
    approx = P[:, :1] @ y[:1]
    period = 2 * np.pi / w[0]
    rms = lambda e: np.sqrt(np.mean(e ** 2, axis=1))  # noqa: E731
    err = approx - exact
    return w, period, rms(err[:, t <= period]), rms(err[:, t >= t_end - period])


@pytest.mark.parametrize("damping, example", [(0.0, "Example 1"), (0.1, "Example 2")])
def test_the_readme_rms_table_to_its_quoted_digits(damping, example):
    """README "The paper's examples": the RMS error table (m), every cell, from modalcpp
    and from an independent numpy computation; the natural frequencies and the period."""
    s = paper.three_dof_study(damping=damping)
    w, period, first, last = _numpy_rms_errors(damping)
    for part, ours, theirs in (("first period", s["rms_error_first_cycle"], first),
                               ("last period", s["rms_error_last_cycle"], last)):
        cells = table_row("README.md", f"{example}, {part}")
        assert len(cells) == 3
        for mass, (a, b, text) in enumerate(zip(ours, theirs, cells)):
            assert rounds_to(a, text), (example, part, mass, a, text)
            assert rounds_to(b, text), (example, part, mass, b, text)
            assert a == pytest.approx(b, rel=1e-9, abs=1e-15)
    assert_quoted(s["omega"][0], "0.6622", "README.md",
                  "Natural frequencies 0.6622, 1.7321, 2.1358 rad/s")
    for value, text in zip(s["omega"], ("0.6622", "1.7321", "2.1358")):
        assert rounds_to(value, text)
    np.testing.assert_allclose(s["omega"], w, rtol=1e-12)
    assert_quoted(s["period"], "9.49", "README.md", "period of mode 1 (9.49 s) of a 50 s run")


def test_example2_difference_shrinks_as_vibration_decays():
    """The README: with damping the error falls by three orders of magnitude; without it
    it does not decay (the energy difference is conserved)."""
    s = paper.three_dof_study(damping=0.1)
    first, last = s["rms_error_first_cycle"], s["rms_error_last_cycle"]
    assert np.all(last < 2e-3 * first) and np.all(last > 1e-4 * first), (first, last)
    u = paper.three_dof_study(damping=0.0)
    assert np.all(u["rms_error_last_cycle"] > 0.8 * u["rms_error_first_cycle"])
