"""Issue 27 items 8 and 11: numbers bounded by meaning before anything is built, every problem in one pass."""
from __future__ import annotations

import pytest

from suspension.cli import main
from suspension.core.fields import Field
from suspension.config.suspension_schema import SCHEMAS


def lines_exit_2(argv, capsys) -> list[str]:
    code = main(argv)
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err, err
    return err.splitlines()


def study(tmp_path, text: str) -> str:
    path = tmp_path / "b.yaml"
    path.write_text(text)
    return str(path)


def test_every_number_key_of_a_template_has_an_upper_bound():
    from suspension.core.fields import PHYSICAL_LIMITS

    for kind, schema in SCHEMAS.items():
        for key, f in schema.items():
            if f.type is float and not f.choices:
                assert f.high is not None or f.limit() is not None, f"{kind}: {key}"
    assert Field(float, "mm").check(1e308) == "must be within [-5000, 5000] mm (a bound by meaning), got 1e+308"
    assert set(PHYSICAL_LIMITS) >= {f.unit for s in SCHEMAS.values() for f in s.values() if f.type is float}


def test_huge_lengths_and_travel_are_refused_by_validate_before_planning(tmp_path, capsys):
    path = study(tmp_path, """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    reference.swingarm.length_mm: [1.0e308]
    eccentric.travel.wheel_travel_mm: [1e7, 100]
""")
    lines = lines_exit_2(["validate", path], capsys)
    assert lines == [f"{path}:5: design.factors.reference.swingarm.length_mm: must be <= 2000, got 1e+308",
                     f"{path}:6: design.factors.eccentric.travel.wheel_travel_mm: must be <= 1000, got 1e+07"]


def test_six_huge_set_values_and_a_huge_bump_are_reported_together(capsys):
    keys = ["eccentric.swingarm.length_mm", "eccentric.travel.wheel_travel_mm", "eccentric.spring.preload_mm",
            "eccentric.masses.wheel_kg", "eccentric.vehicle.mass_kg", "scenario.speed_kmh"]
    argv = ["simulate", "eccentric", "--scenario", "leyni", "--set", "scenario.road.height_mm=1e9"]
    for key in keys:
        argv += ["--set", f"{key}=1e308"]
    lines = lines_exit_2(argv, capsys)
    assert len(lines) == 7 and all(line.startswith("--set: ") for line in lines)
    assert {line.split(": ")[1] for line in lines} == {*keys, "scenario.road.height_mm"}
    assert "scenario.road.height_mm: must be <= 500 mm (a bound by meaning" in "\n".join(lines)


def test_every_bad_level_of_a_factor_is_named_in_one_pass(tmp_path, capsys):
    path = study(tmp_path, """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: [45, .inf, .NaN, 1e308, -0.0]
""")
    assert lines_exit_2(["validate", path], capsys) == [
        f"{path}:5: design.factors.scenario.speed_kmh: levels must be finite numbers, got inf, nan"]
    path = study(tmp_path, """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: [45, 1e308, 500, -3]
""")
    assert lines_exit_2(["validate", path], capsys) == [
        f"{path}:5: design.factors.scenario.speed_kmh: must be <= 130, got 1e+308; must be <= 130, got 500; "
        "must be >= 0, got -3"]


def test_factor_errors_are_reported_with_the_set_errors_of_the_same_suspension(tmp_path, capsys):
    path = study(tmp_path, """\
suspensions:
  ecc: {template: eccentric, set: {kind: reference, spring.rate_N_per_mm: -5}}
scenario: leyni
design:
  factors:
    ecc.kind: [reference]
    ecc.spring.rate_N_per_mm: [-1, 50]
""")
    lines = lines_exit_2(["validate", path], capsys)
    assert [line.split(": ")[1] for line in lines] == [
        "suspensions.ecc.set.kind", "suspensions.ecc.set.spring.rate_N_per_mm", "design.factors.ecc.kind",
        "design.factors.ecc.spring.rate_N_per_mm"]


@pytest.mark.parametrize("value", ["1e308", "-1e308"])
def test_a_coordinate_is_bounded_both_ways(value, capsys):
    lines = lines_exit_2(["simulate", "eccentric", "--scenario", "leyni", "--set", f"eccentric.frame.F_x_mm={value}"],
                         capsys)
    assert lines == [f"--set: eccentric.frame.F_x_mm: must be within [-5000, 5000] mm (a bound by meaning), "
                     f"got {float(value):g}"]
