"""suspension claim: the paper_claim block of the documentation from the study's results.

The block lives in ``docs/explanations/paper-claim.md`` (``--page``; ``--readme`` is
its older name), between two ``<!-- paper_claim -->`` lines; its numbers are kept
in ``claims/NAME.csv`` in the current folder, and a test compares the two.
"""
from __future__ import annotations

from pathlib import Path

from suspension.core.errors import UsageError
from suspension.core.out_files import check_target, write_file
from suspension.core.safe_io import check_name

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


#: Largest page read (a docs page is text of some kilobytes; a bigger file is not one).
MAX_README_BYTES = 4 * 1024 * 1024


def _readme(path: Path) -> str:
    if not path.is_file():
        raise UsageError(f"claim: --page: no file {path}")
    if path.stat().st_size > MAX_README_BYTES:
        raise UsageError(f"claim: --page {path}: larger than {MAX_README_BYTES // 2**20} MB; not a docs page")
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise UsageError(f"claim: --page {path}: not UTF-8 text (byte {err.start}); give the docs page") from None


def run(args) -> int:
    from suspension.analysis.claim import FACTORS, MARKER, claim_table, current_block, markdown_block, replace_block
    from suspension.study.store.reading import read_results, results_folder

    folder = results_folder(check_name(args.name, "claim: NAME"), args.results)
    if not (folder / "runs.parquet").is_file():
        raise UsageError(f"claim: no results at {folder / 'runs.parquet'}; run `suspension run {args.name}` first")
    readme = Path(args.page).expanduser()
    text = _readme(readme)
    if text.count(MARKER) != 2:
        raise UsageError(f"claim: {readme}: needs exactly two {MARKER} lines, found {text.count(MARKER)}")
    csv = Path(args.table).expanduser() if args.table else Path("claims") / f"{args.name}.csv"
    if not args.check:
        check_target(readme, "claim: --page")
        check_target(csv, "claim: --table")
    runs = read_results(folder)[0]
    missing = [f for f in FACTORS if f not in runs.columns]
    if missing or not {"reference", "eccentric"} <= set(runs["suspension"]):
        lacks = f"the factors {', '.join(missing)}" if missing else "both suspensions reference and eccentric"
        raise UsageError(f"claim: {folder}: not a paper_claim study (its table lacks {lacks}); claim reads "
                         "studies made like studies/paper_claim.yaml")
    table = claim_table(runs)
    if table.empty:
        raise UsageError(f"claim: {folder}: no design point with both suspensions ok")
    block = markdown_block(table)
    print(block, end="")
    if args.check:
        return 0 if current_block(text) == block else 1
    write_file(csv, table.to_csv(index=False, float_format="%.6g").encode(), "claim: --table")
    write_file(readme, replace_block(text, block).encode(), "claim: --page")
    return 0
