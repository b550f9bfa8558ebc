"""studies/eccentric_tolerances.yaml: the README's probabilities, recomputed from the kinetostatics alone.

Each draw's wheel-load error is computed here as the study computes it (the
pre-pass curve on the 2 mm grid against the reference's, ``kin_error``), without
the runner, the store or the wheel columns: an independent path to the same counts.
"""
from __future__ import annotations

import pytest

from suspension.study import curve_records, design_check, kin_error, plan


@pytest.mark.slow
def test_the_readme_counts_of_breaking_the_wheel_load_band():
    study, points = design_check.load("eccentric_tolerances")
    reference = kin_error.reference_curve(study)
    rows = [r for r in plan.plan(study, points[:3]) if r["sample"] >= 0]
    broken = {0: 0, 1: 0, 2: 0}
    for r in rows:
        assert not r["status"], "every draw of these widths is within its keys' ranges"
        reason, curve = curve_records.judged_curve(r["params"])
        assert reason is None, "every draw of these widths assembles and moves over its travel"
        broken[r["point"]] += kin_error.max_error_pct(reference, curve) > 3.8
    # README, "Tolerance studies": 53.5 %, 0.78 % and 1.95 % of 256 draws
    assert broken == {0: 137, 1: 2, 2: 5}
