"""The kinetostatic work of new eccentric geometries, for instruction counts the machine's load does not move.

What a run of a new geometry asks before its model is built (feasibility over
the travel, sag, start positions, link table: ``multibody.kinetostatic_cache``),
for ``N`` new geometries (default 10), counted alone through functools.reduce
after a warm-up on another geometry; with ``--study``, as in a study's run: the
task's pre-pass first (``study.worker_prepass``: verdict, stored curve, wheel
columns), then the same. Run it in this tree or in another one
(``--tree DIR``, e.g. ``git archive PARENT | tar -x -C DIR``) to compare:

    valgrind --tool=callgrind --toggle-collect=functools_reduce \\
        .venv/bin/python bench/callgrind_kinetostatics.py [--tree DIR] [--study] [N]   # prints "I refs" at the end
"""
from __future__ import annotations

import argparse
import functools
import sys
from pathlib import Path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("n", nargs="?", type=int, default=10)
    ap.add_argument("--tree", type=Path, default=Path(__file__).resolve().parents[1])
    ap.add_argument("--study", action="store_true", help="the study task's pre-pass first")
    args = ap.parse_args(argv)
    tree = str(args.tree.resolve())
    sys.meta_path[:] = [f for f in sys.meta_path if "editable" not in repr(f).lower()]  # not the installed tree
    sys.path.insert(0, tree)
    import suspension

    assert suspension.__file__.startswith(tree), suspension.__file__
    from suspension.config.templates import load_suspension
    from suspension.multibody import kinetostatic_cache as kc

    from suspension.config.scenarios import load_scenario
    from suspension.config.runspec import resolve

    spec = resolve(load_suspension("eccentric"), load_scenario("leyni"))
    base = spec["params"]

    def chain(i: int) -> None:
        p = {**base, "geometry.FG_mm": 8.6 + 1e-4 * i}
        if args.study:
            from suspension.study.run import worker_prepass

            worker_prepass.run({**spec, "params": p})
        kc.feasibility(p)
        sag = kc.sag_mm(p)
        kc.positions_mm(p, sag)
        kc.positions_mm(p, 0.0)
        kc.link_properties(p)

    chain(-1)  # warm-up: imports, first calls
    functools.reduce(lambda _, i: chain(i), range(args.n + 1))  # the counted geometries: 1..n
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
