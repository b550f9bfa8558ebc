"""suspension claim: the README's paper_claim block from the study's results."""
from __future__ import annotations

from pathlib import Path

from ..errors import UsageError
from ..safe_io import SafeDir

HELP = ("rewrite the README block between <!-- paper_claim --> markers (and its table, claims/NAME.csv) "
        "from results/NAME")


def add_arguments(p) -> None:
    p.add_argument("name", nargs="?", default="paper_claim", metavar="NAME",
                   help="study name (results/NAME), default paper_claim")
    p.add_argument("--results", metavar="DIR",
                   help="folder holding the study results (default: $SUSPENSION_RESULTS, else ./results)")
    p.add_argument("--readme", default="README.md", metavar="FILE", help="file with the two markers (README.md)")
    p.add_argument("--table", metavar="FILE.csv",
                   help="where the block's numbers are kept (default claims/NAME.csv beside the README)")
    p.add_argument("--check", action="store_true", help="write nothing; exit 1 when the README differs")


def _publish(path: Path, text: str) -> None:
    """Replace ``path`` in one step, never writing through a symlink."""
    SafeDir(path.parent).write_text(path.name, text)


def run(args) -> int:
    from ..analysis.claim import MARKER, claim_table, current_block, markdown_block, replace_block
    from ..results import read_results, results_folder

    folder = results_folder(args.name, args.results)
    if not (folder / "runs.parquet").is_file():
        raise UsageError(f"claim: no results at {folder / 'runs.parquet'}; run `suspension run {args.name}` first")
    readme = Path(args.readme)
    if not readme.is_file():
        raise UsageError(f"claim: --readme: no file {readme}")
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
    csv = Path(args.table) if args.table else readme.resolve().parent / "claims" / f"{args.name}.csv"
    csv.parent.mkdir(parents=True, exist_ok=True)
    _publish(csv, table.to_csv(index=False, float_format="%.6g"))
    _publish(readme, replace_block(text, block))
    return 0
