"""Every example in the facade's docstrings runs, as written, in an empty folder.

The examples are the facade's documentation: one that no longer runs, or
prints something else, fails here. They run in a fresh temporary folder
(no ./studies, no ./results) after the shipped study ``leyni`` ran there
once, because the examples of open_results, rerun, gc, report and nightly
read its results. One pytest item per docstring.
"""
from __future__ import annotations

import doctest
import importlib
import io

import pytest

MODULES = ("suspension.api.simulation", "suspension.api.runs", "suspension.api.kinematics", "suspension.api.studies",
           "suspension.api.nightly_gate",
           "suspension.api.optimisation", "suspension.api.comparison", "suspension.api.curve_report",
           "suspension.api.fit_report", "suspension.api.claim", "suspension.api.choices",
           "suspension.study.store.results", "suspension.study.store.reading", "suspension.config.runspec")
FLAGS = doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE


def _examples():
    finder = doctest.DocTestFinder()
    for name in MODULES:
        for test in finder.find(importlib.import_module(name)):
            if test.examples:
                # The animate example renders a GIF frame by frame (10-20 s): run by make test-slow.
                marks = [pytest.mark.slow] if test.name.endswith(".animate") else []
                yield pytest.param(test, id=test.name, marks=marks)


@pytest.fixture(scope="module")
def house(tmp_path_factory):
    """An empty folder holding the results of one leyni run (serial: no pool to spawn)."""
    import suspension as s

    folder = tmp_path_factory.mktemp("doctest-house")
    with pytest.MonkeyPatch.context() as mp:
        mp.chdir(folder)
        mp.delenv("SUSPENSION_RESULTS", raising=False)
        s.run_study("leyni", executor="serial", progress=io.StringIO())
    return folder


@pytest.mark.parametrize("test", list(_examples()))
def test_docstring_example(test, house, monkeypatch):
    monkeypatch.chdir(house)
    monkeypatch.delenv("SUSPENSION_RESULTS", raising=False)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    out = io.StringIO()
    runner.run(test, out=out.write)
    assert runner.failures == 0, out.getvalue()


def test_every_public_facade_function_has_an_example():
    # The facade's promise: no public function without a runnable example.
    import inspect

    import suspension as s

    missing = [name for name in s.__all__ if name[0].islower() and not name.startswith("__")
               and inspect.isfunction(getattr(s, name)) and ">>>" not in (getattr(s, name).__doc__ or "")]
    assert missing == []
