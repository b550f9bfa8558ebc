"""Run specs and run_ids: determinism, sharing, and what changes an id."""
from __future__ import annotations

import json

from hypothesis import given, settings, strategies as st

from suspension.study.store import code_version
from suspension.study.design import check as design_check
from suspension.study.store import identity
from suspension.study.run import plan


def write(tmp_path, text: str, name: str = "s.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


FACTORIAL = """\
suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    eccentric.spring.rate_N_per_mm: [80.0, 90.4, 100.0]
    scenario.speed_kmh: [30, 45]
"""


def test_rows_are_point_major_and_share_equal_runs(tmp_path):
    study, points = design_check.load(write(tmp_path, FACTORIAL))
    rows = plan.plan(study, points)
    assert [(r["point"], r["suspension"]) for r in rows] == [(i, s) for i in range(6) for s in ("reference", "eccentric")]
    ref = {r["run_id"] for r in rows if r["suspension"] == "reference"}
    ecc = {r["run_id"] for r in rows if r["suspension"] == "eccentric"}
    assert len(ref) == 2, "the reference only sees the speed"
    assert len(ecc) == 6 and not ref & ecc


def test_run_ids_are_deterministic_and_independent_of_the_file(tmp_path):
    a = plan.plan(*design_check.load(write(tmp_path, FACTORIAL, "a.yaml")))
    b = plan.plan(*design_check.load(write(tmp_path, "# a comment\n" + FACTORIAL, "b.yaml")))
    assert [r["run_id"] for r in a] == [r["run_id"] for r in b]


def test_int_and_float_levels_are_the_same_run(tmp_path):
    a = plan.plan(*design_check.load(write(tmp_path, FACTORIAL, "a.yaml")))
    b = plan.plan(*design_check.load(write(tmp_path, FACTORIAL.replace("[30, 45]", "[30.0, 45.0]"), "b.yaml")))
    assert [r["run_id"] for r in a] == [r["run_id"] for r in b]


def test_spec_carries_everything_by_value(tmp_path):
    study, points = design_check.load(write(tmp_path, FACTORIAL))
    row = plan.plan(study, points)[5]  # point 2 (rate 90.4, 30 km/h), eccentric
    s = row["spec"]
    assert s["params"]["spring.rate_N_per_mm"] == 90.4 and s["scenario"]["speed_kmh"] == 30
    assert s["damper_curve"]["force_N"] and s["tire"]
    json.dumps(s)  # plain data


def test_model_version_and_exudyn_change_the_id(monkeypatch):
    s = {"params": {"a": 1.0}}
    before = identity.run_id(s)
    monkeypatch.setattr(code_version, "model_version", lambda: "other")
    assert identity.run_id(s) != before
    monkeypatch.undo()
    monkeypatch.setattr(code_version, "exudyn_version", lambda: "0.0")
    assert identity.run_id(s) != before


def test_a_test_double_never_shares_ids_with_the_model():
    s = {"params": {"a": 1.0}}
    assert identity.run_id(s, "tests:fake") != identity.run_id(s)
    assert identity.run_id(s, None) == identity.run_id(s, "suspension.multibody.simulate:simulate")


def test_combination_rejected_by_cross_checks_is_infeasible(tmp_path):
    text = """\
suspensions: [eccentric]
scenario: leyni
design:
  factors:
    eccentric.geometry.DH_mm: [36.2, 60.0]
"""
    rows = plan.plan(*design_check.load(write(tmp_path, text)))
    assert rows[0]["status"] is None
    assert rows[1]["status"] == "infeasible" and "geometry.DH_mm must be < geometry.CH_mm" in rows[1]["error"]


@settings(max_examples=15, deadline=None)
@given(seed=st.integers(0, 2**31 - 1), samples=st.integers(1, 12),
       low=st.floats(6.0, 9.0), width=st.floats(0.1, 3.0))
def test_sampled_studies_are_reproducible_and_in_bounds(tmp_path_factory, seed, samples, low, width):
    text = f"""\
suspensions: [eccentric]
scenario: leyni
design:
  method: latin_hypercube
  seed: {seed}
  samples: {samples}
  factors:
    eccentric.geometry.FG_mm: {{low: {low!r}, high: {low + width!r}}}
    scenario.speed_kmh: [30, 45, 60]
"""
    folder = tmp_path_factory.mktemp("lhs")
    first = design_check.load(write(folder, text))
    again = design_check.load(write(folder, text, "copy.yaml"))
    assert first[1] == again[1] and len(first[1]) == samples
    for p in first[1]:
        assert low <= p["eccentric.geometry.FG_mm"] <= low + width
        assert p["scenario.speed_kmh"] in (30, 45, 60)
    ids = [r["run_id"] for r in plan.plan(*first)]
    assert ids == [r["run_id"] for r in plan.plan(*again)]


def test_canonical_refuses_objects():
    import pytest

    with pytest.raises(TypeError):
        identity.canonical({"x": object()})


def test_run_id_is_the_hash_of_the_documented_payload():
    """The fast run_id (JSON per entry, remembered) hashes exactly the text of the plain definition."""
    import hashlib
    import json

    from suspension.study.store import code_version
    from suspension.study.store import identity as specs

    def plain(run_spec, simulate=None):
        named = {k: v for k, v in run_spec.items() if k != "suspension"}  # a label, not hashed
        payload = {"spec": specs.canonical(named), "model": code_version.model_version(),
                   "exudyn": code_version.exudyn_version()}
        if simulate:
            payload["simulate"] = simulate
        text = json.dumps(payload, sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()[:20]

    cases = [{"params": {"a": 1, "b": 1.0, "c": True, "d": [1.0, 2.5]}, "z": None, "curve": [0.1, 0.2]},
             {"params": {"a": 1.0, "b": 1.0, "c": True, "d": [1.0, 2.5]}, "z": None, "curve": [0.1, 0.2]},
             {"nested": {"x": {"y": [1, "two", float("nan")]}}, "é": "ü"}]
    # A large flat table (a suspension's params) takes the direct path: every scalar kind, keys out of order.
    big = {f"k{i:02d}.x_mm": 0.1 * i for i in range(40)}
    big.update({"z.kind": "eccentric", "a.flag": False, "b.count": 3, "c.none": None, "d.nan": float("nan"),
                "e.inf": float("-inf"), "é.name": "ü", 7: 1e300, "f.tiny": 5e-324})
    cases.append({"params": big, "scenario": {"speed_kmh": 30}})
    # Remembered by value, a large table must still tell apart what equal keys conflate: -0.0 and 0.0,
    # 1 and True (the params of a sweep are remembered, see identity._entry_text).
    for a, b in ((0.0, -0.0), (1, True)):
        first, second = {"params": {**big, "g.x": a}}, {"params": {**big, "g.x": b}}
        for case in (first, second) * 2:
            assert specs.run_id(case) == plain(case)
        assert specs.run_id(first) != specs.run_id(second)
    for case in cases * 2:  # the second time from the remembered texts
        assert specs.run_id(case) == plain(case)
        assert specs.run_id(case, "m:f") == plain(case, "m:f")
    assert specs.run_id(cases[0]) == specs.run_id(cases[1]), "1 and 1.0 are the same value in a spec"
    named = {**cases[0], "suspension": "eccentric"}
    assert specs.run_id(named) == plain(named) == specs.run_id({**cases[0], "suspension": "trial_12"}), \
        "an exported trial (another template name, the same values) keeps its run_id"
