"""suspension claim: the documentation's result blocks from a study's results.

Which blocks a study has, and on which pages, is :mod:`suspension.api.claim`'s: a
paper_claim study's table and findings on ``docs/explanations/paper-claim.md``
(``--page``; ``--readme`` is its older name) and its paragraph in the README
(``--front``), a contact map's table and findings, a comfort study's table on
``docs/explanations/ride-comfort.md`` and its README sentence, a Saltelli study's Sobol
block on ``docs/explanations/studies.md``. Each table's numbers
are kept in ``claims/NAME.csv`` in the current folder, and a test compares every
block with what that table gives.
"""
from __future__ import annotations

import argparse

from suspension.api.claim import COMFORT_PAGE, FRONT, PAGE, SOBOL_PAGE
from suspension.core.errors import UsageError

HELP = ("rewrite the docs' result blocks of a study (paper_claim: the table and findings on the docs page and "
        "the README's paragraph; contact_map: its table and findings; a comfort study: its table and the README's "
        "sentence; a Saltelli study: its Sobol block on the studies page) and its table, claims/NAME.csv, from results/NAME; --all: every study with a claims/NAME.csv")


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("name", nargs="?", default="paper_claim", metavar="NAME",
                   help="study name (results/NAME), default paper_claim")
    p.add_argument("--results", metavar="DIR",
                   help="folder holding the study results (default: $SUSPENSION_RESULTS, else ./results)")
    p.add_argument("--page", "--readme", dest="page", metavar="FILE",
                   help=f"file with the table's markers (default {PAGE} for paper_claim, {COMFORT_PAGE} for a "
                        f"comfort study, {SOBOL_PAGE} for a Saltelli study)")
    p.add_argument("--front", default=FRONT, metavar="FILE",
                   help=f"file with the summary's two markers (default {FRONT})")
    p.add_argument("--table", metavar="FILE.csv",
                   help="where the block's numbers are kept (default claims/NAME.csv in the current folder)")
    p.add_argument("--check", action="store_true", help="write nothing; exit 1 when a block of either page differs")
    p.add_argument("--all", action="store_true",
                   help="every study that has a claims/NAME.csv here, each to its default pages (with --check: "
                        "exit 1 when any block differs)")


def run(args: argparse.Namespace) -> int:
    from suspension.api.claim import claimed_studies

    if not getattr(args, "all", False):
        return _run_one(args, args.name)
    if args.page is not None or args.table is not None or args.name != "paper_claim":
        raise UsageError("claim: --all takes no NAME, --page or --table (each study goes to its default pages)")
    worst = 0
    for name in claimed_studies():
        code = _run_one(args, name, quiet=True)
        print(f"{name}: {'current' if code == 0 else 'differs'}" if args.check else f"{name}: written")
        worst = max(worst, code)
    return worst


def _run_one(args: argparse.Namespace, name: str, quiet: bool = False) -> int:
    """One study's blocks: printed (the table's) unless ``quiet``, compared (``--check``: 1 when one differs) or written."""
    from suspension.api.claim import claim

    found = claim(name, args.results, args.page, args.front, args.table, check=args.check)
    if not quiet:
        print(found.block, end="")
    if args.check:
        return 0 if found.up_to_date else 1
    found.write()
    return 0
