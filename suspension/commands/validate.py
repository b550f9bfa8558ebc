"""suspension validate: check a study file and show its design; runs nothing, writes nothing."""
from __future__ import annotations

import argparse

HELP = "check a study file, print its number of runs and its factor table (runs nothing)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("study", metavar="STUDY")
    p.add_argument("--results", metavar="DIR", help="also count the runs already stored under DIR/NAME/")


def run(args: argparse.Namespace) -> int:
    from suspension.api.studies import validate

    v = validate(args.study, args.results)
    print(v.line)
    for line in v.details:
        print(line)
    return 0
