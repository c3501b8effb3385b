"""Modes of dense systems: closed forms, scipy, normalisation, sign, selection."""

import numpy as np
import pytest
import scipy.linalg

import modalcpp as mc


def random_pair(n, seed):
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, n))
    b = rng.standard_normal((n, n))
    return a @ a.T + n * np.eye(n), b @ b.T + 0.1 * np.eye(n)


def test_three_dof_frequencies_closed_form():
    M, K = mc.examples.three_dof()
    modes = mc.solve_modes(M, K)
    # det(K - l M) = (3 - l)(2 l^2 - 10 l + 4) for this chain
    closed = np.sqrt(np.sort([3.0, (10 - np.sqrt(68)) / 4, (10 + np.sqrt(68)) / 4]))
    np.testing.assert_allclose(modes.omega, closed, rtol=0, atol=1e-12)
    np.testing.assert_allclose(modes.omega, [0.66, 1.73, 2.14], atol=5e-3)  # the paper
    P = modes.shapes
    np.testing.assert_allclose(P.T @ M @ P, np.eye(3), atol=1e-12)


@pytest.mark.parametrize("n", [5, 40, 120])
def test_matches_scipy_eigh(n):
    M, K = random_pair(n, n)
    modes = mc.solve_modes(M, K)
    w2, V = scipy.linalg.eigh(K, M)
    np.testing.assert_allclose(modes.omega, np.sqrt(w2), rtol=1e-10)
    # Same subspace and normalisation, up to the sign convention.
    P = modes.shapes
    for j in range(n):
        assert abs(abs(P[:, j] @ M @ V[:, j]) - 1.0) < 1e-8
        k = np.argmax(np.abs(P[:, j]))
        assert P[k, j] > 0


def test_band_matches_scipy_eigh_subset():
    # count and max_omega select a band (LAPACK: bisection and inverse iteration).
    n = 120
    M, K = random_pair(n, 4)
    w2, V = scipy.linalg.eigh(K, M, subset_by_index=[0, 10])
    by_count = mc.solve_modes(M, K, count=10)
    by_omega = mc.solve_modes(M, K, max_omega=0.5 * (np.sqrt(w2[9]) + np.sqrt(w2[10])))
    for modes in (by_count, by_omega):
        assert modes.count == 10
        np.testing.assert_allclose(modes.omega, np.sqrt(w2[:10]), rtol=1e-10)
        P = modes.shapes
        np.testing.assert_allclose(np.abs(np.sum(P * (M @ V[:, :10]), axis=0)), 1.0, atol=1e-8)
        np.testing.assert_allclose(P.T @ M @ P, np.eye(10), atol=1e-12)


def test_shapes_are_reproducible_and_memory_layout_does_not_matter():
    M, K = random_pair(30, 3)
    a = mc.solve_modes(M, K)
    b = mc.solve_modes(np.asfortranarray(M), np.asfortranarray(K))
    c = mc.solve_modes(M.tolist(), K.tolist())
    np.testing.assert_array_equal(a.shapes, b.shapes)
    np.testing.assert_array_equal(a.shapes, c.shapes)


def test_eq24_on_random_spd_systems():
    for seed in range(5):
        M, K = random_pair(20, seed)
        modes = mc.solve_modes(M, K, count=7)
        P, w2 = modes.shapes, modes.omega**2
        np.testing.assert_allclose(P.T @ M, (P.T @ K) / w2[:, None], atol=1e-9 * np.abs(P.T @ M).max())


def test_selection():
    M, K = mc.examples.three_dof()
    assert mc.solve_modes(M, K, count=1).count == 1
    assert mc.solve_modes(M, K, max_omega=1.8).count == 2
    assert mc.solve_modes(M, K, max_omega=10).count == 3
    assert len(mc.solve_modes(M, K, count=2)) == 2


def test_free_free_rigid_mode():
    modes = mc.solve_modes(*mc.examples.free_free_pair(1.0, 2.0, 3.0))
    np.testing.assert_array_equal(modes.is_rigid, [True, False])
    assert modes.omega[0] == 0.0
    assert modes.omega[1] == pytest.approx(np.sqrt(3.0 * (1 + 0.5)), rel=1e-12)
    np.testing.assert_allclose(modes.shapes[:, 0], [1 / np.sqrt(3)] * 2, rtol=1e-12)


def test_version_matches_cpp_header():
    import pathlib
    import re

    header = pathlib.Path(__file__).parents[1] / "cpp/include/modalcpp/core/version.hpp"
    if header.exists():
        version = re.search(r'MODALCPP_VERSION "([0-9.]+)"', header.read_text()).group(1)
        assert mc.__version__ == version
    assert re.fullmatch(r"\d+\.\d+\.\d+", mc.__version__)


def test_build_info_names_the_libraries_behind_the_numerics():
    import pathlib
    import re

    info = mc.build_info()
    assert info["version"] == mc.__version__
    # SUNDIALS 6.4 (Debian 12) or 7.x (Debian 13): the two majors CMake accepts.
    major, minor = (int(p) for p in info["sundials_version"].split(".")[:2])
    assert (major, minor) >= (6, 4) and major < 8
    assert isinstance(info["sundials_mpi"], bool)
    assert re.fullmatch(r"3\.4\.\d+", info["eigen_version"])
    assert re.fullmatch(r"1\.\d+\.\d+", info["spectra_version"])
    assert info["compiler"] and info["compiler"] != "unknown"
    # LAPACK/BLAS (MODALCPP_USE_LAPACK, on when found) or Eigen for dense modes and products.
    assert isinstance(info["lapack"], bool)
    assert info["blas"] is info["lapack"]
    if info["lapack"]:
        assert info["dense_eigensolver"] == "lapack dsygvd, dstebz+dstein or dpotrf + lanczos for a band"
        # The file serving LAPACK (Debian: the alternative .../openblas-pthread/liblapack.so.3).
        assert pathlib.Path(info["lapack_library"]).is_file()
    else:
        assert info["dense_eigensolver"] == "eigen"
        assert info["lapack_library"] == ""
