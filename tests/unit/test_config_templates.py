"""Template loading: every bad input gives its one-line message, file and line."""
from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from suspension.cli import main
from suspension.core import folders
from suspension.config.templates import load_suspension
from suspension.core.yamlio import parse_yaml
from suspension.core.errors import ConfigError

BAD = Path(__file__).parents[1] / "data" / "bad_templates"

# file -> the exact lines the CLI must print (after the "path:" prefix where one is given)
EXPECTED = {
    "unknown_key.yaml": [":3: geometry.FG_nm: unknown key; did you mean 'FG_mm'?"],
    "misspelt_section.yaml": [":3: sprung.rate_N_per_mm: unknown key; did you mean 'spring.rate_N_per_mm'?"],
    "wrong_type.yaml": [":3: geometry.FG_mm: must be a number, got 'eight'"],
    "bool_as_number.yaml": [":3: spring.rate_N_per_mm: must be a number, got True"],
    "negative_length.yaml": [":7: geometry.FG_mm: must be > 0, got -8.8"],
    "angle_out_of_range.yaml": [":3: geometry.omega_deg: must be < 180, got 190"],
    "duplicate_key.yaml": [":4: geometry.FG_mm: duplicate key (first on line 3)"],
    "syntax_error.yaml": [":4: YAML syntax error: mapping values are not allowed here"],
    "python_tag.yaml": [":3: geometry.FG_mm: tag 'tag:yaml.org,2002:python/object/apply:os.system' "
                        "is not allowed (plain YAML values only)"],
    "many_problems.yaml": [":3: geometry.FG_mm: must be > 0, got -1",
                           ":4: geometry.EF_mm: must be > 0, got 0",
                           ":5: geometry.omega_deg: must be a number, got 'abc'",
                           ":7: spring.rate_N_per_m: unknown key; did you mean 'rate_N_per_mm'?"],
    "missing_keys.yaml": [":9: geometry.DE_mm: missing key", ":26: spring.rate_N_per_mm: missing key"],
    "unknown_kind.yaml": [":1: kind: must be one of reference, eccentric; got 'monoshock'"],
    "rod_eye_off_body.yaml": [":3: geometry.DH_mm: must be < geometry.CH_mm (57): D lies on the lower body"],
    "unknown_base.yaml": [":1: extends: unknown suspension template 'eccentirc'; did you mean 'eccentric'? "
                          "(shipped: eccentric, reference)"],
    "not_a_mapping.yaml": [":1: top level must be a mapping of keys to values"],
    "empty.yaml": [": file is empty"],
    "damper_scale_zero.yaml": [":4: damper.scale: must be > 0, got 0"],
    "damper_scale_too_big.yaml": [":4: damper.scale: must be <= 10, got 25"],
    "damper_scale_text.yaml": [":4: damper.scale: must be a number, got 'double'"],
    "damper_match_unknown.yaml": [":4: damper.match: must be one of none, wheel; got 'shaft'"],
}


def test_corpus_is_complete():
    assert sorted(EXPECTED) == sorted(p.name for p in BAD.glob("*.yaml"))


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_bad_template_messages(name, capsys, tmp_path):
    out = tmp_path / "c.csv"
    code = main(["curves", str(BAD / name), "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert err.splitlines() == [f"{BAD / name}{line}" for line in EXPECTED[name]]
    assert "Traceback" not in err
    assert not out.exists(), "nothing half-written"


def test_python_tag_is_never_constructed(tmp_path):
    marker = tmp_path / "owned"
    text = f"kind: eccentric\nx: !!python/object/apply:os.system ['touch {marker}']\n"
    with pytest.raises(ConfigError):
        parse_yaml(text, "t.yaml")
    assert not marker.exists()


def test_template_copied_elsewhere_still_resolves(tmp_path):
    copy = tmp_path / "mine.yaml"
    shutil.copy(folders.shipped("templates", "suspensions", "eccentric.yaml"), copy)
    t = load_suspension(str(copy))
    assert t.name == "mine" and t.params["geometry.FG_mm"] == 8.8
    child = tmp_path / "child.yaml"
    child.write_text("extends: eccentric\nspring:\n  rate_N_per_mm: 95.0\n")
    c = load_suspension(str(child))
    assert c.params["spring.rate_N_per_mm"] == 95.0 and c.params["geometry.DE_mm"] == 258.4


def test_overrides_are_validated():
    t = load_suspension("eccentric", {"spring.rate_N_per_mm": 95.0})
    assert t.params["spring.rate_N_per_mm"] == 95.0
    with pytest.raises(ConfigError) as err:
        load_suspension("eccentric", {"spring.rate_N_per_m": 95.0, "geometry.FG_mm": -1.0})
    lines = str(err.value).splitlines()
    assert lines == ["--set: spring.rate_N_per_m: unknown parameter; did you mean 'rate_N_per_mm'?",
                     "--set: geometry.FG_mm: must be > 0, got -1"]


def test_table1_values_under_their_keys():
    p = load_suspension("eccentric").params
    table1 = {"geometry.CH_mm": 57.0, "geometry.DH_mm": 36.2, "geometry.DE_mm": 258.4, "geometry.EF_mm": 42.2,
              "geometry.FG_mm": 8.8, "geometry.omega_deg": 85.1, "spring.rate_N_per_mm": 90.4,
              "spring.preload_mm": 24.0, "spring.gas_force_N": 84.5}
    assert {k: p[k] for k in table1} == table1


def test_every_shipped_key_has_a_source():
    for name in ("reference", "eccentric"):
        t = load_suspension(name)
        missing = [k for k in t.params if k not in ("kind", "description") and k not in t.sources]
        assert not missing, f"{name}: keys without a source: {missing}"
