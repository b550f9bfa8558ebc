"""A run's work in the two sweeps of ``bench/geometry.py``, for instruction counts the machine's load does not move.

Seven tasks of each sweep (every 24th row of the 192: the geometry sweep's
distinct geometries, the speed sweep's speeds of one geometry), each as a
worker runs it: the pre-pass (``study.worker_prepass``), then ``simulate``,
after a warm-up on the sweep's first row (on a worker, a speed sweep's geometry
is then known). Counted alone through functools.reduce; the ratio of the two
counts is the geometry sweep's cost over the speed sweep's, worker side:

    valgrind --tool=callgrind --toggle-collect=functools_reduce \\
        .venv/bin/python bench/callgrind_sweeps.py speed|geometry [--tree DIR]   # "I refs" / 7: one task
"""
from __future__ import annotations

import argparse
import functools
import sys
import tempfile
from pathlib import Path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("sweep", choices=("speed", "geometry"))
    ap.add_argument("--tree", type=Path, default=Path(__file__).resolve().parents[1])
    args = ap.parse_args(argv)
    tree = str(args.tree.resolve())
    sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in repr(f).lower()]  # not the installed tree
    sys.path.insert(0, tree)
    import suspension

    assert suspension.__file__.startswith(tree), suspension.__file__
    sys.path.insert(0, str(Path(__file__).resolve().parent))
    import geometry
    from suspension.multibody.simulate import simulate
    from suspension.study.design import check as design_check
    from suspension.study.run import plan
    from suspension.study.run import worker_prepass

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"{args.sweep}.yaml"
        path.write_text(geometry.SPEEDS if args.sweep == "speed" else geometry.GEOMETRIES)
        study, points = design_check.load(str(path))
        specs = [r["spec"] for r in plan.plan(study, points)[::24]]

    def task(_, spec) -> None:
        worker_prepass.run(spec)
        simulate(spec)

    task(None, specs[0])  # warm-up: imports, the road, the first geometry
    functools.reduce(task, specs[1:], None)  # the counted tasks
    print(f"{len(specs) - 1} tasks counted")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
