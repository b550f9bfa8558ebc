"""At least 85 % of suspension/'s public functions carry type annotations, so mypy checks their callers.

A function counts when it is public (its name, and no enclosing class's, starts with ``_``; nested
functions are not counted: they are implementation, nor ``@overload`` signatures) and annotated in full: its return and every
parameter but a method's ``self``/``cls``. ``python tests/facade/test_annotations.py`` lists the
ratio per package and the functions still to annotate.
"""
from __future__ import annotations

import ast
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "suspension"
MIN_RATIO = 0.85


def public_functions(tree: ast.Module) -> list[tuple[str, ast.FunctionDef | ast.AsyncFunctionDef, bool]]:
    """(qualified name, node, is a method) of every public module-level function and public method."""
    found: list[tuple[str, ast.FunctionDef | ast.AsyncFunctionDef, bool]] = []

    def walk(node: ast.AST, prefix: str, in_class: bool) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                if not child.name.startswith("_") and not _is_overload(child):
                    found.append((prefix + child.name, child, in_class))
            elif isinstance(child, ast.ClassDef):
                if not child.name.startswith("_"):
                    walk(child, f"{prefix}{child.name}.", True)
            elif not isinstance(child, ast.Lambda):
                walk(child, prefix, in_class)  # if/try blocks at module or class level

    walk(tree, "", False)
    return found


def _is_overload(node: ast.FunctionDef | ast.AsyncFunctionDef) -> bool:
    """An ``@overload`` signature: the function it describes is counted once, by its implementation."""
    return any((isinstance(d, ast.Name) and d.id == "overload") or (isinstance(d, ast.Attribute) and d.attr == "overload")
               for d in node.decorator_list)


def annotated(node: ast.FunctionDef | ast.AsyncFunctionDef, method: bool) -> bool:
    """Return and every parameter annotated (a method's first, ``self``/``cls``, needs none)."""
    args = node.args
    params = [*args.posonlyargs, *args.args]
    static = any(isinstance(d, ast.Name) and d.id == "staticmethod" for d in node.decorator_list)
    if method and not static and params:
        params = params[1:]
    params += [*args.kwonlyargs, *(a for a in (args.vararg, args.kwarg) if a is not None)]
    return node.returns is not None and all(p.annotation is not None for p in params)


def census(root: Path = PACKAGE) -> dict[Path, list[tuple[str, bool]]]:
    """Per module: (qualified name, annotated) of each public function."""
    out = {}
    for path in sorted(root.rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
        out[path] = [(name, annotated(node, method)) for name, node, method in public_functions(tree)]
    return out


def ratio(found: dict[Path, list[tuple[str, bool]]]) -> tuple[int, int]:
    flags = [ok for functions in found.values() for _, ok in functions]
    return sum(flags), len(flags)


def test_most_public_functions_are_annotated():
    done, total = ratio(census())
    assert total > 300, "the census found too few functions: is PACKAGE right?"
    missing = [f"{path.relative_to(ROOT)}: {name}" for path, functions in census().items()
               for name, ok in functions if not ok]
    assert done / total >= MIN_RATIO, (f"{done}/{total} = {done / total:.1%} of public functions annotated, "
                                       f"below {MIN_RATIO:.0%}; e.g.\n" + "\n".join(missing[:30]))


def test_the_census_counts_what_it_says(tmp_path):
    (tmp_path / "m.py").write_text(
        "def f(a: int) -> int:\n    def inner(x):\n        return x\n    return a\n\n"
        "def g(a, b: int) -> None: ...\n\ndef h(a: int): ...\n\ndef _private(a): ...\n\n"
        "class C:\n    def m(self, x: int) -> int: ...\n    @staticmethod\n    def s(x) -> None: ...\n"
        "    @classmethod\n    def k(cls) -> C: ...\n    def _p(self): ...\n\n"
        "class _Hidden:\n    def m(self): ...\n\n"
        "if True:\n    def late(*args: int, **kw: str) -> None: ...\n\n"
        "@overload\ndef o(x: int) -> int: ...\ndef o(x): ...\n", encoding="utf-8")
    found = census(tmp_path)[tmp_path / "m.py"]
    assert found == [("f", True), ("g", False), ("h", False), ("C.m", True), ("C.s", False), ("C.k", True),
                     ("late", True), ("o", False)]
    assert ratio({tmp_path / "m.py": found}) == (4, 8)


if __name__ == "__main__":
    found = census()
    parts = {"suspension/ (all)": found,
             "suspension/ without commands/": {p: f for p, f in found.items() if "commands" not in p.parts}}
    for label, subset in parts.items():
        done, total = ratio(subset)
        print(f"{label}: {done}/{total} = {done / total:.1%}")
    if "-v" in sys.argv:
        for path, functions in found.items():
            for name, ok in functions:
                if not ok:
                    print(f"{path.relative_to(ROOT)}: {name}")
