"""The pivot raise of studies/swingarm_pivot.yaml: a re-placed linkage, and the shipped rows that say it."""
from __future__ import annotations

import math

import numpy as np
import pytest

from suspension import kinetostatics
from suspension.core import folders
from suspension.config.templates import load_suspension
from suspension.core.yamlio import load_yaml
from suspension.kinetostatics import chain_drive
from suspension.kinetostatics.pivot_move import moved_pivot

RAISES_MM = (-10.0, 0.0, 10.0, 20.0, 30.0)
SPROCKET_X_MM = (60.0, 80.0)
MEMBERS = ("reference", "eccentric")


def _expected_rows() -> list[dict]:
    params = {n: load_suspension(n).params for n in MEMBERS}
    rows = []
    for d in RAISES_MM:
        for x in SPROCKET_X_MM:
            row = {}
            for n in MEMBERS:
                row.update({f"{n}.{k}": v for k, v in moved_pivot(params[n], d).items()})
                row[f"{n}.chain.sprocket_x_mm"] = x
            rows.append(row)
    return rows


def test_the_shipped_study_rows_are_the_moved_pivot():
    rows = load_yaml(folders.shipped("studies", "swingarm_pivot.yaml"))["design"]["rows"]
    expected = _expected_rows()
    text = "\n".join("    - {" + ", ".join(f"{k}: {v!r}" for k, v in r.items()) + "}" for r in expected)
    assert [dict(r) for r in rows] == expected, "studies/swingarm_pivot.yaml rows should be:\n" + text


def _points(params: dict) -> dict[str, np.ndarray]:
    """O, the extended axle B, C and the frame points of a template's linkage."""
    from suspension.kinetostatics.swingarm import axle_extended_mm

    out = {"O": np.zeros(2), "B": axle_extended_mm(params["swingarm.length_mm"], params["travel.wo_extended_mm"]),
           "C": np.array([params["swingarm.C_x_mm"], params["swingarm.C_y_mm"]])}
    for k in params:
        if k.startswith("frame.") and k.endswith("_x_mm"):
            out[k] = np.array([params[k], params[k[:-5] + "_y_mm"]])
    return out


@pytest.mark.parametrize("name", MEMBERS)
@pytest.mark.parametrize("d", [-10.0, 25.0])
def test_the_linkage_is_the_same_linkage_turned(name, d):
    """Every distance between linkage points at full extension is kept (a rigid turn about O), so the
    extended shock length is the same; the axle is d lower relative to the pivot and so is the sprocket."""
    p = load_suspension(name).params
    q = dict(p, **moved_pivot(p, d))
    a, b = _points(p), _points(q)
    for i in a:
        for j in a:
            assert np.hypot(*(b[i] - b[j])) == pytest.approx(np.hypot(*(a[i] - a[j])), abs=2e-6), (i, j)
    # Turned, not mirrored: the signed angle from B to C about O is kept.
    def angle(pts):
        (bx, by), (cx, cy) = pts["B"], pts["C"]
        return math.atan2(bx * cy - by * cx, bx * cx + by * cy)
    assert angle(b) == pytest.approx(angle(a), abs=1e-8)
    assert q["travel.wo_extended_mm"] == p["travel.wo_extended_mm"] - d
    assert q["chain.sprocket_y_mm"] == p["chain.sprocket_y_mm"] - d
    assert kinetostatics.solve(q, [0.0])["extended_length_mm"] == pytest.approx(
        kinetostatics.solve(p, [0.0])["extended_length_mm"], abs=1e-5)


def test_a_higher_pivot_gives_more_anti_squat():
    """Foale: raising the pivot raises the swing-arm line and the squat point."""
    p = load_suspension("reference").params
    tire = {"radius_m": 0.320, "vertical.stiffness_N_per_m": 160000.0}
    values = []
    for d in RAISES_MM:
        q = dict(p, **moved_pivot(p, d))
        values.append(chain_drive.drive_quantities(q, tire, kinetostatics.sag_mm(q))["anti_squat_sag_pct"])
    assert np.all(np.diff(values) > 10.0)


def test_no_raise_is_no_change_and_the_arm_has_a_reach():
    p = load_suspension("eccentric").params
    assert all(p[k] == v for k, v in moved_pivot(p, 0.0).items())
    with pytest.raises(ValueError, match="out of the arm's reach"):
        moved_pivot(p, 500.0)
