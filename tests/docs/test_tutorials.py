"""The getting-started page and the tutorials run end to end, each in an empty folder.

Every runnable block of a page (see :mod:`doc_blocks`) runs in order against the
installed package, from a fresh temporary folder, as a reader who copies the page
would run it; the numbers a page quotes are checked by its own ``assert`` lines.
The pages run real multibody studies, so they are slow tests (``make test-slow``).
"""
from __future__ import annotations

import pytest
from doc_blocks import DOCS, blocks, run_page, run_text

PAGES = ["getting-started.md", "tutorials/paper-comparison.md", "tutorials/first-doe-study.md",
         "tutorials/sobol-sensitivity.md", "tutorials/optimisation.md",
         "tutorials/ride-comfort.md",
         "tutorials/dask-cluster.md", "tutorials/nightly.md"]


def test_every_tutorial_in_the_nav_is_run_here():
    tutorials = sorted(str(p.relative_to(DOCS)) for p in (DOCS / "tutorials").glob("*.md"))
    assert set(tutorials) <= set(PAGES), f"tutorials not run by this test: {set(tutorials) - set(PAGES)}"


@pytest.mark.parametrize("page", PAGES)
def test_page_has_runnable_blocks(page):
    assert sum(b.language in ("python", "sh") for b in blocks((DOCS / page).read_text())) >= 2


@pytest.mark.slow
@pytest.mark.parametrize("page", PAGES)
def test_page_runs_end_to_end(page, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("SUSPENSION_RESULTS", raising=False)
    run_page(page, tmp_path)


def test_blocks_run_in_order_and_a_failing_one_names_its_line(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    text = ('# probe\n\n```yaml title="sub/x.yaml"\na: 1\n```\n\n```sh\ntest -f sub/x.yaml\necho hi > out.txt\n```\n\n'
            '```python\nx = open("out.txt").read()\n```\n\n```shell\nfalse\n```\n')
    assert run_text(text, "probe.md", tmp_path)["x"] == "hi\n"  # the shell block is shown, not run
    with pytest.raises(AssertionError, match=r"probe.md:3: sh block exited 1"):
        run_text("# probe\n\n```sh\ntrue\nfalse\n```\n", "probe.md", tmp_path)
    with pytest.raises(AssertionError, match=r"probe.md:3: python block failed: AssertionError"):
        run_text("# probe\n\n```python\nassert 1 == 2\n```\n", "probe.md", tmp_path)
