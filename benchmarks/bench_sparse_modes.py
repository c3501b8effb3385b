"""Sparse band modes: modalcpp (Spectra shift-invert Lanczos on an LDL^T factorisation,
with a Sturm count) against scipy.sparse.linalg.eigsh(M=..., sigma=..., which="LM")
(ARPACK on a SuperLU factorisation) on the same matrices, as ratios.

    python benchmarks/bench_sparse_modes.py [--sizes 1e4 1e5 [1e6]] [--quick]

The model: a clamped square steel plate in plane stress (1 m x 1 m, 10 mm), bilinear
quadrilaterals with consistent mass, assembled with vectorised numpy/scipy.sparse. The
geometry is fixed and the mesh refined, so a fixed cut-off keeps about the same band
(about 100 modes) at every size. Each solver runs in its own subprocess on matrices saved
once to disk: its wall time, and its peak resident memory above the baseline after loading
(ru_maxrss; C++ allocations included). Both use one thread. Ratio = modalcpp / scipy
(below 1: modalcpp is faster or smaller). The frequencies found by both must agree.
"""

from __future__ import annotations

import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile

import numpy as np

F_CUT_HZ = 14_500.0  # about 100 in-plane modes of the plate below it


def plate(n_dof_target: float, E=210e9, nu=0.3, rho=7850.0, t=0.01, L=1.0):
    """Clamped (x = 0 edge) square plate in plane stress with about n_dof_target DOFs."""
    import scipy.sparse as sp

    ne = max(2, int(round(np.sqrt(n_dof_target / 2.0)))) - 1  # elements per side
    h = L / ne
    # Q4 element matrices (identical for every square element), 2 x 2 Gauss.
    D = E / (1 - nu**2) * np.array([[1, nu, 0], [nu, 1, 0], [0, 0, (1 - nu) / 2]])
    xi = np.array([-1, 1, 1, -1.0])
    eta = np.array([-1, -1, 1, 1.0])
    Ke = np.zeros((8, 8))
    Me = np.zeros((8, 8))
    g = 1 / np.sqrt(3)
    for a in (-g, g):
        for b in (-g, g):
            N = 0.25 * (1 + a * xi) * (1 + b * eta)
            dN = np.stack([0.25 * xi * (1 + b * eta), 0.25 * eta * (1 + a * xi)]) * (2 / h)
            B = np.zeros((3, 8))
            B[0, 0::2] = dN[0]
            B[1, 1::2] = dN[1]
            B[2, 0::2] = dN[1]
            B[2, 1::2] = dN[0]
            Nm = np.zeros((2, 8))
            Nm[0, 0::2] = N
            Nm[1, 1::2] = N
            w = t * (h / 2) ** 2
            Ke += w * B.T @ D @ B
            Me += w * rho * Nm.T @ Nm
    nn = ne + 1
    node = np.arange(nn * nn).reshape(nn, nn)  # [j, i]
    corners = np.stack([node[:-1, :-1], node[:-1, 1:], node[1:, 1:], node[1:, :-1]], -1).reshape(-1, 4)
    dofs = np.stack([2 * corners, 2 * corners + 1], -1).reshape(-1, 8)
    rows = np.repeat(dofs, 8, axis=1).ravel()
    cols = np.tile(dofs, (1, 8)).ravel()
    n = 2 * nn * nn
    K = sp.csc_matrix((np.tile(Ke.ravel(), len(dofs)), (rows, cols)), shape=(n, n))
    M = sp.csc_matrix((np.tile(Me.ravel(), len(dofs)), (rows, cols)), shape=(n, n))
    del rows, cols
    clamped = np.zeros(n, bool)
    clamped[2 * node[:, 0]] = clamped[2 * node[:, 0] + 1] = True
    free = np.flatnonzero(~clamped)
    K = K[free][:, free].tocsc()
    M = M[free][:, free].tocsc()
    K = (K + K.T) * 0.5  # exact symmetry (assembly round-off)
    M = (M + M.T) * 0.5
    return M.tocsc(), K.tocsc()


CHILD = r"""
import json, resource, sys, time
import numpy as np, scipy.sparse as sp
which, mfile, kfile, w_cut, n_band, out = sys.argv[1:7]
M = sp.load_npz(mfile).tocsc(); K = sp.load_npz(kfile).tocsc()
w_cut = float(w_cut); n_band = int(n_band)
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
if which == "modalcpp":
    from modalcpp.sparse_modes import solve_sparse_modes
    t0 = time.perf_counter()
    modes = solve_sparse_modes(M, K, max_omega=w_cut)
    dt = time.perf_counter() - t0
    lam = modes.omega ** 2
    extra = {"attempts": modes.report.attempts, "factorizations": modes.report.factorizations,
             "sturm_count": modes.report.sturm_count, "max_residual": modes.report.max_residual,
             "max_orthogonality_error": modes.report.max_orthogonality_error}
else:
    import scipy.sparse.linalg as spla
    t0 = time.perf_counter()
    vals, vecs = spla.eigsh(K, k=n_band, M=M, sigma=-1e-3 * w_cut ** 2, which="LM")
    dt = time.perf_counter() - t0
    lam = np.sort(vals)
    extra = {}
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
np.save(out, lam)
print(json.dumps({"time_s": dt, "peak_kb": peak, "base_kb": base, **extra}))
"""


def run_child(which, mfile, kfile, w_cut, n_band, out):
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    proc = subprocess.run([sys.executable, "-c", CHILD, which, mfile, kfile, repr(w_cut),
                           str(n_band), out], capture_output=True, text=True, env=env)
    if proc.returncode != 0:
        raise RuntimeError(f"{which} failed:\n{proc.stderr}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def main(argv=None) -> int:
    import scipy
    import scipy.sparse as sp
    from _timing import machine

    import modalcpp as mc

    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=float, nargs="+", default=[1e4, 1e5],
                    help="target numbers of DOFs (default: 1e4 1e5; 1e6 takes long)")
    ap.add_argument("--f-cut-hz", type=float, default=F_CUT_HZ, help="cut-off frequency, Hz")
    ap.add_argument("--quick", action="store_true", help="a 2e3-DOF smoke run")
    args = ap.parse_args(argv)
    sizes = [2e3] if args.quick else args.sizes
    w_cut = 2 * np.pi * args.f_cut_hz
    print(f"machine: {machine()}")
    print(f"numpy {np.__version__}, scipy {scipy.__version__}, modalcpp {mc.__version__}; "
          "one thread each")
    print(f"band: all modes up to {args.f_cut_hz:g} Hz of a clamped 1 m x 1 m plate (plane stress)")
    print(f"{'DOFs':>9} {'modes':>6} {'modalcpp (s)':>13} {'eigsh (s)':>10} {'t ratio':>8} "
          f"{'modalcpp MB':>12} {'eigsh MB':>9} {'mem ratio':>10} {'max rel df':>11} {'attempts':>9}")
    with tempfile.TemporaryDirectory() as tmp:
        for size in sizes:
            M, K = plate(size)
            n = M.shape[0]
            mfile, kfile = os.path.join(tmp, "M.npz"), os.path.join(tmp, "K.npz")
            sp.save_npz(mfile, M)
            sp.save_npz(kfile, K)
            del M, K
            # eigsh needs k: give it the band size (from modalcpp's Sturm count, below).
            ours = run_child("modalcpp", mfile, kfile, w_cut, 0, os.path.join(tmp, "a.npy"))
            n_band = ours["sturm_count"]
            theirs = run_child("eigsh", mfile, kfile, w_cut, n_band, os.path.join(tmp, "b.npy"))
            la = np.load(os.path.join(tmp, "a.npy"))
            lb = np.load(os.path.join(tmp, "b.npy"))
            df = np.max(np.abs(np.sqrt(la) - np.sqrt(lb)) / np.sqrt(lb)) if la.size == lb.size else np.inf
            mem_a = (ours["peak_kb"] - ours["base_kb"]) / 1024
            mem_b = (theirs["peak_kb"] - theirs["base_kb"]) / 1024
            print(f"{n:>9d} {la.size:>6d} {ours['time_s']:>13.2f} {theirs['time_s']:>10.2f} "
                  f"{ours['time_s'] / theirs['time_s']:>8.2f} {mem_a:>12.0f} {mem_b:>9.0f} "
                  f"{mem_a / mem_b:>10.2f} {df:>11.1e} {ours['attempts']:>9d}", flush=True)
            print(f"{'':>9} modalcpp: {ours['factorizations']} factorisations, max residual "
                  f"{ours['max_residual']:.1e}, max |P^T M P - I| {ours['max_orthogonality_error']:.1e}",
                  flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
