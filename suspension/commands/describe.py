"""suspension describe: every key of a template with unit, range, value and source."""
from __future__ import annotations

import argparse
from typing import Any

from suspension.core.errors import InfeasibleError

HELP = "list every key of a suspension, scenario or tire template with its unit, allowed range, value and source"
KINDS = ("suspension", "scenario", "tire")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", metavar="NAME_OR_PATH", help="a shipped template name or a path")
    p.add_argument("--kind", choices=KINDS, default="suspension",
                   help="what NAME is: a suspension (default), a scenario or a tire template")


def run(args: argparse.Namespace) -> int:
    from suspension.api.kinematics import describe

    table = describe(args.name, args.kind)
    rows = [("key", "unit", "range", "value", "source"),
            *((r.key, r.unit, r.range, _text(r.value), r.source) for r in table.itertuples(index=False))]
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    print(table.attrs["title"])
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r[:4], widths)) + "  " + r[4])
    if args.kind == "suspension":
        _wheel(args.name)
    return 0


def _text(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _wheel(name: str) -> None:
    """The wheel-referenced numbers at the kinetostatic sag (damper.match against the shipped reference)."""
    from suspension.api.curve_table import WHEEL_UNITS
    from suspension.api.kinematics import wheel_at_sag

    print("\nat the kinetostatic sag (damper.match against the shipped reference):")
    try:
        q = wheel_at_sag(name)
    except InfeasibleError as err:
        print(f"  none: {err.reason}")
        return
    width = max(len(k) for k in q)
    for key, value in q.items():
        print(f"  {key.ljust(width)}  {value:.6g} {WHEEL_UNITS.get(key, '')}".rstrip())
