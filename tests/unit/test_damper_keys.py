"""damper.scale and damper.match: schema, run specs, run_ids and the row's resolved k."""
from __future__ import annotations

import pytest

from suspension.cli import main
from suspension.config.templates import load_suspension
from suspension.config.scenarios import load_scenario
from suspension.core.errors import ConfigError
from suspension.kinetostatics.damper_match import lever_ratio_at_sag
from suspension.config.runspec import resolve
from suspension.study.design import check as design_check
from suspension.study.run import plan

STUDY = """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    eccentric.damper.match: [none, wheel]
    eccentric.damper.scale: [1.0, 1.5]
"""


def write(tmp_path, text: str, name: str = "s.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def test_defaults_and_template_values():
    for name in ("reference", "eccentric"):
        p = load_suspension(name).params
        assert p["damper.scale"] == 1.0 and p["damper.match"] == "none"


def test_overrides_are_checked():
    with pytest.raises(ConfigError, match="damper.match: must be one of none, wheel; got 'shaft'"):
        load_suspension("eccentric", {"damper.match": "shaft"})
    with pytest.raises(ConfigError, match=r"damper.scale: must be > 0, got -1"):
        load_suspension("eccentric", {"damper.scale": -1.0})


def test_set_errors_exit_2_with_one_line(capsys):
    code = main(["simulate", "eccentric", "--scenario", "leyni", "--set", "eccentric.damper.scale=0"])
    err = capsys.readouterr().err
    assert code == 2 and err.strip() == "--set: eccentric.damper.scale: must be > 0, got 0"


def test_resolved_k_is_in_the_spec():
    ref, ecc = load_suspension("reference"), load_suspension("eccentric", {"damper.match": "wheel"})
    scen = load_scenario("leyni")
    s = resolve(ecc, scen, match_reference=ref.params)
    k = lever_ratio_at_sag(ecc.params)[1] / lever_ratio_at_sag(ref.params)[1]
    assert s["damper_match_k"] == pytest.approx(k, rel=1e-12) and 1.05 < k < 1.12  # 2.303 / 2.135
    assert resolve(ecc, scen)["damper_match_k"] == s["damper_match_k"]  # None: the shipped reference
    assert resolve(load_suspension("eccentric"), scen)["damper_match_k"] == 1.0


def test_both_keys_enter_the_run_id_and_the_row(tmp_path):
    study, points = design_check.load(write(tmp_path, STUDY))
    rows = plan.plan(study, points)
    ecc = [r for r in rows if r["suspension"] == "eccentric"]
    assert len({r["run_id"] for r in ecc}) == 4, "every (match, scale) is its own run"
    ref = {r["run_id"] for r in rows if r["suspension"] == "reference"}
    assert len(ref) == 1, "the eccentric's damper keys do not touch the reference"
    ks = {(r["factors"]["eccentric.damper.match"], r["spec"]["damper_match_k"]) for r in ecc}
    assert {m for m, k in ks if k == 1.0} == {"none"} and all(k > 1.0 for m, k in ks if m == "wheel")


def test_match_follows_the_reference_at_the_same_point(tmp_path):
    text = """\
suspensions:
  reference: {template: reference}
  eccentric: {template: eccentric, set: {damper.match: wheel}}
scenario: leyni
design:
  factors:
    reference.spring.preload_mm: [12.0, 17.4]
"""
    study, points = design_check.load(write(tmp_path, text))
    rows = plan.plan(study, points)
    ecc = [r for r in rows if r["suspension"] == "eccentric"]
    assert len({r["run_id"] for r in ecc}) == 2, "another reference sag, another k"
    for r in ecc:
        ref_p = {**load_suspension("reference").params, "spring.preload_mm": r["factors"]["reference.spring.preload_mm"]}
        want = lever_ratio_at_sag(r["spec"]["params"])[1] / lever_ratio_at_sag(ref_p)[1]
        assert r["spec"]["damper_match_k"] == pytest.approx(want, rel=1e-12)


def test_describe_shows_the_keys_and_wheel_numbers(capsys):
    assert main(["describe", "eccentric"]) == 0
    out = capsys.readouterr().out
    assert "damper.scale" in out and "damper.match" in out and "none | wheel" in out
    for col in ("wheel_rate_sag_N_per_mm", "damping_wheel_bump_Ns_per_m", "body_freq_hz", "wheel_hop_freq_hz",
                "unsprung_mass_eff_kg", "damper_match_k"):
        assert col in out


def test_curves_prints_the_wheel_numbers_matched_against_the_given_reference(tmp_path, capsys):
    mine = tmp_path / "mine.yaml"
    mine.write_text("extends: eccentric\ndamper:\n  match: wheel\n  scale: 1.5\n")
    assert main(["curves", "reference", str(mine), "--out", str(tmp_path / "c.csv")]) == 0
    err = capsys.readouterr().err.splitlines()
    ref = next(line for line in err if line.startswith("reference at sag:"))
    got = next(line for line in err if line.startswith("mine at sag:"))
    assert "damping at the wheel 1207 bump / 2414 rebound N s/m" in ref
    assert "damping at the wheel 1810 bump / 3620 rebound N s/m" in got  # 1.5 x the reference's at the wheel
    assert "damper scale 1.5, match wheel (k 1.0787)" in got
