"""The README's and the reference pages' Python examples run, in an empty folder, against small studies.

Every ```python block of README.md, then of each page of :data:`DOC_PAGES` (the
documentation pages that explain rather than teach; the tutorials have their own
test, tests/docs/test_tutorials.py), is executed in order in one namespace
(later blocks may use earlier names), from a temporary folder holding the
results of the shipped ``leyni`` study and of small copies of
``spring_rate_speed`` and ``comfort_random_road``, the studies the examples read.
"""
from __future__ import annotations

import io
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
#: Documentation pages whose Python examples this test runs (after the README's, in one namespace).
DOC_PAGES = ["api/facade.md", "explanations/model.md", "explanations/result-store.md",
             "explanations/ride-comfort.md"]
BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)

#: A small stand-in for the shipped spring_rate_speed study: same factors, 2 x 2 points, one suspension
#: varied, so that main effects have two levels of each factor and the example runs in a few seconds.
SMALL_STUDY = """\
description: README example stand-in for spring_rate_speed.
suspensions: [reference, eccentric]
scenario: leyni
design:
  method: full_factorial
  factors:
    eccentric.spring.rate_N_per_mm: [85.0, 95.0]
    scenario.speed_kmh: [40, 50]
"""

#: A small stand-in for comfort_random_road: both suspensions, one class and one speed factor level
#: each of two, 2 replicate roads of 30 m, so replicate_summary has pairs to compare.
SMALL_COMFORT = """\
description: README example stand-in for comfort_random_road.
suspensions: [reference, eccentric]
scenario: {template: random_road_a, set: {road.length_m: 30.0}}
solver: {bump_step_s: 0.002}
design:
  method: full_factorial
  replicates: 2
  factors:
    scenario.speed_kmh: [90]
    scenario.road.class: [A, B]
"""


def blocks(path: Path = README) -> list[str]:
    return BLOCK.findall(path.read_text(encoding="utf-8"))


def test_the_readme_has_python_examples():
    assert len(blocks()) >= 1


def test_readme_python_blocks_run(tmp_path, monkeypatch):
    import suspension as s

    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("SUSPENSION_RESULTS", raising=False)
    (tmp_path / "studies").mkdir()
    (tmp_path / "studies" / "spring_rate_speed.yaml").write_text(SMALL_STUDY)
    (tmp_path / "studies" / "comfort_random_road.yaml").write_text(SMALL_COMFORT)
    for study in ("leyni", "spring_rate_speed", "comfort_random_road"):
        s.run_study(study, executor="serial", progress=io.StringIO())
    namespace: dict = {}
    for path in [README, *(ROOT / "docs" / page for page in DOC_PAGES)]:
        name = path.relative_to(ROOT)
        for i, code in enumerate(blocks(path)):
            try:
                exec(compile(code, f"{name} python block {i + 1}", "exec"), namespace)
            except Exception as err:  # name the block, not this test's line
                pytest.fail(f"{name} python block {i + 1} failed: {type(err).__name__}: {err}\n{code}")


@pytest.mark.parametrize("page", DOC_PAGES)
def test_each_doc_page_has_python_examples(page):
    assert blocks(ROOT / "docs" / page), f"docs/{page} has no python block: drop it from DOC_PAGES"
