"""Throughput of mc.sweep: serial against 2 threads and against a Dask LocalCluster of 2
worker processes (1 thread each), on 16 default-size cases and on 16 cases of ~0.2 s.

    python benchmarks/bench_sweep.py

Best of 3 runs each. Cases per second for each executor, the speed-up over serial, and
the Dask overhead per case: (2 T_dask - T_serial) / n, the time two ideal workers would
not need, relative to the mean case time. Each table is checked equal to the serial one.
"""

from __future__ import annotations

import time

import pandas as pd
from _timing import machine

import modalcpp as mc

GRID = {"speed_kmh": [80.0, 120.0, 160.0, 200.0], "angle_mrad": [5.0, 10.0, 20.0, 30.0]}
STUDIES = {
    "default size (dt 1e-6, 30 ms)": dict(t_end=None, dt=1e-6),
    "~0.2 s per case (dt 2.5e-8)": dict(t_end=None, dt=2.5e-8, output_dt=1e-6),
}


def timed(executor, options, repeat: int = 3) -> tuple[float, pd.DataFrame]:
    """Best wall time (s) of ``repeat`` sweeps, and the table."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        df = mc.sweep(mc.ImpactCase(), GRID, executor=executor, progress=False, **options)
        best = min(best, time.perf_counter() - t0)
    return best, df


def main() -> int:
    from distributed import Client, LocalCluster

    print(machine())
    n = len(GRID["speed_kmh"]) * len(GRID["angle_mrad"])
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        print(f"| study ({n} cases) | serial (cases/s) | 2 threads (cases/s, x serial) | "
              "Dask 2 workers (cases/s, x serial) | Dask overhead / case |")
        print("|---|---|---|---|---|")
        for name, options in STUDIES.items():
            timed(None, options, 1)  # warm-up
            t_serial, ref = timed(None, options)
            t_threads, df_threads = timed(2, options)
            timed(client, options, 1)  # warm-up: workers import modalcpp
            t_dask, df_dask = timed(client, options)
            for df in (df_threads, df_dask):
                pd.testing.assert_frame_equal(df.drop(columns="wall_time"),
                                              ref.drop(columns="wall_time"), check_exact=True)
            case = t_serial / n
            overhead = (2 * t_dask - t_serial) / n
            print(f"| {name} | {n / t_serial:.1f} | {n / t_threads:.1f} "
                  f"({t_serial / t_threads:.2f}) | {n / t_dask:.1f} ({t_serial / t_dask:.2f}) | "
                  f"{overhead * 1e3:.1f} ms = {overhead / case:.1%} of a {case * 1e3:.0f} ms case |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
