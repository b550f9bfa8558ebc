"""suspension compare: the suspensions of a study side by side, per design point, with Δ %."""
from __future__ import annotations

import sys

HELP = "print every metric of each suspension per design point, absolute and Δ % against the reference"


def add_arguments(p) -> None:
    p.add_argument("name", metavar="NAME", help="study name (results/NAME) or a results folder")
    p.add_argument("--point", action="append", type=int, metavar="N",
                   help="design point to show (repeatable; default: every point, or an overview "
                        "and 4 points when there are more than 4)")
    p.add_argument("--reference", metavar="SUSPENSION",
                   help="the suspension the others are compared with (default: reference)")
    p.add_argument("--out", metavar="FILE.csv", help="also write the long table (every point and metric)")
    p.add_argument("--results", metavar="DIR",
                   help="folder holding the study results (default: $SUSPENSION_RESULTS, else ./results)")


def print_comparison(cmp, points=None, stream=None) -> None:
    """The CLI form: an overview when there are many points, then a table and a sentence per point."""
    import pandas as pd

    from suspension.analysis.side_by_side import conditions_text, default_points, delta_overview, describe_point, point_table

    stream = stream or sys.stdout
    chosen = list(points) if points else default_points(cmp, 4)
    with pd.option_context("display.max_columns", None, "display.width", 200,
                           "display.max_colwidth", 60, "display.float_format", "{:+.2f}".format):
        if cmp["point"].nunique() > len(chosen):
            print("Δ % over all compared points", file=stream)
            print(delta_overview(cmp).to_string(index=False), file=stream)
            print(file=stream)
        for p in chosen:
            sub = cmp[cmp["point"] == p]
            print(f"Point {p}{conditions_text(sub.iloc[0], cmp.attrs['factors'])}", file=stream)
            print(point_table(cmp, p).to_string(index=False), file=stream)
            for line in describe_point(cmp, p):
                print(line, file=stream)
            print(file=stream)
    print(f"Δ % = 100 (x - x_ref) / x_ref against {cmp.attrs['reference']} at the same point; "
          "✓ better by the metric's direction; ≈ within the metric's accuracy", file=stream)


def run(args) -> int:
    from suspension.api.studies import compare
    from suspension.core.errors import UsageError

    cmp = compare(args.name, args.reference, args.results)
    bad = [p for p in args.point or [] if p not in set(cmp["point"])]
    if bad:
        raise UsageError(f"--point {', '.join(map(str, bad))}: no compared point with that number "
                         f"(0 to {int(cmp['point'].max())})")
    print_comparison(cmp, args.point)
    if args.out:
        from suspension.core.out_files import write_file

        out = write_file(args.out, cmp.to_csv(index=False, float_format="%.10g").encode())
        print(f"wrote {out}", file=sys.stderr)
    return 0
