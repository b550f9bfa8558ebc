"""suspension gc: delete stored runs that the study's current design no longer has."""
from __future__ import annotations

import argparse

HELP = "delete the stored runs of a study that are not in its current design (old points, old code)"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", metavar="NAME", help="study name (or path); its results are under results/NAME/")
    p.add_argument("--results", metavar="DIR", help="results folder (default: $SUSPENSION_RESULTS, else ./results)")
    p.add_argument("--check", action="store_true",
                   help="delete nothing: list unreadable records (the next `run` moves them aside and re-runs them)")


def run(args: argparse.Namespace) -> int:
    from suspension.api.store_maintenance import check
    from suspension.api.studies import gc

    if args.check:
        problems = check(args.name, results_dir=args.results)
        for line in problems:
            print(line)
        print(f"{args.name}: {len(problems)} unreadable records or files; the next `suspension run` heals each" if problems
              else f"{args.name}: every record reads")
        return 1 if problems else 0
    out = gc(args.name, args.results)
    for line in out.get("notes", ()):
        print(line)
    print(f"{out['study']}: deleted {out['deleted']} stored runs not in the current design "
          f"({out['bytes'] / 1024:.0f} kB); {out['kept']} kept")
    return 0
