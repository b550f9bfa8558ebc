"""The documentation's result blocks from a study's results (``suspension claim``).

Three kinds of study have blocks. A contact map (``contact_map``: ramp x speed): its table
and findings in ``docs/explanations/paper-claim.md`` between ``<!-- contact_map -->`` and
``<!-- contact_map:findings -->`` lines. ``paper_claim`` (the factors of studies/paper_claim.yaml):
its table in ``docs/explanations/paper-claim.md`` between two ``<!-- paper_claim -->``
lines, its findings in words between two ``<!-- paper_claim:findings -->`` lines, and the
README's paragraph on what the comparison shows between two ``<!-- paper_claim:summary -->``
lines. A comfort study (a free frame with the reference, the eccentric and
``eccentric_match_wheel``): its table in ``docs/explanations/ride-comfort.md`` between
``<!-- comfort:NAME -->`` lines and the README's sentence between
``<!-- comfort:NAME:summary -->`` lines. A Saltelli study (``eccentric_sobol_10k``): what
drives its responses, in ``docs/explanations/studies.md`` between two ``<!-- sobol_claim -->``
lines. Each table's numbers are kept in
``claims/NAME.csv``, and a test compares every block with what that table gives.
Light at import: the CLI reads the page names for its help.
"""
from __future__ import annotations

import sys
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

from suspension.core.errors import UsageError

if TYPE_CHECKING:
    import pandas as pd

#: The pages that hold the blocks, relative to a clone's root (where `suspension claim` is run).
PAGE = "docs/explanations/paper-claim.md"
MODEL_PAGE = "docs/explanations/model.md"
COMFORT_PAGE = "docs/explanations/ride-comfort.md"
SOBOL_PAGE = "docs/explanations/studies.md"
FRONT = "README.md"
#: Largest page read (a docs page is text of some kilobytes; a bigger file is not one).
MAX_PAGE_BYTES = 4 * 1024 * 1024


@dataclass
class Claim:
    """A study's blocks, made from its results, and the pages and table they belong in.

    Attributes
    ----------
    study : str
    table : pandas.DataFrame
        The blocks' numbers.
    block : str
        The main page's first block (its table), what ``suspension claim`` prints.
    csv : Path
        Where the numbers are kept.
    texts : dict
        Each page's text now, by resolved path; ``given`` the path as given (what is written),
        ``wanted`` the blocks each page should hold, by marker.
    """

    study: str
    table: "pd.DataFrame"
    block: str
    csv: Path
    texts: dict[Path, str]
    given: dict[Path, Path]
    wanted: dict[Path, dict[str, str]]

    @property
    def up_to_date(self) -> bool:
        """Whether every page's blocks already read as the results give them."""
        from suspension.analysis.claim import current_block

        return all(current_block(self.texts[k], m) == b for k, blocks in self.wanted.items() for m, b in blocks.items())

    def write(self) -> None:
        """Write the table to :attr:`csv`, then each page with its blocks replaced (each file whole or not at all)."""
        from suspension.analysis.claim import replace_block
        from suspension.core.out_files import write_file

        # full precision: the blocks read back from this file must round exactly as from the results
        write_file(self.csv, self.table.to_csv(index=False).encode(), "claim: --table")
        for key, blocks in self.wanted.items():
            text = self.texts[key]
            for marker, block in blocks.items():
                text = replace_block(text, block, marker)
            write_file(self.given[key], text.encode(), f"claim: {self.given[key]}")


def claim(study: str = "paper_claim", results: str | Path | None = None, page: str | Path | None = None,
          front: str | Path = FRONT, table: str | Path | None = None, *, check: bool = False,
          notes: TextIO | None = None) -> Claim:
    """A study's documentation blocks from its results, checked against the pages they belong in.

    Parameters
    ----------
    study : str
        The study's name (``results/NAME``): a paper_claim, contact map or comfort study.
    results : str or Path, optional
        Root of the results; default ``$SUSPENSION_RESULTS``, else ``./results``.
    page : str or Path, optional
        The file with the table's markers; default the study kind's page (:data:`PAGE`, :data:`COMFORT_PAGE`).
    front : str or Path
        The file with the summary's markers (default :data:`FRONT`; left out when absent there).
    table : str or Path, optional
        Where the numbers are kept (default ``claims/NAME.csv``).
    check : bool
        Only compare: the pages and the table are not checked as targets to write.
    notes : file, optional
        Where a block left out (its page or markers absent) is said; default stderr.

    Returns
    -------
    Claim
        :meth:`Claim.write` writes it; :attr:`Claim.up_to_date` compares it.

    >>> from suspension.api.claim import claim
    >>> claim("leyni")
    Traceback (most recent call last):
    ...
    suspension.core.errors.UsageError: claim: results/leyni: not a paper_claim study ...
    """
    from suspension.core.out_files import check_target
    from suspension.core.safe_io import check_name
    from suspension.study.store.reading import read_results, results_folder

    stream = sys.stderr if notes is None else notes
    folder = results_folder(check_name(study, "claim: NAME"), results)
    if not (folder / "runs.parquet").is_file():
        raise UsageError(f"claim: no results at {folder / 'runs.parquet'}; run `suspension run {study}` first")
    texts: dict[Path, str] = {}   # by resolved path: two options naming one file read and write it once
    given: dict[Path, Path] = {}   # the path as given, which is what is checked and written
    if page is not None:  # a page given is judged before any result is read
        path = Path(page).expanduser()
        texts[path.resolve()], given[path.resolve()] = _page_text(path), path
        if not check:
            check_target(path, "claim: --page")
    csv = Path(table).expanduser() if table else Path("claims") / f"{study}.csv"
    runs, manifest = read_results(folder)[:2]
    default_page, numbers, page_blocks, front_blocks, others = _blocks(study, folder, runs, manifest or {})
    main = Path(page or default_page).expanduser()
    # (path, blocks, required, option): the main page must exist and hold its table's markers;
    # the README (at its default place) and the other pages are left out when absent
    pages = [(main, page_blocks, True, "--page"), (Path(front).expanduser(), front_blocks, front != FRONT, "--front")]
    pages += [(Path(path), blocks, False, "") for path, blocks in others.items()]
    wanted: dict[Path, dict[str, str]] = {}
    for path, blocks, required, option in pages:
        if not blocks:
            continue
        if not required and path != main and not path.exists():
            print(f"claim: no {path} here; its blocks are not written", file=stream)
            continue
        key = path.resolve()
        if key not in texts:
            texts[key], given[key] = _page_text(path, option or str(path)), path
            if not check:
                check_target(path, f"claim: {option or path}")
        wanted.setdefault(key, {}).update(_markers(path, texts[key], blocks, path == main, stream))
    if not check:
        check_target(csv, "claim: --table")
    return Claim(study, numbers, next(iter(page_blocks.values())), csv, texts, given, wanted)


def claimed_studies() -> list[str]:
    """The studies with a ``claims/NAME.csv`` in the current folder (``suspension claim --all``).

    >>> from suspension.api.claim import claimed_studies
    >>> claimed_studies()
    Traceback (most recent call last):
    ...
    suspension.core.errors.UsageError: claim: --all: no claims/NAME.csv in the current folder; run it from a clone's root
    """
    studies = sorted(p.stem for p in Path("claims").glob("*.csv"))
    if not studies:
        raise UsageError("claim: --all: no claims/NAME.csv in the current folder; run it from a clone's root")
    return studies


def _page_text(path: Path, option: str = "--page") -> str:
    if not path.is_file():
        raise UsageError(f"claim: {option}: no file {path}")
    if path.stat().st_size > MAX_PAGE_BYTES:
        raise UsageError(f"claim: {option} {path}: larger than {MAX_PAGE_BYTES // 2**20} MB; not a docs page")
    try:
        return path.read_text(encoding="utf-8")
    except UnicodeDecodeError as err:
        raise UsageError(f"claim: {option} {path}: not UTF-8 text (byte {err.start}); give the docs page") from None


def _markers(path: Path, text: str, blocks: dict[str, str], required: bool, notes: TextIO) -> dict[str, str]:
    """The blocks whose markers ``text`` holds; each must be there exactly twice or not at all.

    The first block of a required page (the table) must be there; a page without the other
    blocks' markers (notes of one's own with just the table) gets only those it has.
    """
    kept = {}
    for i, (marker, block) in enumerate(blocks.items()):
        count = text.count(marker)
        if count == 0 and not (required and i == 0):
            print(f"claim: {path}: no {marker} lines; that block is not written", file=notes)
            continue
        if count != 2:
            raise UsageError(f"claim: {path}: needs exactly two {marker} lines, found {count}")
        kept[marker] = block
    return kept


def _blocks(name: str, folder: Path, runs: "pd.DataFrame", manifest: dict) -> tuple[
        str, "pd.DataFrame", dict[str, str], dict[str, str], dict[str, Any]]:
    """(default page, the table, its page blocks, its front blocks, other pages' blocks), for the study's kind.

    Blocks are by marker; the other pages (a page of the docs beside the main one) by path.
    """
    from suspension.analysis import claim, comfort_claim, contact_claim, contact_map

    from suspension.study.store.reading import resolved_study

    study = resolved_study(manifest)
    design = study.get("design") or {}
    if design.get("method") == "saltelli":
        return _sobol_blocks(name, folder, runs, design, list(study.get("responses") or []))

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


def _sobol_blocks(name: str, folder: Path, runs: "pd.DataFrame", design: dict,
                  responses: list[str]) -> tuple[str, "pd.DataFrame", dict[str, str], dict[str, str], dict[str, Any]]:
    """A Saltelli study's Sobol table (kept to 6 significant digits, as the block reads it) and its block."""
    import io

    import pandas as pd

    from suspension.analysis import sobol_claim
    from suspension.analysis.table import AnalysisError

    if not responses:
        raise UsageError(f"claim: {folder}: the manifest names no responses to analyse")
    try:
        table = sobol_claim.sobol_table(runs, design, responses)
    except AnalysisError as err:
        raise UsageError(f"claim: {folder}: {err}") from None
    # The block is made from the numbers as claims/NAME.csv keeps them, so the test reading the
    # file back gets the very block.
    table = pd.read_csv(io.StringIO(table.to_csv(index=False, float_format="%.6g")))
    return SOBOL_PAGE, table, {sobol_claim.MARKER: sobol_claim.markdown_block(table, name)}, {}, {}
