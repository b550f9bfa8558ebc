"""MkDocs hook: the reference tables written from the code at every build.

A page asks for a table with a line ``<!-- generated: NAME -->``; the hook
replaces it with the markdown of ``NAME`` (see :data:`SECTIONS`). An unknown
name fails the build, so a page cannot ask for a table that is not made.
The tables come from the schema objects, the argparse parsers and
``suspension.core.names`` (the ``ref_*`` modules beside this one), so they cannot
drift from what the package accepts and prints.
"""
from __future__ import annotations

import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import ref_cli  # noqa: E402
import ref_keys  # noqa: E402
import ref_metrics  # noqa: E402

SECTIONS = {**ref_keys.SECTIONS, **ref_cli.SECTIONS, **ref_metrics.SECTIONS}
MARKER = re.compile(r"^<!-- generated: ([\w-]+) -->$", re.M)


def expand(markdown: str, where: str = "page") -> str:
    """``markdown`` with every ``<!-- generated: NAME -->`` line replaced by its table."""
    def one(match: re.Match) -> str:
        name = match.group(1)
        if name not in SECTIONS:
            raise KeyError(f"{where}: unknown generated section {name!r}; known: {', '.join(sorted(SECTIONS))}")
        return SECTIONS[name]()

    return MARKER.sub(one, markdown)


def on_page_markdown(markdown, page, config, files):  # noqa: ARG001 -- the MkDocs hook signature
    return expand(markdown, page.file.src_path)
