"""solve_modes(solver="lanczos"): the dense shift-invert band path against scipy's eigh, on
random pencils and on a free-free disc wheel (three rigid modes, exactly degenerate pairs
of diametral modes)."""

import importlib.util
import pathlib

import numpy as np
import pytest
import scipy.linalg

import modalcpp as mc

ROOT = pathlib.Path(__file__).parents[1]
LANCZOS = "lapack dpotrf + lanczos"

pytestmark = pytest.mark.skipif(not mc.build_info()["lapack"], reason="no LAPACK in this build")


def random_pair(n, seed):
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, n))
    b = rng.standard_normal((n, n))
    return a @ a.T + n * np.eye(n), b @ b.T + 0.1 * np.eye(n)


def small_disc_wheel(n_theta=16):
    """The shipped disc-wheel generator with fewer elements around: 16 rings x n_theta nodes."""
    spec = importlib.util.spec_from_file_location(
        "make_disc_wheel", ROOT / "examples" / "models" / "make_disc_wheel.py")
    gen = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(gen)
    gen.N_THETA = n_theta
    M, K, _ = gen.assemble()
    return M.toarray(), K.toarray()


def clusters(w2, rtol):
    """Index ranges of eigenvalues equal to rtol (relative to 1e-3 of the largest for the
    rigid modes' round-off zeros)."""
    out, j0, scale = [], 0, max(abs(w2).max(), 1.0)
    for j in range(1, len(w2) + 1):
        if j == len(w2) or abs(w2[j] - w2[j0]) > rtol * max(abs(w2[j0]), 1e-3 * scale):
            out.append((j0, j))
            j0 = j
    return out


def assert_band_matches(modes, M, w2_ref, V_ref):
    m = modes.count
    P = modes.shapes
    np.testing.assert_allclose(P.T @ M @ P, np.eye(m), rtol=0, atol=1e-12)
    scale = max(abs(w2_ref[:m]).max(), 1.0)
    w2 = np.where(modes.is_rigid, 0.0, modes.omega**2)
    np.testing.assert_allclose(w2, np.where(modes.is_rigid, 0.0, w2_ref[:m]), rtol=0,
                               atol=1e-10 * scale)
    for j0, j1 in clusters(w2_ref[: m + 5], 1e-8):
        if j1 > m:
            break
        a, b = P[:, j0:j1], V_ref[:, j0:j1]
        # The M-orthogonal projectors onto the eigenspace (a shape up to sign for j1 = j0 + 1).
        np.testing.assert_allclose(a @ (a.T @ M), b @ (b.T @ M), rtol=0, atol=1e-7)


@pytest.mark.parametrize("n, count", [(200, 10), (400, 20)])
def test_matches_eigh_subset_on_random_pencils(n, count):
    M, K = random_pair(n, n)
    modes = mc.solve_modes(M, K, count=count, solver="lanczos")
    assert modes.solver == LANCZOS
    assert modes.count == count
    w2, V = scipy.linalg.eigh(K, M, subset_by_index=[0, count + 4])
    assert_band_matches(modes, M, w2, V)
    assert not modes.is_rigid.any()
    # The same modes as the dsygvx steps, sign convention included.
    ref = mc.solve_modes(M, K, count=count, solver="lapack")
    assert ref.solver == "lapack dstebz+dstein"
    np.testing.assert_allclose(modes.shapes, ref.shapes, rtol=0, atol=1e-7)


def test_automatic_takes_it_for_a_small_band_of_a_large_problem():
    M, K = random_pair(400, 1)
    assert mc.solve_modes(M, K, count=20).solver == LANCZOS
    assert mc.solve_modes(M, K, count=200).solver == "lapack dstebz+dstein"
    assert mc.solve_modes(random_pair(200, 1)[0], random_pair(200, 1)[1], count=10).solver == (
        "lapack dstebz+dstein")


def test_free_free_disc_wheel_rigid_modes_and_diametral_pairs():
    M, K = small_disc_wheel()
    n = M.shape[0]
    w2, V = scipy.linalg.eigh(K, M, subset_by_index=[0, 25])
    for count in (12, 20):
        modes = mc.solve_modes(M, K, count=count, solver="lanczos")
        assert modes.solver == LANCZOS
        assert modes.count == count
        # Plane motion, free-free: two translations and a rotation.
        np.testing.assert_array_equal(modes.is_rigid, np.arange(count) < 3)
        assert (modes.omega[:3] == 0.0).all()
        pairs = [c for c in clusters(w2[:count], 1e-8) if c[1] - c[0] == 2]
        assert len(pairs) >= 3, "the wheel has pairs of diametral modes"
        assert_band_matches(modes, M, w2, V)
    assert n == 2 * 16 * 16


def test_bad_input_messages_are_those_of_the_other_paths():
    M, K = random_pair(100, 3)
    with pytest.raises(ValueError, match=r"^solver: must be \"auto\", \"lapack\", \"eigen\" or "
                                         r"\"lanczos\", got \"arpack\""):
        mc.solve_modes(M, K, count=5, solver="arpack")
    with pytest.raises(ValueError, match=r"^solver: lanczos computes the lowest `count` modes"):
        mc.solve_modes(M, K, solver="lanczos")
    with pytest.raises(TypeError, match="solver applies to dense input only"):
        mc.solve_modes(M, K, count=5, sparse=True, solver="lanczos")
    Mneg = M.copy()
    Mneg[4, 4] = -1e3
    for solver in ("lanczos", "lapack"):
        with pytest.raises(ValueError, match="^M: must be positive definite"):
            mc.solve_modes(Mneg, K, count=5, solver=solver)
    Kneg = K - 2.0 * np.eye(100) * np.abs(scipy.linalg.eigh(K, M, eigvals_only=True)).max()
    msgs = []
    for solver in ("lanczos", "lapack"):
        with pytest.raises(ValueError, match="^K: must be positive semi-definite") as e:
            mc.solve_modes(M, Kneg, count=5, solver=solver)
        msgs.append(str(e.value))
    assert msgs[0] == msgs[1]
