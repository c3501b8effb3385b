"""Throughput of mc.sweep: serial against 2 threads and against Dask LocalClusters of 2
worker processes (1 thread each): one with Dask's default configuration, one made by
mc.local_cluster (mc.DASK_CONFIG). Three studies of 16 cases: default size (dt 1e-6,
~8 ms), ~0.13 s of unequal lengths (the ImpactCase's own duration: 2.5x between the
slowest and the fastest pass) and ~0.1 s all of the same length (t_end fixed), which
separates the uneven end of a study from Dask's own cost.

    python benchmarks/bench_sweep.py [ROUNDS]      # default 5

Interleaved rounds (serial, threads and each cluster take turns, so that a slow spell of
the shared machine hits all of them alike); each executor keeps its best round. Printed:
cases per second, the speed-up over serial, and the Dask overhead per case
- wall: (2 T_dask - T_serial) / n, the time two ideal workers would not need, relative to
  the mean serial case time (it counts the 2 cores' own scaling and the end of the study);
- against threads: 2 (T_dask - T_threads) / n, what Dask adds to a pool of 2 threads that
  gets the same cases in the same order (longest first);
- CPU: (CPU of the client, scheduler and nanny process + CPU of the workers - CPU of the
  serial run) / n, from the processes' own clocks (psutil, 10 ms ticks).
Then, for mc.local_cluster, where the wall overhead goes, from Dask's task stream of one
more run (per case, summed over both workers; the parts add up to the total, 2 T_dask -
the serial case times): cases running slower two at a time (compute in the workers
against the serial case times), the start (call to the first task on each worker), gaps
between tasks on a worker, the uneven end (a worker idle after its last task while the
other still computes) and the last result's way back into the table.
Each table is checked equal to the serial one.
"""

from __future__ import annotations

import contextlib
import os
import sys
import time

import pandas as pd
import psutil
from _timing import machine

import modalcpp as mc

GRID = {"speed_kmh": [80.0, 120.0, 160.0, 200.0], "angle_mrad": [5.0, 10.0, 20.0, 30.0]}
N = len(GRID["speed_kmh"]) * len(GRID["angle_mrad"])
STUDIES = {
    "default size (dt 1e-6)": (mc.ImpactCase(), dict(t_end=None, dt=1e-6)),
    "~0.13 s, unequal lengths (dt 2.5e-8)": (mc.ImpactCase(),
                                             dict(t_end=None, dt=2.5e-8, output_dt=1e-6)),
    "~0.1 s, equal lengths (t_end 22.5 ms, dt 2.5e-8)": (
        mc.ImpactCase(half_length_mm=200.0, position_mm=250.0),
        dict(t_end=0.0225, dt=2.5e-8, output_dt=1e-6)),
}


def _cpu(processes) -> float:
    total = 0.0
    for p in processes:
        t = p.cpu_times()
        total += t.user + t.system
    return total


def timed(base, executor, options, processes) -> tuple[float, float, pd.DataFrame]:
    """Wall time (s) of one sweep, the CPU time (s) of ``processes`` in it, the table."""
    c0, t0 = _cpu(processes), time.perf_counter()
    df = mc.sweep(base, GRID, executor=executor, progress=False, **options)
    return time.perf_counter() - t0, _cpu(processes) - c0, df


def breakdown(client, base, options, serial_case_times) -> dict[str, float]:
    """Where 2 T_dask - sum(serial case times) goes (s, summed over the 2 workers)."""
    from distributed import get_task_stream

    with get_task_stream(client) as stream:
        start = time.time()
        df = mc.sweep(base, GRID, executor=client, progress=False, **options)
        end = time.time()
    runs: dict[str, list[tuple[float, float]]] = {}
    for task in stream.data:
        for s in task["startstops"]:
            if s["action"] == "compute":
                runs.setdefault(task["worker"], []).append((s["start"], s["stop"]))
    last = max(r[-1][1] for r in runs.values()) if runs else end
    parts = {"slower two at a time": sum(b - a for r in runs.values() for a, b in r)
             - serial_case_times, "start": 0.0, "gaps": 0.0, "uneven end": 0.0}
    for r in runs.values():
        r.sort()
        parts["start"] += r[0][0] - start
        parts["gaps"] += sum(r[k + 1][0] - r[k][1] for k in range(len(r) - 1))
        parts["uneven end"] += last - r[-1][1]
    parts["uneven end"] += (2 - len(runs)) * (last - start)  # a worker that got no task
    parts["last result to the table"] = 2 * (end - last)
    parts["total"] = 2 * (end - start) - serial_case_times
    assert len(df) == N
    return parts


@contextlib.contextmanager
def default_cluster():
    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        yield client


def main(rounds: int = 5) -> int:
    print(machine())
    me = psutil.Process()
    print(f"best of {rounds} interleaved rounds, {N} cases per study")
    print("| study | serial (cases/s) | 2 threads (x serial) | Dask, 2 workers (x serial) | "
          "Dask overhead / case: wall | against threads | CPU |")
    print("|---|---|---|---|---|---|---|")
    notes = []
    with contextlib.ExitStack() as stack:
        clients = {"Dask defaults": stack.enter_context(default_cluster()),
                   "mc.local_cluster": stack.enter_context(mc.local_cluster(2))}
        # the nannies run in this process, the workers in their own
        workers = {k: [psutil.Process(p) for p in c.run(os.getpid).values()]
                   for k, c in clients.items()}
        for name, (base, options) in STUDIES.items():
            warm = {}
            for label, executor in {"serial": None, "threads": 2, **clients}.items():
                warm[label] = timed(base, executor, options, [me])[0]  # workers import
            best = {}
            for _ in range(rounds):
                runs = {"serial": (None, [me]), "threads": (2, [me])}
                runs.update({k: (c, [me, *workers[k]]) for k, c in clients.items()})
                for label, (executor, procs) in runs.items():
                    wall, cpu, df = timed(base, executor, options, procs)
                    if label not in best or wall < best[label][0]:
                        best[label] = (wall, cpu, df)
            t_serial, cpu_serial, ref = best["serial"]
            for label in best:
                pd.testing.assert_frame_equal(best[label][2].drop(columns="wall_time"),
                                              ref.drop(columns="wall_time"), check_exact=True)
            case = t_serial / N
            t_threads = best["threads"][0]
            first = True
            for label in clients:
                t_dask, cpu_dask, _ = best[label]
                wall = (2 * t_dask - t_serial) / N
                vs_threads = 2 * (t_dask - t_threads) / N
                cpu = (cpu_dask - cpu_serial) / N
                head = (f"| {name} | {N / t_serial:.1f} | {t_serial / t_threads:.2f}"
                        if first else "| | | ")
                first = False
                print(f"{head} | {label}: {N / t_dask:.1f} cases/s ({t_serial / t_dask:.2f}) | "
                      f"{wall * 1e3:.1f} ms = {wall / case:.1%} | {vs_threads * 1e3:.1f} ms = "
                      f"{vs_threads / case:.1%} | {cpu * 1e3:.1f} ms = {cpu / case:.1%} of a "
                      f"{case * 1e3:.0f} ms case |")
            if not notes:  # the first study: fresh workers import modalcpp in its warm-up
                notes.append("first sweep, fresh workers (import modalcpp, first case): " +
                             ", ".join(f"{k} {warm[k] - best[k][0]:+.3f} s against its best"
                                       for k in warm))
            parts = breakdown(clients["mc.local_cluster"], base, options,
                              ref.wall_time.sum())
            notes.append(f"{name}, mc.local_cluster, wall overhead / case: " + ", ".join(
                f"{k} {v / N * 1e3:.1f} ms ({v / N / case:.1%})" for k, v in parts.items()))
    print()
    for line in notes:
        print(line)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(*(int(a) for a in sys.argv[1:])))
