"""Timing helper for the benchmarks: best of several repeats, same process for both sides."""

from __future__ import annotations

import os
import platform
import time


def best_time(fn, repeat: int = 5, min_time: float = 0.05) -> float:
    """Best wall time (s) of one call of ``fn`` over ``repeat`` rounds of >= ``min_time``."""
    best = float("inf")
    for _ in range(repeat):
        n, start = 0, time.perf_counter()
        while True:
            fn()
            n += 1
            elapsed = time.perf_counter() - start
            if elapsed >= min_time:
                break
        best = min(best, elapsed / n)
    return best


def machine() -> str:
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return f"{cpu}, {os.cpu_count()} cores, Python {platform.python_version()}"
