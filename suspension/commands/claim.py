"""suspension claim: the paper_claim block of the documentation from the study's results.

The block lives in ``docs/explanations/paper-claim.md`` (``--page``; ``--readme`` is
its older name), between two ``<!-- paper_claim -->`` lines; its numbers are kept
in ``claims/NAME.csv`` in the current folder, and a test compares the two.
"""
from __future__ import annotations

from pathlib import Path

from ..errors import UsageError
from ..safe_io import SafeDir

#: The page that holds the block, relative to a clone's root (where `suspension claim` is run).
PAGE = "docs/explanations/paper-claim.md"
HELP = ("rewrite the block between <!-- paper_claim --> markers of the docs page (and its table, claims/NAME.csv) "
        "from results/NAME")


def add_arguments(p) -> None:
    p.add_argument("name", nargs="?", default="paper_claim", metavar="NAME",
                   help="study name (results/NAME), default paper_claim")
    p.add_argument("--results", metavar="DIR",
                   help="folder holding the study results (default: $SUSPENSION_RESULTS, else ./results)")
    p.add_argument("--page", "--readme", dest="page", default=PAGE, metavar="FILE",
                   help=f"file with the two markers (default {PAGE})")
    p.add_argument("--table", metavar="FILE.csv",
                   help="where the block's numbers are kept (default claims/NAME.csv in the current folder)")
    p.add_argument("--check", action="store_true", help="write nothing; exit 1 when the page's block differs")


def _publish(path: Path, text: str) -> None:
    """Replace ``path`` in one step, never writing through a symlink."""
    SafeDir(path.parent).write_text(path.name, text)


def run(args) -> int:
    from ..analysis.claim import MARKER, claim_table, current_block, markdown_block, replace_block
    from ..results import read_results, results_folder

    folder = results_folder(args.name, args.results)
    if not (folder / "runs.parquet").is_file():
        raise UsageError(f"claim: no results at {folder / 'runs.parquet'}; run `suspension run {args.name}` first")
    readme = Path(args.page)
    if not readme.is_file():
        raise UsageError(f"claim: --page: no file {readme}")
    text = readme.read_text(encoding="utf-8")
    if text.count(MARKER) != 2:
        raise UsageError(f"claim: {readme}: needs exactly two {MARKER} lines, found {text.count(MARKER)}")
    table = claim_table(read_results(folder)[0])
    if table.empty:
        raise UsageError(f"claim: {folder}: no design point with both suspensions ok")
    block = markdown_block(table)
    print(block, end="")
    if args.check:
        return 0 if current_block(text) == block else 1
    csv = Path(args.table) if args.table else Path("claims") / f"{args.name}.csv"
    csv.parent.mkdir(parents=True, exist_ok=True)
    _publish(csv, table.to_csv(index=False, float_format="%.6g"))
    _publish(readme, replace_block(text, block))
    return 0
