"""The project's reference in its linear limit against an independent 1-DOF model.

Linear limit: one spring rate (rate2 = rate1), a two-point linear damper curve, the
single-point tire without slip. The independent model (tests/independent_swingarm.py)
is a scipy ODE written from the template's numbers alone. Both runs keep contact.
Tolerances: peaks within 1.5 %; RMS of the difference over RMS of the independent
model's deviation from static within 1 % (wheel height) and 3 % (wheel acceleration):
the project's default step (1 ms on obstacles) against a tightly toleranced ODE.
"""
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("exudyn")

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from independent_swingarm import SwingArm1DOF  # noqa: E402
from suspension.config.scenarios import load_scenario  # noqa: E402
from suspension.config.templates import load_suspension  # noqa: E402
from suspension.road.profile import build_road  # noqa: E402
from suspension.multibody.simulate import simulate  # noqa: E402
from suspension.config.runspec import resolve  # noqa: E402

#: Linear damper at the shaft [N s/m]: the shipped curve's bump slope at low speed.
DAMPING = 5500.0
LINEAR_TIRE = {"tire.contact.model": "single_point", "model.slip_enabled": False}
SINE_SCENARIO = """kind: leyni
description: 10 mm / 2 m sine, the independent check's second road
speed_kmh: 45.0
road: {kind: sine, amplitude_mm: 10.0, wavelength_m: 2.0, cycles: 3, run_in_m: 7.0, run_out_m: 3.0}
"""


def _project(tmp_path, scenario, over):
    curve = tmp_path / "linear_damper.csv"
    curve.write_text(f"velocity_m_per_s,force_N\n-1.0,{-DAMPING}\n1.0,{DAMPING}\n")
    ref = load_suspension("reference", {"spring.rate2_N_per_mm": 85.0, "damper.curve": str(curve)})
    return simulate(resolve(ref, load_scenario(scenario, {**LINEAR_TIRE, **over})))


@pytest.mark.parametrize("road", ["bump", "sine"])
def test_linear_reference_agrees_with_an_independent_1dof_model(tmp_path, road):
    if road == "bump":
        bump = {"road.ramp_mm": 500.0, "road.count": 1, "road.run_in_m": 7.0, "road.run_out_m": 3.0}
        res = _project(tmp_path, "leyni", bump)
        spec = load_scenario("leyni", bump)
    else:
        path = tmp_path / "sine.yaml"
        path.write_text(SINE_SCENARIO)
        res = _project(tmp_path, str(path), {})
        spec = load_scenario(str(path))
    sig, m = res["signals"], res["metrics"]
    assert m["liftoff_s"] == 0.0 and m["tire_load_min_N"] > 500.0  # the linear regime: contact kept
    road_poly = build_road(spec.road)
    ind = SwingArm1DOF(DAMPING, road_poly.x_m, road_poly.y_m, spec.params["speed_kmh"] / 3.6)
    t = sig["t_s"]
    y_ind, a_ind = ind.run(t)
    y, a = sig["wheel_y_mm"], sig["wheel_ay_ms2"]

    # statics first: the same geometry, masses, spring and load give the same axle height
    assert y[0] == pytest.approx(y_ind[0], abs=0.05)
    rise, rise_ind = np.max(y) - y[0], np.max(y_ind) - y_ind[0]
    assert rise == pytest.approx(rise_ind, rel=0.015)
    assert np.max(np.abs(a)) == pytest.approx(np.max(np.abs(a_ind)), rel=0.015)
    disp = np.sqrt(np.mean((y - y_ind) ** 2)) / np.sqrt(np.mean((y_ind - y_ind[0]) ** 2))
    acc = np.sqrt(np.mean((a - a_ind) ** 2)) / np.sqrt(np.mean(a_ind ** 2))
    assert disp <= 0.01, disp
    assert acc <= 0.03, acc
