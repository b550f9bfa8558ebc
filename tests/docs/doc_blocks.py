"""Run a documentation page's code blocks in order, as a reader would, in one folder.

The convention the pages follow (docs/index.md says it too):

- ```` ```python ```` blocks run in one namespace per page (later blocks use earlier names);
- ```` ```sh ```` blocks run line by line in bash (``set -euo pipefail``) with the test's
  ``suspension`` first on the PATH; a line that fails fails the page;
- ```` ```yaml title="PATH" ```` blocks are written to ``PATH`` (relative to the folder)
  before the blocks after them run, so a study a page shows is the study it runs;
- ```` ```shell ````, ```` ```py ````, ```` ```text ````, ```` ```yaml ```` without a title and
  other languages are shown only (commands for a clone such as ``make``, code that needs a
  batch system, printed output).
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

DOCS = Path(__file__).resolve().parents[2] / "docs"
_FENCE = re.compile(r'^```(\w+)([^\n]*)\n(.*?)^```\s*$', re.S | re.M)
_TITLE = re.compile(r'title="([^"]+)"')


@dataclass
class Block:
    language: str
    title: str | None
    code: str
    line: int


def blocks(text: str) -> list[Block]:
    """The fenced blocks of a markdown text, with the line each starts on."""
    out = []
    for m in _FENCE.finditer(text):
        title = _TITLE.search(m.group(2))
        out.append(Block(m.group(1), title.group(1) if title else None, m.group(3),
                         text.count("\n", 0, m.start()) + 1))
    return out


def runnable(text: str) -> list[Block]:
    return [b for b in blocks(text) if b.language in ("python", "sh") or (b.language == "yaml" and b.title)]


def run_page(page: str, folder: Path, namespace: dict | None = None) -> dict:
    """Run every runnable block of ``docs/PAGE`` in ``folder`` (the caller's cwd); return the namespace."""
    return run_text((DOCS / page).read_text(encoding="utf-8"), f"docs/{page}", folder, namespace)


def run_text(text: str, name: str, folder: Path, namespace: dict | None = None) -> dict:
    """Run the runnable blocks of a markdown ``text``; a failing one raises AssertionError naming ``name:line``."""
    namespace = {} if namespace is None else namespace
    env = dict(os.environ, PATH=f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}")
    env.pop("SUSPENSION_RESULTS", None)
    for b in runnable(text):
        where = f"{name}:{b.line}"
        if b.language == "yaml":
            target = folder / b.title
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(b.code, encoding="utf-8")
        elif b.language == "sh":
            r = subprocess.run(["bash", "-euo", "pipefail", "-c", b.code], cwd=folder, env=env,
                               capture_output=True, text=True, timeout=900)
            assert r.returncode == 0, f"{where}: sh block exited {r.returncode}\n{b.code}\n{r.stdout[-2000:]}{r.stderr[-3000:]}"
        else:
            try:
                exec(compile(b.code, where, "exec"), namespace)
            except Exception as err:  # name the page and line, not this helper's
                raise AssertionError(f"{where}: python block failed: {type(err).__name__}: {err}\n{b.code}") from err
    return namespace
