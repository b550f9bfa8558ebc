"""suspension fit: fit a template's dimensions to a reference wheel-load curve (paper section 2.2)."""
from __future__ import annotations

import argparse
import math
from pathlib import Path

from suspension.core.errors import UsageError

#: The fit's objectives and default bounds, as kinetostatics.fit defines them (a test holds them
#: equal): written here so that building the CLI's help does not import numpy and scipy.
OBJECTIVES = ("max", "rms", "paper")
DEFAULT_OBJECTIVE = "max"
RELATIVE_SPAN = 0.30

HELP = "fit the eccentric's dimensions (Table 1 variables) to the reference WL/WT curve; write a template"


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--reference", default="reference", metavar="NAME_OR_PATH",
                   help="curve to match (default reference)")
    p.add_argument("--start", default="eccentric", metavar="NAME_OR_PATH",
                   help="start template (default eccentric)")
    p.add_argument("--vary", nargs="+", metavar="KEY",
                   help="keys to fit (default: the Table 1 variables but the gas force)")
    p.add_argument("--objective", choices=OBJECTIVES, default=DEFAULT_OBJECTIVE,
                   help="max: largest relative error over the travel (default); rms; paper: error at the "
                        "reference's rate change with both end points imposed")
    p.add_argument("--global", dest="global_search", action="store_true",
                   help="differential evolution over the bounds first (slow; for starts far from any good design)")
    p.add_argument("--span-pct", type=float, default=100 * RELATIVE_SPAN,
                   help="bounds: start +- this %% of a size, +- this many deg or mm of an angle or coordinate")
    p.add_argument("--plot", help="write the Fig. 6-style WL/WT comparison to FILE.png")
    p.add_argument("--out", required=True, help="fitted template, FILE.yaml")


def run(args: argparse.Namespace) -> int:
    from suspension.api.fit_report import fit_report

    if args.plot and Path(args.plot).suffix != ".png":
        raise UsageError(f"--plot: must end in .png, got {args.plot}")
    if not (math.isfinite(args.span_pct) and 0 < args.span_pct < 100):
        raise UsageError(f"--span-pct: must be between 0 and 100, got {args.span_pct:g}")
    report = fit_report(args.reference, args.start, vary=args.vary, objective=args.objective,
                        span=args.span_pct / 100, global_search=args.global_search, out=args.out)
    for line in report.lines():
        print(line)
    print(f"wrote {args.out}")
    if args.plot:
        report.plot(args.plot)
        print(f"wrote {args.plot}")
    return 0
