"""suspension check: joint forces, link stresses, safety factors, masses and inertias (paper section 2.3)."""
from __future__ import annotations

import argparse
from pathlib import Path

from suspension.core.errors import UsageError

HELP = ("joint forces, link stresses and safety factors over the travel, with link masses and inertias "
        "(exit 1 when a safety factor is below the template's structure.safety_factor_min)")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("suspension", metavar="NAME_OR_PATH")
    p.add_argument("--out", help="write the per-link table to FILE.csv")
    p.add_argument("--load-factor", type=float, default=1.0,
                   help="multiply the wheel load at every WT (default 1: the spring's own load, largest at full bump)")
    p.add_argument("--step-mm", type=float, default=1.0, help="WT step (default 1 mm)")


def run(args: argparse.Namespace) -> int:
    from suspension.api.kinematics import check

    if args.out and Path(args.out).suffix != ".csv":
        raise UsageError(f"--out: must end in .csv, got {args.out}")
    result = check(args.suspension, load_factor=args.load_factor, step_mm=args.step_mm)
    for line in result.lines():
        print(line)
    if args.out:
        result.write_links(args.out)
    return 0 if result.meets else 1
