"""The run's step plan (multibody/integrate.py): which step holds where, on the output grid."""
import math

import pytest

from suspension.config.runspec import resolve
from suspension.config.scenarios import load_scenario
from suspension.config.templates import load_suspension
from suspension.multibody.integrate import event_spans_s, event_windows_s, segments

SAMPLE_S = 1e-3


def _steps(plan):
    """[(start, end, h)] of each segment."""
    out, start = [], 0.0
    for t_end, h in plan:
        out.append((start, t_end, h))
        start = t_end
    return out


def _step_at(plan, t):
    return next(h for t0, t1, h in _steps(plan) if t0 <= t < t1)


def _leyni():
    spec = resolve(load_suspension("eccentric"), load_scenario("leyni"))
    sc, solver = spec["scenario"], spec["solver"]
    return spec, event_spans_s(sc, spec["tire"], solver, sc["duration_s"])


def test_tail_runs_at_its_own_step_and_contact_at_the_fine_one():
    spec, spans = _leyni()
    solver, end_s = spec["solver"], spec["scenario"]["duration_s"]
    plan = segments(spans, end_s, solver["step_s"], 1e-3, SAMPLE_S, rest_s=0.02, tail_s=3e-3)
    assert len(spans) == 4
    for t0, t_contact, t1 in spans:
        assert t1 - t_contact == pytest.approx(solver["event_tail_s"])
        assert _step_at(plan, 0.5 * (t0 + t_contact)) == pytest.approx(1e-3)
        assert _step_at(plan, t_contact + 0.01) == pytest.approx(3e-3)
        assert _step_at(plan, t1 + 0.05) == pytest.approx(solver["step_s"], rel=0.01)
    assert _step_at(plan, 0.1) == pytest.approx(0.02, rel=0.01)  # the run-in rests
    # every segment ends on the output grid and no step is above its nominal size
    for t0, t1, h in _steps(plan):
        assert abs(t1 / SAMPLE_S - round(t1 / SAMPLE_S)) < 1e-6
        assert h <= max(0.02, solver["step_s"]) + 1e-12
    assert plan[-1][0] == pytest.approx(end_s)


def test_tail_step_is_bounded_by_the_fine_and_the_coarse_step():
    spec, spans = _leyni()
    end_s = spec["scenario"]["duration_s"]
    t_tail = spans[0][1] + 0.01
    too_fine = segments(spans, end_s, 8e-3, 1e-3, SAMPLE_S, tail_s=1e-5)
    too_coarse = segments(spans, end_s, 8e-3, 1e-3, SAMPLE_S, tail_s=0.009)
    assert _step_at(too_fine, t_tail) == pytest.approx(1e-3)
    assert _step_at(too_coarse, t_tail) == pytest.approx(8e-3, rel=0.02)


def test_no_tail_step_keeps_the_plan_of_one_fine_window():
    """Without ``tail_s`` the tail is fine, one segment per obstacle, as before the tail step."""
    spec, spans = _leyni()
    end_s = spec["scenario"]["duration_s"]
    plan = segments(spans, end_s, 8e-3, 1e-3, SAMPLE_S, rest_s=0.02)
    fine = [(t0, t1) for t0, t1, h in _steps(plan) if h == pytest.approx(1e-3)]
    windows = event_windows_s(spec["scenario"], spec["tire"], spec["solver"], end_s)
    assert len(fine) == len(windows) == 4
    for (a0, a1), (w0, w1) in zip(fine, windows):
        assert a0 == pytest.approx(math.floor(w0 / SAMPLE_S) * SAMPLE_S)
        assert a1 == pytest.approx(math.ceil(w1 / SAMPLE_S) * SAMPLE_S)


def test_bumps_closer_than_the_tail_merge_into_one_fine_span():
    """1 m apart at 45 km/h the next bump's cams touch within the last one's tail: one
    span, fine from the first contact to the last, then one tail."""
    sc = load_scenario("leyni", {"road.spacing_m": 1.0}, override_where="test")
    spec = resolve(load_suspension("eccentric"), sc)
    solver, end_s = spec["solver"], spec["scenario"]["duration_s"]
    (t0, t_contact, t1), = event_spans_s(spec["scenario"], spec["tire"], solver, end_s)
    speed = spec["scenario"]["speed_kmh"] / 3.6
    assert t_contact - t0 > 3 * 1.0 / speed  # covers all four bumps
    plan = segments([(t0, t_contact, t1)], end_s, solver["step_s"], 1e-3, SAMPLE_S, tail_s=3e-3)
    for k in range(1, 20):
        assert _step_at(plan, t0 + k / 20 * (t_contact - t0)) == pytest.approx(1e-3)
    assert _step_at(plan, t_contact + 0.01) == pytest.approx(3e-3)
