"""Resident memory of one process that calls ``simulate`` many times (issue 11, item 5).

Prints the RSS (after ``gc.collect()``) every 20 runs and the growth per run
from run 20 on (the first runs fill caches and import lazily). Goal: <= 0.05 MB
per run, so that a worker does not need recycling for its memory.

    python bench/memory.py [--runs 200] [--scenario leyni] [--suspension eccentric]
    python bench/memory.py --pool [--runs 1000] [--recycling off|on|both]   (2 pool workers)

``--pool`` runs a real study's runs on a 2-worker process pool, first with
recycling off (goal: each worker grows <= 0.05 MB per run), then on (goal: no
worker's RSS exceeds its RSS after 20 runs by more than 100 MB).
"""
from __future__ import annotations

import argparse
import gc
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from suspension.study.design import check as design_check
from suspension.study.run import plan  # noqa: E402
from suspension.study.run.worker import rss_mb  # noqa: E402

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


def _slope(points: list[tuple[int, float]]) -> float:
    if len(points) < 2:
        return float("nan")
    n_mean = sum(n for n, _ in points) / len(points)
    r_mean = sum(r for _, r in points) / len(points)
    return sum((n - n_mean) * (r - r_mean) for n, r in points) / max(1e-9, sum((n - n_mean) ** 2 for n, _ in points))


def pool_memory(runs: int, recycle: bool, folder: Path) -> list[str]:
    """Per-worker RSS figures of ``runs`` real runs on a 2-worker pool."""
    from suspension.study.store import code_version
    from suspension.study.run.pool import RECYCLE_RSS_MB, RECYCLE_RUNS, ProcessPool

    path = folder / "pool.yaml"
    path.write_text(STUDY.format(scenario="leyni", suspension="eccentric"))
    row = plan.plan(*design_check.load(str(path)))[0]
    expect = code_version.versions()
    tasks = [{"run_id": f"r{i}", "spec": row["spec"], "expect": expect, "simulate": None, "timeseries": False,
              "timeout_s": None} for i in range(runs)]
    pool = ProcessPool(2, recycle_runs=RECYCLE_RUNS if recycle else 0, recycle_rss_mb=RECYCLE_RSS_MB if recycle else 0)
    t0 = time.perf_counter()
    statuses = [r["status"] for r in pool.run(tasks)]
    wall = time.perf_counter() - t0
    by_pid: dict[int, list[tuple[int, float]]] = {}
    for pid, n, rss in pool.memory:
        by_pid.setdefault(pid, []).append((n, rss))
    lines = [f"pool, recycling {'on' if recycle else 'off'}: {runs} runs in {wall:.0f} s, "
             f"{statuses.count('ok')} ok, {len(by_pid)} worker processes"]
    for pid, points in by_pid.items():
        at20 = dict(points).get(20)
        worst = max(r for _, r in points)
        above = f", max {worst - at20:+.1f} MB over its RSS after 20 runs" if at20 is not None else ""
        lines.append(f"  worker {pid}: {len(points)} runs, {points[0][1]:.0f} -> {points[-1][1]:.0f} MB, "
                     f"{_slope([p for p in points if p[0] >= 20]):.3f} MB per run from run 20{above}")
    return lines


def main(argv=None) -> None:
    import tempfile

    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--scenario", default="leyni")
    parser.add_argument("--suspension", default="eccentric")
    parser.add_argument("--pool", action="store_true", help="2 pool workers, recycling off then on")
    parser.add_argument("--recycling", choices=("off", "on", "both"), default="both", help="with --pool")
    args = parser.parse_args(argv)
    if args.pool:
        import tempfile

        with tempfile.TemporaryDirectory() as tmp:
            for recycle in {"off": (False,), "on": (True,), "both": (False, True)}[args.recycling]:
                print("\n".join(pool_memory(args.runs, recycle, Path(tmp))), flush=True)
        return
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        samples, slope = growth(args.runs, args.scenario, args.suspension, Path(tmp))
    for n, r in samples:
        print(f"  after {n:4d} runs: {r:7.1f} MB")
    print(f"memory: {args.suspension} on {args.scenario}, {args.runs} runs in one process "
          f"({time.perf_counter() - t0:.0f} s): {slope:.3f} MB per run from run 20 (goal <= 0.05)")


if __name__ == "__main__":
    main(sys.argv[1:])
