"""The nightly gate end to end on a tiny tagged study (runner test double, no Exudyn)."""
from __future__ import annotations

import shutil

import pytest
import test_runner_support as fake

from suspension.core import folders
from suspension.nightly import night as nights
from suspension.nightly import summary

STUDY = """\
description: tiny nightly study
suspensions:
  reference: {{template: reference}}
  mine: {{template: {template}}}
scenario: leyni
design:
  factors:
    scenario.speed_kmh: [30, 45]
{nightly}
tags: [nightly]
"""


@pytest.fixture
def house(tmp_path, monkeypatch):
    """A studies/ folder with one tagged and one untagged study, a template copy, results, baselines."""
    studies = tmp_path / "studies"
    studies.mkdir()
    template = tmp_path / "mine.yaml"
    shutil.copy(folders.shipped("templates", "suspensions", "eccentric.yaml"), template)
    (studies / "tiny.yaml").write_text(STUDY.format(template=template, nightly="nightly: {tolerances: {sag_mm: 0.5mm}}"))
    (studies / "other.yaml").write_text("suspensions: [reference]\nscenario: leyni\ntags: [weekly]\n")
    monkeypatch.setattr(folders, "study_folders", lambda: [studies])  # not the shipped ones
    return {"template": template, "results": tmp_path / "results", "baselines": tmp_path / "baselines",
            "studies": studies}


def _night(house):
    paths = nights.tagged_studies("nightly")
    return nights.night(paths, results_dir=house["results"], executor="serial", baselines_root=house["baselines"],
                        _simulate=fake.TARGET)


def _accept(house):
    return nights.accept(nights.tagged_studies("nightly"), results_dir=house["results"], executor="serial",
                         baselines_root=house["baselines"], _simulate=fake.TARGET)


def _edit(template, old, new):
    text = template.read_text()
    assert old in text
    template.write_text(text.replace(old, new))


def test_only_tagged_studies_run(house):
    assert [p.stem for p in nights.tagged_studies("nightly")] == ["tiny"]


def test_second_night_reuses_everything_and_no_baseline_is_not_a_regression(house):
    first, = _night(house)
    assert first.executed == 4 and not first.has_baseline and not first.regressed
    second, = _night(house)
    assert second.executed == 0 and second.reused == 4 and not second.regressed


def test_template_change_reruns_exactly_the_affected_runs(house):
    _night(house)
    _edit(house["template"], "gas_force_N: 84.5", "gas_force_N: 90.0")
    r, = _night(house)
    assert r.executed == 2 and r.reused == 2  # the copied template's two speeds, not the reference's


def test_metric_past_tolerance_regresses_within_does_not_and_accept_clears_it(house, tmp_path):
    _night(house)
    _accept(house)
    _edit(house["template"], "preload_mm: 24.0", "preload_mm: 23.9")  # sag moves by a fraction of a mm
    r, = _night(house)
    assert r.has_baseline and not r.regressed, [f for f in r.findings]
    _edit(house["template"], "preload_mm: 23.9", "preload_mm: 20.0")  # sag moves by several mm
    r, = _night(house)
    assert r.regressed
    sag = [f for f in r.findings if f.what == "sag_mm"]
    assert sag and all(f.regression for f in sag) and float(sag[0].new) > float(sag[0].old) + 0.5
    text = summary.markdown([r], "2026-12-13", "abc..def")
    assert "tiny" in text and "sag_mm" in text and sag[0].old in text and sag[0].new in text
    _accept(house)
    r, = _night(house)
    assert not r.regressed and r.executed == 0


def test_a_study_that_fails_to_run_is_a_regression_and_others_still_run(house):
    (house["studies"] / "broken.yaml").write_text("suspensions: [nope]\nscenario: leyni\ntags: [nightly]\n")
    results = _night(house)
    by_name = {r.name: r for r in results}
    assert by_name["broken"].regressed and "unknown suspension template 'nope'" in by_name["broken"].error
    assert by_name["tiny"].executed == 4 and not by_name["tiny"].regressed


def test_bad_tolerance_in_a_study_is_reported_with_file_and_line(house):
    from suspension.core.errors import ConfigError
    from suspension.study.design import check as design_check

    bad = house["studies"] / "tiny.yaml"
    bad.write_text(STUDY.format(template=house["template"], nightly="nightly: {tolerances: {sag_mm: 0.5N}}"))
    with pytest.raises(ConfigError) as err:
        design_check.load(str(bad))
    assert f"{bad}:9: nightly.tolerances.sag_mm: unit 'N' does not match the metric's unit 'mm'" in str(err.value)


def test_a_binary_file_in_studies_is_its_own_regression_not_the_nights(house):
    (house["studies"] / "blob.yaml").write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR")
    (house["studies"] / "latin1.yaml").write_bytes(b"description: caf\xe9\ntags: [nightly]\n")
    by_name = {r.name: r for r in _night(house)}
    assert "binary file" in by_name["blob"].error and "not UTF-8" in by_name["latin1"].error
    assert by_name["blob"].regressed and by_name["tiny"].executed == 4 and not by_name["tiny"].regressed


def test_a_baseline_with_only_its_header_does_not_pass(house):
    _night(house)
    _accept(house)
    runs = house["baselines"] / "tiny" / "runs.csv"
    runs.write_text(runs.read_text().splitlines()[0] + "\n")
    r, = _night(house)
    assert r.regressed and "baseline has no rows" in r.error  # was: "absent -> present", passed


def test_failed_runs_are_a_regression_even_without_a_baseline(house):
    # gas force 1.0 N makes the test double raise: that run's row is 'failed'
    _edit(house["template"], "gas_force_N: 84.5", "gas_force_N: 1.0")
    r, = _night(house)
    assert not r.has_baseline and r.regressed
    assert r.failures[0].startswith("tiny: 2 runs failed (first: ") and "injected failure" in r.failures[0]
    assert r.failures[-1].endswith("--retry failed,timeout")
    assert "Runs that failed" in summary.markdown([r], "2026-12-22", "abc..def")
    again, = _night(house)  # cached failures are still failures
    assert again.executed == 0 and again.regressed


def test_an_optimisation_in_the_nightly_is_refused_by_name(tmp_path):
    from suspension.core.errors import UsageError
    from suspension.nightly.night import run_study

    path = folders.shipped("studies", "eccentric_optimum.yaml")
    with pytest.raises(UsageError, match=r"eccentric_optimum.yaml: an optimisation has no fixed design points"):
        run_study(path, results_dir=tmp_path, executor="serial", workers=1, scheduler=None)
    assert not any(tmp_path.iterdir())  # refused before anything was written
