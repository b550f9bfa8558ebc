"""Tolerance studies' ``uncertainty:`` block: every bad input is one line with file, line and key; exit 2."""
from __future__ import annotations

from pathlib import Path

import pytest

from suspension.cli import main

BAD = Path(__file__).parents[1] / "data" / "bad_uncertainty"

EXPECTED = {
    "unknown_input.yaml": [
        ":7: uncertainty.inputs.eccentric.geometry.FG_m: unknown parameter; did you mean 'FG_mm'?",
        ":8: uncertainty.inputs.eccentirc.geometry.CH_mm: must be <suspension>.<key> or scenario.<key>; "
        "did you mean 'eccentric'? (suspensions: eccentric)"],
    "unknown_distribution.yaml": [
        ":7: uncertainty.inputs.eccentric.geometry.FG_mm.normall: unknown distribution 'normall'; did you mean "
        "'normal'? (distributions: normal, normal_pct, uniform, uniform_pct)",
        ":8: uncertainty.inputs.eccentric.geometry.CH_mm.triangular: unknown distribution 'triangular' "
        "(distributions: normal, normal_pct, uniform, uniform_pct)"],
    "negative_width.yaml": [
        ":7: uncertainty.inputs.eccentric.geometry.FG_mm.normal: the width must be >= 0 (a standard deviation "
        "or half-width), got -0.05",
        ":8: uncertainty.inputs.eccentric.spring.rate_N_per_mm.uniform_pct: the width must be a finite number, "
        "got 'two'"],
    "bad_block.yaml": [
        ":3: uncertainty.samples: missing key",
        ":4: uncertainty.sample: unknown key; did you mean 'samples'?",
        ":5: uncertainty.seed: must be an integer in [0, 4294967295], got -1",
        ":6: uncertainty.method: must be one of sobol | random, got 'halton'",
        ":8: uncertainty.inputs.eccentric.geometry.branch: must be a number-valued key (scatter moves numbers)",
        ":9: uncertainty.inputs.eccentric.geometry.FG_mm: must be one distribution and its width, e.g. "
        "{normal: 0.05}; distributions: normal, normal_pct, uniform, uniform_pct",
        ":11: uncertainty.limits.kin_max_eror_pct: unknown response 'kin_max_eror_pct'; did you mean "
        "'kin_max_error_pct'?",
        ":12: uncertainty.limits.safety_factor_worst: must be \"<= NUMBER\" or \">= NUMBER\", got '> 3'"],
    "width_factor.yaml": [
        ":5: design.factors.uncertainty.eccentric.geometry.FG_mm: the width must be >= 0 (a standard deviation "
        "or half-width), got -0.1",
        ":6: design.factors.uncertainty.eccentric.geometry.CH_mm: sweeps the width of 'eccentric.geometry.CH_mm', "
        "which is not an uncertainty input; did you mean 'FG_mm'?"],
    "kinetostatic_timeseries.yaml": [
        ":3: outputs.timeseries: needs the multibody run, but outputs.multibody is false"],
    "too_many_runs.yaml": [
        ":5: uncertainty.samples: makes 130 runs (1 points x 65 samples, the nominal one included, x 2 "
        "suspensions); execution.max_runs is 100"],
    "with_replicates.yaml": [
        ":5: uncertainty: design.replicates and uncertainty: not both (each sample would need its own roads)",
        ":9: uncertainty.inputs.scenario.road.kind: must be a number-valued key (scatter moves numbers)",
        ":10: uncertainty.inputs.scenario.speed_kph: unknown parameter; did you mean 'speed_kmh'?",
        ":11: uncertainty.limits: must be a mapping of response -> \"<= X\" or \">= X\""],
    "with_optimize.yaml": [
        ":3: outputs.multibody: an optimisation runs the multibody model for its objectives: drop outputs.multibody",
        ":9: uncertainty: an optimize: study cannot have an uncertainty block (yet): evaluate the chosen designs in "
        "a study with design: rows",
        ":12: uncertainty.inputs: must be a non-empty mapping of <suspension>.<key> -> {normal: SD} | "
        "{uniform: HALF_WIDTH} (or normal_pct, uniform_pct)"],
}


def test_corpus_is_complete():
    assert sorted(EXPECTED) == sorted(p.name for p in BAD.glob("*.yaml"))


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_bad_uncertainty_messages(name, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # `run` must write nothing, not even results/
    code = main(["run", str(BAD / name), "--executor", "serial"])
    err = capsys.readouterr().err
    assert code == 2
    assert err.splitlines() == [f"{BAD / name}{line}" for line in EXPECTED[name]]
    assert "Traceback" not in err
    assert not any(tmp_path.iterdir()), "nothing written for a bad study"


def test_the_shipped_tolerance_study_is_valid():
    from suspension.study.design import check as design_check
    from suspension.study.design import uncertainty

    study, points = design_check.load("eccentric_tolerances")
    u = uncertainty.require(study)
    assert len(points) == 6 and u.samples == 256 and len(u.inputs) == 6
    assert [x.text for x in u.limits] == ["kin_max_error_pct <= 3.8", "safety_factor_worst >= 3"]
    assert study.outputs["multibody"] is False
