"""suspension list: the studies there are and the state of their results."""
from __future__ import annotations

import argparse

HELP = "list the studies (./studies and the shipped ones) and the state of their results"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--results", metavar="DIR", help="results folder (default: $SUSPENSION_RESULTS, else ./results)")


def run(args: argparse.Namespace) -> int:
    from suspension.api.studies import list_studies

    table = list_studies(args.results)
    width = max((len(n) for n in table.study), default=4)
    for name, state in zip(table.study, table.state):
        print(f"{name.ljust(width)}  {state}")
    return 0
