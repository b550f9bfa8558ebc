"""`make bench`: every benchmark section that exists, medians, one run.

Speed is measured here, never in tests. Each section is a module in bench/
with a main(); a section whose module is missing is skipped with a note.
"""
from __future__ import annotations

import importlib
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))

SECTIONS = ["kinetostatics", "fit", "multibody", "tail_step", "study", "scale", "optimize", "tolerance",
            "geometry"]


def main() -> int:
    selected = sys.argv[1:] or SECTIONS
    del sys.argv[1:]  # the section names are ours; each section reads its own defaults
    for name in selected:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as err:
            if err.name != name:
                raise
            print(f"[{name}] not available yet")
            continue
        print(f"[{name}]")
        module.main()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
