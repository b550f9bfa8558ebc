"""suspension report: the analyses of a study's results as one self-contained HTML file."""
from __future__ import annotations

import argparse

HELP = ("write results/NAME/report/index.html, one file: the suspensions compared, main effects, "
        "surfaces, sensitivity, Pareto, curves")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", metavar="NAME", help="study name (results/NAME) or a results folder")
    p.add_argument("--response", action="append", metavar="R",
                   help="response column to analyse (repeatable; default: the main ride/road metrics)")
    p.add_argument("--point", action="append", type=int, metavar="N",
                   help="design point shown in detail in the comparison (repeatable, at most 4; "
                        "default: up to 4 spread over the design)")
    p.add_argument("--reference", metavar="SUSPENSION",
                   help="the suspension the others are compared with (default: reference)")
    p.add_argument("--results", metavar="DIR",
                   help="folder holding the study results (default: $SUSPENSION_RESULTS, else ./results)")


def run(args: argparse.Namespace) -> int:
    # Imported here so the CLI starts without pandas/matplotlib for other commands.
    from suspension.api.studies import report

    print(report(args.name, args.response, args.results, points=args.point, reference=args.reference))
    return 0
