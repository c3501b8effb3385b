"""Bad input raises TypeError/ValueError naming the argument; nothing crashes."""

import numpy as np
import pytest

import modalcpp as mc

M3, K3 = mc.examples.three_dof()


@pytest.mark.parametrize(
    "M, K, exc, pattern",
    [
        (np.ones((3, 2)), K3, ValueError, "^M: must be a non-empty square"),
        (M3, np.eye(2), ValueError, "^K: has shape"),
        (M3 + np.triu(np.ones((3, 3)), 1), K3, ValueError, "^M: must be symmetric"),
        (M3, K3 + np.triu(np.ones((3, 3)), 1), ValueError, "^K: must be symmetric"),
        (np.diag([1.0, -2.0, 1.0]), K3, ValueError, "^M: must be positive definite"),
        (M3, -K3, ValueError, "^K: must be positive semi-definite"),
        (np.where(np.eye(3) > 0, np.nan, 0.0), K3, ValueError, "^M: contains NaN"),
        (M3, np.where(K3 != 0, np.inf, 0.0), ValueError, "^K: contains NaN or infinity"),
        ("mass", K3, TypeError, "^M: expected a real numeric"),
        (M3, [[1, "a", 0]] * 3, TypeError, "^K: expected a real numeric"),
        (M3 + 1j, K3, TypeError, "^M: must be real"),
        (np.ones(3), K3, ValueError, "^M: must be 2-D"),
        (np.zeros((0, 0)), np.zeros((0, 0)), ValueError, "^M: must be a non-empty"),
    ],
)
def test_solve_modes_bad_matrices(M, K, exc, pattern):
    with pytest.raises(exc, match=pattern):
        mc.solve_modes(M, K)


@pytest.mark.parametrize(
    "kwargs, exc, pattern",
    [
        ({"count": 0}, ValueError, "^count: must lie in 1..3"),
        ({"count": 4}, ValueError, "^count: must lie in 1..3"),
        ({"count": 1.5}, TypeError, "^count: expected an integer"),
        ({"max_omega": 0.1}, ValueError, "^max_omega: selects no mode"),
        ({"max_omega": -1.0}, ValueError, "^max_omega: must be non-negative"),
        ({"count": 1, "max_omega": 3.0}, ValueError,
         "^count: give at most one of count, max_omega and max_frequency_hz"),
        ({"max_frequency_hz": 1e-3}, ValueError, "^max_frequency_hz: selects no mode"),
        ({"max_omega": 3.0, "max_frequency_hz": 0.5}, TypeError,
         "^max_omega: give either max_omega or max_frequency_hz, not both"),
        ({"max_omega": "high"}, TypeError, "^max_omega: expected a real number"),
    ],
)
def test_solve_modes_bad_selection(kwargs, exc, pattern):
    with pytest.raises(exc, match=pattern):
        mc.solve_modes(M3, K3, **kwargs)


@pytest.fixture(scope="module")
def modes():
    return mc.solve_modes(M3, K3, count=2)


@pytest.mark.parametrize(
    "call, exc, pattern",
    [
        (lambda m: m.to_modal([1.0, 2.0]), ValueError, "^x: has length 2 but must have length 3"),
        (lambda m: m.to_modal([1.0, np.nan, 0.0]), ValueError, "^x: contains NaN"),
        (lambda m: m.to_modal([1, 2, 3], method="energy"), ValueError, "^method: must be 'mass'"),
        (lambda m: m.free_response([0, 1], v0=[1, 1, 0], damping=-0.1), ValueError,
         "^damping: must be non-negative"),
        (lambda m: m.free_response([0, 1], v0=[1, 1, 0], damping=[0.1, 0.1, 0.1]), ValueError,
         "^damping: has length 3 but must be a scalar or have length 2"),
        (lambda m: m.free_response([[0, 1]], v0=[1, 1, 0]), ValueError, "^t: must be 0-D or 1-D"),
        (lambda m: m.free_response([0, np.inf], v0=[1, 1, 0]), ValueError, "^t: contains NaN"),
        (lambda m: m.free_response([], v0=[1, 1, 0]), ValueError, "^t: must be a non-empty"),
        (lambda m: m.free_response([0, 1], v0=[1, 1]), ValueError, "^v0: has length 2"),
        (lambda m: m.free_response([0, 1], quantity="acceleration"), ValueError, "^quantity:"),
        (lambda m: m.forced_response([0, 1, 0.5], np.zeros((3, 3))), ValueError,
         "^t: must be strictly increasing"),
        (lambda m: m.forced_response([0, 1], np.zeros((3, 3))), ValueError,
         r"^force \(columns\): has length 3"),
        (lambda m: m.forced_response([0, 1], np.zeros((2, 2))), ValueError,
         r"^force \(rows\): has length 2"),
        (lambda m: m.to_physical([1.0, 2.0, 3.0]), ValueError, r"^y \(rows\): has length 3"),
    ],
)
def test_mode_methods_bad_input(modes, call, exc, pattern):
    with pytest.raises(exc, match=pattern):
        call(modes)


def test_weighted_distance_bad_input():
    with pytest.raises(ValueError, match="^W: must be a non-empty square"):
        mc.weighted_distance(np.ones((2, 3)), [1, 2], [1, 2])
    with pytest.raises(ValueError, match="^a: contains NaN"):
        mc.weighted_distance(np.eye(2), [np.nan, 2], [1, 2])
