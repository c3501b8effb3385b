"""A Dask configuration for studies of long CPU-bound cases, and a local cluster that uses
it (``pip install 'modalcpp[dask]'``).

Dask's defaults are made for many short tasks and an interactive dashboard. Every worker
samples its own stack every 10 ms for the statistical profiler, and every server checks
its event loop every 20 ms and its memory and CPU several times a second. On a 2-core
machine measured with ``benchmarks/bench_sweep.py`` that background costs about 0.1 CPU
seconds per second with 2 workers, about 5 % of the machine, whether cases run or not.
:data:`DASK_CONFIG` turns the profiler off and slows the monitors down. It changes
nothing in how tasks are scheduled, retried or rescheduled after a lost worker, and the
numbers of a sweep do not depend on it.
"""

from __future__ import annotations

import contextlib
from typing import Iterator

#: Dask configuration keys for sweeps of cases of 10 ms or more (``dask.config.set``).
#: For an existing cluster, put them in the scheduler's and the workers' Dask
#: configuration (e.g. a YAML file in ``~/.config/dask/``); :func:`local_cluster` applies
#: them itself.
DASK_CONFIG = {
    # The statistical profiler behind the dashboard's profile page (a stack sample of
    # every worker thread each 10 ms): the largest part of an idle worker's CPU.
    "distributed.worker.profile.enabled": False,
    # Event-loop responsiveness check (default 20 ms) and the system monitor (500 ms).
    "distributed.admin.tick.interval": "1s",
    "distributed.admin.system-monitor.interval": "2s",
    # The worker's memory-limit check (default 100 ms): a case's memory is bounded by
    # ImpactModel.simulate's output bound, so a slower check is safe.
    "distributed.worker.memory.monitor-interval": "1s",
}


@contextlib.contextmanager
def local_cluster(n_workers: int = 2, **cluster_options) -> Iterator:
    """A ``distributed.LocalCluster`` of ``n_workers`` single-threaded worker processes
    on loopback, without dashboard, started under :data:`DASK_CONFIG`, and a ``Client``
    of it: ``with mc.local_cluster(2) as client: mc.sweep(..., executor=client)``.
    ``cluster_options`` are passed to ``LocalCluster`` (they override the defaults
    above). In a script, call it under ``if __name__ == "__main__":`` (the workers are
    spawned processes that import the script)."""
    if isinstance(n_workers, bool) or not isinstance(n_workers, int) or n_workers < 1:
        raise ValueError(f"n_workers: must be an int >= 1, got {n_workers!r}")
    try:
        import dask
        from distributed import Client, LocalCluster
    except ImportError:
        raise ImportError("local_cluster: needs dask.distributed: pip install "
                          "'modalcpp[dask]'") from None
    options = {"n_workers": n_workers, "threads_per_worker": 1, "processes": True,
               "host": "127.0.0.1", "dashboard_address": None, **cluster_options}
    with dask.config.set(DASK_CONFIG):
        cluster = LocalCluster(**options)
    try:
        with Client(cluster) as client:
            yield client
    finally:
        cluster.close()
