"""The arrays of Modes, SparseModes and FeWheel's band are read-only views of the C++ data
(issue 19, "copies on access"): the same object on every access, the memory of the
compiled object, alive after the wrapper is gone; ``np.array(...)`` is a writable copy.
The values are checked against scipy's eigensolver."""

import gc

import numpy as np
import pytest
import scipy.linalg
import scipy.sparse as sp

import modalcpp as mc


def chain(n=6):
    """A free-free chain of n masses (kg) and springs (N/m)."""
    m = np.linspace(100.0, 150.0, n)
    K = np.zeros((n, n))
    for i, k in enumerate(np.linspace(1e9, 2e9, n - 1)):
        K[i:i + 2, i:i + 2] += k * np.array([[1, -1], [-1, 1]])
    return np.diag(m), K


def dense():
    return mc.solve_modes(*chain())


def sparse():
    M, K = chain(40)
    return mc.solve_modes(sp.csc_matrix(M), sp.csc_matrix(K), count=5)


def fe_wheel():
    M, K = chain(8)
    return mc.FeWheel(sp.csc_matrix(M), sp.csc_matrix(K), 7, [0], max_frequency_hz=4000.0)


CASES = {
    "Modes": (dense, ["omega", "shapes", "is_rigid", "mass", "stiffness"]),
    "SparseModes": (sparse, ["omega", "shapes", "is_rigid", "residuals"]),
    "FeWheel": (fe_wheel, ["omega", "shapes", "is_rigid", "residuals", "load_weights"]),
}
PARAMS = [(k, a) for k, (_, attrs) in CASES.items() for a in attrs]


@pytest.mark.parametrize("kind,name", PARAMS)
def test_every_access_returns_the_same_read_only_view_of_the_cpp_data(kind, name):
    obj = CASES[kind][0]()
    a = getattr(obj, name)
    assert getattr(obj, name) is a  # no new array, no copy, on access
    assert np.shares_memory(a, getattr(obj._impl, name))  # the compiled object's memory
    assert not a.flags.writeable
    with pytest.raises(ValueError, match="read-only"):
        a.flat[0] = a.flat[-1]
    copy = np.array(a)
    copy.flat[0] = 1  # a copy is independent and writable
    assert a.dtype == (bool if name == "is_rigid" else np.float64)


@pytest.mark.parametrize("kind", list(CASES))
def test_frequency_hz_is_made_once_and_frozen(kind):
    obj = CASES[kind][0]()
    f = obj.frequency_hz
    assert obj.frequency_hz is f and not f.flags.writeable
    np.testing.assert_array_equal(f, obj.omega / (2 * np.pi))


@pytest.mark.parametrize("kind", list(CASES))
def test_views_outlive_their_wrapper(kind):
    obj = CASES[kind][0]()
    omega, shapes = obj.omega, obj.shapes
    expected = np.array(omega), np.array(shapes)
    del obj
    gc.collect()
    for _ in range(3):  # reuse freed memory, were the views dangling
        CASES[kind][0]()
    np.testing.assert_array_equal(omega, expected[0])
    np.testing.assert_array_equal(shapes, expected[1])


def test_the_views_hold_the_modes_scipy_finds():
    M, K = chain()
    m = dense()
    w2, P = scipy.linalg.eigh(K, M)
    np.testing.assert_allclose(m.omega[1:], np.sqrt(w2[1:]), rtol=1e-10)
    assert m.omega[0] == 0.0 and m.is_rigid.tolist() == [True] + [False] * 5
    np.testing.assert_allclose(np.abs(m.shapes), np.abs(P), rtol=1e-8, atol=1e-12)
    np.testing.assert_array_equal(m.mass, M)
    np.testing.assert_array_equal(m.stiffness, K)


def test_sparse_mass_and_stiffness_are_made_once_and_read_only():
    m = sparse()
    M, K = chain(40)
    for name, ref in (("mass", M), ("stiffness", K)):
        a = getattr(m, name)
        assert getattr(m, name) is a and sp.issparse(a)
        np.testing.assert_array_equal(a.toarray(), ref)
        for arr in (a.data, a.indices, a.indptr):
            assert not arr.flags.writeable
        with pytest.raises(ValueError, match="read-only"):
            a.data[0] = 0.0


def test_an_unpickled_mode_set_has_its_own_views():
    import pickle

    m = dense()
    m2 = pickle.loads(pickle.dumps(m))
    assert m2.omega is m2.omega and not m2.omega.flags.writeable
    assert not np.shares_memory(m2.omega, m.omega)
    np.testing.assert_array_equal(m2.shapes, m.shapes)
