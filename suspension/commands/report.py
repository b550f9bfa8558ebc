"""suspension report: the DoE analyses of a study's results as a self-contained HTML page."""
from __future__ import annotations

from ..errors import UsageError

HELP = "write results/NAME/report/index.html (main effects, surfaces, sensitivity, Pareto, curves)"


def add_arguments(p) -> None:
    p.add_argument("name", metavar="NAME", help="study name (results/NAME) or a results folder")
    p.add_argument("--response", action="append", metavar="R",
                   help="response column to analyse (repeatable; default: the main ride/road metrics)")
    p.add_argument("--results", metavar="DIR",
                   help="folder holding the study results (default: $SUSPENSION_RESULTS, else ./results)")


def run(args) -> int:
    # Imported here so the CLI starts without pandas/matplotlib for other commands.
    from ..analysis.report import write_report
    from ..results import results_folder

    folder = results_folder(args.name, args.results)
    if not (folder / "runs.parquet").is_file():
        raise UsageError(f"report: no results at {folder / 'runs.parquet'}; run `suspension run {args.name}` first")
    print(write_report(folder, args.response))
    return 0
