"""suspension report: the DoE analyses of a study's results as a self-contained HTML page."""
from __future__ import annotations

from pathlib import Path

from ..errors import UsageError

HELP = "write results/NAME/report/index.html (main effects, surfaces, sensitivity, Pareto, curves)"


def add_arguments(p) -> None:
    p.add_argument("name", metavar="NAME", help="study name (results/NAME) or a results folder")
    p.add_argument("--response", action="append", metavar="R",
                   help="response column to analyse (repeatable; default: the main ride/road metrics)")
    p.add_argument("--results", metavar="DIR", default="results",
                   help="folder holding the study results (default: results)")


def run(args) -> int:
    # Imported here so the CLI starts without pandas/matplotlib for other commands.
    from ..analysis.report import write_report

    folder = Path(args.name)
    if not (folder / "runs.parquet").exists():
        folder = Path(args.results) / args.name
    if not (folder / "runs.parquet").exists():
        raise UsageError(f"report: no results at {folder / 'runs.parquet'}; "
                         f"run `suspension run studies/{args.name}.yaml` first")
    print(write_report(folder, args.response))
    return 0
