"""Scenario and tire templates, damper curves, run specs and --set addressing."""
import numpy as np
import pytest

from suspension.damper.curve_file import load_damper_curve
from suspension.kinetostatics.shock_force import hinge_coefficients, hinge_eval
from suspension.config.scenarios import load_scenario
from suspension.config.templates import load_suspension
from suspension.core.errors import ConfigError, UsageError
from suspension.config.runspec import apply_set, resolve
from suspension.config.solver import SOLVER_SCHEMA


def test_shipped_scenarios_load():
    ley = load_scenario("leyni")
    assert ley.kind == "leyni" and ley.params["road.count"] == 4 and ley.params["duration_s"] > 2.0
    assert load_scenario("quarter_vehicle").kind == "quarter_vehicle"
    assert len(load_scenario("static_sweep").params["loads_N"]) >= 5


@pytest.mark.parametrize("over, text", [
    ({"speed_kmh": 200}, "scenario.speed_kmh: must be <= 130"),
    ({"sped_kmh": 3}, "did you mean 'speed_kmh'"),
    ({"road.run_in_m": 3.0}, "needs >= 0.5 s"),
    ({"road.height_mm": -1}, "scenario.road.height_mm"),
    ({"speed_kmh": 0.0}, "give duration_s"),
])
def test_scenario_errors_name_the_key(over, text):
    with pytest.raises(ConfigError) as err:
        load_scenario("leyni", over)
    assert text in str(err.value) and len(str(err.value).splitlines()) == 1


def test_unknown_scenario_suggests():
    with pytest.raises(ConfigError, match="did you mean 'leyni'"):
        load_scenario("leyn")


def test_damper_curve_hinge_is_the_table():
    c = load_damper_curve("damper")
    v = np.linspace(-3, 3, 601)
    expect = np.interp(v, c["velocity_m_per_s"], c["force_N"])
    inside = (v >= c["velocity_m_per_s"][0]) & (v <= c["velocity_m_per_s"][-1])
    got = hinge_eval(hinge_coefficients(c["velocity_m_per_s"], c["force_N"]), v)
    assert np.allclose(got[inside], expect[inside], atol=1e-9)
    assert np.all(got * v >= 0)  # dissipative on both branches, also extrapolated


def test_bad_damper_curve(tmp_path):
    f = tmp_path / "bad.csv"
    f.write_text("velocity_m_per_s,force_N\n-1,-100\n0,0\n0.5,-3\n0.4,10\n")
    with pytest.raises(ConfigError) as err:
        load_damper_curve(str(f))
    assert "increase strictly" in str(err.value) and f"{f}:5" in str(err.value)


def test_apply_set_and_resolve():
    per, scen, solver = apply_set(["eccentric.spring.rate_N_per_mm=95", "scenario.speed_kmh=60",
                                   "solver.step_s=1e-3"], ["reference", "eccentric"])
    assert per == {"reference": {}, "eccentric": {"spring.rate_N_per_mm": 95}}
    assert scen == {"speed_kmh": 60} and solver == {"step_s": 1e-3}
    spec = resolve(load_suspension("eccentric", per["eccentric"]), load_scenario("leyni", scen), solver)
    assert spec["params"]["spring.rate_N_per_mm"] == 95 and spec["scenario"]["speed_kmh"] == 60
    assert spec["scenario"]["static_load_N"] == pytest.approx(2700.0, abs=1.0)  # paper Eq. 2
    assert spec["solver"]["step_s"] == 1e-3 and set(spec["solver"]) == set(SOLVER_SCHEMA)
    assert spec["damper_curve"]["force_N"] and spec["tire"]["radius_m"] == 0.32
    import json
    json.dumps(spec)  # by value, plain data


@pytest.mark.parametrize("item, text", [
    ("solver.stp_s=1", "did you mean 'step_s'"),
    ("ecentric.spring.rate_N_per_mm=1", "did you mean 'eccentric'"),
    ("solver.step_s=5", "must be <= 0.01"),
])
def test_apply_set_errors(item, text):
    with pytest.raises(ConfigError, match=text):
        apply_set([item], ["reference", "eccentric"])


def test_apply_set_needs_equals():
    with pytest.raises(UsageError):
        apply_set(["scenario.speed_kmh"], ["reference"])
