"""suspension describe: every key of a template with unit, range, value and source."""
from __future__ import annotations

from ..config.suspension_schema import SCHEMAS
from ..config.templates import load_suspension

HELP = "list every key of a suspension template with its unit, allowed range, value and source"


def add_arguments(p) -> None:
    p.add_argument("suspension", metavar="NAME_OR_PATH")


def run(args) -> int:
    t = load_suspension(args.suspension)
    rows = [("key", "unit", "range", "value", "source")]
    for key, fld in SCHEMAS[t.kind].items():
        value = t.params.get(key)
        rows.append((key, fld.unit or "-", fld.range_text(), f"{value:g}" if isinstance(value, float) else str(value),
                     t.sources.get(key, "default" if key not in t.lines else "")))
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    print(f"{t.name} ({t.kind}) from {t.file}")
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r[:4], widths)) + "  " + r[4])
    _wheel(t)
    return 0


def _wheel(t) -> None:
    """The wheel-referenced numbers at the kinetostatic sag (damper.match against the shipped reference)."""
    from ..kinetostatic_table import WHEEL_UNITS, wheel_numbers
    from ..errors import InfeasibleError

    print("\nat the kinetostatic sag (damper.match against the shipped reference):")
    try:
        q = wheel_numbers(t)
    except InfeasibleError as err:
        print(f"  none: {err.reason}")
        return
    width = max(len(k) for k in q)
    for key, value in q.items():
        print(f"  {key.ljust(width)}  {value:.6g} {WHEEL_UNITS.get(key, '')}".rstrip())
