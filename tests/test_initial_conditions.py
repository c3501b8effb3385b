"""The paper's transform and its alternatives: exactness, optimality (Eq. 17/18), Eq. 24."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

import modalcpp as mc

METHODS = ["mass", "least_squares", "stiffness"]


def chain(n, seed):
    rng = np.random.default_rng(seed)
    return mc.examples.spring_chain(rng.uniform(0.5, 3.0, n), rng.uniform(0.5, 4.0, n + 1))


@pytest.mark.parametrize("method", METHODS)
def test_all_modes_reproduce_x0_and_v0(method):
    M, K = mc.examples.three_dof()
    modes = mc.solve_modes(M, K)
    for x in ([0.3, -1.2, 0.7], [1.0, 1.0, 0.0]):
        np.testing.assert_allclose(modes.to_physical(modes.to_modal(x, method=method)), x, atol=1e-12)


def test_mass_transform_is_p_transpose_m():
    M, K = chain(6, 1)
    modes = mc.solve_modes(M, K, count=2)
    x = np.arange(6.0)
    np.testing.assert_allclose(modes.to_modal(x), modes.shapes.T @ M @ x, rtol=1e-13)
    X = np.stack([x, -x, x**2], axis=1)
    np.testing.assert_allclose(modes.to_modal(X), modes.shapes.T @ M @ X, rtol=1e-13)


def test_least_squares_is_unweighted_fit():
    M, K = chain(6, 2)
    modes = mc.solve_modes(M, K, count=3)
    x = np.linspace(-1, 1, 6) ** 3
    P = modes.shapes
    np.testing.assert_allclose(modes.to_modal(x, method="least_squares"),
                               np.linalg.lstsq(P, x, rcond=None)[0], rtol=1e-10)


@settings(max_examples=60, deadline=None)
@given(
    seed=st.integers(0, 10_000),
    m=st.integers(1, 4),
    x=arrays(np.float64, 7, elements=st.floats(-10, 10)),
    e=arrays(np.float64, 4, elements=st.floats(-1, 1)),
)
def test_mass_transform_minimises_weighted_distances(seed, m, x, e):
    """Eq. 17/18: any other modal initial condition is at least as far, M- and K-weighted."""
    M, K = chain(7, seed)
    modes = mc.solve_modes(M, K, count=m)
    y = modes.to_modal(x)
    e = e[:m]
    dv = modes.mass_distance(x, y)
    dd = modes.stiffness_distance(x, y)
    scale = 1e-12 * (1 + x @ M @ x + x @ K @ x)
    # Eq. 17 exactly: the M-distance grows by |e|^2.
    assert modes.mass_distance(x, y + e) == pytest.approx(dv + e @ e, abs=scale)
    assert modes.stiffness_distance(x, y + e) >= dd - scale
    for other in ("least_squares",):
        yo = modes.to_modal(x, method=other)
        assert modes.mass_distance(x, yo) >= dv - scale
        assert modes.stiffness_distance(x, yo) >= dd - scale


def test_truncated_least_squares_differs_from_mass():
    M, K = chain(8, 5)
    modes = mc.solve_modes(M, K, count=2)
    x = np.ones(8)
    y_mass, y_ls = modes.to_modal(x), modes.to_modal(x, method="least_squares")
    assert np.abs(y_mass - y_ls).max() > 1e-3
    assert modes.mass_distance(x, y_ls) > modes.mass_distance(x, y_mass)


def test_stiffness_equals_mass_for_flexible_modes():
    M, K = chain(8, 9)
    modes = mc.solve_modes(M, K, count=4)
    x = np.sin(np.arange(8.0))
    np.testing.assert_allclose(modes.to_modal(x, method="stiffness"), modes.to_modal(x), rtol=1e-10)


def test_free_free_stiffness_refused_mass_works():
    modes = mc.solve_modes(*mc.examples.free_free_pair())
    y = modes.to_modal([1.0, 1.0])
    assert y[0] == pytest.approx(np.sqrt(3.0))  # rigid translation by 1 m: total mass 3 kg
    assert abs(y[1]) < 1e-12
    with pytest.raises(ValueError, match="rigid-body modes"):
        modes.to_modal([1.0, 0.0], method="stiffness")


def test_weighted_distance():
    W = np.array([[2.0, 1.0], [1.0, 3.0]])
    assert mc.weighted_distance(W, [1, 2], [0, 1]) == 7.0
    with pytest.raises(ValueError, match="^b:"):
        mc.weighted_distance(W, [1, 2], [0, 1, 2])
