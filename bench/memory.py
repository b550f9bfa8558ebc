"""Resident memory of one process that calls ``simulate`` many times (issue 11, item 5).

Prints the RSS (after ``gc.collect()``) every 20 runs and the growth per run
from run 20 on (the first runs fill caches and import lazily). Goal: <= 0.05 MB
per run, so that a worker does not need recycling for its memory.

    python bench/memory.py [--runs 200] [--scenario leyni] [--suspension eccentric]
"""
from __future__ import annotations

import argparse
import gc
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from suspension.study import design_check, plan  # noqa: E402
from suspension.study.worker import rss_mb  # noqa: E402

STUDY = """\
suspensions: [{suspension}]
scenario: {scenario}
"""


def growth(runs: int, scenario: str, suspension: str, folder: Path) -> tuple[list[tuple[int, float]], float]:
    """[(runs done, RSS MB)] and the least-squares MB per run from run 20 on."""
    from suspension.multibody.simulate import simulate

    path = folder / "mem.yaml"
    path.write_text(STUDY.format(scenario=scenario, suspension=suspension))
    row = plan.plan(*design_check.load(str(path)))[0]
    samples = []
    for i in range(1, runs + 1):
        simulate(row["spec"])
        if i % 20 == 0 or i == 1:
            gc.collect()
            samples.append((i, rss_mb()))
    tail = [(n, r) for n, r in samples if n >= 20]
    n_mean = sum(n for n, _ in tail) / len(tail)
    r_mean = sum(r for _, r in tail) / len(tail)
    slope = sum((n - n_mean) * (r - r_mean) for n, r in tail) / max(1e-9, sum((n - n_mean) ** 2 for n, _ in tail))
    return samples, slope


def main(argv=None) -> None:
    import tempfile

    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--scenario", default="leyni")
    parser.add_argument("--suspension", default="eccentric")
    args = parser.parse_args(argv)
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        samples, slope = growth(args.runs, args.scenario, args.suspension, Path(tmp))
    for n, r in samples:
        print(f"  after {n:4d} runs: {r:7.1f} MB")
    print(f"memory: {args.suspension} on {args.scenario}, {args.runs} runs in one process "
          f"({time.perf_counter() - t0:.0f} s): {slope:.3f} MB per run from run 20 (goal <= 0.05)")


if __name__ == "__main__":
    main(sys.argv[1:])
