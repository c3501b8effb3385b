"""Throughput of mc.sweep: serial against 2 threads and against Dask LocalClusters of 2
worker processes (1 thread each): one with Dask's default configuration, one made by
mc.local_cluster (mc.DASK_CONFIG). 16 default-size cases and 16 cases of ~0.13 s.

    python benchmarks/bench_sweep.py

Best of 3 runs each. Cases per second for each executor, the speed-up over serial, and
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


def main() -> int:
    import os

    print(machine())
    n = len(GRID["speed_kmh"]) * len(GRID["angle_mrad"])
    me = psutil.Process()
    clusters = {"Dask defaults": default_cluster, "mc.local_cluster": mc.local_cluster}
    print(f"| study ({n} cases) | serial (cases/s) | 2 threads (x serial) | Dask, 2 workers "
          "(x serial) | Dask overhead / case: wall | CPU |")
    print("|---|---|---|---|---|---|")
    for name, options in STUDIES.items():
        timed(None, options, [me], 1)  # warm-up
        t_serial, cpu_serial, ref = timed(None, options, [me])
        t_threads, _, df_threads = timed(2, options, [me])
        pd.testing.assert_frame_equal(df_threads.drop(columns="wall_time"),
                                      ref.drop(columns="wall_time"), check_exact=True)
        case = t_serial / n
        first = True
        for label, make in clusters.items():
            with make() as client:
                workers = [psutil.Process(p) for p in client.run(os.getpid).values()]
                timed(client, options, [me], 1)  # warm-up: workers import modalcpp
                t_dask, cpu_dask, df_dask = timed(client, options, [me, *workers])
            pd.testing.assert_frame_equal(df_dask.drop(columns="wall_time"),
                                          ref.drop(columns="wall_time"), check_exact=True)
            wall = (2 * t_dask - t_serial) / n
            cpu = (cpu_dask - cpu_serial) / n
            head = (f"| {name} | {n / t_serial:.1f} | {t_serial / t_threads:.2f}" if first
                    else "| | | ")
            first = False
            print(f"{head} | {label}: {n / t_dask:.1f} cases/s ({t_serial / t_dask:.2f}) | "
                  f"{wall * 1e3:.1f} ms = {wall / case:.1%} | {cpu * 1e3:.1f} ms = "
                  f"{cpu / case:.1%} of a {case * 1e3:.0f} ms case |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
