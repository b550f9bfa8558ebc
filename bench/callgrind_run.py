"""One warm `leyni` run for instruction counts, which the machine's load does not move.

The measured run is called through functools.reduce, so callgrind can count it
alone (imports, the first run's caches and the warm-up are left out):

    valgrind --tool=callgrind --toggle-collect=functools_reduce \\
        .venv/bin/python bench/callgrind_run.py eccentric      # prints "I refs" at the end
"""
from __future__ import annotations

import functools
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))


def main(argv=None) -> int:
    from suspension.config.runspec import resolve
    from suspension.config.scenarios import load_scenario
    from suspension.config.templates import load_suspension
    from suspension.multibody.simulate import simulate

    name = (argv if argv is not None else sys.argv[1:] or ["eccentric"])[0]
    spec = resolve(load_suspension(name), load_scenario("leyni"))
    simulate(spec)  # warm-up: imports, road tables, the geometry's kinetostatics
    functools.reduce(lambda _, __: simulate(spec), [0, 1])  # the one counted run
    return 0


if __name__ == "__main__":
    sys.exit(main())
