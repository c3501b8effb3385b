"""Dense modes and free responses: modalcpp against scipy/numpy, as ratios.

    python benchmarks/bench_modes.py [--quick]

Ratio = modalcpp time / baseline time (below 1: modalcpp is faster).

With LAPACK, both sides run the same LAPACK drivers on OpenBLAS (Debian's for modalcpp,
numpy's bundled one for scipy), each with its own thread pool. On a shared machine the
two-thread pools are at the mercy of the other load; ``OPENBLAS_NUM_THREADS=1 python
benchmarks/bench_modes.py`` compares the two single-threaded, like for like.
"""

from __future__ import annotations

import argparse
import sys
import time

import numpy as np
import scipy.linalg
from _timing import best_time, machine

import modalcpp as mc


def random_pair(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    a = rng.standard_normal((n, n))
    b = rng.standard_normal((n, n))
    return a @ a.T + n * np.eye(n), b @ b.T + 0.1 * np.eye(n)


def numpy_free_response(P, M, omega, zeta, x0, v0, t):
    """The same physics in plain numpy: Eq. 12/25 transform, closed form, superposition."""
    y0, yd0 = P.T @ (M @ x0), P.T @ (M @ v0)
    a = (zeta * omega)[:, None]
    wd = (omega * np.sqrt(1 - zeta**2))[:, None]
    e = np.exp(-a * t[None, :])
    c, s = np.cos(wd * t[None, :]), np.sin(wd * t[None, :]) / wd
    y = e * (y0[:, None] * c + (yd0[:, None] + a * y0[:, None]) * s)
    return P @ y


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="small sizes only (smoke run)")
    args = ap.parse_args(argv)
    sizes = [100, 300] if args.quick else [100, 300, 1000, 2000]
    print(f"machine: {machine()}")
    print(f"numpy {np.__version__}, scipy {scipy.__version__}, modalcpp {mc.__version__}")
    info = mc.build_info()
    print("modalcpp dense eigensolver: " + info.get("dense_eigensolver", "eigen (no build_info field)")
          + ", BLAS superposition: " + str(info.get("blas", False)))
    print("\nsolve_modes vs scipy.linalg.eigh(K, M) (all modes, eigenvectors)")
    print(f"{'n':>6} {'modalcpp (s)':>13} {'scipy (s)':>11} {'ratio':>7}")
    for n in sizes:
        M, K = random_pair(n)
        rep = 3 if n >= 1000 else 5
        t_mc = best_time(lambda: mc.solve_modes(M, K), repeat=rep, min_time=0.0)
        t_sp = best_time(lambda: scipy.linalg.eigh(K, M), repeat=rep, min_time=0.0)
        print(f"{n:>6} {t_mc:>13.4f} {t_sp:>11.4f} {t_mc / t_sp:>7.2f}")

    band_sizes = [300] if args.quick else [1000, 2000]
    m = 20
    print(f"\nsolve_modes(count={m}) vs scipy.linalg.eigh(K, M, subset_by_index=[0, {m - 1}]);"
          " interleaved, best of 5 (wall; process CPU, all threads, in brackets)")
    print(f"{'n':>6} {'solver':>8} {'modalcpp (s)':>18} {'scipy (s)':>18} {'ratio':>6}"
          f" {'cpu ratio':>9} {'max |dw2|/w2':>12}")
    for n in band_sizes:
        M, K = random_pair(n)
        runs = {
            "auto": lambda: mc.solve_modes(M, K, count=m),
            "lapack": lambda: mc.solve_modes(M, K, count=m, solver="lapack"),
            "scipy": lambda: scipy.linalg.eigh(K, M, subset_by_index=[0, m - 1]),
        }
        wall = {k: np.inf for k in runs}
        cpu = {k: np.inf for k in runs}
        for _ in range(5):
            for key, fn in runs.items():
                w0, c0 = time.perf_counter(), time.process_time()
                fn()
                wall[key] = min(wall[key], time.perf_counter() - w0)
                cpu[key] = min(cpu[key], time.process_time() - c0)
        w2_ref = scipy.linalg.eigh(K, M, subset_by_index=[0, m - 1], eigvals_only=True)
        for key in ("auto", "lapack"):
            modes = runs[key]()
            err = np.abs(modes.omega**2 - w2_ref).max() / np.abs(w2_ref).max()
            label = "lanczos" if "lanczos" in modes.solver else "dsygvx"
            print(f"{n:>6} {label:>8} {wall[key]:>8.4f} ({cpu[key]:>7.4f}) {wall['scipy']:>8.4f}"
                  f" ({cpu['scipy']:>7.4f}) {wall[key] / wall['scipy']:>6.2f}"
                  f" {cpu[key] / cpu['scipy']:>9.2f} {err:>12.1e}")

    n, m, nt = (300, 20, 2000) if args.quick else (1000, 50, 10_000)
    M, K = random_pair(n, 1)
    modes = mc.solve_modes(M, K, count=m)
    rng = np.random.default_rng(2)
    x0, v0 = rng.standard_normal(n), rng.standard_normal(n)
    t = np.linspace(0.0, 10.0, nt)
    zeta = np.full(m, 0.05)
    P, omega = modes.shapes, modes.omega
    ref = numpy_free_response(P, M, omega, zeta, x0, v0, t)
    got = modes.free_response(t, x0, v0, damping=zeta)
    err = np.abs(got - ref).max() / np.abs(ref).max()
    t_mc = best_time(lambda: modes.free_response(t, x0, v0, damping=zeta), repeat=5, min_time=0.0)
    t_np = best_time(lambda: numpy_free_response(P, M, omega, zeta, x0, v0, t), repeat=5, min_time=0.0)
    print(f"\nfree response, n = {n}, {m} modes, {nt} times (max rel. difference {err:.1e})")
    print(f"{'':>6} {'modalcpp (s)':>13} {'numpy (s)':>11} {'ratio':>7}")
    print(f"{'':>6} {t_mc:>13.4f} {t_np:>11.4f} {t_mc / t_np:>7.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
