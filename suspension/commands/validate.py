"""suspension validate: check a study file and show its design; runs nothing, writes nothing."""
from __future__ import annotations

HELP = "check a study file, print its number of runs and its factor table (runs nothing)"


def add_arguments(p) -> None:
    p.add_argument("study", metavar="STUDY")
    p.add_argument("--results", metavar="DIR", help="also count the runs already stored under DIR/NAME/")


def run(args) -> int:
    from suspension.api.studies import validate

    v = validate(args.study, args.results)
    print(v.line)
    for line in v.budget[1:] or design_table(v.design):
        print(line)
    return 0


def _cell(value) -> str:
    """Compact text of one table cell (``%g`` keeps floats short)."""
    return format(value, "g") if isinstance(value, float) else str(value)


def design_table(points: list[dict]) -> list[str]:
    """Tab-separated header + one line per point, for logs and dry runs.

    Columns are ``point`` then every factor in first-seen order; a factor a
    point lacks (ragged ``list`` rows) shows as empty.
    """
    names = list(dict.fromkeys(k for p in points for k in p))
    lines = ["\t".join(["point", *names])]
    for i, p in enumerate(points):
        lines.append("\t".join([str(i), *(_cell(p[n]) if n in p else "" for n in names)]))
    return lines
