"""Sparse band modes: modalcpp (its thick-restart block Lanczos in shift-invert mode with a
Sturm count) against scipy.sparse.linalg.eigsh(M=..., sigma=..., which="LM") on the same
matrices, as CPU-time ratios, with two baselines: ARPACK on a SuperLU factorisation (plain
eigsh) and ARPACK with scikit-sparse's CHOLMOD factor as OPinv ("eigsh+cholmod", the `bench`
extra); modalcpp with CHOLMOD's supernodal LL^T (when the build has it,
build_info()["cholmod"]) and with Eigen's SimplicialLDLT (factorization="simplicial"), and
optionally another build's package (--before DIR), so before and after come from one run.

    python benchmarks/bench_sparse_modes.py [--sizes 1e4 1e5 1e6] [--skip-1e6]
        [--models plate membrane] [--factorizations auto simplicial] [--quick]

Models (the geometry fixed and the mesh refined, so a fixed cut-off keeps about the same
band, about 100 modes, at every size):
- plate: a square steel plate in plane stress (1 m x 1 m, 10 mm) clamped on one edge,
  bilinear quadrilaterals with consistent mass (2 DOFs per node, 18 entries per row);
- membrane: a scalar clamped square membrane (1 m x 1 m, tension 1e4 N/m, 10 kg/m^2), the
  5-point Laplacian with lumped (diagonal) mass: 5 entries per row, a different fill-in.
Assembled with vectorised numpy/scipy.sparse. Each solver runs in its own subprocess on
matrices saved once to disk: its wall time, and its peak resident memory above the
baseline after loading (ru_maxrss; C++ allocations included). All use one thread
(OMP/OPENBLAS/MKL_NUM_THREADS=1). Ratio = modalcpp / eigsh (below 1: modalcpp is faster or
smaller); on a shared machine the CPU-time ratio (user + system time of each process, one
thread each) is the steadier one. The frequencies found by all must agree. modalcpp's time is split into the
factorisation at the shift, the Lanczos iterations (its solves) and the Sturm count, from
its solver log. The 10^6-DOF cases take several minutes each (their time is printed).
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

F_CUT_HZ = {"plate": 14_500.0,  # about 100 in-plane modes of the plate below it
            "membrane": 200.0}  # about 100 modes of the membrane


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


def membrane(n_dof_target: float, tension=1e4, rho=10.0, L=1.0):
    """Clamped square membrane, 5-point Laplacian on m x m interior nodes (m^2 ~ n_dof_target),
    lumped mass: K = tension (D2 x I + I x D2), M = rho h^2 I."""
    import scipy.sparse as sp

    m = max(2, int(round(np.sqrt(n_dof_target))))
    h = L / (m + 1)
    e = np.ones(m)
    D2 = sp.diags([-e[:-1], 2 * e, -e[:-1]], [-1, 0, 1], format="csc")
    eye = sp.identity(m, format="csc")
    K = (tension * (sp.kron(eye, D2) + sp.kron(D2, eye))).tocsc()
    M = sp.diags(np.full(m * m, rho * h * h), format="csc")
    return M, K


MODELS = {"plate": plate, "membrane": membrane}


CHILD = r"""
import json, resource, sys, time
import numpy as np, scipy.sparse as sp
import re
which, mfile, kfile, w_cut, n_band, out = sys.argv[1:7]
M = sp.load_npz(mfile).tocsc(); K = sp.load_npz(kfile).tocsc()
w_cut = float(w_cut); n_band = int(n_band)
base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
def cpu():
    u = resource.getrusage(resource.RUSAGE_SELF)
    return u.ru_utime + u.ru_stime
if which.startswith("modalcpp"):
    from modalcpp.sparse_modes import solve_sparse_modes
    t0, c0 = time.perf_counter(), cpu()
    modes = solve_sparse_modes(M, K, max_omega=w_cut, factorization=which.split(":")[1])
    dt, dc = time.perf_counter() - t0, cpu() - c0
    lam = modes.omega ** 2
    r = modes.report
    log = r.log
    # The profile, from the log: the factorisation at the first shift, the Lanczos solves,
    # the Sturm count at the cut-off.
    # (thread CPU times: the steadier measure on a shared machine)
    num = r"([0-9.e+-]+)"
    shift = re.search(r"^shift [^:]*: [^,]*, " + num + r" s \(cpu " + num, log, re.M)
    lanczos = re.findall(r"([0-9]+) solves \(cpu " + num + r" s\), " + num + r" s \(cpu " + num, log)
    sturm = re.search(r"^Sturm count: [^\n]*LDL\^T, " + num + r" s \(cpu " + num, log, re.M)
    extra = {"attempts": r.attempts, "factorizations": r.factorizations,
             "factorization": r.factorization, "sturm_count": r.sturm_count,
             "max_residual": r.max_residual, "max_orthogonality_error": r.max_orthogonality_error,
             "t_shift": float(shift.group(2)) if shift else float("nan"),
             "solves": sum(int(a[0]) for a in lanczos),
             "t_solves": sum(float(a[1]) for a in lanczos),
             "t_lanczos": sum(float(a[3]) for a in lanczos),
             "t_sturm": float(sturm.group(2)) if sturm else float("nan")}
elif which == "eigsh":
    import scipy.sparse.linalg as spla
    t0, c0 = time.perf_counter(), cpu()
    vals, vecs = spla.eigsh(K, k=n_band, M=M, sigma=-1e-3 * w_cut ** 2, which="LM")
    dt, dc = time.perf_counter() - t0, cpu() - c0
    lam = np.sort(vals)
    extra = {}
else:  # "eigsh+cholmod": ARPACK with scikit-sparse's CHOLMOD factor of K - sigma M as OPinv
    import scipy.sparse.linalg as spla
    from sksparse.cholmod import cholesky
    t0, c0 = time.perf_counter(), cpu()
    sigma = -1e-3 * w_cut ** 2
    factor = cholesky((K - sigma * M).tocsc())
    opinv = spla.LinearOperator(K.shape, matvec=factor, dtype=np.float64)
    vals, vecs = spla.eigsh(K, k=n_band, M=M, sigma=sigma, which="LM", OPinv=opinv)
    dt, dc = time.perf_counter() - t0, cpu() - c0
    lam = np.sort(vals)
    extra = {}
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
np.save(out, lam)
print(json.dumps({"time_s": dt, "cpu_s": dc, "peak_kb": peak, "base_kb": base, **extra}))
"""


def run_child(which, mfile, kfile, w_cut, n_band, out, pythonpath=None):
    env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1")
    if pythonpath:
        env["PYTHONPATH"] = pythonpath + os.pathsep + env.get("PYTHONPATH", "")
    proc = subprocess.run([sys.executable, "-c", CHILD, which, mfile, kfile, repr(w_cut),
                           str(n_band), out], capture_output=True, text=True, env=env)
    if proc.returncode != 0:
        raise RuntimeError(f"{which} failed:\n{proc.stderr}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def have_sksparse() -> bool:
    try:
        import sksparse.cholmod  # noqa: F401
    except ImportError:
        return False
    return True


def main(argv=None) -> int:
    import time

    import scipy
    import scipy.sparse as sp
    from _timing import machine

    import modalcpp as mc

    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sizes", type=float, nargs="+", default=[1e4, 1e5, 1e6],
                    help="target numbers of DOFs (default: 1e4 1e5 1e6)")
    ap.add_argument("--skip-1e6", action="store_true",
                    help="leave out sizes above 2e5 DOFs (the 1e6 cases take minutes each)")
    ap.add_argument("--models", nargs="+", choices=sorted(MODELS), default=["plate", "membrane"])
    ap.add_argument("--factorizations", nargs="+", choices=["auto", "cholmod", "simplicial"],
                    default=["auto", "simplicial"],
                    help="modalcpp runs (factorization=...); default: auto and simplicial")
    ap.add_argument("--baselines", nargs="+", choices=["eigsh", "eigsh+cholmod"],
                    default=["eigsh", "eigsh+cholmod"],
                    help="scipy runs: eigsh on SuperLU, and eigsh with scikit-sparse's CHOLMOD "
                         "factor as OPinv (left out, with a note, when scikit-sparse is "
                         "missing); the first one listed is the ratios' denominator")
    ap.add_argument("--before", metavar="DIR",
                    help="also run the modalcpp package found in DIR (e.g. a copy of another "
                         "build's installed package) with factorization auto, as 'before'")
    ap.add_argument("--repeat", type=int, default=1,
                    help="rounds of all runs, interleaved; the table gives the least CPU time "
                         "of each run and the range of the per-round CPU ratios")
    ap.add_argument("--quick", action="store_true", help="2e3-DOF smoke runs")
    args = ap.parse_args(argv)
    sizes = [2e3] if args.quick else [s for s in args.sizes if not (args.skip_1e6 and s > 2e5)]
    baselines = list(args.baselines)
    if "eigsh+cholmod" in baselines and not have_sksparse():
        print("scikit-sparse is missing (pip install '.[bench]'): no eigsh+cholmod baseline")
        baselines.remove("eigsh+cholmod")
    if not baselines:
        ap.error("no baseline to run")
    info = mc.build_info()
    print(f"machine: {machine()}; load average {os.getloadavg()[0]:.1f} at the start")
    print(f"numpy {np.__version__}, scipy {scipy.__version__}, modalcpp {mc.__version__} "
          f"(CHOLMOD {info['cholmod_version'] or 'absent'}, default sparse factorisation: "
          f"{info['sparse_factorization']}; Sturm counts: {info.get('sturm_factorization', 'eigen simplicial LDL^T')}); "
          f"one thread each; {args.repeat} round(s)")
    ref = baselines[0]
    print(f"{'model':>8} {'DOFs':>9} {'modes':>6} {'run':>18} {'time (s)':>9} {'t ratio':>8} "
          f"{'cpu (s)':>8} {'cpu ratio':>9} {'range':>11} "
          + "".join(f"{'/' + b:>15}" for b in baselines[1:]) +
          f"{'MB':>6} {'mem ratio':>10} {'max rel df':>11} {'shift s':>8} {'solves':>7} "
          f"{'solves s':>9} {'Lanczos s':>10} {'Sturm s':>8}")
    print(f"(ratios against {ref}; '/x' columns: CPU ratio against baseline x; modalcpp's "
          "profile columns are CPU seconds: the factorisation at the shift, the number of "
          "shift-invert solves and their time, the whole Lanczos run including them, the Sturm "
          "count at the cut-off)")
    runs = [f"modalcpp:{f}" for f in args.factorizations]
    if args.before:
        runs.append("before:auto")
    with tempfile.TemporaryDirectory() as tmp:
        for model in args.models:
            w_cut = 2 * np.pi * F_CUT_HZ[model]
            for size in sizes:
                started = time.perf_counter()
                M, K = MODELS[model](size)
                n = M.shape[0]
                mfile, kfile = os.path.join(tmp, "M.npz"), os.path.join(tmp, "K.npz")
                sp.save_npz(mfile, M)
                sp.save_npz(kfile, K)
                del M, K
                rounds = []  # one dict per round: run -> result
                n_band = 0
                for _ in range(args.repeat):
                    results = {}
                    for run in runs + baselines:
                        out = os.path.join(tmp, f"{len(results)}.npy")
                        path = args.before if run.startswith("before") else None
                        child = "modalcpp:" + run.split(":")[1] if ":" in run else run
                        # eigsh needs k: the band size (from modalcpp's Sturm count).
                        results[run] = run_child(child, mfile, kfile, w_cut, n_band, out, path)
                        results[run]["lam"] = np.load(out)
                        if not n_band and "sturm_count" in results[run]:
                            n_band = results[run]["sturm_count"]
                    rounds.append(results)
                best = {run: min((r[run] for r in rounds), key=lambda x: x["cpu_s"])
                        for run in runs + baselines}
                theirs = best[ref]
                lb = theirs["lam"]
                mem_b = (theirs["peak_kb"] - theirs["base_kb"]) / 1024
                for run in baselines + runs:
                    r = best[run]
                    la = r["lam"]
                    df = (np.max(np.abs(np.sqrt(la) - np.sqrt(lb)) / np.sqrt(lb))
                          if la.size == lb.size else np.inf)
                    mem_a = (r["peak_kb"] - r["base_kb"]) / 1024
                    mem_ratio = mem_a / mem_b if mem_b > 0 else float("nan")
                    per_round = [x[run]["cpu_s"] / x[ref]["cpu_s"] for x in rounds]
                    span = f"{min(per_round):.2f}-{max(per_round):.2f}"
                    others = "".join(f"{r['cpu_s'] / best[b]['cpu_s']:>15.2f}" for b in baselines[1:])
                    name = run.split(":")[0] if run.startswith("before") else run.split(":")[-1]
                    head = (f"{model:>8} {n:>9d}" if run == ref else f"{'':>8} {'':>9}")
                    line = (f"{head} {la.size:>6d} {name:>18} {r['time_s']:>9.2f} "
                            f"{r['time_s'] / theirs['time_s']:>8.2f} {r['cpu_s']:>8.2f} "
                            f"{r['cpu_s'] / theirs['cpu_s']:>9.2f} {span:>11} {others}"
                            f"{mem_a:>6.0f} {mem_ratio:>10.2f} {df:>11.1e}")
                    if run in runs:
                        line += (f" {r['t_shift']:>8.2f} {r['solves']:>7d} {r['t_solves']:>9.2f} "
                                 f"{r['t_lanczos']:>10.2f} {r['t_sturm']:>8.2f}")
                    print(line, flush=True)
                    if run in runs:
                        print(f"{'':>27} {r['factorization']}; {r['attempts']} attempt(s), "
                              f"{r['factorizations']} factorisations, max residual "
                              f"{r['max_residual']:.1e}, max |P^T M P - I| "
                              f"{r['max_orthogonality_error']:.1e}", flush=True)
                print(f"{'':>27} ({model} at {n} DOFs: {time.perf_counter() - started:.0f} s "
                      f"in all; load average {os.getloadavg()[0]:.1f})", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
