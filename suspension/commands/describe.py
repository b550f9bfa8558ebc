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
    return 0
