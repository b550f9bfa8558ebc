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


@pytest.mark.parametrize("name", ["reference", "eccentric"])
def test_arm_carries_the_wheel_mass_with_the_kinetic_energy_of_a_hinged_wheel(name):
    """The arm body holds the wheel's mass at B; only the spin is the wheel's own coordinate.

    Turning about O at omega, a wheel hinged at B (not spinning) has 1/2 m_w |B - O|^2 omega^2:
    the combined body must have the arm's own kinetic energy plus that, and weigh as much as
    both (1e-12: parallel-axis arithmetic, round-off only).
    """
    from suspension.multibody.kinetostatic_cache import link_properties

    spec = resolve(load_suspension(name), load_scenario("leyni"))
    frame_y_m = 0.3
    model = build(spec, wt0_mm=0.0, frame_y_m=frame_y_m)  # full extension: where link_properties puts the arm
    p, pts, arm = spec["params"], model.points_m, model.planar.bodies["swingarm"]
    own = link_properties(p)["swingarm"]
    cg = np.asarray(own["cg_mm"], float) / 1000.0 + np.array([0.0, frame_y_m])
    o, b = pts["O"], pts["B"]
    inertia_about_o = arm["inertia"] + arm["mass"] * np.sum((arm["com"] - o) ** 2)
    separate = own["inertia_kg_m2"] + own["mass_kg"] * np.sum((cg - o) ** 2) + p["masses.wheel_kg"] * np.sum((b - o) ** 2)
    assert inertia_about_o == pytest.approx(separate, rel=1e-12)
    assert arm["mass"] == pytest.approx(own["mass_kg"] + p["masses.wheel_kg"], rel=1e-12)
    assert model.planar.bodies["wheel"]["inertia"] == p["masses.wheel_inertia_kg_m2"]


def test_lifting_the_held_frame_moves_the_bodies_not_the_wheels_spin():
    """The static preload lifts frame and bodies together; the spin is an angle and stays 0.

    Exact: a lift adds dy to each body's y coordinate and nothing else.
    """
    import exudyn as exu

    spec = resolve(load_suspension("eccentric"), load_scenario("leyni"))
    model = build(spec, wt0_mm=40.0, frame_y_m=0.3)
    sd, initial = model.mbs.systemData, exu.ConfigurationType.Initial
    before = np.array(sd.GetODE2Coordinates(configuration=initial))
    model.lift_frame(0.01)
    after = np.array(sd.GetODE2Coordinates(configuration=initial))
    spin = model.mbs.GetNodeODE2Index(model.node("wheel"))
    ys = [model.mbs.GetNodeODE2Index(b["node"]) + 1 for b in model.planar.bodies.values()
          if b["node"] is not None and not b.get("spin")]
    expected = before.copy()
    expected[ys] += 0.01
    assert after[spin] == before[spin] == 0.0
    assert np.array_equal(after, expected)
    assert model.frame_y_m == pytest.approx(0.31)
