"""suspension curves: kinetostatic curves of suspension templates (paper section 2.1)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from suspension.core.errors import UsageError

HELP = ("kinetostatic curves (positions, lever ratio, wheel load, wheel rate) of suspension templates, "
        "and their wheel-referenced rate, damping, frequencies and unsprung mass at sag")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("suspensions", nargs="+", metavar="NAME_OR_PATH")
    p.add_argument("--out", help="write the table to FILE.csv or FILE.parquet instead of printing it")
    p.add_argument("--step-mm", type=float, default=1.0, help="WT step (default 1 mm)")
    p.add_argument("--plot", help="write the WL/WT comparison and the mechanism at several WT to FILE.png, "
                   "and each linkage at full extension, sag and full bump to FILE_mechanism.png")


def run(args: argparse.Namespace) -> int:
    import pandas as pd

    from suspension.api.curve_report import curve_report

    if not args.step_mm > 0:
        raise UsageError(f"--step-mm: must be > 0, got {args.step_mm:g}")
    if args.out and Path(args.out).suffix not in (".csv", ".parquet"):
        raise UsageError(f"--out: must end in .csv or .parquet, got {args.out}")
    if args.plot and Path(args.plot).suffix != ".png":
        raise UsageError(f"--plot: must end in .png, got {args.plot}")
    report = curve_report(args.suspensions, args.step_mm)
    if args.out:
        report.write(args.out)
    else:
        with pd.option_context("display.max_rows", None, "display.max_columns", None, "display.width", 200):
            print(report.table.to_string(index=False))
    if args.plot:
        _, mechanism = report.plot(args.plot)
        print(f"wrote {mechanism}", file=sys.stderr)
    print("\n".join(report.lines), file=sys.stderr)
    return 0
