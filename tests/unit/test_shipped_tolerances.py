"""studies/eccentric_tolerances.yaml: the probabilities of docs/explanations/tolerances.md, recomputed from the kinetostatics alone.

Each draw's wheel-load error is computed here as the study computes it (the
pre-pass curve on the 2 mm grid against the reference's, ``kin_error``), without
the runner, the store or the wheel columns: an independent path to the same counts.
"""
from __future__ import annotations

from pathlib import Path

import pytest

from suspension.study.store import curve_records
from suspension.study.design import check as design_check
from suspension.study.store import kin_error
from suspension.study.run import plan

PAGE = Path(__file__).resolve().parents[2] / "docs" / "explanations" / "tolerances.md"


@pytest.mark.slow
def test_the_page_counts_of_breaking_the_wheel_load_band():
    study, points = design_check.load("eccentric_tolerances")
    reference = kin_error.reference_curve(study)
    rows = [r for r in plan.plan(study, points[:3]) if r["sample"] >= 0]
    broken = {0: 0, 1: 0, 2: 0}
    for r in rows:
        assert not r["status"], "every draw of these widths is within its keys' ranges"
        reason, curve = curve_records.judged_curve(r["params"])
        assert reason is None, "every draw of these widths assembles and moves over its travel"
        broken[r["point"]] += kin_error.max_error_pct(reference, curve) > 3.8
    # the page, "The shipped study": 53.5 %, 0.78 % and 1.95 % of 256 draws
    assert broken == {0: 137, 1: 2, 2: 5}


def test_the_page_quotes_those_counts_as_percentages_of_256_draws():
    text = PAGE.read_text(encoding="utf-8")
    for count, quoted in {137: "53.5", 2: "0.78", 5: "1.95"}.items():  # the counts the test above holds
        assert f"{100 * count / 256:.{len(quoted.split('.')[1])}f}" == quoted
        assert f"{quoted} %" in text, f"{PAGE.name} should quote {count} of 256 draws as {quoted} %"
