"""suspension export: an optimisation trial as a template that simulate, curves and check take."""
from __future__ import annotations

import argparse
import sys

HELP = "write one trial of an optimisation study as a suspension template (extends the study's template)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", metavar="NAME", help="optimisation study name (or path); results under results/NAME/")
    p.add_argument("--trial", type=int, required=True, metavar="N", help="trial number (the table's trial column)")
    p.add_argument("--out", required=True, metavar="FILE.yaml", help="template file to write")
    p.add_argument("--results", metavar="DIR", help="results folder (default: $SUSPENSION_RESULTS, else ./results)")


def run(args: argparse.Namespace) -> int:
    from suspension.api.optimisation import export_trial

    run_id = export_trial(args.name, args.trial, args.out, args.results)
    print(f"{args.out}: trial {args.trial} of {args.name} (run_id {run_id})", file=sys.stderr)
    return 0
