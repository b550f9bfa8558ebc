"""Arbitrary documents and bytes: the loaders either load or raise the project's own error, nothing else.

``FUZZ_EXAMPLES=1000`` searches longer (the default keeps ``make test`` short).
"""
from __future__ import annotations

import os

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from suspension.config.scenarios import load_scenario
from suspension.config.study.keys import DESIGN_KEYS, TOP_KEYS
from suspension.config.suspension_schema import SCHEMAS
from suspension.config.templates import load_suspension
from suspension.core.errors import SuspensionError
from suspension.study.design import check as design_check
from suspension.study.run import plan

# Keys the loaders know, so that generated documents reach past the unknown-key check.
_KEYS = sorted({*TOP_KEYS, *DESIGN_KEYS, "factors", "template", "set", "eccentric", "reference", "leyni",
                "scenario.speed_kmh", "eccentric.geometry.FG_mm", "low", "high", "start", "stop", "num", "step",
                "workers", "timeout_s", "max_runs", "road", "count", "spacing_m", "kind", "extends",
                *(k.split(".")[0] for k in SCHEMAS["eccentric"]), *SCHEMAS["eccentric"]})
_scalars = st.one_of(st.none(), st.booleans(), st.integers(-10**30, 10**30), st.floats(allow_nan=True),
                     st.text(max_size=12), st.sampled_from(["eccentric", "reference", "leyni", "full_factorial",
                                                            "latin_hypercube", "saltelli", "morris", "1:30",
                                                            "0x10", "yes", "nightly", "/etc/passwd", "..",
                                                            "1e400"]))
_keys = st.one_of(st.sampled_from(_KEYS), st.text(min_size=1, max_size=8))
_docs = st.recursive(_scalars, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                        st.dictionaries(_keys, inner, max_size=5)), max_leaves=25)
_FUZZ = settings(max_examples=int(os.environ.get("FUZZ_EXAMPLES", "40")), deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])


def _loads_or_refuses(load, path) -> None:
    try:
        load(str(path))
    except SuspensionError as err:
        assert str(err)  # the user gets a message, one line per problem
        assert all(p.message for p in err.problems)


@_FUZZ
@given(doc=st.dictionaries(_keys, _docs, max_size=8))
def test_study_loader_on_arbitrary_documents(tmp_path, doc):
    path = tmp_path / "fuzz.yaml"
    path.write_text(yaml.safe_dump(doc, allow_unicode=True))
    _loads_or_refuses(lambda p: plan.plan(*design_check.load(p)), path)


@_FUZZ
@given(doc=st.dictionaries(_keys, _docs, max_size=8))
def test_template_loaders_on_arbitrary_documents(tmp_path, doc):
    path = tmp_path / "fuzz.yaml"
    path.write_text(yaml.safe_dump({"kind": "eccentric", "extends": "eccentric", **doc}, allow_unicode=True))
    _loads_or_refuses(load_suspension, path)
    path.write_text(yaml.safe_dump(doc, allow_unicode=True))
    _loads_or_refuses(load_suspension, path)
    _loads_or_refuses(load_scenario, path)


@_FUZZ
@given(data=st.one_of(st.binary(max_size=300),
                      st.text(max_size=300).map(lambda t: t.encode("utf-8", "surrogatepass")),
                      st.sampled_from([b"a: &x [1]\nb: *x\n", b"a: " + b"[" * 400, b"\xff\xfe", b"a: !!binary x",
                                       b"suspensions: 42\n", b"- 1\n- 2\n", b"a: {b: }\n"])))
def test_loaders_on_arbitrary_bytes(tmp_path, data):
    path = tmp_path / "fuzz.yaml"
    path.write_bytes(data)
    _loads_or_refuses(design_check.load, path)
    _loads_or_refuses(load_suspension, path)
    _loads_or_refuses(load_scenario, path)
