"""suspension rerun: reproduce one stored run, with its time series and figures.

How an engineer looks into a failed or surprising row: the run's spec is
stored with it (by value), so the run is repeated exactly, in this process,
with the full traceback if it fails, whatever the study file says today.
"""
from __future__ import annotations

import argparse
import math
import sys
import traceback
from pathlib import Path

from suspension.core.errors import UsageError

HELP = "reproduce one row of a study's results (NAME RUN_ID), writing its metrics, time series and figures"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", metavar="NAME", help="study name: results/NAME/")
    p.add_argument("run_id", metavar="RUN_ID", help="the run_id of the row (a unique prefix is enough)")
    p.add_argument("--out", metavar="DIR", help="output folder (default results/NAME/rerun/RUN_ID/)")
    p.add_argument("--plot", action="store_true", help="also draw every signal against time (signals.png)")
    p.add_argument("--results", metavar="DIR", help="results folder (default: $SUSPENSION_RESULTS, else ./results)")


def run(args: argparse.Namespace) -> int:
    from suspension.api.studies import rerun

    try:
        again = rerun(args.name, args.run_id, args.out, args.results)
    except UsageError:
        raise
    except Exception:  # the point of rerun: show the whole story of a failure
        traceback.print_exc()
        return 1
    record, out = again.result["stored"], Path(again.result["folder"])
    print(f"{record['run_id']}: stored status {record['status']}{': ' + record['error'] if record['error'] else ''}",
          file=sys.stderr)
    metrics = again.result.get("metrics") or {}
    width = max((len(k) for k in metrics), default=0)
    for key, value in metrics.items():
        before = record["metrics"].get(key, math.nan)
        print(f"{key.ljust(width)}  {value:12.6g}  (stored {before:.6g})")
    if args.plot and again.result.get("signals"):
        again.plot_signals(out / "signals.png")
    print(f"wrote {out}", file=sys.stderr)
    return 0
