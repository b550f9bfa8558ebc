"""suspension describe: every key of a template with unit, range, value and source."""
from __future__ import annotations

from ..config.scenarios import SCENARIO_SCHEMA, TIRE_SCHEMA, load_scenario, load_tire
from ..config.suspension_schema import SCHEMAS
from ..config.templates import find, load_suspension
from ..config.yamlio import flatten, load_yaml

HELP = "list every key of a suspension, scenario or tire template with its unit, allowed range, value and source"
KINDS = ("suspension", "scenario", "tire")


def add_arguments(p) -> None:
    p.add_argument("name", metavar="NAME_OR_PATH", help="a shipped template name or a path")
    p.add_argument("--kind", choices=KINDS, default="suspension",
                   help="what NAME is: a suspension (default), a scenario or a tire template")


def run(args) -> int:
    title, rows = {"suspension": _suspension, "scenario": _scenario, "tire": _tire}[args.kind](args.name)
    rows = [("key", "unit", "range", "value", "source"), *rows]
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    print(title)
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r[:4], widths)) + "  " + r[4])
    if args.kind == "suspension":
        _wheel(load_suspension(args.name))
    return 0


def _text(value) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _suspension(name: str):
    t = load_suspension(name)
    rows = [(key, fld.unit or "-", fld.range_text(), _text(t.params.get(key)),
             t.sources.get(key, "default" if key not in t.lines else "")) for key, fld in SCHEMAS[t.kind].items()]
    return f"{t.name} ({t.kind}) from {t.file}", rows


def _scenario(name: str):
    s = load_scenario(name)
    rows = [(key, fld.unit or "-", fld.range_text(), _text(s.params[key]), "file" if key in s.lines else "default")
            for key, fld in SCENARIO_SCHEMA.items() if key in s.params]
    # The road's keys are checked by the road's own schema (suspension.road), per road kind.
    rows += [(key, _unit(key), "-", _text(v), "file" if key in s.lines else "default")
             for key, v in s.params.items() if key.startswith("road.")]
    return f"{s.name} ({s.kind}) from {s.file}", rows


def _tire(name: str):
    path = find(name, "tires")
    stem, values = load_tire(name)
    sources = flatten(load_yaml(path).get("sources") or {})
    rows = [(key, fld.unit or "-", fld.range_text(), _text(values.get(key)), str(sources.get(key, "")))
            for key, fld in TIRE_SCHEMA.items()]
    return f"{stem} (tire) from {path}", rows


def _unit(key: str) -> str:
    for suffix, unit in (("_mm", "mm"), ("_m", "m"), ("_kmh", "km/h"), ("_s", "s")):
        if key.endswith(suffix):
            return unit
    return "-"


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
