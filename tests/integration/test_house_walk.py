"""A walk from ``run_study`` to the stored table reads top-down: no module calls back into one that called it.

The walk is traced (``sys.setprofile``) while a small study runs with the
runner's test simulate. An edge ``a -> b`` is a call from a function of module
``a`` to one of module ``b`` that ``a`` names: a module-level function, a
method or a property it refers to by name. A function it was handed as a value
(a callback, a lambda, a generator it iterates) is the caller's choice, not a
step of the reader's walk, and does not count. The edges must form no cycle:
reading the modules in call order, no module is entered again after the walk
left it for a module it called.
"""
from __future__ import annotations

import io
import os
import sys
import textwrap
import types

import test_runner_support as fake

from suspension.core.folders import shipped


def _trace(call) -> dict[tuple[str, str], tuple[str, str]]:
    """{(caller module, callee module): (caller function, callee function)} of the named calls ``call()`` makes."""
    edges: dict[tuple[str, str], tuple[str, str]] = {}

    def profile(frame, event, arg):
        if event != "call" or frame.f_back is None:
            return
        back = frame.f_back
        callee, caller = frame.f_globals.get("__name__", ""), back.f_globals.get("__name__", "")
        if callee == caller or not (callee.startswith("suspension") and caller.startswith("suspension")):
            return
        if frame.f_code.co_name not in back.f_code.co_names:  # handed over as a value, not named
            return
        edges.setdefault((caller, callee), (back.f_code.co_name, frame.f_code.co_name))

    sys.setprofile(profile)
    try:
        call()
    finally:
        sys.setprofile(None)
    return edges


def _cycles(edges) -> list[list[str]]:
    """Strongly connected groups of more than one module (Tarjan)."""
    graph: dict[str, set[str]] = {}
    for a, b in edges:
        graph.setdefault(a, set()).add(b)
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                found.append(sorted(group))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def _described(edges, groups) -> list[str]:
    return [f"{a} -> {b} ({fa} calls {fb})" for group in groups for (a, b), (fa, fb) in sorted(edges.items())
            if a in group and b in group]


def test_a_study_run_reads_top_down(tmp_path, monkeypatch):
    from suspension.api.studies import execute, open_results

    monkeypatch.setenv(fake.DELAY_ENV, "0")

    def walk():
        summary = execute(shipped("studies", "leyni.yaml"), executor="serial", results_dir=tmp_path,
                          _simulate=fake.TARGET, stream=io.StringIO())
        assert open_results(os.path.dirname(summary["table"])).runs["status"].eq("ok").all()

    edges = _trace(walk)
    assert len(edges) > 40  # the walk was traced: loading, planning, running, storing, the tables
    assert any(b == "suspension.study.store.tables" for _, b in edges)
    groups = _cycles(edges)
    assert groups == [], "\n".join(_described(edges, groups))


def test_the_walk_counts_named_calls_and_not_callbacks():
    # Guards the rule: b calling a's function by name is an edge back (a cycle); b calling what a
    # handed it is not.
    a = types.ModuleType("suspension_walk_a")
    b = types.ModuleType("suspension_walk_b")
    a.__dict__["__name__"] = "suspension.walk_a"
    b.__dict__["__name__"] = "suspension.walk_b"
    exec(textwrap.dedent("""
        def helper():
            return 1
        def start(b):
            return b.run(helper) + b.back(__import__("sys").modules["suspension.walk_a"])
    """), a.__dict__)
    exec(textwrap.dedent("""
        def run(callback):
            return callback()
        def back(a):
            return a.helper()
    """), b.__dict__)
    sys.modules["suspension.walk_a"] = a
    try:
        edges = _trace(lambda: a.start(b))
    finally:
        del sys.modules["suspension.walk_a"]
    assert ("suspension.walk_b", "suspension.walk_a") in edges  # back() names a.helper
    assert edges[("suspension.walk_b", "suspension.walk_a")] == ("back", "helper")
    assert _cycles(edges) == [["suspension.walk_a", "suspension.walk_b"]]
    del edges[("suspension.walk_b", "suspension.walk_a")]
    assert _cycles(edges) == []  # run()'s call of the callback it was handed is not an edge
