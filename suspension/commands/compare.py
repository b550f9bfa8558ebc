"""suspension compare: the suspensions of a study side by side, per design point, with Δ %."""
from __future__ import annotations

import argparse
import sys

HELP = "print every metric of each suspension per design point, absolute and Δ % against the reference"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", metavar="NAME", help="study name (results/NAME) or a results folder")
    p.add_argument("--point", action="append", type=int, metavar="N",
                   help="design point to show (repeatable; default: every point, or an overview "
                        "and 4 points when there are more than 4)")
    p.add_argument("--reference", metavar="SUSPENSION",
                   help="the suspension the others are compared with (default: reference)")
    p.add_argument("--out", metavar="FILE.csv", help="also write the long table (every point and metric)")
    p.add_argument("--results", metavar="DIR",
                   help="folder holding the study results (default: $SUSPENSION_RESULTS, else ./results)")


def run(args: argparse.Namespace) -> int:
    from suspension.api.comparison import comparison_lines, write_comparison
    from suspension.api.studies import compare

    cmp = compare(args.name, args.reference, args.results)
    for line in comparison_lines(cmp, args.point):
        print(line)
    if args.out:
        print(f"wrote {write_comparison(cmp, args.out)}", file=sys.stderr)
    return 0
