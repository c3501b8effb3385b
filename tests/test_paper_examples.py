"""The paper's Examples 1 and 2 (3-dof chain, first mode only, Eq. 12)."""

import numpy as np

import modalcpp as mc
from modalcpp import paper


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


def test_example2_difference_shrinks_as_vibration_decays():
    s = paper.three_dof_study(damping=0.1)
    first, last = s["rms_error_first_cycle"], s["rms_error_last_cycle"]
    assert np.all(last < 0.1 * first), (first, last)
    # And it does not shrink without damping (energy difference is conserved).
    u = paper.three_dof_study(damping=0.0)
    assert np.all(u["rms_error_last_cycle"] > 0.3 * u["rms_error_first_cycle"])
