"""Benchmark: the default `suspension fit` from a +-5 % start (issue 3 goal: < 30 s on one core).

The start moves every Table 1 design variable by 5 %, alternating signs: the
rod-length change alone opens the loop, so the time includes the restoration
phase. Median of a few runs; the fit is deterministic, so they differ only by
machine noise.
"""
from __future__ import annotations

import statistics
import time

from suspension.config.templates import load_suspension
from suspension.kinetostatics.fit import DEFAULT_VARY, fit

REPEATS = 5
SIGNS = (1, -1, 1, -1, 1, -1, 1, -1)


def _start() -> dict:
    p = dict(load_suspension("eccentric").params)
    for key, sign in zip(DEFAULT_VARY, SIGNS):
        p[key] *= 1.0 + 0.05 * sign
    return p


def main() -> None:
    ref, start = load_suspension("reference").params, _start()
    times, res = [], None
    for _ in range(REPEATS):
        t0 = time.perf_counter()
        res = fit(ref, start)
        times.append(time.perf_counter() - t0)
    print(f"  fit from a +-5 % start (default objective {res.objective}): median {statistics.median(times):.2f} s "
          f"over {REPEATS} runs (goal < 30 s); max WL error {100 * res.max_rel:.2f} %, {res.iterations} iterations, "
          f"{res.evaluations} solves, restored {res.restored}")


if __name__ == "__main__":
    main()
