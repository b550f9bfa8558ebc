"""The plan's shared suspension kits: run_ids, specs and stored bytes exactly as resolving every run afresh gives.

The plan resolves and encodes a suspension's kit (params, damper curve, tire,
solver) once and shares it by reference among its runs (``plan._Kits``,
``config.runspec.resolve_kit``); run_id and the stored form take the kit's
texts only for that very object. These tests compare with the plain
definitions: one full ``resolve`` per row and the documented hashed payload.
"""
from __future__ import annotations

import hashlib
import json

import pytest

from suspension.config import runspec
from suspension.config.scenarios import scenario_overrider
from suspension.core.errors import ConfigError
from suspension.study.store import code_version
from suspension.study.design import check as design_check
from suspension.study.store import identity
from suspension.study.run import plan
from suspension.study.store import codec as spec_codec

# Geometry, the reference's spring (which damper.match: wheel reads), speed, road, a tire
# override (which changes the kit) and the solver: every part of a kit's key varies.
STUDY = """\
suspensions:
  reference: {template: reference}
  eccentric: {template: eccentric, set: {damper.match: wheel}}
scenario: leyni
design:
  factors:
    eccentric.geometry.FG_mm: [8.8, 9.4]
    reference.spring.rate2_N_per_mm: [200.0, 215]
    scenario.speed_kmh: [30, 45.0]
    scenario.road.height_mm: [20.0, 30]
    scenario.tire.vertical.damping_N_s_per_m: [200.0, 250.0]
    solver.step_s: [0.0005, 0.001]
"""
#: sha256 of the 128 run_ids (one a line, plan order) this study gets with the model and Exudyn
#: versions below: the ids a finished study is cached under. First main's (a5d1d67, before kits:
#: 0610a3b1...); since 36cc69b every spec carries solver.tail_step_s, a new default, so every id
#: changed once, checked against the plain definition by the next test. Issue 24's eccentric
#: solver (analytic slopes, not complex steps) moved the eccentric's sag and lever ratio in their
#: last bits (~1e-15 relative), hence the damper.match: wheel factor at FG 9.4
#: (1.077730818305066 -> ...065; at FG 8.8 it is unchanged) and the ids of those 32 rows (6687670a...).
#: Since the chain drive (issue 29) the shipped templates carry chain.* and vehicle.cg_height_mm,
#: which the stored anti-squat columns read: every id of a shipped template changed once more
#: (a template without those keys keeps its spec text and ids, test_chain_keys_absent_keep_run_ids);
#: with issue 24's solver, b7f5b5c9...
PRE_CHAIN_IDS_SHA256 = "6687670a108089ba19bc7b2fb9c4ba41257b6e62846d58aee867acbb435bcc19"
MAIN_IDS_SHA256 = "b7f5b5c952f41266e4249a012979b09d71ec923ea9155ae6ffc9303955e0ea15"


def _plain_run_id(spec: dict, simulate=None) -> str:
    """The documented definition of a run_id, without any remembered text."""
    named = {k: v for k, v in spec.items() if k != "suspension"}
    payload = {"spec": identity.canonical(named), "model": code_version.model_version(),
               "exudyn": code_version.exudyn_version()}
    if simulate:
        payload["simulate"] = simulate
    return hashlib.sha256(json.dumps(payload, sort_keys=True, separators=(",", ":")).encode()).hexdigest()[:20]


@pytest.fixture
def fixed_versions(monkeypatch):
    monkeypatch.setattr(code_version, "model_version", lambda: "model-fixed")
    monkeypatch.setattr(code_version, "exudyn_version", lambda: "exudyn-fixed")


def _rows(tmp_path, text=STUDY):
    path = tmp_path / "s.yaml"
    path.write_text(text)
    study, points = design_check.load(str(path))
    return study, list(points), plan.plan(study, points)


def test_run_ids_are_the_ones_main_gave(tmp_path, fixed_versions):
    _, _, rows = _rows(tmp_path)
    ids = [r["run_id"] for r in rows]
    assert len(ids) == 128 and len(set(ids)) == 64
    assert hashlib.sha256("\n".join(ids).encode()).hexdigest() == MAIN_IDS_SHA256


def test_specs_and_ids_equal_a_full_resolve_of_every_row(tmp_path, fixed_versions):
    study, points, rows = _rows(tmp_path)
    ref = study.members["reference"]
    for row in rows:
        point = row["factors"]
        members, scen_over, solver_over = plan._split(study, point)
        member = study.members[row["suspension"]]
        template = member.template.__class__(**{**member.template.__dict__,
                                                "params": {**member.template.params, **members[row["suspension"]]}})
        spec = runspec.resolve(template, study.scenario_with(scen_over), {**study.solver, **solver_over},
                               match_reference={**ref.template.params, **members["reference"]})
        assert row["spec"] == spec and list(row["spec"]) == list(spec), "same entries, same order (stored bytes)"
        assert row["run_id"] == _plain_run_id(spec) == identity.run_id(spec)
        assert spec_codec.split(row["spec"]) == spec_codec.split(spec)


def test_what_changes_a_kit_changes_the_id(tmp_path, fixed_versions):
    _, _, rows = _rows(tmp_path)

    def ids(**fixed):
        return {r["run_id"] for r in rows if r["suspension"] == "eccentric"
                and all(r["factors"][k] == v for k, v in fixed.items())}

    same = {"scenario.speed_kmh": 30.0, "scenario.road.height_mm": 20.0, "solver.step_s": 0.0005}
    # A changed suspension override (the geometry) within one scenario: another id.
    assert not ids(**same, **{"eccentric.geometry.FG_mm": 8.8}) & ids(**same, **{"eccentric.geometry.FG_mm": 9.4})
    # The scenario's tire override changes the kit's tire: another id, with the rest equal.
    a = ids(**same, **{"scenario.tire.vertical.damping_N_s_per_m": 200.0})
    b = ids(**same, **{"scenario.tire.vertical.damping_N_s_per_m": 250.0})
    assert a and b and not a & b
    tires = {r["spec"]["tire"]["vertical.damping_N_s_per_m"] for r in rows}
    assert tires == {200.0, 250.0}


def _without_chain(text: str) -> str:
    """A shipped template's text without the chain drive's keys and their sources (a template written before them)."""
    from suspension.kinetostatics.chain_drive import KEYS

    leaves = {k.rsplit(".", 1)[1] for k in KEYS}
    out, in_chain = [], False
    for line in text.splitlines():
        if line == "chain:":
            in_chain = True
            continue
        if in_chain and line.startswith("  "):
            continue
        in_chain = False
        key = line.strip().split(":", 1)[0]
        if key in KEYS or (line.startswith("  ") and key in leaves):
            continue
        out.append(line)
    return "\n".join(out) + "\n"


def test_chain_keys_absent_keep_run_ids(tmp_path, fixed_versions):
    """The chain keys are optional without defaults: a template without them has the spec, and ids, of before."""
    from suspension.core import folders

    study = STUDY
    for name in ("reference", "eccentric"):
        shipped = folders.shipped("templates", "suspensions", f"{name}.yaml").read_text()
        assert "chain:" in shipped and "cg_height_mm" in shipped
        path = tmp_path / f"old_{name}.yaml"
        path.write_text(_without_chain(shipped))
        study = study.replace(f"{{template: {name}", f"{{template: {path}")
    (tmp_path / "plan").mkdir()
    _, _, rows = _rows(tmp_path / "plan", study)
    assert all("chain.pitch_mm" not in r["spec"]["params"] for r in rows)
    ids = [r["run_id"] for r in rows]
    assert hashlib.sha256("\n".join(ids).encode()).hexdigest() == PRE_CHAIN_IDS_SHA256


def test_a_chain_key_changes_the_id(tmp_path, fixed_versions):
    """The stored anti-squat columns read the chain keys: another sprocket height, another run."""
    text = STUDY.replace("    solver.step_s: [0.0005, 0.001]\n", "    eccentric.chain.sprocket_y_mm: [5.0, 25.0]\n")
    _, _, rows = _rows(tmp_path, text)
    eccentric = [r for r in rows if r["suspension"] == "eccentric"]
    by_height = {h: {r["run_id"] for r in eccentric if r["factors"]["eccentric.chain.sprocket_y_mm"] == h}
                 for h in (5.0, 25.0)}
    assert by_height[5.0] and by_height[25.0] and not by_height[5.0] & by_height[25.0]


def test_rows_of_one_suspension_share_one_kit_by_reference(tmp_path):
    _, _, rows = _rows(tmp_path, STUDY.replace("damping_N_s_per_m: [200.0, 250.0]", "damping_N_s_per_m: [200.0]"))
    ecc = [r for r in rows if r["suspension"] == "eccentric"
           and r["factors"]["eccentric.geometry.FG_mm"] == 8.8 and r["factors"]["solver.step_s"] == 0.0005]
    assert len(ecc) == 8  # 2 reference springs x 2 speeds x 2 heights (FG, step and tire fixed)
    # damper.match: wheel reads the reference's spring: one kit per reference spring level.
    kits = {id(r["kit"]) for r in ecc}
    assert len(kits) == 2
    for r in ecc:
        assert all(r["spec"][k] is v for k, v in r["kit"].items())


def test_known_texts_are_used_only_for_the_very_object():
    kit = {"params": {"a.x_mm": 0.0, "b.n": 1}, "tire": {"k": 1.0}}
    known = identity.entry_texts(kit)
    spec = {**kit, "scenario": {"speed_kmh": 30.0}}
    assert identity.run_id(spec, known=known) == identity.run_id(spec) == _plain_run_id(spec)
    # Equal as a value (-0.0 == 0.0, True == 1), yet another text: never taken from the kit's.
    for params in ({"a.x_mm": -0.0, "b.n": 1}, {"a.x_mm": 0.0, "b.n": True}):
        other = {**spec, "params": params}
        assert params == kit["params"]
        assert identity.run_id(other, known=known) == _plain_run_id(other) != identity.run_id(spec)
    # The stored form likewise.
    codec_known = spec_codec.entry_texts(kit)
    assert spec_codec.split(spec, codec_known) == spec_codec.split(spec)
    other = {**spec, "params": {"a.x_mm": -0.0, "b.n": 1}}
    assert spec_codec.split(other, codec_known) == spec_codec.split(other) != spec_codec.split(spec)


def test_flat_tables_take_the_plain_text_whatever_their_key_order_and_values():
    cases = [{"b": 1.0, "a": "é\"x", "c": True, "d": None, "e": float("nan"), "f": float("-inf"), "g": -0.0, "h": 3},
             {"h": 3, "g": -0.0, "f": float("-inf"), "e": float("nan"), "d": None, "c": True, "a": "é\"x", "b": 1.0},
             {1: "one", "1": "text one"},  # keys whose str() is equal: canonical() merges them, so must the id
             {}]
    for scenario in cases:
        spec = {"scenario": scenario, "scenario_name": "leyni"}
        assert identity.run_id(spec) == _plain_run_id(spec)
    assert identity.run_id({"scenario": cases[0]}) == identity.run_id({"scenario": cases[1]}), "key order is no value"
    assert identity.run_id({"scenario": {"g": -0.0}}) != identity.run_id({"scenario": {"g": 0.0}})


def test_wire_with_a_memo_gives_the_same_text():
    big = {f"k{i}": float(i) for i in range(40)}
    specs = [{"params": big, "tire": big, "scenario": {"speed_kmh": float(v)}, "kind": "eccentric"} for v in range(3)]
    specs.append({"params": big})  # parts only
    stored: dict = {}
    memo: dict = {}
    for spec in specs * 2:
        blob, parts = spec_codec.split(spec)
        stored.update(parts)
        text = spec_codec.wire(blob, stored.__getitem__, memo)
        assert text == spec_codec.wire(blob, stored.__getitem__)
        assert json.loads(text) == spec


def test_a_remembered_road_course_never_serves_another_type():
    with_overrides = scenario_overrider("leyni")
    assert with_overrides({"road.count": 1}).params["duration_s"] > 0
    # True == 1 as a key: a cache keyed by value alone would pass it as a checked road.
    with pytest.raises(ConfigError, match="road.count"):
        with_overrides({"road.count": True})
    first = with_overrides({"road.count": 4.0}).params["duration_s"]
    assert with_overrides({"road.count": 4}).params["duration_s"] == first
