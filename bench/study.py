"""Benchmark of the study runner (issue 5, item 9), ratios measured in one run.

1. serial study of N runs against N bare ``simulate`` calls on the same specs
   (goal: overhead <= 5 %);
2. process pool, 2 workers against 1 (goal >= 1.85x);
3. dask LocalCluster against the process pool, 2 workers each (goal >= 0.9x);
4. wall time of re-running a finished 1000-row study (goal < 2 s).

1-3 run the real multibody model on ``speed_sweep``-like studies. The pool
figures include forking the workers but not the one-time start of the fork
server that imports the model (~1 s per driver process, warmed first); the
Dask figure likewise excludes starting its LocalCluster (once per process). 4 measures
the planning, cache look-up and table rebuild only, so the study is finished
beforehand with a cheap stand-in for simulate (this module's ``_instant``,
which never leaves the benchmark).

    python bench/study.py [--runs N]      (default 64 runs in 1-3)
"""
from __future__ import annotations

import argparse
import io
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from suspension.study.design import check as design_check
from suspension.study.run import plan
from suspension.study.run import runner  # noqa: E402
from suspension.study.run.worker import DEFAULT_SIMULATE, load_callable  # noqa: E402

SWEEP = """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: {{start: 25, stop: 70, num: {num}}}
"""
THOUSAND = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    eccentric.geometry.FG_mm: {start: 8.0, stop: 9.6, num: 10}
    eccentric.geometry.omega_deg: {start: 82.0, stop: 88.0, num: 10}
    scenario.speed_kmh: {start: 30, stop: 60, num: 10}
"""


def _instant(run_spec: dict) -> dict:
    """Stand-in for simulate when only the store's bookkeeping is measured."""
    p = run_spec["params"]
    return {"metrics": {"sag_mm": p["spring.preload_mm"]}, "signals": {}, "static": {}}


def _timed(fun):
    t0 = time.perf_counter()
    out = fun()
    return time.perf_counter() - t0, out


def _study(folder: Path, text: str, name: str) -> str:
    path = folder / f"{name}.yaml"
    path.write_text(text)
    return str(path)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser()
    # Enough runs that starting the workers (spawn + Exudyn import, ~1 s) is amortised
    # as it is in real studies; the ratio is the executor's, not the start-up's.
    parser.add_argument("--runs", type=int, default=64)
    parser.add_argument("--dask-only", type=int, metavar="ROUNDS", default=0,
                        help="only item 3, ROUNDS times alternating (pool, dask), and the median ratio")
    args = parser.parse_args(argv or [])
    if args.dask_only:
        return _dask_rounds(args.runs, args.dask_only)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        path = _study(tmp, SWEEP.format(num=max(1, args.runs // 2)), "sweep")
        study, points = design_check.load(path)
        specs = [r["spec"] for r in plan.plan(study, points)]
        simulate = load_callable(DEFAULT_SIMULATE)
        simulate(specs[0])  # warm-up: imports, compiled user functions
        bare, _ = _timed(lambda: [simulate(s) for s in specs])

        def study_s(results: str, **kw) -> float:
            return _timed(lambda: runner.run(path, results_dir=tmp / results, force=True,
                                             stream=io.StringIO(), **kw))[0]

        serial = study_s("serial", executor="serial")
        print(f"  {len(specs)} runs: bare simulate {bare:.2f} s, serial study {serial:.2f} s, "
              f"overhead {100 * (serial / bare - 1):+.1f} %  (goal <= 5 %)")
        # The pool forks its workers from a server that imports the model once per
        # driver process (~1 s); warm it so that neither figure below carries it.
        warm = _study(tmp, SWEEP.format(num=1), "warm")
        runner.run(warm, results_dir=tmp / "warm", executor="process", workers=1, stream=io.StringIO())
        one = study_s("p1", executor="process", workers=1)
        two = study_s("p2", executor="process", workers=2)
        print(f"  process pool: 1 worker {one:.2f} s, 2 workers {two:.2f} s, speed-up {one / two:.2f}x  "
              f"(goal >= 1.85x)")
        # Likewise the LocalCluster, which lives for the process once started.
        runner.run(warm, results_dir=tmp / "warm-dask", executor="dask", workers=2, stream=io.StringIO())
        dask = study_s("dask", executor="dask", workers=2)
        print(f"  dask LocalCluster, 2 workers {dask:.2f} s vs process pool {two:.2f} s: {two / dask:.2f}x  "
              f"(goal >= 0.9x)")

        big = _study(tmp, THOUSAND, "thousand")
        target = f"{_instant.__module__}:_instant"
        runner.run(big, results_dir=tmp / "big", executor="serial", _simulate=target, stream=io.StringIO())
        again, summary = _timed(lambda: runner.run(big, results_dir=tmp / "big", executor="serial",
                                                   _simulate=target, stream=io.StringIO()))
        note = "" if summary["runs_executed"] == 0 else \
            f" [{summary['runs_executed']} runs re-executed: model code changed during the benchmark]"
        print(f"  re-run of a finished {summary['rows']}-row study: {again:.2f} s  (goal < 2 s){note}")


def _dask_rounds(runs: int, rounds: int) -> None:
    """Item 3 alone: the process pool and the LocalCluster alternately on one study, both warmed."""
    import os
    import statistics

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        path = _study(tmp, SWEEP.format(num=max(1, runs // 2)), "sweep")
        warm = _study(tmp, SWEEP.format(num=1), "warm")
        runner.run(warm, results_dir=tmp / "warm", executor="process", workers=1, stream=io.StringIO())
        runner.run(warm, results_dir=tmp / "warm-dask", executor="dask", workers=2, stream=io.StringIO())
        ratios = []
        for i in range(rounds):
            two = _timed(lambda: runner.run(path, results_dir=tmp / "p2", force=True, executor="process",
                                            workers=2, stream=io.StringIO()))[0]
            dask = _timed(lambda: runner.run(path, results_dir=tmp / "dask", force=True, executor="dask",
                                             workers=2, stream=io.StringIO()))[0]
            ratios.append(two / dask)
            print(f"  round {i + 1}: process pool {two:.1f} s, dask LocalCluster {dask:.1f} s: {two / dask:.2f}x "
                  f"(load {os.getloadavg()[0]:.1f})", flush=True)
        print(f"  dask vs process pool, 2 workers, {runs} runs, median of {rounds}: "
              f"{statistics.median(ratios):.2f}x  (goal >= 0.9x)")


if __name__ == "__main__":
    main(sys.argv[1:])
