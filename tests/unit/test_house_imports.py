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
import sys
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
    ("suspension.study",),  # design, store, run, optimize: one direction inside (test_no_package_cycles)
    ("suspension.multibody",),
    ("suspension.config",),
    ("suspension.kinetostatics", "suspension.road", "suspension.signals", "suspension.tire", "suspension.damper"),
    ("suspension.core",),  # errors, names, folders, safe writes: every floor may use them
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


def package_graph(edges, mods, package: str) -> dict[str, set[str]]:
    """Imports between the parts of ``package``: each subpackage one node, its own modules together one.

    A part is a direct subpackage (with everything below it) or ``package`` itself
    (its own modules, not those of its subpackages): ``study`` importing
    ``study.optimize`` while ``study.optimize`` imports a module of ``study`` is
    the cycle ``study -> study.optimize -> study``, although no module imports
    itself back.
    """
    subs = {m for m, (_, is_pkg) in mods.items() if is_pkg and m.rpartition(".")[0] == package}

    def part(m: str) -> str | None:
        if m != package and not m.startswith(package + "."):
            return None
        for sub in subs:
            if m == sub or m.startswith(sub + "."):
                return sub
        return package

    graph: dict[str, set[str]] = {}
    for m, targets in edges.items():
        if m == ROOT or part(m) is None:
            continue
        for t in targets:
            if t != ROOT and part(t) is not None and part(t) != part(m):
                graph.setdefault(part(m), set()).add(part(t))
    return graph


def package_cycles(edges, mods) -> list[str]:
    """Cycles between the parts of every package (see :func:`package_graph`)."""
    found = []
    for name, (_, is_pkg) in sorted(mods.items()):
        if is_pkg:
            found += cycles(package_graph(edges, mods, name))
    return found


def test_no_package_cycles():
    assert package_cycles(EDGES, MODS) == []


def test_the_checker_sees_a_package_importing_its_subpackage_back():
    # The layout before the house moves: study/runner.py ran optimisations (study.optimize.loop),
    # whose loop planned with study/plan.py. No module cycle, a package cycle.
    mods = {"suspension.study": (None, True), "suspension.study.runner": (None, False),
            "suspension.study.plan": (None, False), "suspension.study.optimize": (None, True),
            "suspension.study.optimize.loop": (None, False)}
    edges = {"suspension.study.runner": {"suspension.study.optimize.loop", "suspension.study.plan"},
             "suspension.study.optimize.loop": {"suspension.study.plan"}, "suspension.study.plan": set()}
    assert cycles(edges) == []
    assert package_cycles(edges, mods) == ["suspension.study -> suspension.study.optimize -> suspension.study"]
    edges["suspension.study.runner"].discard("suspension.study.optimize.loop")
    assert package_cycles(edges, mods) == []


def test_no_private_names_across_modules():
    assert PRIVATE == []


def test_only_multibody_imports_exudyn():
    users = sorted(m for m, (path, _) in MODS.items()
                   if any(isinstance(n, (ast.Import, ast.ImportFrom))
                          and any((getattr(n, "module", None) or a.name).split(".")[0] == "exudyn" for a in n.names)
                          for n in ast.walk(ast.parse(path.read_text(encoding="utf-8")))))
    assert [m for m in users if not m.startswith("suspension.multibody")] == []


#: What a command may import from the package: the facade (``suspension``), its implementation, the
#: errors it raises, and the other commands. A command parses its arguments and calls the facade;
#: what it computes, loads, writes or draws is the facade's, where a Python user gets it too.
COMMAND_IMPORTS = ("suspension.api", "suspension.core.errors", "suspension.commands")
#: Packages beyond the standard library a command may import, and only inside a function: to
#: print (pandas' display options) or to name what it catches. At module level, nothing but the
#: standard library: building the parser for ``--help`` must stay light.
COMMAND_LOCAL = frozenset({"pandas", "exudyn", "optuna", "matplotlib"})


def command_import_problems(name: str, text: str, targets: set[str]) -> list[str]:
    """What command module ``name`` imports beyond the rules; ``targets``: its edges (:func:`module_edges`)."""
    problems = [f"{name} -> {t}" for t in sorted(targets)
                if t != ROOT and not any(t == p or t.startswith(p + ".") for p in COMMAND_IMPORTS)]

    def walk(node: ast.AST, local: bool) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.Import):
                tops = [a.name.split(".")[0] for a in child.names]
            elif isinstance(child, ast.ImportFrom) and not child.level:
                tops = [(child.module or "").split(".")[0]]
            else:
                tops = []
            for top in tops:
                if top != ROOT and top not in sys.stdlib_module_names and not (local and top in COMMAND_LOCAL):
                    problems.append(f"{name} -> {top}" + ("" if local else " (at module level)"))
            walk(child, local or isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)))

    walk(ast.parse(text), False)
    return problems


def test_commands_import_only_the_facade():
    found = [problem for m, (path, _) in sorted(MODS.items()) if m.startswith("suspension.commands")
             for problem in command_import_problems(m, path.read_text(encoding="utf-8"), EDGES[m])]
    assert found == []


def test_the_checker_sees_a_command_reaching_past_the_facade():
    mods = {"suspension": (None, True), "suspension.commands": (None, True), "suspension.commands.x": (None, False),
            "suspension.commands.y": (None, False), "suspension.api": (None, True),
            "suspension.api.kinematics": (None, False), "suspension.config": (None, True),
            "suspension.config.templates": (None, False), "suspension.core": (None, True),
            "suspension.core.errors": (None, False), "suspension.core.out_files": (None, False)}
    text = ("import sys\nimport pandas\nfrom suspension.core.errors import UsageError\n"
            "from suspension.core.out_files import write_file\n"
            "def run(args):\n    import pandas as pd\n    import numpy.linalg\n    from suspension import simulate\n"
            "    from suspension.api.kinematics import check\n    from . import y\n"
            "    from suspension.config.templates import load_suspension\n")
    edges, _ = module_edges("suspension.commands.x", False, text, mods)
    assert command_import_problems("suspension.commands.x", text, edges) == [
        "suspension.commands.x -> suspension.config.templates", "suspension.commands.x -> suspension.core.out_files",
        "suspension.commands.x -> pandas (at module level)", "suspension.commands.x -> numpy"]


def test_every_command_function_is_annotated():
    missing = []
    for m, (path, _) in sorted(MODS.items()):
        if not m.startswith("suspension.commands"):
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                a = node.args
                params = [*a.posonlyargs, *a.args, *a.kwonlyargs, *(p for p in (a.vararg, a.kwarg) if p)]
                if node.returns is None or any(p.annotation is None for p in params):
                    missing.append(f"{m}.{node.name}")
    assert missing == []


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
