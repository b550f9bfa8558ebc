"""The optimize: block: every problem is one line with file, line and key (exit 2), all at once."""
from __future__ import annotations

import pytest

from suspension.cli import main
from suspension.core.errors import ConfigError
from suspension.study.design import check as design_check
from suspension.study.design import optimize_schema as schema

HEAD = "suspensions: [reference, eccentric]\nscenario: leyni\n"
GOOD = """\
optimize:
  variables:
    eccentric.geometry.CH_mm: {low: 45, high: 70}
    eccentric.spring.rate_N_per_mm: {low: 70, high: 110}
  objectives: {wheel_acc_max_ms2: min, "delta_pct(wheel_rise_max_mm)": min}
  constraints: {kin_max_error_pct: "<= 3.8", safety_factor_worst: ">= 3", tire_load_min_N: ">= 270",
                sag_travel_pct: "30 .. 60", shock_travel_max_mm: "<= damper.stroke_mm"}
  trials: 3000
  seed: 1
"""


def problems(tmp_path, body: str, head: str = HEAD) -> list[str]:
    path = tmp_path / "o.yaml"
    path.write_text(head + body)
    with pytest.raises(ConfigError) as err:
        design_check.load(str(path))
    return [line.removeprefix(str(path)) for line in str(err.value).splitlines()]


def test_a_good_block_parses_with_its_defaults(tmp_path):
    path = tmp_path / "o.yaml"
    path.write_text(HEAD + GOOD)
    study, points = design_check.load(str(path))
    opt = schema.parse(study)
    assert points == [] and opt.member == "eccentric" and opt.sampler == "nsga2"
    assert opt.batch == opt.population == schema.DEFAULT_POPULATION and opt.trials == 3000
    assert [c.text for c in opt.constraints] == [
        "kin_max_error_pct <= 3.8", "safety_factor_worst >= 3", "tire_load_min_N >= 270",
        "sag_travel_pct >= 30", "sag_travel_pct <= 60", "shock_travel_max_mm <= damper.stroke_mm"]
    assert [(q.name, q.delta, d) for q, d in opt.objectives] == [
        ("wheel_acc_max_ms2", False, "min"), ("delta_pct(wheel_rise_max_mm)", True, "min")]
    assert opt.references


BAD = {
    "not a mapping": ("optimize: 3\n", [":3: optimize: must be a mapping with variables, objectives, trials, seed, ..."]),
    "unknown key, missing keys": ("optimize:\n  variabels: {}\n", [
        ":3: optimize.variables: must be a non-empty mapping of <suspension>.<key> -> {low, high}",
        ":3: optimize.objectives: must be a non-empty mapping of column -> min | max",
        ":3: optimize: missing key", ":3: optimize.seed: missing key",
        ":4: optimize.variabels: unknown key; did you mean 'variables'?"]),
}
BASE = "  objectives: {wheel_acc_max_ms2: min}\n  trials: 10\n  seed: 1\n"
VARIABLE = {
    "unknown suspension": ("eccentirc.geometry.CH_mm: {low: 45, high: 70}",
                           "must address one of the study's suspensions (reference, eccentric); "
                           "did you mean 'eccentric'?"),
    "unknown parameter": ("eccentric.geometry.CH_m: {low: 45, high: 70}", "unknown parameter; did you mean 'CH_mm'?"),
    "a text key": ("eccentric.damper.curve: {low: 1, high: 2}", "must be a number-valued key (an optimisation varies numbers)"),
    "levels, not bounds": ("eccentric.geometry.CH_mm: [45, 70]", "must be {low: NUMBER, high: NUMBER}"),
    "low above high": ("eccentric.geometry.CH_mm: {low: 70, high: 45}", "needs numbers with low < high, got low 70, high 45"),
    "outside the key's range": ("eccentric.geometry.omega_deg: {low: 80, high: 190}", "must be < 180, got 190"),
}


@pytest.mark.parametrize("name", list(BAD))
def test_block_shape_problems(tmp_path, name):
    body, expected = BAD[name]
    assert problems(tmp_path, body) == expected


@pytest.mark.parametrize("name", list(VARIABLE))
def test_variable_problems(tmp_path, name):
    entry, message = VARIABLE[name]
    key = entry.partition(":")[0]
    body = f"optimize:\n  variables:\n    {entry}\n{BASE}"
    assert problems(tmp_path, body) == [f":5: optimize.variables.{key}: {message}"]


def test_variables_of_two_suspensions_and_a_lone_suspension(tmp_path):
    two = ("optimize:\n  variables:\n    eccentric.geometry.CH_mm: {low: 45, high: 70}\n"
           "    reference.spring.preload_mm: {low: 5, high: 10}\n" + BASE)
    assert problems(tmp_path, two) == [
        ":4: optimize.variables: every variable must address the same suspension, got eccentric, reference"]
    lone = "optimize:\n  variables:\n    eccentric.geometry.CH_mm: {low: 45, high: 70}\n" + BASE
    assert problems(tmp_path, lone, "suspensions: [eccentric]\nscenario: leyni\n") == [
        ":1: suspensions: needs a second suspension to compare with (e.g. suspensions: [reference, eccentric])"]


def test_too_many_variables_is_a_bound(tmp_path):
    many = "".join(f"    eccentric.geometry.CH_mm{i}: {{low: 1, high: 2}}\n" for i in range(schema.MAX_VARIABLES + 1))
    assert problems(tmp_path, "optimize:\n  variables:\n" + many + BASE) == [
        f":4: optimize.variables: at most {schema.MAX_VARIABLES} variables, got {schema.MAX_VARIABLES + 1}"]


OBJECTIVES = {
    "unknown column": ("{wheel_acc_max: min}", ":8: optimize.objectives.wheel_acc_max: unknown result column "
                       "'wheel_acc_max'; did you mean 'wheel_acc_max_ms2'?"),
    "no delta of the kinetostatic error": ('{"delta_pct(kin_max_error_pct)": min}',
                                           ":8: optimize.objectives.delta_pct(kin_max_error_pct): delta_pct is not "
                                           "defined for kin_max_error_pct (the reference's own error is 0)"),
    "direction": ("{wheel_acc_max_ms2: lowest}", ":8: optimize.objectives.wheel_acc_max_ms2: must be min or max, "
                  "got 'lowest'"),
    "too many": ("{" + ", ".join(f"{m}: min" for m in ("sag_mm", "wheel_acc_max_ms2", "wheel_rise_max_mm",
                                                         "tire_load_dlc", "liftoff_s")) + "}",
                 ":8: optimize.objectives: at most 4 objectives, got 5"),
}
CONSTRAINTS = {
    "bad text": ('{tire_load_min_N: "at least 270"}', ':9: optimize.constraints.tire_load_min_N: must be "<= X", '
                 '">= X" or "LOW .. HIGH" (X a number or a template key), got \'at least 270\''),
    "empty range": ('{sag_travel_pct: "60 .. 30"}', ":9: optimize.constraints.sag_travel_pct: needs LOW < HIGH, "
                    "got '60 .. 30'"),
    "bound key": ('{shock_travel_max_mm: "<= damper.stroke"}', ":9: optimize.constraints.shock_travel_max_mm: "
                  "bound 'damper.stroke' is neither a number nor a number-valued key of eccentric; did you mean "
                  "'stroke_mm'?"),
    "not a mapping": ('["<= 3"]', ':9: optimize.constraints: must be a mapping of column -> "<= X", ">= X" or '
                      '"LOW .. HIGH"'),
}


def _one_variable(objectives="{wheel_acc_max_ms2: min}", constraints=None, extra="") -> str:
    text = ("optimize:\n  variables:\n    eccentric.geometry.CH_mm: {low: 45, high: 70}\n"
            f"  trials: 10\n  seed: 1\n  objectives: {objectives}\n")
    if constraints:
        text += f"  constraints: {constraints}\n"
    return text + extra


@pytest.mark.parametrize("name", list(OBJECTIVES))
def test_objective_problems(tmp_path, name):
    value, line = OBJECTIVES[name]
    assert problems(tmp_path, _one_variable(value)) == [line]


@pytest.mark.parametrize("name", list(CONSTRAINTS))
def test_constraint_problems(tmp_path, name):
    value, line = CONSTRAINTS[name]
    assert problems(tmp_path, _one_variable(constraints=value)) == [line]


def test_budget_and_sampler_problems(tmp_path):
    text = ("optimize:\n  variables:\n    eccentric.geometry.CH_mm: {low: 45, high: 70}\n"
            "  objectives: {wheel_acc_max_ms2: min}\n  trials: 1000000\n  seed: -1\n  sampler: cmaes\n")
    assert problems(tmp_path, text) == [
        f":7: optimize.trials: must be an integer in [1, {schema.MAX_TRIALS}], got 1000000",
        ":8: optimize.seed: must be an integer in [0, 4294967295], got -1",
        ":9: optimize.sampler: must be one of nsga2 | tpe | random, got 'cmaes'"]
    assert problems(tmp_path, _one_variable(extra="  sampler: nsga2\n  batch: 4\n")) == [
        ":10: optimize.batch: not used by nsga2: a batch is one generation (population)"]
    assert problems(tmp_path, _one_variable(extra="  sampler: tpe\n  population: 4\n")) == [
        ":10: optimize.population: only used by nsga2"]


def test_design_and_optimize_together(tmp_path):
    text = "design:\n  factors: {scenario.speed_kmh: [30, 45]}\n" + GOOD
    assert problems(tmp_path, text) == [":5: optimize: a study has design: or optimize:, not both"]


def test_cli_exits_2_with_one_line_per_problem(tmp_path, capsys):
    path = tmp_path / "o.yaml"
    path.write_text(HEAD + _one_variable("{wheel_acc_max: min}", extra="  sampler: cmaes\n"))
    assert main(["validate", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and all(line.startswith(f"{path}:") for line in err)
    assert "Traceback" not in "".join(err)


def test_a_broken_template_is_reported_once_not_for_every_variable(tmp_path):
    bad = tmp_path / "ecc.yaml"
    bad.write_text("extends: eccentric\ngeometry: {FG_mm: -1.0}\n")
    head = f"suspensions: [reference, {bad}]\nscenario: leyni\n"
    lines = problems(tmp_path, "optimize:\n  variables:\n    ecc.geometry.CH_mm: {low: 45, high: 70}\n" + BASE, head)
    assert len(lines) == 1 and "geometry.FG_mm" in lines[0] and "optimize" not in lines[0]
