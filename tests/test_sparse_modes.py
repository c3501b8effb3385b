"""Sparse band modes (shift-invert Lanczos + Sturm count) against scipy's dense and sparse
eigen-solvers (independent implementations: LAPACK and ARPACK)."""

import subprocess
import sys

import numpy as np
import pytest

import scipy.linalg as sla
import scipy.sparse as sp
import scipy.sparse.linalg as spla

import modalcpp as mc  # noqa: E402
from modalcpp.sparse_modes import (  # noqa: E402
    SparseModes,
    count_eigenvalues_below,
    solve_sparse_modes,
)
from thread_helpers import in_two_threads  # noqa: E402


def lattice(nx, ny, seed=0):
    """Free-free 2-D truss lattice (2 DOFs per node, bars along edges and cell diagonals),
    unequal masses: 3 rigid modes."""
    rng = np.random.default_rng(seed)
    node = np.arange(nx * ny).reshape(ny, nx)
    bars = []
    for a, b, k in ((node[:, :-1], node[:, 1:], 1000.0), (node[:-1, :], node[1:, :], 1000.0),
                    (node[:-1, :-1], node[1:, 1:], 700.0), (node[:-1, 1:], node[1:, :-1], 700.0)):
        bars.append((a.ravel(), b.ravel(), np.full(a.size, k)))
    a = np.concatenate([b[0] for b in bars])
    b = np.concatenate([b[1] for b in bars])
    k = np.concatenate([b[2] for b in bars])
    xy = np.stack([np.arange(nx * ny) % nx, np.arange(nx * ny) // nx], axis=1).astype(float)
    d = xy[b] - xy[a]
    L = np.hypot(d[:, 0], d[:, 1])
    c = d / L[:, None]
    rows, cols, vals = [], [], []
    for p in range(2):
        for q in range(2):
            v = k * c[:, p] * c[:, q] / L
            for i, j, s in ((a, a, 1), (b, b, 1), (a, b, -1), (b, a, -1)):
                rows.append(2 * i + p)
                cols.append(2 * j + q)
                vals.append(s * v)
    n = 2 * nx * ny
    K = sp.csc_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(n, n))
    m = np.repeat(1.0 + 0.3 * rng.random(nx * ny), 2)
    return sp.diags(m).tocsc(), K


def ring(n, ground, k=500.0, m=2.0):
    i = np.arange(n)
    j = (i + 1) % n
    K = sp.csc_matrix((np.concatenate([np.full(n, 2 * k + ground), np.full(n, -k), np.full(n, -k)]),
                       (np.concatenate([i, i, j]), np.concatenate([i, j, i]))), shape=(n, n))
    return sp.identity(n, format="csc") * m, K


def bar(elements, k=1e4, m=0.5):
    n = elements - 1
    K = sp.diags([np.full(n - 1, -k), np.full(n, 2 * k), np.full(n - 1, -k)], [-1, 0, 1])
    M = sp.diags([np.full(n - 1, m / 6), np.full(n, 2 * m / 3), np.full(n - 1, m / 6)], [-1, 0, 1])
    return M.tocsc(), K.tocsc()


def dense_reference(M, K, m):
    lam, vec = sla.eigh(K.toarray(), M.toarray())
    return lam[:m], vec[:, :m]


def compare(modes, lam_ref, vec_ref, M, cluster_rtol=1e-8):
    """Frequencies to 1e-9 relative; shapes up to sign, clusters as subspaces."""
    scale = lam_ref.max()
    # the solver's rigid criterion: |omega^2| <= 1e-10 max_i K_ii / M_ii
    rigid_ref = np.abs(lam_ref) <= 1e-10 * (modes.stiffness.diagonal() / modes.mass.diagonal()).max()
    np.testing.assert_array_equal(modes.is_rigid, rigid_ref)
    np.testing.assert_array_equal(modes.omega[modes.is_rigid], 0.0)
    w_ref = np.sqrt(lam_ref[~rigid_ref])
    np.testing.assert_allclose(modes.omega[~rigid_ref], w_ref, rtol=1e-9, atol=0)
    P = modes.shapes
    Md = M.toarray()
    np.testing.assert_allclose(P.T @ Md @ P, np.eye(modes.count), atol=1e-12)
    start = 0
    while start < modes.count:
        end = start + 1
        while end < modes.count and lam_ref[end] - lam_ref[end - 1] <= cluster_rtol * scale:
            end += 1
        A, B = P[:, start:end], vec_ref[:, start:end]
        s = np.linalg.svd(A.T @ Md @ B, compute_uv=False)
        assert np.sqrt(max(0.0, 1 - s.min() ** 2)) < 1e-6, (start, end)
        start = end
    assert modes.residuals.max() < 1e-9


def test_free_free_lattice_count_matches_scipy_eigh():
    M, K = lattice(20, 15)  # 600 DOFs
    modes = mc.solve_modes(M, K, count=40)
    assert isinstance(modes, SparseModes)
    assert modes.is_rigid.sum() == 3
    lam, vec = dense_reference(M, K, 40)
    compare(modes, lam, vec, M)
    r = modes.report
    assert r.found == 40 and r.sturm_count >= 40 and r.max_residual < 1e-9
    assert r.max_orthogonality_error < 1e-12
    assert "attempt 1" in r.log


def test_band_matches_scipy_eigsh_shift_invert():
    M, K = lattice(40, 30)  # 2400 DOFs
    f_max = 2.0
    modes = mc.solve_modes(M, K, max_frequency_hz=f_max)
    n_band = modes.report.sturm_count
    assert modes.count == n_band > 20
    sigma = -1e-3 * (2 * np.pi * f_max) ** 2
    lam = np.sort(spla.eigsh(K, k=n_band + 3, M=M, sigma=sigma, which="LM",
                             return_eigenvectors=False))
    assert lam[n_band - 1] <= (2 * np.pi * f_max) ** 2 < lam[n_band]
    flexible = ~modes.is_rigid
    np.testing.assert_allclose(modes.omega[flexible] ** 2, lam[:n_band][flexible], rtol=1e-8)
    assert np.all(modes.frequency_hz <= f_max)
    np.testing.assert_allclose(modes.frequency_hz, modes.omega / (2 * np.pi))
    # The band in Hz is the band up to max_omega = 2 pi f (the C++ converts it): the same
    # modes bit for bit, through solve_sparse_modes too (it took only max_omega before).
    by_omega = solve_sparse_modes(M, K, max_omega=2 * np.pi * f_max)
    by_hz = solve_sparse_modes(M, K, max_frequency_hz=f_max)
    np.testing.assert_array_equal(by_hz.omega, by_omega.omega)
    np.testing.assert_array_equal(by_hz.omega, modes.omega)


def test_degenerate_ring_pairs_match_closed_form_and_dense_subspaces():
    M, K = ring(400, 50.0)
    modes = mc.solve_modes(M, K, count=31)
    wave = (np.arange(31) + 1) // 2
    w = np.sqrt((50.0 + 4 * 500.0 * np.sin(np.pi * wave / 400) ** 2) / 2.0)
    np.testing.assert_allclose(modes.omega, w, rtol=1e-9)
    lam, vec = dense_reference(M, K, 31)
    compare(modes, lam, vec, M)


def test_sturm_count_matches_dense_eigenvalues():
    M, K = lattice(12, 10)
    lam = sla.eigh(K.toarray(), M.toarray(), eigvals_only=True)
    for j in (3, 17, 120):
        assert count_eigenvalues_below(M, K, 0.5 * (lam[j - 1] + lam[j])) == j
    assert count_eigenvalues_below(M, K, -1.0) == 0


def test_missed_modes_are_found_by_the_retry_and_reported():
    """Two unconnected bars, a start vector zero on the second: the first Lanczos run
    cannot see the second bar; the Sturm count catches it and the retry recovers."""
    Ma, Ka = bar(300)
    Mb, Kb = bar(170)
    M, K = sp.block_diag([Ma, Mb]).tocsc(), sp.block_diag([Ka, Kb]).tocsc()
    lam, vec = dense_reference(M, K, 30)
    w_cut = 0.5 * (np.sqrt(lam[23]) + np.sqrt(lam[24]))
    v = np.zeros(M.shape[0])
    v[: Ma.shape[0]] = 1.0
    modes = solve_sparse_modes(M, K, max_omega=w_cut, start_vector=v)
    r = modes.report
    assert r.sturm_count == 24 and r.attempts == 2
    assert "found 15 of 24 below the cut-off; retry" in r.log
    compare(modes, lam[:24], vec[:, :24], M)
    with pytest.raises(mc.SolverError, match="Sturm count is 24"):
        solve_sparse_modes(M, K, max_omega=w_cut, start_vector=v, max_attempts=1)


def test_two_threads_give_identical_results():
    M, K = lattice(30, 25)
    results = in_two_threads(lambda i: mc.solve_modes(M, K, count=30))
    np.testing.assert_array_equal(results[0].omega, results[1].omega)
    np.testing.assert_array_equal(results[0].shapes, results[1].shapes)


def test_transforms_and_receptance_match_numpy():
    M, K = ring(200, 50.0)
    modes = mc.solve_modes(M, K, count=9)
    P, Md, Kd = modes.shapes, M.toarray(), K.toarray()
    x = np.sin(np.linspace(0, 3, 200))
    np.testing.assert_allclose(modes.to_modal(x), P.T @ Md @ x, atol=1e-12)
    np.testing.assert_allclose(modes.to_modal(x, "least_squares"),
                               np.linalg.lstsq(P, x, rcond=None)[0], atol=1e-10)
    np.testing.assert_allclose(modes.to_modal(x, "stiffness"),
                               (P.T @ Kd @ x) / modes.omega ** 2, atol=1e-10)
    y = modes.to_modal(x)
    d = x - P @ y
    assert modes.mass_distance(x, y) == pytest.approx(d @ Md @ d, rel=1e-12)
    assert modes.stiffness_distance(x, y) == pytest.approx(d @ Kd @ d, rel=1e-10)
    np.testing.assert_allclose(modes.to_physical(y), P @ y)
    f = np.array([0.5, 1.3, 4.0])
    w = 2 * np.pi * f
    zeta = 0.03
    H = sum(P[5, k] * P[17, k] / (modes.omega[k] ** 2 - w ** 2 + 2j * zeta * modes.omega[k] * w)
            for k in range(9))
    np.testing.assert_allclose(modes.receptance(f, 5, 17, damping=zeta), H, rtol=1e-12)
    with pytest.raises(ValueError, match="dof_out"):
        modes.receptance(f, 200, 0)
    with pytest.raises(TypeError, match="^dof_in"):  # the 0.1 order (dof_out, dof_in, f_hz)
        modes.receptance(5, 17, f)


def test_free_free_refuses_stiffness_transform():
    M, K = lattice(8, 6)
    modes = mc.solve_modes(M, K, count=6)
    with pytest.raises(ValueError, match="^method: 'stiffness'"):
        modes.to_modal(np.ones(M.shape[0]), "stiffness")


def test_dense_path_unchanged_and_sparse_false():
    M, K = ring(30, 10.0)
    dense = mc.solve_modes(M, K, count=5, sparse=False)
    assert isinstance(dense, mc.Modes)
    ref = mc.solve_modes(M.toarray(), K.toarray(), count=5)
    np.testing.assert_array_equal(dense.omega, ref.omega)
    forced = mc.solve_modes(M.toarray(), K.toarray(), count=5, sparse=True)
    assert isinstance(forced, SparseModes)
    np.testing.assert_allclose(forced.omega, ref.omega, rtol=1e-10)


def test_bad_input_is_named():
    M, K = ring(40, 10.0)
    with pytest.raises(ValueError, match="^count:"):
        mc.solve_modes(M, K)
    with pytest.raises(ValueError, match="^count:"):
        mc.solve_modes(M, K, count=3, max_omega=10.0)
    Kb = K.tolil()
    Kb[0, 1] += 1.0
    with pytest.raises(ValueError, match="^K: must be symmetric"):
        mc.solve_modes(M, Kb.tocsc(), count=3)
    with pytest.raises(ValueError, match="^M: must be positive definite"):
        mc.solve_modes(-M, K, count=3)
    with pytest.raises(ValueError, match="^K: must be positive semi-definite"):
        mc.solve_modes(M, K - 30.0 * M, count=3)
    with pytest.raises(TypeError, match="^M: must be real"):
        mc.solve_modes(M.astype(complex), K, count=3)
    with pytest.raises(TypeError, match="ncv"):
        mc.solve_modes(M.toarray(), K.toarray(), count=3, ncv=10)
    with pytest.raises(TypeError, match="^max_omega: give either max_omega or max_frequency_hz"):
        mc.solve_modes(M, K, max_omega=1.0, max_frequency_hz=1.0)
    with pytest.raises(TypeError, match="^max_omega: give either"):
        solve_sparse_modes(M, K, max_omega=1.0, max_frequency_hz=1.0)
    with pytest.raises(ValueError, match="^start_vector:"):
        mc.solve_modes(M, K, count=3, start_vector=np.ones(3))


def test_package_imports_and_solves_dense_without_scipy():
    code = ("import sys; sys.modules['scipy'] = None\n"
            "import numpy as np, modalcpp as mc, modalcpp.fe_io, modalcpp.sparse_modes\n"
            "print(mc.solve_modes(np.eye(3), np.diag([1.0, 2.0, 3.0]), count=2).count)\n"
            "try:\n    mc.solve_modes(np.eye(3), np.eye(3), count=1, sparse=True)\n"
            "except ImportError as e:\n    print('ImportError', e)\n")
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    lines = proc.stdout.splitlines()
    assert lines[0] == "2" and lines[1].startswith("ImportError") and "pip install scipy" in lines[1]


def membrane(m):
    """Clamped square membrane, m x m interior nodes, 5-point Laplacian, lumped mass (unit
    tension and density): eigenvalues 4 / h^2 (sin^2(i pi h / 2) + sin^2(j pi h / 2))."""
    h = 1.0 / (m + 1)
    D2 = sp.diags([-np.ones(m - 1), 2 * np.ones(m), -np.ones(m - 1)], [-1, 0, 1])
    eye = sp.identity(m)
    return (sp.identity(m * m) * h * h).tocsc(), (sp.kron(eye, D2) + sp.kron(D2, eye)).tocsc()


def membrane_eigenvalues(m):
    h = 1.0 / (m + 1)
    s = np.sin(np.arange(1, m + 1) * np.pi * h / 2) ** 2
    return np.sort((4 / h**2 * (s[:, None] + s[None, :])).ravel())


CHOLMOD = "cholmod supernodal LL^T"
SIMPLICIAL = "eigen simplicial LDL^T"


@pytest.mark.parametrize("model, options", [
    ("membrane", {"max_omega": 35.0}),
    ("lattice", {"count": 25}),           # free-free: near-singular default shift
    ("bar", {"max_omega": 40.0}),         # consistent mass
    ("membrane", {"max_omega": 35.0, "shift": 400.0}),  # a shift inside the spectrum
])
def test_cholmod_path_agrees_with_the_simplicial_ldlt(model, options):
    M, K = {"membrane": lambda: membrane(36), "lattice": lambda: lattice(13, 10),
            "bar": lambda: bar(400)}[model]()
    info = mc.build_info()
    ref = solve_sparse_modes(M, K, factorization="simplicial", **options)
    fast = solve_sparse_modes(M, K, **options)  # factorization="auto"
    assert ref.report.factorization == SIMPLICIAL
    inside = "shift" in options  # K - sigma M indefinite: the LDL^T serves the solves
    assert fast.report.factorization == (CHOLMOD if info["cholmod"] and not inside else SIMPLICIAL)
    assert fast.report.sturm_count == ref.report.sturm_count
    assert fast.count == ref.count > 5
    scale = ref.omega.max()
    np.testing.assert_allclose(fast.omega, ref.omega, rtol=0, atol=1e-12 * scale)
    # Shapes: the same sign convention; the membrane's degenerate pairs as subspaces.
    Md = M.toarray()
    lam = ref.omega ** 2
    start = 0
    while start < ref.count:
        end = start + 1
        while end < ref.count and lam[end] - lam[end - 1] <= 1e-6 * lam.max():
            end += 1
        A, B = fast.shapes[:, start:end], ref.shapes[:, start:end]
        if end - start == 1 and ref.omega[start] > 0:
            np.testing.assert_allclose(A, B, rtol=0, atol=1e-8 * np.abs(B).max())
        else:
            s = np.linalg.svd(A.T @ Md @ B, compute_uv=False)
            assert np.sqrt(max(0.0, 1 - s.min() ** 2)) < 1e-7, (start, end)
        start = end
    if model == "membrane":  # independent truth: the closed-form grid eigenvalues
        np.testing.assert_allclose(fast.omega ** 2, membrane_eigenvalues(36)[:fast.count],
                                   rtol=1e-11)


def test_factorization_option_and_build_info():
    info = mc.build_info()
    assert isinstance(info["cholmod"], bool)
    assert bool(info["cholmod_version"]) is info["cholmod"]
    assert info["sparse_factorization"] == (CHOLMOD if info["cholmod"] else SIMPLICIAL)
    M, K = membrane(12)
    if info["cholmod"]:
        assert solve_sparse_modes(M, K, count=4, factorization="cholmod").report.factorization == CHOLMOD
    else:
        with pytest.raises(ValueError, match='^factorization: "cholmod" needs a build with CHOLMOD'):
            solve_sparse_modes(M, K, count=4, factorization="cholmod")
    assert mc.solve_modes(M, K, count=4, factorization="simplicial").report.factorization == SIMPLICIAL
    with pytest.raises(ValueError, match='^factorization: must be "auto", "cholmod" or "simplicial"'):
        solve_sparse_modes(M, K, count=4, factorization="supernodal")
    with pytest.raises(TypeError, match="^factorization: must be a string"):
        solve_sparse_modes(M, K, count=4, factorization=1)


@pytest.mark.parametrize("factorization", ["auto", "simplicial"])
def test_bad_input_errors_do_not_depend_on_the_factorization(factorization):
    M, K = bar(50)
    Mb = M.tolil()
    Mb[5, 5] = -0.2
    with pytest.raises(ValueError, match=r"^M: must be positive definite \(its LDL\^T "
                                         "factorisation has 1 negative pivots"):
        solve_sparse_modes(Mb.tocsc(), K, count=3, factorization=factorization)
    Mr, Kr = ring(40, 10.0)
    with pytest.raises(ValueError, match="^K: must be positive semi-definite"):
        solve_sparse_modes(Mr, Kr - 30.0 * Mr, count=3, factorization=factorization)


def test_sturm_counts_by_mumps_and_eigen_equal_scipy_eigh():
    """The inertia of K - lam M by MUMPS's LDL^T (when built) and Eigen's, against the number
    of eigenvalues below lam from LAPACK's dense eigh (free-free: K singular; consistent
    mass; degenerate pairs)."""
    info = mc.build_info()
    assert isinstance(info["mumps"], bool)
    assert bool(info["mumps_version"]) is info["mumps"]
    assert info["sturm_factorization"] == ("mumps multifrontal LDL^T" if info["mumps"]
                                           else SIMPLICIAL)
    hows = ["simplicial", "auto"] + (["mumps"] if info["mumps"] else [])
    for M, K in (lattice(9, 7), bar(120), ring(90, 0.0), membrane(14)):
        lam = sla.eigh(K.toarray(), M.toarray(), eigvals_only=True)
        span = lam[-1] - lam[0]
        for j in range(1, lam.size, 11):
            if lam[j] - lam[j - 1] <= 1e-9 * span:
                continue
            probe = 0.5 * (lam[j - 1] + lam[j])
            for how in hows:
                assert count_eigenvalues_below(M, K, probe, sturm_factorization=how) == j, (how, j)
    if not info["mumps"]:
        with pytest.raises(ValueError, match='^sturm_factorization: "mumps" needs a build with MUMPS'):
            count_eigenvalues_below(M, K, 1.0, sturm_factorization="mumps")
    with pytest.raises(ValueError, match='^sturm_factorization: must be "auto", "mumps" or '
                                         '"simplicial"'):
        solve_sparse_modes(M, K, count=4, sturm_factorization="ldlt")
    with pytest.raises(TypeError, match="^sturm_factorization: must be a string"):
        solve_sparse_modes(M, K, count=4, sturm_factorization=2)


@pytest.mark.parametrize("block_size", [1, 3, 6])
def test_block_sizes_match_scipy_eigh(block_size):
    """Every Lanczos block size gives LAPACK's band (free-free lattice, 3 rigid modes)."""
    M, K = lattice(16, 12)
    lam_ref, vec_ref = dense_reference(M, K, 31)
    cut = np.sqrt(0.5 * (lam_ref[29] + lam_ref[30]))
    modes = solve_sparse_modes(M, K, max_omega=cut, block_size=block_size)
    compare(modes, lam_ref[:30], vec_ref[:, :30], M)
    with pytest.raises(ValueError, match="^block_size: must lie in 0..64"):
        solve_sparse_modes(M, K, count=30, block_size=65)
