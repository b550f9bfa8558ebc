"""studies/eccentric_sobol.yaml: most samples assemble, as its comment says (measured, not hoped)."""
from __future__ import annotations

import numpy as np

from suspension import kinetostatics
from suspension.study.design import check as design_check
from suspension.study.run import plan


def test_eccentric_sobol_mostly_assembles():
    study, points = design_check.load("eccentric_sobol")
    assert study.design["method"] == "saltelli" and study.responses == ["wheel_acc_max_ms2", "kin_max_error_pct"]
    rows = plan.plan(study, points)
    ok = np.array([not r["status"] and kinetostatics.check(r["params"]).feasible for r in rows])
    assert ok.sum() == 253 and ok.size == 256, "update the study's comment with the new fraction"
    blocks = ok.reshape(16, -1).all(axis=1)
    assert blocks.sum() == 14, "complete Saltelli blocks, as the comment says"
