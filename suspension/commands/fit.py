"""suspension fit: fit a template's dimensions to a reference wheel-load curve (paper section 2.2)."""
from __future__ import annotations

import math
from pathlib import Path

from suspension.core.errors import UsageError

#: The fit's objectives and default bounds, as kinetostatics.fit defines them (a test holds them
#: equal): written here so that building the CLI's help does not import numpy and scipy.
OBJECTIVES = ("max", "rms", "paper")
DEFAULT_OBJECTIVE = "max"
RELATIVE_SPAN = 0.30

HELP = "fit the eccentric's dimensions (Table 1 variables) to the reference WL/WT curve; write a template"


def add_arguments(p) -> None:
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


def run(args) -> int:
    from suspension.api.kinematics import fit
    from suspension.config.templates import load_suspension
    from suspension.kinetostatics import check

    if args.plot and Path(args.plot).suffix != ".png":
        raise UsageError(f"--plot: must end in .png, got {args.plot}")
    if not (math.isfinite(args.span_pct) and 0 < args.span_pct < 100):
        raise UsageError(f"--span-pct: must be between 0 and 100, got {args.span_pct:g}")
    res = fit(args.reference, args.start, vary=args.vary, objective=args.objective, span=args.span_pct / 100,
              global_search=args.global_search, out=args.out)
    ref, start = load_suspension(args.reference), load_suspension(args.start)
    fitted = load_suspension(args.out)  # the written file is what a user gets: report on it
    start_state = check(start.params)
    unit = "%" if res.objective == "max" else "%^2"
    print(f"fit {start.name} -> {ref.name}: objective {res.objective}, value {res.objective_value:.4g} {unit}")
    print(f"  start: {'feasible' if start_state.feasible else 'infeasible (' + str(start_state.reason) + ')'}"
          f"{', restored to the nearest working design first' if res.restored else ''}")
    print(f"  fitted: max WL error {100 * res.max_rel:.2f} % at WT {res.at_wt_mm:.0f} mm, RMS {100 * res.rms_rel:.2f} %"
          f" (1 mm grid, as `suspension curves`)")
    print(f"  {res.iterations} iterations, {res.evaluations} kinetostatic solves, wall {res.wall_s:.1f} s")
    width = max(len(k) for k in res.vary)
    print(f"  {'key'.ljust(width)}  {'start':>10}  {'fitted':>10}  bounds")
    for key in res.vary:
        (lo, hi), value = res.bounds[key], fitted.params[key]
        # a variable on its bound says the box, not the mechanism, stopped the fit: --span-pct widens it
        at = "  (at bound)" if min(abs(value - lo), abs(value - hi)) < 1e-6 * max(1.0, abs(hi)) else ""
        print(f"  {key.ljust(width)}  {start.params[key]:>10.4g}  {value:>10.4g}  [{lo:.4g}, {hi:.4g}]{at}")
    print(f"wrote {args.out}")
    if args.plot:
        from suspension.figures.kinetostatics import curves_figure
        from suspension.kinetostatics import solve

        shown = [ref, fitted] + ([start] if start_state.feasible else [])
        curves_figure(shown, [solve(t.params) for t in shown], args.plot)
        print(f"wrote {args.plot}")
    return 0
