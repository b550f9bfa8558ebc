"""suspension simulate: multibody runs of suspension templates in one scenario (paper section 2.4, 3)."""
from __future__ import annotations

import sys
from pathlib import Path

from typing import TYPE_CHECKING

from suspension.core.errors import UsageError

if TYPE_CHECKING:
    import pandas as pd

HELP = "run suspension templates in a scenario (default leyni) and print the metrics"


def shipped_scenarios() -> list[str]:
    """The scenario templates shipped with the package, by name (read from the folder, not parsed)."""
    from suspension.core.folders import shipped

    return sorted(p.stem for p in shipped("templates", "scenarios").glob("*.yaml"))


def add_arguments(p) -> None:
    p.add_argument("suspensions", nargs="+", metavar="NAME_OR_PATH")
    p.add_argument("--scenario", default="leyni",
                   help="scenario template (default leyni): a path, or one of " + ", ".join(shipped_scenarios()))
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override <suspension>.<key>, scenario.<key> or solver.<key> (repeatable)")
    p.add_argument("--out", metavar="DIR", help="write DIR/metrics.csv and DIR/timeseries.parquet")
    p.add_argument("--plot", action="store_true", help="also write Fig. 10 and Fig. 11 PNGs into --out DIR")


def run(args) -> int:
    import pandas as pd

    from suspension.api.simulation import Runs, simulate
    from suspension.config.runspec import parse_assignments
    from suspension.multibody.integrate import SolverFailure

    if args.plot and not args.out:
        raise UsageError("--plot: needs --out DIR (the figures are written there)")
    if args.out and Path(args.out).exists() and not Path(args.out).is_dir():
        raise UsageError(f"--out: {args.out} exists and is not a folder")
    overrides = parse_assignments(args.set)
    try:
        out = simulate(*args.suspensions, scenario=args.scenario, overrides=overrides, where="--set")
    except SolverFailure as err:
        print(err, file=sys.stderr)
        return 1
    runs = out if isinstance(out, Runs) else Runs([out])
    table = runs.metrics
    static = runs[0].spec["scenario"]["kind"] == "static_sweep"
    if len(runs) > 1 and not static:
        _print_comparison(table)
    elif not static:
        # One run: a metric per line, named for people (the CSV keeps the column names).
        from suspension.core import names

        for col in table.columns[1:]:
            value = table[col].iloc[0]
            if value == value:  # NaN: the metric does not apply to this scenario
                print(f"{names.label(col):<45} {value:.4g}")
    else:
        with pd.option_context("display.max_columns", None, "display.width", 250,
                               "display.float_format", "{:.4g}".format):
            print(table.to_string(index=False))
    if args.out:
        from suspension.core.out_files import write_file

        folder = Path(args.out).expanduser()
        write_file(folder / "metrics.csv", table.to_csv(index=False, float_format="%.10g").encode())
        if not static:
            write_file(folder / "timeseries.parquet", runs.timeseries.to_parquet(index=False))
        if args.plot and not static:
            from suspension.figures.dynamics import dynamics_figures

            results = {r.name: r.result for r in runs}
            specs = {r.name: r.spec for r in runs}
            for path in dynamics_figures(results, specs, folder):
                print(f"wrote {path}", file=sys.stderr)
    return 0


def _print_comparison(table: "pd.DataFrame") -> None:
    """Two or more suspensions: the metrics side by side with Δ %, as ``suspension compare`` prints them."""
    from suspension.analysis.side_by_side import compare
    from suspension.commands.compare import print_comparison

    runs = table.assign(point=0, run_id=table["suspension"], status="ok")
    print_comparison(compare(runs))
