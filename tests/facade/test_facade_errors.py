"""Bad input to the facade: one clear error naming the source and key, before any simulation."""
from __future__ import annotations

import pytest

import suspension as s
from suspension.api.simulation import resolve_specs


def test_an_override_of_an_unknown_target_names_it_and_suggests():
    with pytest.raises(s.ConfigError) as err:
        resolve_specs(("eccentric",), overrides={"eccentrc.spring.rate_N_per_mm": 95})
    assert str(err.value).startswith("overrides: eccentrc.spring.rate_N_per_mm: unknown target 'eccentrc'")
    assert "did you mean 'eccentric'" in str(err.value)


def test_an_override_without_a_target_is_refused():
    with pytest.raises(s.ConfigError, match="overrides: speed_kmh: must be <suspension>.<key>"):
        resolve_specs(("eccentric",), overrides={"speed_kmh": 60})


def test_a_bad_solver_key_is_refused_before_any_run():
    with pytest.raises(s.SuspensionError, match="step_sec"):
        resolve_specs(("eccentric",), overrides={"solver.step_sec": 1e-4})


def test_an_unknown_suspension_key_names_the_suspension():
    with pytest.raises(s.SuspensionError, match=r"eccentric\.spring\.rate_N_per_m\b.*rate_N_per_mm"):
        resolve_specs(("eccentric",), overrides={"eccentric.spring.rate_N_per_m": 95})


def test_no_template_and_a_template_twice_are_refused():
    with pytest.raises(s.UsageError, match="simulate: name at least one suspension template"):
        s.simulate()
    with pytest.raises(s.UsageError, match="suspensions: each may be given once"):
        s.simulate("eccentric", "eccentric")


def test_overrides_reach_the_spec_by_study_addressing():
    specs = resolve_specs(("reference", "eccentric"), overrides={
        "eccentric.spring.rate_N_per_mm": 95, "scenario.speed_kmh": 60, "solver.step_s": 5e-4})
    assert specs["eccentric"]["params"]["spring.rate_N_per_mm"] == 95
    assert specs["reference"]["params"]["spring.rate1_N_per_mm"] != 95  # the other suspension untouched
    assert all(sp["scenario"]["speed_kmh"] == 60 and sp["solver"]["step_s"] == 5e-4 for sp in specs.values())


@pytest.mark.parametrize("bad, message", [
    (dict(step_mm=0), "--step-mm: must be > 0, got 0"),
])
def test_curves_refuses_a_bad_step(bad, message):
    with pytest.raises(s.UsageError, match=message):
        s.curves("eccentric", **bad)


def test_check_and_fit_refuse_bad_options():
    with pytest.raises(s.UsageError, match="--load-factor: must be > 0 and <= 1000, got -1"):
        s.check("eccentric", load_factor=-1)
    with pytest.raises(s.UsageError, match="--out: must end in .yaml, got x.txt"):
        s.fit(out="x.txt")
    with pytest.raises(s.UsageError, match="--vary: geometry.FG_m: unknown parameter"):
        s.fit(vary=["geometry.FG_m"])
