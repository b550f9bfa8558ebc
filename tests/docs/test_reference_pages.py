"""The generated reference pages list everything the package knows, and fail loudly when they cannot.

The tables are made by docs/hooks/ at every `make docs`; these tests call the same
generators without MkDocs, so they run in `make test`.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "docs" / "hooks"))

import generated  # noqa: E402
import ref_keys  # noqa: E402
import ref_metrics  # noqa: E402


@pytest.fixture(scope="module")
def keys_page() -> str:
    page = (Path(generated.__file__).parents[1] / "reference" / "keys.md").read_text(encoding="utf-8")
    return generated.expand(page, "reference/keys.md")


@pytest.mark.parametrize("name, kind", [("reference", "suspension"), ("eccentric", "suspension"),
                                        ("leyni", "scenario"), ("quarter_vehicle", "scenario"),
                                        ("random_road_c", "scenario"), ("static_sweep", "scenario"),
                                        ("rear_190_55_17", "tire")])
def test_the_key_page_lists_every_key_describe_knows(keys_page, name, kind):
    import suspension as s

    missing = [k for k in s.describe(name, kind).key if f"`{k}`" not in keys_page and f"`road.{k}`" not in keys_page]
    assert missing == [], f"{name} ({kind}): not on the key page: {missing}"


def test_the_key_page_lists_every_study_section_solver_key_and_design_method(keys_page):
    from suspension.config.solver import SOLVER_SCHEMA
    from suspension.config.study.keys import DESIGN_KEYS, EXECUTION_SCHEMA, TOP_KEYS
    from suspension.study.design.points import METHODS

    assert all(f"`{k}`" in keys_page for k in TOP_KEYS)
    assert all(f"`design.{k}`" in keys_page for k in DESIGN_KEYS)
    assert all(f"`execution.{k}`" in keys_page for k in EXECUTION_SCHEMA)
    assert all(f"`solver.{k}`" in keys_page for k in SOLVER_SCHEMA)
    assert all(f"`{m}`" in keys_page for m in METHODS)


def test_a_section_key_without_a_meaning_fails_the_build(monkeypatch):
    monkeypatch.delitem(ref_keys.STUDY_MEANINGS, "tags")
    with pytest.raises(KeyError, match="study key 'tags' has no meaning"):
        ref_keys.study_section()


def test_an_unknown_generated_section_fails_the_build():
    with pytest.raises(KeyError, match="x.md: unknown generated section 'nope'"):
        generated.expand("# t\n\n<!-- generated: nope -->\n", "x.md")


def test_the_cli_page_lists_every_command_and_option():
    from suspension.commands import COMMANDS

    page = generated.expand("<!-- generated: cli -->")
    for name, module in COMMANDS.items():
        assert f"## `suspension {name}`" in page, name
        p = argparse.ArgumentParser()
        module.add_arguments(p)
        for action in p._actions:  # argparse keeps its actions only here
            if isinstance(action, argparse._HelpAction):
                continue
            for option in action.option_strings:
                assert f"`{option}`" in page, f"{name} {option}"


def test_the_metric_page_lists_every_result_column_with_its_direction():
    from suspension.signals.metrics import METRIC_NAMES
    from suspension.core.names import RESULTS

    page = generated.expand("<!-- generated: metrics-results -->")
    assert all(f"`{m}`" in page for m in METRIC_NAMES), "every metric the model computes has a row"
    acc = next(line for line in page.splitlines() if line.startswith("| `wheel_acc_max_ms2` |"))
    assert acc == f"| `wheel_acc_max_ms2` | {RESULTS['wheel_acc_max_ms2'].name} | m/s² | lower | 0.2 % of the value |"


def test_exit_code_1_is_documented_for_exactly_the_commands_that_return_it():
    assert set(ref_metrics.commands_returning_1()) == set(ref_metrics.EXIT_1)
    page = generated.expand("<!-- generated: exit-codes -->")
    assert "| 2 | bad input" in page and "| 130 |" in page
