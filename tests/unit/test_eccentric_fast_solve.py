"""The fast eccentric solver (issue 24) against the solver it replaced (tests/frozen_eccentric_scan.py).

Same curves: positions within 1e-9 mm, wheel load and lever within 1e-9
relative, over the whole travel, on the shipped geometry and on 50 random
closing ones from the eccentric_sobol box; same sag. Same verdict (feasible,
reason, WT) on every sample of the shipped eccentric_sobol and
eccentric_geometry_lhs designs, on the feasibility check's 1 mm grid and on
the study pre-pass's 2 mm grid. Both tolerances are far above the round-off
of either solver (~1e-13 mm) and far below anything a curve or a verdict
could show.
"""
from __future__ import annotations

import contextlib
import json
import os
import sys
from pathlib import Path

import numpy as np
import pytest

from suspension import kinetostatics
from suspension.config.templates import load_suspension
from suspension.core.errors import InfeasibleError
from suspension.kinetostatics import eccentric, eccentric_loop, eccentric_scan
from suspension.study.store import curve_records
from suspension.study.design import check as design_check
from suspension.study.run import plan

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import frozen_eccentric_scan as frozen  # noqa: E402

POSITION_MM = 1e-9
RELATIVE = 1e-9
#: The wheel rate has a central difference of the lever (h = 1e-3 mm) in it: round-off
#: of ~1e-16 in dl/dWO becomes ~1e-13 / 2e-3 there, so it gets a looser, still tight, bound.
RATE_RELATIVE = 1e-7
GEOMETRY = ("geometry.CH_mm", "geometry.DH_mm", "geometry.DE_mm", "geometry.EF_mm", "geometry.FG_mm",
            "geometry.omega_deg")
VERDICTS = Path(__file__).resolve().parents[1] / "data" / "eccentric_design_verdicts.json"
SOBOL_BOX = {  # studies/eccentric_sobol.yaml's factors
    "geometry.CH_mm": (56.0, 58.0), "geometry.DH_mm": (35.0, 37.0), "geometry.DE_mm": (257.5, 259.5),
    "geometry.EF_mm": (42.0, 46.0), "geometry.FG_mm": (7.5, 10.0), "geometry.omega_deg": (80.0, 90.0),
    "spring.rate_N_per_mm": (80.0, 100.0),
}


@contextlib.contextmanager
def old_solver():
    """kinetostatics with the 2026-12-22 eccentric solver in place of today's."""
    today = eccentric.solve
    eccentric.solve = lambda p, wt, span_mm=None: frozen.solve(p, wt)
    kinetostatics.forget()  # no remembered sag of either solver crosses over
    try:
        yield
    finally:
        eccentric.solve = today
        kinetostatics.forget()


def _agree(params: dict, step_mm: float = 1.0) -> None:
    new = kinetostatics.solve(params, step_mm=step_mm)
    with old_solver():
        old = kinetostatics.solve(params, step_mm=step_mm)
    assert old["points"].keys() == new["points"].keys()
    for name, xy in old["points"].items():
        assert np.abs(new["points"][name] - xy).max() < POSITION_MM, name
    for key in ("shock_length_mm", "dl_dwo", "lever_ratio", "spring_force_N", "wheel_load_N"):
        assert np.abs(new[key] / old[key] - 1.0).max() < RELATIVE, key
    assert np.abs(new["wheel_rate_N_per_mm"] / old["wheel_rate_N_per_mm"] - 1.0).max() < RATE_RELATIVE
    assert np.abs(new["psi_rad"] - old["psi_rad"]).max() < 1e-12
    assert np.abs(new["transmission_deg"] - old["transmission_deg"]).max() < 1e-9
    sag_new, rate_new = kinetostatics.sag_and_rate(params)
    with old_solver():
        sag_old, rate_old = kinetostatics.sag_and_rate(params)
    assert sag_new == pytest.approx(sag_old, abs=POSITION_MM)
    assert rate_new == pytest.approx(rate_old, rel=RATE_RELATIVE)


def test_shipped_geometry_same_curves():
    params = load_suspension("eccentric").params
    _agree(params)
    _agree(params, step_mm=0.25)


def test_fifty_random_closing_geometries_same_curves():
    base = load_suspension("eccentric").params
    rng = np.random.default_rng(24)
    closing = 0
    for _ in range(200):
        params = {**base, **{k: float(rng.uniform(lo, hi)) for k, (lo, hi) in SOBOL_BOX.items()}}
        with old_solver():
            try:
                kinetostatics.solve(params)
            except InfeasibleError:
                continue
        _agree(params)
        closing += 1
        if closing == 50:
            break
    assert closing == 50


def _design_samples() -> list[dict]:
    """Every sample of the two shipped designs, as its geometry values (the template fills the rest)."""
    out = []
    for name in ("eccentric_sobol", "eccentric_geometry_lhs"):
        study, points = design_check.load(name)
        out += [{"study": name, **{k: r["params"][k] for k in GEOMETRY}}
                for r in plan.plan(study, points) if not r["status"]]
    return out


def _verdicts(samples: list[dict]) -> list[list]:
    """[feasible, reason, WT] of ``kinetostatics.check`` and the pre-pass's reason (2 mm grid) per sample."""
    base = load_suspension("eccentric").params
    out = []
    for sample in samples:
        params = {**base, **{k: sample[k] for k in GEOMETRY}}
        verdict = kinetostatics.check(params)
        out.append([verdict.feasible, verdict.reason, verdict.wt_mm, curve_records.judged_curve(params)[0]])
    return out


def test_same_verdict_on_every_shipped_design_sample():
    """Today's verdicts are the stored ones; the stored ones are the old solver's (the slow test below)."""
    samples, verdicts = (list(c) for c in zip(*json.loads(VERDICTS.read_text())))
    assert samples == _design_samples(), "a shipped design changed: regenerate (see test below)"
    assert len(samples) == 256 + 64
    assert _verdicts(samples) == verdicts
    # the counts the two studies' comments quote: both verdicts occur
    assert sum(not v[0] for v in verdicts) == 3 + 7


@pytest.mark.slow
def test_stored_verdicts_are_the_old_solvers():
    """Regenerate with SUSPENSION_REGENERATE=1 (after a change of a shipped design only)."""
    samples = _design_samples()
    with old_solver():
        old = _verdicts(samples)
    if os.environ.get("SUSPENSION_REGENERATE") == "1":
        rows = ",\n".join(json.dumps([s, v]) for s, v in zip(samples, old))
        VERDICTS.write_text(f"[\n{rows}\n]\n")
    assert json.loads(VERDICTS.read_text()) == [[s, v] for s, v in zip(samples, old)]


def test_point_solves_on_the_travel_span_agree_with_their_own():
    """A WT solved on the full travel's coarse curve (sag, start positions) is the WT solved alone."""
    params = load_suspension("eccentric").params
    wt = np.array([0.0, 12.3, 47.0, 169.9])
    own = kinetostatics.positions(params, wt)
    shared = kinetostatics.positions(params, wt, kinetostatics.travel_span_mm(params))
    for name, xy in own["points"].items():
        assert np.abs(shared["points"][name] - xy).max() < POSITION_MM
    assert np.abs(shared["dl_dwo"] / own["dl_dwo"] - 1.0).max() < RELATIVE


def test_remembered_scan_is_the_computed_one():
    params = {**load_suspension("eccentric").params, "geometry.FG_mm": 8.71}
    kinetostatics.forget()
    first = kinetostatics.solve(params)
    again = kinetostatics.solve(params)  # from the memo
    kinetostatics.forget()
    fresh = kinetostatics.solve(params)
    for sol in (again, fresh):
        assert np.array_equal(sol["wheel_load_N"], first["wheel_load_N"])
        assert np.array_equal(sol["points"]["E"], first["points"]["E"])


def test_remembered_failure_raises_the_same_error():
    params = {**load_suspension("eccentric").params, "geometry.DE_mm": 240.0}
    kinetostatics.forget()
    with pytest.raises(InfeasibleError) as first:
        kinetostatics.solve(params)
    with pytest.raises(InfeasibleError) as again:
        kinetostatics.solve(params)
    assert (again.value.reason, again.value.wt_mm) == (first.value.reason, first.value.wt_mm)
    with old_solver(), pytest.raises(InfeasibleError) as old:
        kinetostatics.solve(params)
    assert (old.value.reason, old.value.wt_mm) == (first.value.reason, first.value.wt_mm)


def test_windowed_scan_gives_the_full_scans_roots_or_steps_aside():
    """Over a box far wider than any study's: where the windowed scan answers, it is the scan's answer."""
    base = load_suspension("eccentric").params
    box = {"geometry.CH_mm": (50, 64), "geometry.DH_mm": (30, 42), "geometry.DE_mm": (245, 270),
           "geometry.EF_mm": (35, 55), "geometry.FG_mm": (3, 16), "geometry.omega_deg": (60, 110)}
    rng = np.random.default_rng(5)
    rows = np.linspace(0.0, 170.001, 36)
    answered = refused = 0
    for _ in range(300):
        loop = eccentric_loop.Loop({**base, **{k: float(rng.uniform(*b)) for k, b in box.items()}})
        windowed = eccentric_scan.windowed_roots(loop, rows)
        try:
            scanned = eccentric_scan.scanned_roots(loop, rows, eccentric_loop.GRID)
        except InfeasibleError:
            assert windowed is None
            refused += 1
            continue
        assert windowed is not None  # not a correctness requirement: the speed-up is used where the loop closes
        assert np.abs(windowed - scanned).max() < 1e-12
        answered += 1
    assert answered > 50 and refused > 50
