"""The house's import rules, read from the source: floors, no cycles, no private names.

Every import counts, including those written inside functions: a function-local
import hides a cycle from Python's loader, not from a reader. Edges run from
module to module (``from .. import kinetostatics`` is an edge to
``suspension.kinetostatics``; ``from . import store`` inside ``suspension.study``
to ``suspension.study.store.store``). The root facade ``suspension/__init__.py`` is
exempt: it re-exports from every floor by design.
"""
from __future__ import annotations

import ast
from pathlib import Path

import suspension

PACKAGE = Path(suspension.__file__).resolve().parent
ROOT = "suspension"

#: Floors from the top down (docs/explanations/design.md): a module may import its own
#: floor and the floors below it, never one above.
FLOORS = (
    ("suspension.cli", "suspension.__main__", "suspension.commands"),
    ("suspension.api",),  # the facade's implementation, re-exported lazily by suspension/__init__.py
    ("suspension.nightly",),
    ("suspension.analysis", "suspension.figures"),
    ("suspension.study", "suspension.study.store.reading", "suspension.api.curve_table"),
    ("suspension.multibody",),
    ("suspension.config",),
    ("suspension.kinetostatics", "suspension.road.profile", "suspension.road.spec", "suspension.signals.metrics",
     "suspension.signals.spectra", "suspension.core.errors", "suspension.core.folders", "suspension.core.safe_io", "suspension.core.out_files", "suspension.core.names", "suspension.core.delta",
     "suspension.core.value_keys"),
)


def modules() -> dict[str, tuple[Path, bool]]:
    """{dotted name: (file, is a package)} of every module under suspension/."""
    out = {}
    for path in PACKAGE.rglob("*.py"):
        parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        package = parts[-1] == "__init__"
        if package:
            parts = parts[:-1]
        out[".".join(parts)] = (path, package)
    return out


def module_edges(name: str, package: bool, text: str, mods) -> tuple[set[str], list[str]]:
    """(modules that ``text``, the source of module ``name``, imports; private names it imports)."""
    def owner(dotted: str) -> str:
        while dotted not in mods:
            dotted = dotted.rpartition(".")[0]
        return dotted

    here = name if package else name.rpartition(".")[0]
    out, private = set(), []
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            out |= {owner(a.name) for a in node.names if a.name.split(".")[0] == ROOT}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here.split(".")[: len(here.split(".")) - (node.level - 1)]
                source = ".".join(base + ([node.module] if node.module else []))
            else:
                source = node.module or ""
            if source.split(".")[0] != ROOT:
                continue
            for alias in node.names:
                full = f"{source}.{alias.name}"
                if full in mods:
                    out.add(full)
                    continue
                out.add(owner(source))
                if alias.name.startswith("_") and not alias.name.startswith("__"):
                    private.append(f"{name}: imports {source}.{alias.name}")
    out.discard(name)
    return out, private


def imports(mods) -> tuple[dict[str, set[str]], list[str]]:
    """({module: modules it imports}, ["module: imports private name"]) of every module."""
    edges, private = {}, []
    for name, (path, package) in mods.items():
        edges[name], found = module_edges(name, package, path.read_text(encoding="utf-8"), mods)
        private += found
    return edges, private


def floor(name: str) -> int | None:
    for level, prefixes in enumerate(FLOORS):
        if any(name == p or name.startswith(p + ".") for p in prefixes):
            return len(FLOORS) - level
    return None


MODS = modules()
EDGES, PRIVATE = imports(MODS)


def test_every_module_has_a_floor():
    assert [m for m in MODS if m != ROOT and floor(m) is None] == []


def test_imports_run_down_the_floors():
    up = [f"{m} -> {t}" for m, targets in EDGES.items() if m != ROOT
          for t in targets if t != ROOT and floor(t) > floor(m)]
    assert up == []


def cycles(edges) -> list[str]:
    """Every cycle a depth-first walk meets, as ``a -> b -> a`` (the root facade left out)."""
    graph = {m: {t for t in ts if t != ROOT} for m, ts in edges.items() if m != ROOT}
    state: dict[str, int] = {}
    found = []

    def visit(node, stack):
        state[node] = 1  # on the current path
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == 1:
                found.append(" -> ".join(stack[stack.index(nxt):] + [nxt]))
            elif nxt not in state:
                visit(nxt, stack + [nxt])
        state[node] = 2  # done

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])
    return found


def test_no_import_cycles():
    assert cycles(EDGES) == []


def test_no_private_names_across_modules():
    assert PRIVATE == []


def test_only_multibody_imports_exudyn():
    users = sorted(m for m, (path, _) in MODS.items()
                   if any(isinstance(n, (ast.Import, ast.ImportFrom))
                          and any((getattr(n, "module", None) or a.name).split(".")[0] == "exudyn" for a in n.names)
                          for n in ast.walk(ast.parse(path.read_text(encoding="utf-8")))))
    assert [m for m in users if not m.startswith("suspension.multibody")] == []


def test_the_checker_sees_local_relative_imports_cycles_and_private_names():
    # Guards the test itself: a cycle hidden in a function, written relatively, is found.
    mods = {"suspension.config": (None, True), "suspension.config.a": (None, False),
            "suspension.multibody": (None, True), "suspension.multibody.b": (None, False)}
    a, _ = module_edges("suspension.config.a", False,
                        "def f():\n    from ..multibody import b\n", mods)
    b, private = module_edges("suspension.multibody.b", False,
                              "from ..config.a import _helper\n", mods)
    assert a == {"suspension.multibody.b"} and b == {"suspension.config.a"}
    assert private == ["suspension.multibody.b: imports suspension.config.a._helper"]
    assert cycles({"suspension.config.a": a, "suspension.multibody.b": b}) != []
    assert floor("suspension.multibody.b") > floor("suspension.config.a")  # a -> b goes up
