"""suspension claim: the documentation's result blocks from a study's results.

Three kinds of study have blocks. A contact map (``contact_map``: ramp x speed): its table
and findings in ``docs/explanations/paper-claim.md`` between ``<!-- contact_map -->`` and
``<!-- contact_map:findings -->`` lines. ``paper_claim`` (the factors of studies/paper_claim.yaml):
its table in ``docs/explanations/paper-claim.md`` (``--page``; ``--readme`` is its older
name) between two ``<!-- paper_claim -->`` lines, its findings in words between two
``<!-- paper_claim:findings -->`` lines, and the README's paragraph on what the
comparison shows between two ``<!-- paper_claim:summary -->`` lines (``--front``). A
comfort study (a free frame with the reference, the eccentric and
``eccentric_match_wheel``, e.g. ``quarter_vehicle_comfort``, ``comfort_random_road``): its
table in ``docs/explanations/ride-comfort.md`` between ``<!-- comfort:NAME -->`` lines and
the README's sentence between ``<!-- comfort:NAME:summary -->`` lines. Each table's
numbers are kept in ``claims/NAME.csv`` in the current folder, and a test compares
every block with what that table gives.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from suspension.core.errors import UsageError
from suspension.core.out_files import check_target, write_file
from suspension.core.safe_io import check_name

#: The pages that hold the blocks, relative to a clone's root (where `suspension claim` is run).
PAGE = "docs/explanations/paper-claim.md"
MODEL_PAGE = "docs/explanations/model.md"
COMFORT_PAGE = "docs/explanations/ride-comfort.md"
FRONT = "README.md"
HELP = ("rewrite the docs' result blocks of a study (paper_claim: the table and findings on the docs page and "
        "the README's paragraph; contact_map: its table and findings; a comfort study: its table and the README's "
        "sentence) and its table, claims/NAME.csv, from results/NAME; --all: every study with a claims/NAME.csv")


def add_arguments(p) -> None:
    p.add_argument("name", nargs="?", default="paper_claim", metavar="NAME",
                   help="study name (results/NAME), default paper_claim")
    p.add_argument("--results", metavar="DIR",
                   help="folder holding the study results (default: $SUSPENSION_RESULTS, else ./results)")
    p.add_argument("--page", "--readme", dest="page", metavar="FILE",
                   help=f"file with the table's markers (default {PAGE} for paper_claim, {COMFORT_PAGE} for a "
                        "comfort study)")
    p.add_argument("--front", default=FRONT, metavar="FILE",
                   help=f"file with the summary's two markers (default {FRONT})")
    p.add_argument("--table", metavar="FILE.csv",
                   help="where the block's numbers are kept (default claims/NAME.csv in the current folder)")
    p.add_argument("--check", action="store_true", help="write nothing; exit 1 when a block of either page differs")
    p.add_argument("--all", action="store_true",
                   help="every study that has a claims/NAME.csv here, each to its default pages (with --check: "
                        "exit 1 when any block differs)")


#: Largest page read (a docs page is text of some kilobytes; a bigger file is not one).
MAX_README_BYTES = 4 * 1024 * 1024


def _readme(path: Path, option: str = "--page") -> str:
    if not path.is_file():
        raise UsageError(f"claim: {option}: no file {path}")
    if path.stat().st_size > MAX_README_BYTES:
        raise UsageError(f"claim: {option} {path}: larger than {MAX_README_BYTES // 2**20} MB; not a docs page")
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise UsageError(f"claim: {option} {path}: not UTF-8 text (byte {err.start}); give the docs page") from None


def _markers(path: Path, text: str, blocks: dict, required: bool) -> dict:
    """The blocks whose markers ``text`` holds; each must be there exactly twice or not at all.

    The first block of a required page (the table) must be there; a page without the other
    blocks' markers (notes of one's own with just the table) gets only those it has.
    """
    kept = {}
    for i, (marker, block) in enumerate(blocks.items()):
        count = text.count(marker)
        if count == 0 and not (required and i == 0):
            print(f"claim: {path}: no {marker} lines; that block is not written", file=sys.stderr)
            continue
        if count != 2:
            raise UsageError(f"claim: {path}: needs exactly two {marker} lines, found {count}")
        kept[marker] = block
    return kept


def _blocks(name: str, folder: Path, runs):
    """(default page, the table, its page blocks, its front blocks, other pages' blocks), for the study's kind.

    Blocks are by marker; the other pages (a page of the docs beside the main one) by path.
    """
    from suspension.analysis import claim, comfort_claim, contact_claim, contact_map

    missing = [f for f in claim.FACTORS if f not in runs.columns]
    if not missing and {"reference", "eccentric"} <= set(runs["suspension"]):
        table = claim.claim_table(runs)
        if table.empty:
            raise UsageError(f"claim: {folder}: no design point with both suspensions ok")
        try:
            return (PAGE, table, claim.page_blocks(table), claim.front_blocks(table),
                    {MODEL_PAGE: claim.bench_blocks(table)})
        except ValueError as err:  # a table without the design points the findings name
            raise UsageError(f"claim: {folder}: {err}") from None
    if contact_map.applies(runs):
        table = contact_map.contact_table(runs)
        return PAGE, table, {contact_claim.MARKER: contact_claim.markdown_block(table),
                             contact_claim.FINDINGS_MARKER: contact_claim.findings_block(table)}, {}, {}
    if comfort_claim.applies(runs):
        table = comfort_claim.comfort_claim_table(runs)
        page_marker, front_marker = comfort_claim.markers(name)
        return (COMFORT_PAGE, table, {page_marker: comfort_claim.markdown_block(table)},
                {front_marker: comfort_claim.summary_block(table, name)}, {})
    lacks = (f"the factors {', '.join(missing)}" if missing else "both suspensions reference and eccentric")
    raise UsageError(f"claim: {folder}: not a paper_claim study (its table lacks {lacks}), a contact map (ramp x "
                     f"speed) nor a comfort study (frame comfort of reference, eccentric and {comfort_claim.MATCHED}); "
                     "claim reads studies made like studies/paper_claim.yaml, contact_map.yaml or "
                     "quarter_vehicle_comfort.yaml")


def run(args) -> int:
    if not getattr(args, "all", False):
        return _run_one(args)
    if args.page is not None or args.table is not None or args.name != "paper_claim":
        raise UsageError("claim: --all takes no NAME, --page or --table (each study goes to its default pages)")
    studies = sorted(p.stem for p in Path("claims").glob("*.csv"))
    if not studies:
        raise UsageError("claim: --all: no claims/NAME.csv in the current folder; run it from a clone's root")
    worst = 0
    for name in studies:
        code = _run_one(argparse.Namespace(**{**vars(args), "name": name}), quiet=True)
        print(f"{name}: {'current' if code == 0 else 'differs'}" if args.check else f"{name}: written")
        worst = max(worst, code)
    return worst


def _run_one(args, quiet: bool = False) -> int:
    from suspension.analysis.claim import current_block, replace_block
    from suspension.study.store.reading import read_results, results_folder

    folder = results_folder(check_name(args.name, "claim: NAME"), args.results)
    if not (folder / "runs.parquet").is_file():
        raise UsageError(f"claim: no results at {folder / 'runs.parquet'}; run `suspension run {args.name}` first")
    if args.page is not None:  # a page given is judged before any result is read
        _readme(Path(args.page).expanduser())
        if not args.check:
            check_target(Path(args.page).expanduser(), "claim: --page")
    csv = Path(args.table).expanduser() if args.table else Path("claims") / f"{args.name}.csv"
    runs = read_results(folder)[0]
    default_page, table, page, front_page, others = _blocks(args.name, folder, runs)
    readme = Path(args.page or default_page).expanduser()
    # (path, blocks, required, option): the main page must exist and hold its table's markers;
    # the README (at its default place) and the other pages are left out when absent
    pages = [(readme, page, True, "--page"), (Path(args.front).expanduser(), front_page, args.front != FRONT, "--front")]
    pages += [(Path(path), blocks, False, "") for path, blocks in others.items()]
    texts: dict[Path, str] = {}   # by resolved path: two options naming one file read and write it once
    given: dict[Path, Path] = {}   # the path as given, which is what is checked and written
    wanted: dict[Path, dict] = {}
    for path, blocks, required, option in pages:
        if not blocks:
            continue
        if not required and path != readme and not path.exists():
            print(f"claim: no {path} here; its blocks are not written", file=sys.stderr)
            continue
        key = path.resolve()
        if key not in texts:
            texts[key], given[key] = _readme(path, option or str(path)), path
            if not args.check:
                check_target(path, f"claim: {option or path}")
        wanted.setdefault(key, {}).update(_markers(path, texts[key], blocks, required=path == readme))
    if not args.check:
        check_target(csv, "claim: --table")
    if not quiet:
        print(next(iter(page.values())), end="")
    if args.check:
        return 0 if all(current_block(texts[k], m) == b for k, blocks in wanted.items() for m, b in blocks.items()) else 1
    # full precision: the blocks read back from this file must round exactly as from the results
    write_file(csv, table.to_csv(index=False).encode(), "claim: --table")
    for key, blocks in wanted.items():
        text = texts[key]
        for marker, block in blocks.items():
            text = replace_block(text, block, marker)
        write_file(given[key], text.encode(), f"claim: {given[key]}")
    return 0
