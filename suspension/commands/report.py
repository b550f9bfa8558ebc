"""suspension report: the analyses of a study's results as one self-contained HTML file."""
from __future__ import annotations

from ..errors import UsageError

HELP = ("write results/NAME/report/index.html, one file: the suspensions compared, main effects, "
        "surfaces, sensitivity, Pareto, curves")


def add_arguments(p) -> None:
    p.add_argument("name", metavar="NAME", help="study name (results/NAME) or a results folder")
    p.add_argument("--response", action="append", metavar="R",
                   help="response column to analyse (repeatable; default: the main ride/road metrics)")
    p.add_argument("--point", action="append", type=int, metavar="N",
                   help="design point shown in detail in the comparison (repeatable, at most 4; "
                        "default: up to 4 spread over the design)")
    p.add_argument("--reference", metavar="SUSPENSION",
                   help="the suspension the others are compared with (default: reference)")
    p.add_argument("--results", metavar="DIR",
                   help="folder holding the study results (default: $SUSPENSION_RESULTS, else ./results)")


def existing_results(name: str, results_dir):
    """The results folder of a study (:func:`suspension.results.results_folder`); UsageError without a table."""
    from ..results import results_folder

    folder = results_folder(name, results_dir)
    if not (folder / "runs.parquet").is_file():
        raise UsageError(f"no results at {folder / 'runs.parquet'}; run `suspension run {name}` first")
    return folder


def series_source(folder):
    """``run_ids -> (signals, specs)``: stored series, else the runs repeated (``rerun``'s cache)."""
    import pandas as pd

    from ..study.series import run_signals, store_of

    ts_path = folder / "timeseries.parquet"
    stored = pd.read_parquet(ts_path) if ts_path.exists() else None
    store = store_of(folder)
    return lambda run_ids: run_signals(store, run_ids, stored)


def run(args) -> int:
    # Imported here so the CLI starts without pandas/matplotlib for other commands.
    from ..analysis.report import write_report

    folder = existing_results(args.name, args.results)
    print(write_report(folder, args.response, series=series_source(folder), points=args.point,
                       reference=args.reference))
    return 0
