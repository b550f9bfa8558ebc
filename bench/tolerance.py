"""Benchmark of a kinetostatic-only tolerance study: what one draw costs, and where.

1. a tolerance study of N draws (``outputs: {multibody: false}``, 6 inputs, process
   pool of 2 workers): wall time per draw, worker start included;
2. the parts of one draw, each the median of N calls on the study's drawn params:
   the driver's pre-pass (``curve_records.judged_curve``), the driver's wheel columns
   (``wheel_columns.of_spec``) and the worker's ``kinetostatic_run.simulate``;
3. one multibody run of the nominal design on the Leyni bench, for comparison.

    python bench/tolerance.py [--draws N]      (default 64)
"""
from __future__ import annotations

import argparse
import io
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from suspension.study.store import curve_records
from suspension.study.design import check as design_check
from suspension.study.run import kinetostatic_run
from suspension.study.run import plan
from suspension.study.run import runner
from suspension.study.store import wheel_columns  # noqa: E402
from suspension.study.run.worker import DEFAULT_SIMULATE, load_callable  # noqa: E402

STUDY = """\
suspensions: [eccentric]
scenario: leyni
outputs: {{multibody: false}}
uncertainty:
  samples: {draws}
  seed: 1
  inputs:
    eccentric.geometry.CH_mm: {{uniform: 0.05}}
    eccentric.geometry.DH_mm: {{uniform: 0.05}}
    eccentric.geometry.DE_mm: {{uniform: 0.05}}
    eccentric.geometry.EF_mm: {{uniform: 0.05}}
    eccentric.geometry.FG_mm: {{uniform: 0.05}}
    eccentric.spring.rate_N_per_mm: {{uniform_pct: 2}}
"""


def _median_ms(fn, items) -> float:
    times = []
    for item in items:
        t0 = time.perf_counter()
        fn(item)
        times.append(time.perf_counter() - t0)
    return 1000 * statistics.median(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--draws", type=int, default=64)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "tolerance.yaml"
        path.write_text(STUDY.format(draws=args.draws))
        t0 = time.perf_counter()
        summary = runner.run(str(path), workers=2, results_dir=Path(tmp) / "results", stream=io.StringIO())
        wall = time.perf_counter() - t0
        study, points = design_check.load(str(path))
        rows = [r for r in plan.plan(study, points) if r["spec"] is not None]
    print(f"  study of {summary['runs_executed']} draws, 2 workers: {wall:.1f} s, "
          f"{1000 * wall / summary['runs_executed']:.0f} ms a draw")
    parts = (("driver pre-pass (judged curve)", lambda r: curve_records.judged_curve(r["params"])),
             ("driver wheel columns", lambda r: wheel_columns.of_spec(r["spec"])),
             ("worker kinetostatic run", lambda r: kinetostatic_run.simulate(r["spec"])))
    for what, fn in parts:
        print(f"  {what + ':':32s}{_median_ms(fn, rows):.1f} ms")
    simulate = load_callable(DEFAULT_SIMULATE)
    t0 = time.perf_counter()
    simulate(rows[0]["spec"])
    print(f"  one multibody run (Leyni):      {1000 * (time.perf_counter() - t0):.0f} ms")


if __name__ == "__main__":
    main()
