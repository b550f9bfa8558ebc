"""Tolerance studies' draws: the widths asked for, common random numbers, prefixes, refused draws."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import stats

from suspension.study.design import check as design_check
from suspension.study.run import plan
from suspension.study.design import uncertainty_plan

FG = "eccentric.geometry.FG_mm"
RATE = "eccentric.spring.rate_N_per_mm"


def _study(tmp_path, body: str, name: str = "tol"):
    path = tmp_path / f"{name}.yaml"
    path.write_text("suspensions: [eccentric]\nscenario: leyni\noutputs: {multibody: false}\n" + body)
    return design_check.load(str(path))


def _values(study, points, key):
    """{(point, sample): drawn value of key} from the planned entries."""
    return {(i, extra["sample"]): p[key] for i, p, _, extra in uncertainty_plan.planned(study, points)}


@pytest.mark.parametrize("method", ["sobol", "random"])
def test_a_normal_width_is_recovered(tmp_path, method):
    """256 draws of N(8.8, 0.05): the mean within its t interval of 8.8, the sd within its chi-square interval."""
    study, points = _study(tmp_path, f"uncertainty:\n  samples: 256\n  seed: 3\n  method: {method}\n"
                                     f"  inputs: {{{FG}: {{normal: 0.05}}}}\n")
    values = _values(study, points, FG)
    x = np.array([v for (i, k), v in values.items() if k >= 0])
    assert values[(0, -1)] == 8.8 and x.size == 256
    n, mean, sd = x.size, x.mean(), x.std(ddof=1)
    half = stats.t.ppf(0.995, n - 1) * 0.05 / math.sqrt(n)  # 99 %: a correct draw fails 1 time in 100
    assert abs(mean - 8.8) < half
    lo, hi = (math.sqrt(stats.chi2.ppf(q, n - 1) / (n - 1)) * 0.05 for q in (0.005, 0.995))
    assert lo < sd < hi
    # and it is a normal: a Kolmogorov-Smirnov test against N(8.8, 0.05) does not reject it
    assert stats.kstest(x, "norm", args=(8.8, 0.05)).pvalue > 0.01


def test_sample_k_is_the_same_at_every_design_point(tmp_path):
    """Common random numbers: draw k moves every point by the same amount (absolute) or fraction (%)."""
    study, points = _study(tmp_path, f"design:\n  method: list\n  rows: [{{{FG}: 8.8, {RATE}: 90}}, "
                                     f"{{{FG}: 9.4, {RATE}: 80}}]\n"
                                     f"uncertainty:\n  samples: 16\n  seed: 1\n  inputs:\n"
                                     f"    {FG}: {{uniform: 0.1}}\n    {RATE}: {{normal_pct: 2}}\n")
    fg, rate = _values(study, points, FG), _values(study, points, RATE)
    for k in range(16):
        assert fg[(1, k)] - 9.4 == pytest.approx(fg[(0, k)] - 8.8, abs=1e-12)
        assert rate[(1, k)] / 80 == pytest.approx(rate[(0, k)] / 90, rel=1e-12)
    assert len({fg[(0, k)] for k in range(16)}) == 16  # and the draws differ from one another
    assert all(abs(fg[(0, k)] - 8.8) <= 0.1 for k in range(16))  # uniform: within the half-width


def test_more_samples_keep_the_first_draws(tmp_path):
    for method in ("sobol", "random"):
        few = _values(*_study(tmp_path, f"uncertainty:\n  samples: 8\n  seed: 1\n  method: {method}\n"
                                        f"  inputs: {{{FG}: {{normal: 0.05}}}}\n", "few"), FG)
        many = _values(*_study(tmp_path, f"uncertainty:\n  samples: 20\n  seed: 1\n  method: {method}\n"
                                         f"  inputs: {{{FG}: {{normal: 0.05}}}}\n", "many"), FG)
        assert all(many[key] == value for key, value in few.items())


def test_a_width_factor_scales_the_same_draws(tmp_path):
    study, points = _study(tmp_path, f"design:\n  factors: {{uncertainty.{FG}: [0.0, 0.05, 0.1]}}\n"
                                     f"uncertainty:\n  samples: 8\n  seed: 1\n  inputs: {{{FG}: {{uniform: 1}}}}\n")
    fg = _values(study, points, FG)
    for k in range(8):
        assert fg[(0, k)] == 8.8
        assert fg[(2, k)] - 8.8 == pytest.approx(2 * (fg[(1, k)] - 8.8), abs=1e-12)


def test_a_draw_outside_the_range_is_an_infeasible_row(tmp_path):
    """omega must stay below 180 deg: draws beyond are rows with status infeasible and the reason."""
    study, points = _study(tmp_path, "uncertainty:\n  samples: 16\n  seed: 1\n"
                                     "  inputs: {eccentric.geometry.omega_deg: {uniform: 120}}\n")
    rows = plan.plan(study, points)
    assert [r["sample"] for r in rows] == list(range(-1, 16))
    over = [r for r in rows if r["factors"]["eccentric.geometry.omega_deg"] >= 180]
    assert over, "the test needs draws beyond 180 deg"
    for r in over:
        assert r["status"] == "infeasible"
        assert "drawn eccentric.geometry.omega_deg = " in r["error"] and "must be < 180" in r["error"]
    assert len({r["run_id"] for r in rows}) == len(rows)  # every draw is its own run


def test_the_draws_are_in_the_run_id(tmp_path):
    body = "uncertainty:\n  samples: 4\n  seed: SEED\n  inputs: {" + FG + ": {normal: 0.05}}\n"
    one = plan.plan(*_study(tmp_path, body.replace("SEED", "1")))
    same = plan.plan(*_study(tmp_path, body.replace("SEED", "1"), "same"))
    other = plan.plan(*_study(tmp_path, body.replace("SEED", "2"), "other"))
    assert [r["run_id"] for r in one] == [r["run_id"] for r in same]
    assert one[0]["run_id"] == other[0]["run_id"]  # the nominal row does not depend on the seed
    assert not {r["run_id"] for r in one[1:]} & {r["run_id"] for r in other[1:]}


def test_a_scenario_input_scatters_every_suspension(tmp_path):
    path = tmp_path / "scen.yaml"
    path.write_text("suspensions: [reference, eccentric]\nscenario: leyni\nuncertainty:\n  samples: 4\n  seed: 1\n"
                    "  inputs: {scenario.speed_kmh: {normal_pct: 5}, eccentric.vehicle.payload_kg: {uniform: 20}}\n")
    study, points = design_check.load(str(path))
    rows = plan.plan(study, points)
    assert len(rows) == 2 * 5 and not any(r["status"] for r in rows)
    nominal = study.scenario.params["speed_kmh"]
    for k in range(4):
        pair = [r for r in rows if r["sample"] == k]
        speeds = {r["spec"]["scenario"]["speed_kmh"] for r in pair}
        assert len(speeds) == 1 and speeds != {nominal}  # both suspensions drive the drawn speed
        ref = next(r for r in pair if r["suspension"] == "reference")
        assert ref["spec"]["params"]["vehicle.payload_kg"] == 200.0  # the eccentric's payload is its own
