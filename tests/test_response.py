"""Closed-form modal responses against independent integrations (scipy) and closed forms."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp
from scipy.linalg import expm

import modalcpp as mc

REGIMES = [0.0, 0.05, 0.5, 0.999999, 1.0, 1.000001, 1.7, 25.0]


@pytest.mark.parametrize("zeta", REGIMES)
@pytest.mark.parametrize("omega", [0.0, 0.8, 5.0])
def test_single_mode_against_solve_ivp(zeta, omega):
    t = np.linspace(0.0, 8.0, 81)
    y0, v0 = 0.7, -1.1
    y, v = mc.modal_free_response([omega], zeta, [y0], [v0], t)

    def rhs(_t, z):
        return [z[1], -2 * zeta * omega * z[1] - omega**2 * z[0]]

    ref = solve_ivp(rhs, (0, 8), [y0, v0], t_eval=t, method="DOP853", rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(y[0], ref.y[0], atol=1e-8 * max(1, np.abs(ref.y[0]).max()))
    np.testing.assert_allclose(v[0], ref.y[1], atol=1e-8 * max(1, np.abs(ref.y[1]).max()))


def test_rigid_mode_is_linear_motion():
    t = np.array([-1.0, 0.0, 2.5, 1e3])
    y, v = mc.modal_free_response([0.0], 0.3, [2.0], [0.5], t)
    np.testing.assert_allclose(y[0], 2.0 + 0.5 * t, rtol=1e-14)
    np.testing.assert_allclose(v[0], 0.5, rtol=1e-14)


def physical_state_space(M, K, modes, zeta):
    """Direct physical first-order system with the modal damping C = M P diag(2 zeta w) P^T M."""
    P, w = modes.shapes, modes.omega
    C = M @ P @ np.diag(2 * zeta * w) @ P.T @ M
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    return np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]]), Minv


@pytest.mark.parametrize("zeta", [0.0, 0.1, 1.0, 2.0])
def test_physical_free_response_with_all_modes_equals_direct_integration(zeta):
    M, K = mc.examples.three_dof()
    modes = mc.solve_modes(M, K)
    x0, v0 = np.array([0.1, -0.2, 0.3]), np.array([1.0, 1.0, 0.0])
    t = np.linspace(0, 30, 61)
    x = modes.free_response(t, x0, v0, damping=zeta)
    v = modes.free_response(t, x0, v0, damping=zeta, quantity="velocity")
    A, _ = physical_state_space(M, K, modes, zeta)
    ref = np.stack([expm(A * tk) @ np.r_[x0, v0] for tk in t], axis=1)
    np.testing.assert_allclose(x, ref[:3], atol=1e-10)
    np.testing.assert_allclose(v, ref[3:], atol=1e-10)


def test_forced_response_against_solve_ivp_with_linear_force():
    M, K = mc.examples.three_dof()
    modes = mc.solve_modes(M, K)
    zeta = np.array([0.02, 0.1, 0.5])
    t = np.linspace(0, 20, 401)
    F = np.zeros((3, t.size))
    F[0] = np.sin(0.9 * t)
    F[2] = np.where(t < 5, t / 5, 1.0)
    x0, v0 = np.array([0.0, 0.1, 0.0]), np.array([0.0, 0.0, -0.3])
    x = modes.forced_response(t, F, x0, v0, damping=zeta)
    A, Minv = physical_state_space(M, K, modes, zeta)

    def force(tt):  # the same piecewise-linear force the library integrates
        return np.array([np.interp(tt, t, F[i]) for i in range(3)])

    def rhs(tt, z):
        return A @ z + np.r_[np.zeros(3), Minv @ force(tt)]

    ref = solve_ivp(rhs, (0, 20), np.r_[x0, v0], t_eval=t, method="DOP853",
                    rtol=1e-12, atol=1e-14, max_step=t[1] - t[0])
    np.testing.assert_allclose(x, ref.y[:3], atol=1e-8)


def test_forced_step_on_undamped_mode_closed_form():
    t = np.linspace(0, 10, 101)
    y, _ = mc.modal_forced_response([2.0], 0.0, [0.0], [0.0], t, np.full((1, t.size), 3.0))
    np.testing.assert_allclose(y[0], 0.75 * (1 - np.cos(2 * t)), atol=1e-12)


def test_forced_with_zero_force_equals_free_on_irregular_grid():
    t = np.array([0.0, 0.05, 0.3, 0.31, 2.0, 7.5])
    om, ze = [0.0, 1.3, 8.0], [0.0, 0.2, 3.0]
    y0, v0 = [1.0, -0.4, 0.2], [0.3, 0.6, -1.0]
    free = mc.modal_free_response(om, ze, y0, v0, t)
    forced = mc.modal_forced_response(om, ze, y0, v0, t, np.zeros((3, t.size)))
    np.testing.assert_allclose(forced[0], free[0], atol=1e-12)
    np.testing.assert_allclose(forced[1], free[1], atol=1e-12)
