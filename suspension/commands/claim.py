"""suspension claim: the README's paper_claim block from the study's results."""
from __future__ import annotations

from pathlib import Path

from ..errors import UsageError
from ..out_files import check_target, write_file
from ..safe_io import check_name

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


#: Largest README read (a README is text of some kilobytes; a bigger file is not one).
MAX_README_BYTES = 4 * 1024 * 1024


def _readme(path: Path) -> str:
    if not path.is_file():
        raise UsageError(f"claim: --readme: no file {path}")
    if path.stat().st_size > MAX_README_BYTES:
        raise UsageError(f"claim: --readme {path}: larger than {MAX_README_BYTES // 2**20} MB; not a README")
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise UsageError(f"claim: --readme {path}: not UTF-8 text (byte {err.start}); give the README") from None


def run(args) -> int:
    from ..analysis.claim import FACTORS, MARKER, claim_table, current_block, markdown_block, replace_block
    from ..results import read_results, results_folder

    folder = results_folder(check_name(args.name, "claim: NAME"), args.results)
    if not (folder / "runs.parquet").is_file():
        raise UsageError(f"claim: no results at {folder / 'runs.parquet'}; run `suspension run {args.name}` first")
    readme = Path(args.readme).expanduser()
    text = _readme(readme)
    if text.count(MARKER) != 2:
        raise UsageError(f"claim: {readme}: needs exactly two {MARKER} lines, found {text.count(MARKER)}")
    csv = Path(args.table).expanduser() if args.table else readme.resolve().parent / "claims" / f"{args.name}.csv"
    if not args.check:
        check_target(readme, "claim: --readme")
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
    write_file(readme, replace_block(text, block).encode(), "claim: --readme")
    return 0
