"""Throughput of mc.sweep: serial against 2 threads and against Dask LocalClusters of 2
worker processes (1 thread each): one with Dask's default configuration, one made by
mc.local_cluster (mc.DASK_CONFIG). 16 default-size cases and 16 cases of ~0.13 s.

    python benchmarks/bench_sweep.py

Best of 3 interleaved rounds (serial, threads and each cluster take turns). Cases per second for each executor, the speed-up over serial, and
the Dask overhead per case in two measures:
- wall: (2 T_dask - T_serial) / n, the time two ideal workers would not need, relative
  to the mean case time (noisy on a shared machine: any other load counts);
- CPU: (CPU of the client and scheduler process + CPU of the workers - CPU of the serial
  run) / n, from the processes' own CPU clocks (psutil), which other load hardly moves.
Each table is checked equal to the serial one.
"""

from __future__ import annotations

import contextlib
import time

import pandas as pd
import psutil
from _timing import machine

import modalcpp as mc

GRID = {"speed_kmh": [80.0, 120.0, 160.0, 200.0], "angle_mrad": [5.0, 10.0, 20.0, 30.0]}
STUDIES = {
    "default size (dt 1e-6, 30 ms)": dict(t_end=None, dt=1e-6),
    "~0.13 s per case (dt 2.5e-8)": dict(t_end=None, dt=2.5e-8, output_dt=1e-6),
}


def _cpu(processes) -> float:
    total = 0.0
    for p in processes:
        t = p.cpu_times()
        total += t.user + t.system
    return total


def timed(executor, options, processes, repeat: int = 3) -> tuple[float, float, pd.DataFrame]:
    """Best wall time (s) of ``repeat`` sweeps, the CPU time (s) of ``processes`` in that
    best run, and the table."""
    best, best_cpu = float("inf"), float("nan")
    for _ in range(repeat):
        c0, t0 = _cpu(processes), time.perf_counter()
        df = mc.sweep(mc.ImpactCase(), GRID, executor=executor, progress=False, **options)
        wall, cpu = time.perf_counter() - t0, _cpu(processes) - c0
        if wall < best:
            best, best_cpu = wall, cpu
    return best, best_cpu, df


@contextlib.contextmanager
def default_cluster():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        yield client


def main(rounds: int = 3) -> int:
    import os

    print(machine())
    n = len(GRID["speed_kmh"]) * len(GRID["angle_mrad"])
    me = psutil.Process()
    print(f"| study ({n} cases) | serial (cases/s) | 2 threads (x serial) | Dask, 2 workers "
          "(x serial) | Dask overhead / case: wall | CPU |")
    print("|---|---|---|---|---|---|")
    with contextlib.ExitStack() as stack:
        # Both clusters stay up; the executors take turns in every round (serial, threads,
        # each cluster), so that a slow spell of the shared machine hits all of them alike,
        # and each keeps its best round.
        clients = {"Dask defaults": stack.enter_context(default_cluster()),
                   "mc.local_cluster": stack.enter_context(mc.local_cluster(2))}
        workers = {k: [psutil.Process(p) for p in c.run(os.getpid).values()]
                   for k, c in clients.items()}
        for name, options in STUDIES.items():
            for executor in (None, 2, *clients.values()):
                timed(executor, options, [me], 1)  # warm-up (workers import modalcpp)
            best = {}
            for _ in range(rounds):
                runs = {"serial": (None, [me]), "threads": (2, [me])}
                runs.update({k: (c, [me, *workers[k]]) for k, c in clients.items()})
                for label, (executor, procs) in runs.items():
                    wall, cpu, df = timed(executor, options, procs, 1)
                    if label not in best or wall < best[label][0]:
                        best[label] = (wall, cpu, df)
            t_serial, cpu_serial, ref = best["serial"]
            for label in best:
                pd.testing.assert_frame_equal(best[label][2].drop(columns="wall_time"),
                                              ref.drop(columns="wall_time"), check_exact=True)
            case = t_serial / n
            first = True
            for label in clients:
                t_dask, cpu_dask, _ = best[label]
                wall = (2 * t_dask - t_serial) / n
                cpu = (cpu_dask - cpu_serial) / n
                head = (f"| {name} | {n / t_serial:.1f} | {t_serial / best['threads'][0]:.2f}"
                        if first else "| | | ")
                first = False
                print(f"{head} | {label}: {n / t_dask:.1f} cases/s ({t_serial / t_dask:.2f}) | "
                      f"{wall * 1e3:.1f} ms = {wall / case:.1%} | {cpu * 1e3:.1f} ms = "
                      f"{cpu / case:.1%} of a {case * 1e3:.0f} ms case |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
