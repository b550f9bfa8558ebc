"""Median wall time of a callable (benchmarks only)."""
from __future__ import annotations

import statistics
import time


def median_s(fun, repeats: int = 21, warmup: int = 2) -> float:
    for _ in range(warmup):
        fun()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fun()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)
