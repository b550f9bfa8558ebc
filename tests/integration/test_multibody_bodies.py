"""Multibody bodies start where the kinetostatics puts their links, at any wheel travel."""
import numpy as np
import pytest

pytest.importorskip("exudyn")

from suspension.config.scenarios import load_scenario  # noqa: E402
from suspension.config.templates import load_suspension  # noqa: E402
from suspension.multibody.model import build  # noqa: E402
from suspension.config.runspec import resolve  # noqa: E402


def test_reference_shock_bodies_keep_their_distance_from_their_own_hinge():
    """Upper body's centre of mass rides with A (frame), the lower body's with C (arm).

    At full extension each centre sits a quarter of the shock length from its hinge; a
    body carried with the wrong hinge drifts by the shock's compression (~45 mm at sag).
    1e-9 m: the construction is exact, only round-off is allowed.
    """
    spec = resolve(load_suspension("reference"), load_scenario("leyni"))
    travel = spec["params"]["travel.wheel_travel_mm"]
    distances = []
    for wt in np.linspace(0.0, travel, 5):
        model = build(spec, wt0_mm=float(wt), frame_y_m=0.3)
        bodies, pts = model.planar.bodies, model.points_m
        distances.append((np.linalg.norm(bodies["damper_upper"]["com"] - pts["A"]),
                          np.linalg.norm(bodies["damper_lower"]["com"] - pts["C"])))
    upper, lower = np.array(distances).T
    assert np.all(np.abs(upper - upper[0]) < 1e-9) and np.all(np.abs(lower - lower[0]) < 1e-9)
    assert upper[0] == pytest.approx(0.25 * model.extended_length_m, rel=1e-9)
    assert lower[0] == pytest.approx(0.25 * model.extended_length_m, rel=1e-9)
