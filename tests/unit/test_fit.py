"""suspension fit: the paper's 3.8 % from Table 1 and from perturbed starts; objectives; CLI; writer."""
from __future__ import annotations

import numpy as np
import pytest

from suspension import kinetostatics
from suspension.cli import main
from suspension.config.templates import load_suspension
from suspension.config.writer import template_yaml, write_template
from suspension.kinetostatics.curve_error import wheel_load_error
from suspension.kinetostatics.fit import DEFAULT_VARY, fit, rate_change_wt_mm
from suspension.kinetostatics.loop_margin import transmission_margin_deg

PAPER_MAX_ERROR = 0.038
WT_1MM = np.linspace(0.0, 170.0, 171)


@pytest.fixture(scope="module")
def ref():
    return load_suspension("reference").params


@pytest.fixture(scope="module")
def ecc():
    return load_suspension("eccentric")


def perturbed(params: dict, signs, pct: float = 5.0) -> dict:
    """Table 1 with every design variable moved by +-pct %."""
    out = dict(params)
    for key, sign in zip(DEFAULT_VARY, signs):
        out[key] = params[key] * (1.0 + sign * pct / 100.0)
    return out


def max_error(ref: dict, params: dict) -> float:
    """The number `suspension curves` prints: max relative WL error on the 1 mm grid."""
    return wheel_load_error(kinetostatics.solve(ref, WT_1MM), kinetostatics.solve(params, WT_1MM))["max_rel"]


def test_fit_from_table1_keeps_the_paper_error(ref, ecc):
    start_error = max_error(ref, ecc.params)
    res = fit(ref, ecc.params)
    assert res.feasible and not res.restored
    assert kinetostatics.check(res.params).feasible
    assert res.max_rel <= PAPER_MAX_ERROR
    assert res.max_rel <= start_error + 1e-9, "the fit must not make Table 1 worse"
    assert res.max_rel == pytest.approx(max_error(ref, res.params), rel=1e-12)
    assert res.params["spring.gas_force_N"] == ecc.params["spring.gas_force_N"], "gas force is not a variable"


def test_perturbed_start_through_the_cli(tmp_path, ref, ecc, capsys):
    """The issue's 'done' command: an infeasible +-5 % copy of eccentric.yaml back within 3.8 %."""
    start = perturbed(ecc.params, [1, -1, 1, -1, 1, -1, 1, -1])
    assert not kinetostatics.check(start).feasible, "this start must exercise the restoration"
    start_file = write_template(tmp_path / "start.yaml", start, ecc.sources)
    out = tmp_path / "fitted.yaml"
    assert main(["fit", "--start", str(start_file), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    for word in ("objective max", "max WL error", "RMS", "iterations", "wall"):
        assert word in printed
    fitted = load_suspension(str(out))
    assert max_error(ref, fitted.params) <= PAPER_MAX_ERROR
    assert all(k in fitted.sources for k in fitted.params if k not in ("kind", "description"))


@pytest.mark.slow
@pytest.mark.parametrize("signs", [[1] * 8, [-1] * 8, [1, 1, 1, -1, -1, -1, -1, -1], [-1, 1, 1, 1, 1, 1, 1, 1],
                                   [1, -1, -1, 1, 1, -1, -1, 1], [-1, -1, 1, 1, -1, -1, 1, 1],
                                   [1, 1, -1, 1, -1, 1, -1, -1], [-1, 1, -1, -1, 1, 1, -1, 1]])
def test_perturbed_starts_recover_the_paper_error(ref, ecc, signs):
    res = fit(ref, perturbed(ecc.params, signs))
    assert res.feasible and res.max_rel <= PAPER_MAX_ERROR
    assert kinetostatics.check(res.params).feasible


def test_an_unclosable_start_is_restored_not_crashed(ref, ecc):
    start = dict(ecc.params, **{"geometry.DE_mm": ecc.params["geometry.DE_mm"] * 1.05})
    with pytest.raises(Exception):
        kinetostatics.solve(start)
    assert np.min(transmission_margin_deg(start, WT_1MM)) < 0, "graded margin says the loop opens"
    res = fit(ref, start)
    assert res.restored and res.feasible and res.max_rel <= PAPER_MAX_ERROR


def test_loop_margin_is_the_solver_transmission_where_the_loop_closes(ecc):
    sol = kinetostatics.solve(ecc.params, WT_1MM)
    assert np.allclose(transmission_margin_deg(ecc.params, WT_1MM), sol["transmission_deg"], atol=1e-8)


def test_paper_objective_imposes_end_points_and_the_rate_change(ref, ecc):
    res = fit(ref, ecc.params, objective="paper")
    wt_b = rate_change_wt_mm(ref)
    wt = np.array([0.0, wt_b, 170.0])
    err = wheel_load_error(kinetostatics.solve(ref, wt), kinetostatics.solve(res.params, wt))["rel"]
    assert np.max(np.abs(err)) < 1e-4, "three points matched: the paper's target and constraints"
    assert 140.0 < wt_b < 147.0


@pytest.mark.slow
def test_default_max_objective_beats_rms_and_paper_on_max_error(ref, ecc):
    by = {obj: fit(ref, ecc.params, objective=obj) for obj in ("max", "rms", "paper")}
    assert by["max"].max_rel <= min(by["rms"].max_rel, by["paper"].max_rel) + 1e-4
    assert by["rms"].rms_rel <= by["max"].rms_rel + 1e-4


def test_vary_narrows_the_fit(ref, ecc):
    res = fit(ref, ecc.params, vary=["spring.rate_N_per_mm", "spring.preload_mm"])
    changed = {k for k in ecc.params if res.params[k] != ecc.params[k]}
    assert changed <= {"spring.rate_N_per_mm", "spring.preload_mm"}
    assert res.max_rel <= max_error(ref, ecc.params) + 1e-9


@pytest.mark.slow
def test_global_search_from_a_far_start(ref, ecc):
    start = perturbed(ecc.params, [1, -1, -1, 1, -1, 1, -1, 1], pct=10.0)
    res = fit(ref, start, global_search=True)
    assert res.feasible and res.max_rel <= PAPER_MAX_ERROR


@pytest.mark.parametrize("argv, message", [
    (["fit", "--out", "x.txt"], "--out: must end in .yaml, got x.txt"),
    (["fit", "--vary", "geometry.FG_nm", "--out", "x.yaml"],
     "--vary: geometry.FG_nm: unknown parameter of a eccentric template; did you mean 'FG_mm'?"),
    (["fit", "--objective", "paper", "--reference", "eccentric", "--out", "x.yaml"],
     "--objective paper: the reference must be a dual-rate 'reference' template"),
    (["fit", "--start", "eccentirc", "--out", "x.yaml"],
     "unknown suspension template 'eccentirc'; did you mean 'eccentric'? (shipped: eccentric, reference)"),
    (["fit", "--span-pct", "0", "--out", "x.yaml"], "--span-pct: must be between 0 and 100, got 0"),
])
def test_bad_fit_arguments_exit_2_with_one_line(argv, message, capsys, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(argv) == 2
    assert capsys.readouterr().err.splitlines() == [message]
    assert not (tmp_path / "x.yaml").exists()


@pytest.mark.parametrize("name", ["eccentric", "reference"])
def test_writer_round_trips_a_shipped_template(name, tmp_path):
    t = load_suspension(name)
    path = write_template(tmp_path / f"{name}.yaml", t.params, t.sources, header="copy")
    back = load_suspension(str(path))
    assert back.params == t.params
    assert {k: back.sources[k] for k in t.sources} == t.sources
    assert template_yaml(back.params, back.sources, header="copy") == path.read_text()
