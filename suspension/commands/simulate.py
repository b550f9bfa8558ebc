"""suspension simulate: multibody runs of suspension templates in one scenario (paper section 2.4, 3)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from suspension.api.choices import scenario_names
from suspension.core.errors import UsageError

HELP = "run suspension templates in a scenario (default leyni) and print the metrics"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("suspensions", nargs="+", metavar="NAME_OR_PATH")
    p.add_argument("--scenario", default="leyni",
                   help="scenario template (default leyni): a path, or one of " + ", ".join(scenario_names()))
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override <suspension>.<key>, scenario.<key> or solver.<key> (repeatable)")
    p.add_argument("--out", metavar="DIR", help="write DIR/metrics.csv and DIR/timeseries.parquet")
    p.add_argument("--plot", action="store_true", help="also write Fig. 10 and Fig. 11 PNGs into --out DIR")


def run(args: argparse.Namespace) -> int:
    from suspension import SolverFailure
    from suspension.api.runs import Runs
    from suspension.api.simulation import parse_overrides, simulate

    if args.plot and not args.out:
        raise UsageError("--plot: needs --out DIR (the figures are written there)")
    if args.out and Path(args.out).exists() and not Path(args.out).is_dir():
        raise UsageError(f"--out: {args.out} exists and is not a folder")
    overrides = parse_overrides(args.set)
    try:
        out = simulate(*args.suspensions, scenario=args.scenario, overrides=overrides, where="--set")
    except SolverFailure as err:
        print(err, file=sys.stderr)
        return 1
    runs = out if isinstance(out, Runs) else Runs([out])
    for line in runs.lines():
        print(line)
    if args.out:
        runs.write(args.out)
        if args.plot:
            for path in runs.figures(args.out):
                print(f"wrote {path}", file=sys.stderr)
    return 0
