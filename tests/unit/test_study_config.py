"""Study files: every malformed file gives its lines (file:line: key: message), exit 2."""
from __future__ import annotations

from pathlib import Path

import pytest

from suspension.cli import main
from suspension.core import folders
from suspension.core.errors import ConfigError
from suspension.study.design import check as design_check

BAD = Path(__file__).parents[1] / "data" / "bad_studies"

# file -> the exact lines after the "path" prefix
EXPECTED = {
    "unknown_top_key.yaml": [":3: desription: unknown key; did you mean 'description'?"],
    "unknown_factor_param.yaml": [":5: design.factors.eccentric.spring.rate_N_per_m: unknown parameter; "
                                  "did you mean 'rate_N_per_mm'?"],
    "unknown_suspension_in_factor.yaml": [":5: design.factors.eccentirc.spring.rate_N_per_mm: unknown suspension "
                                          "'eccentirc'; did you mean 'eccentric'?"],
    "factor_of_other_kind.yaml": [":5: design.factors.reference.spring.rate_N_per_mm: unknown parameter; "
                                  "did you mean 'rate2_N_per_mm'?"],
    "unknown_template.yaml": [":3: suspensions.novel.template: unknown suspension template 'eccentirc'; "
                              "did you mean 'eccentric'? (shipped: eccentric, reference)"],
    "unknown_scenario.yaml": [":2: scenario: unknown scenario template 'leyny'; did you mean 'leyni'? "
                              "(shipped: leyni, leyni_sharp, quarter_vehicle, random_road_a, random_road_b, "
                              "random_road_c, static_sweep)"],
    "negative_length_level.yaml": [":6: design.factors.eccentric.geometry.FG_mm: must be > 0, got -2"],
    "damper_levels.yaml": [":5: design.factors.eccentric.damper.match: must be one of none, wheel; got 'shaft'",
                           ":6: design.factors.eccentric.damper.scale: must be > 0, got 0"],
    "negative_speed.yaml": [":5: design.factors.scenario.speed_kmh: must be >= 0, got -10"],
    "bad_outputs_spectra.yaml": [":3: outputs.spectra: must be true or false, got 3"],
    "speed_range_too_fast.yaml": [":5: design.factors.scenario.speed_kmh: must be <= 130, got 200"],
    "duplicate_factor.yaml": [":6: design.factors.eccentric.geometry.FG_mm: duplicate key (first on line 5)"],
    "duplicate_suspension.yaml": [":1: suspensions: suspension 'eccentric' is listed twice"],
    "sampling_without_seed.yaml": [":3: design.seed: missing key (required by latin_hypercube)"],
    "unknown_method.yaml": [":4: design.method: must be one of full_factorial, zip, list, latin_hypercube, "
                            "sobol, random, saltelli, morris; got 'factorial'"],
    "zip_unequal.yaml": [":7: design.factors.scenario.speed_kmh: zip design: factor 'scenario.speed_kmh' "
                         "has 2 levels but 'eccentric.geometry.FG_mm' has 3"],
    "bounds_in_grid.yaml": [":6: design.factors.eccentric.geometry.FG_mm: low/high bounds need a sampling "
                            "method (latin_hypercube, sobol, random)"],
    "low_not_below_high.yaml": [":8: design.factors.eccentric.geometry.FG_mm: low (12) must be < high (6)"],
    "bad_set_key.yaml": [":6: suspensions.eccentric.set.spring.rate_N_per_m: unknown parameter; "
                         "did you mean 'rate_N_per_mm'?"],
    "bad_set_value.yaml": [":6: suspensions.short_link.set.geometry.FG_mm: must be > 0, got 0",
                           ":7: scenario.set.speed_kmh: must be <= 130, got 200"],
    "unknown_solver_key.yaml": [":6: design.factors.solver.step: unknown solver setting; did you mean 'step_s'?"],
    "bad_execution.yaml": [":4: execution.workers: must be >= 1, got 0",
                           ":5: execution.timeout_s: must be > 0, got -1",
                           ":6: execution.executr: unknown key; did you mean 'executor'?"],
    "missing_suspensions.yaml": [": suspensions: missing key"],
    "samples_in_grid.yaml": [":5: design.samples: only used by latin_hypercube | sobol | random | saltelli"],
    "list_rows_bad.yaml": [":7: design.rows[1].eccentric.geometry.FG_m: unknown parameter; did you mean 'FG_mm'?",
                           ":8: design.rows[2].eccentric.geometry.FG_mm: must be > 0, got -9"],
    "python_tag.yaml": [":2: scenario: tag 'tag:yaml.org,2002:python/object/apply:os.system' is not allowed "
                        "(plain YAML values only)"],
    "not_a_factor.yaml": [":5: design.factors.eccentric.kind: 'kind' cannot be a factor"],
    "factor_without_target.yaml": [":5: design.factors.speed_kmh: must be <suspension>.<key path>, "
                                   "scenario.<key path> or solver.<key>"],
    "zero_step.yaml": [":5: design.factors.scenario.speed_kmh: step must be non-zero"],
    "reserved_name.yaml": [":2: suspensions.scenario: 'scenario' cannot name a suspension (letters, digits, _ "
                           "and -; not scenario or solver)",
                           ":4: outputs.timeseries: must be true or false, got 'maybe'"],
    "many_problems.yaml": [":5: design.seed: must be >= 0, got -1",
                           ":6: design.samples: must be >= 1, got 0",
                           ":9: design.factors.eccentric.geometry.omega_deg: must be < 180, got 190",
                           ":10: design.factors.reference.spring.rate_N_per_m: unknown parameter; "
                           "did you mean 'rate2_N_per_mm'?",
                           ":11: tags: must be a list of names"],
    "syntax_error.yaml": [":2: YAML syntax error: expected ',' or ']', but got ':'"],
    "replicates_on_bumps.yaml": [":4: design.replicates: needs a random road (road.kind: iso8608), but scenario "
                                 "'leyni' drives a 'bumps' road: every replicate would be the same run"],
    "analysis_too_many_limits.yaml": [":4: analysis.constraints: at most 50 limits, got 51"],
    "bad_analysis_limits.yaml": [":5: analysis.constraints.kin_max_eror_pct: unknown result column "
                                 "'kin_max_eror_pct'; did you mean 'kin_max_error_pct'?",
                                 ':6: analysis.constraints.wheel_acc_max_ms2: must be "<= X", ">= X" or '
                                 "\"LOW .. HIGH\" (X a number), got 'below 300'",
                                 ":7: analysis.constraints.tire_load_min_N: the bound must be a number, "
                                 "got '>= damper.stroke_mm'",
                                 ":8: analysis.constraints.liftoff_s: needs LOW < HIGH, got '0.1 .. 0.05'",
                                 ":9: analysis.limits: unknown key; the one key here is constraints"],
    "unknown_response.yaml": [":3: responses: unknown response 'kin_max_eror_pct'; "
                              "did you mean 'kin_max_error_pct'?"],
    # bounded inputs (issue 11): refused before anything is allocated, all problems in one pass
    "alias_bomb.yaml": [':4: YAML aliases (*name) are not allowed: write the values out'],
    "deep_nesting.yaml": [':3: nested deeper than 32 levels'],
    "yaml11_scalars.yaml": [":3: execution.workers: '0x10': hexadecimal integers are not read; write the number in decimal", ":3: execution.timeout_s: '1:30': sexagesimal numbers (1:30 = 90) are not read; write the number, or quote it if it is text", ":4: outputs.timeseries: 'yes': is not a boolean here; write true or false (or quote it if it is text)", ":7: design.factors.eccentric.spring.rate_N_per_mm[0]: '0o17': octal integers are not read; write the number in decimal without a leading 0", ":7: design.factors.eccentric.spring.rate_N_per_mm[1]: '1_000': digit separators '_' are not read; write the number without them"],
    "huge_integer.yaml": [':3: execution.workers: integer with 5000 digits; at most 18'],
    "suspensions_not_a_list.yaml": [':1: suspensions: must be a list of template names or a mapping name -> {template, set}', ":5: design.factors.eccentric.spring.rate_N_per_mm: unknown suspension 'eccentric'"],
    "set_kind.yaml": [':4: suspensions.eccentric.set.kind: cannot be overridden: use a template of the kind you want', ':5: scenario.set.kind: cannot be overridden: use a template of the kind you want'],
    "set_tire_not_a_tire.yaml": [":4: suspensions.eccentric.set.tire: unknown tire template '/etc/passwd' (shipped: rear_190_55_17)", ":4: suspensions.eccentric.set.damper.curve: unknown curve template '/etc/hostname' (shipped: damper)"],
    "samples_huge.yaml": [':3: design: makes 1000000000 runs (1000000000 points x 1 suspensions); execution.max_runs is 1000000'],
    "grid_huge.yaml": [':3: design: makes 1000000000 runs (1000000000 points x 1 suspensions); execution.max_runs is 1000000'],
    "levels_huge.yaml": [':5: design.factors.scenario.speed_kmh: has 1000000000 levels; execution.max_runs is 1000000'],
    "saltelli_huge.yaml": [':3: design: makes 6291456 runs (6291456 points x 1 suspensions); execution.max_runs is 1000000'],
    "morris_huge.yaml": [':3: design: makes 2000000000 runs (2000000000 points x 1 suspensions); execution.max_runs is 1000000'],
    "max_runs.yaml": [':4: design: makes 12 runs (6 points x 2 suspensions); execution.max_runs is 10'],
    "workers_huge.yaml": [':3: execution.workers: must be <= 1024, got 100000'],
    "road_count_huge.yaml": [':2: scenario.set.road.count: must be <= 1000, got 1000000000'],
    "road_spacing_huge.yaml": [':2: scenario.set.road.spacing_m: makes a course of 3e+09 m; at most 10000 m'],
    "one_pass.yaml": [":4: suspensions.eccentric.set.geometry.FG_mm: '0x10': hexadecimal integers are not read; write the number in decimal", ':4: suspensions.eccentric.set.spring.rate_N_per_mm: must be > 0, got -1', ':6: scenario: duplicate key (first on line 5)', ':7: execution.workers: must be >= 1, got 0', ':10: design.factors.scenario.speed_kmh: gives 0.36 s of flat road before the first obstacle at 100 km/h; needs >= 0.5 s', ':11: tags: must be a list of names'],
}


def test_corpus_is_complete():
    assert len(EXPECTED) >= 20
    assert sorted(EXPECTED) == sorted(p.name for p in BAD.glob("*.yaml"))


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_bad_study_messages(name, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # `run` must write nothing, not even results/
    code = main(["run", str(BAD / name), "--executor", "serial"])
    err = capsys.readouterr().err
    assert code == 2
    assert err.splitlines() == [f"{BAD / name}{line}" for line in EXPECTED[name]]
    assert "Traceback" not in err
    assert not any(tmp_path.iterdir()), "nothing written for a bad study"


def test_validate_reports_the_same(capsys):
    assert main(["validate", str(BAD / "many_problems.yaml")]) == 2
    assert len(capsys.readouterr().err.splitlines()) == len(EXPECTED["many_problems.yaml"])


@pytest.mark.parametrize("name", ["leyni", "spring_rate_speed", "eccentric_geometry_lhs", "speed_sweep",
                                  "eccentric_sobol", "contact_map", "swingarm_pivot", "eccentric_sobol_10k",
                                  "comfort_random_road", "quarter_vehicle_comfort"])
def test_shipped_studies_are_valid(name):
    study, points = design_check.load(name)
    assert Path(study.file).resolve() == (folders.shipped("studies") / f"{name}.yaml").resolve()
    assert points


def test_shipped_study_sizes():
    assert len(design_check.load("leyni")[1]) == 1
    assert len(design_check.load("spring_rate_speed")[1]) == 27
    assert len(design_check.load("eccentric_geometry_lhs")[1]) >= 64
    assert len(design_check.load("speed_sweep")[1]) == 6
    assert len(design_check.load("eccentric_sobol")[1]) == 16 * (2 * 7 + 2)
    assert len(design_check.load("eccentric_sobol_10k")[1]) == 1024 * (7 + 2)  # first-order and total only
    assert len(design_check.load("contact_map")[1]) == 9 * 3 + 9 * 2  # ramps x speeds, ramps x +-10 % spring
    assert len(design_check.load("swingarm_pivot")[1]) == 5 * 2  # pivot heights x countershaft x


def test_a_study_anywhere_uses_shipped_templates(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    path = tmp_path / "elsewhere" / "mine.yaml"
    path.parent.mkdir()
    path.write_text("suspensions: [eccentric]\nscenario: leyni\n")
    study, points = design_check.load(str(path))
    assert study.name == "mine" and points == [{}]
    assert Path(study.members["eccentric"].template.file).name == "eccentric.yaml"


def test_study_by_unknown_name_suggests(capsys):
    assert main(["validate", "spring_rate_sped"]) == 2
    assert "did you mean 'spring_rate_speed'?" in capsys.readouterr().err


def test_validate_prints_count_and_table(capsys):
    assert main(["validate", "spring_rate_speed"]) == 0
    out = capsys.readouterr().out.splitlines()
    assert "27 points x 2 suspensions" in out[0] and "54 rows, 18 distinct runs" in out[0]
    assert out[1].split("\t") == ["point", "reference.spring.rate1_N_per_mm", "eccentric.spring.rate_N_per_mm",
                                  "scenario.speed_kmh"]
    assert len(out) == 2 + 27


def test_one_pass_reports_what_took_several():
    # Before: only the duplicate key (the YAML reader stopped there); fix it, then the rest appeared.
    assert len(EXPECTED["one_pass.yaml"]) == 6


def test_problems_are_a_config_error():
    with pytest.raises(ConfigError) as err:
        design_check.load(str(BAD / "many_problems.yaml"))
    assert len(err.value.problems) == 5
