"""Griffe extension: doctest lines in a docstring's body are shown as its Examples section.

The package's docstrings put a runnable example (``>>>``) after their prose or their
Returns section, which numpydoc tooling reads as plain text (and MkDocs then as markdown,
where ``[('leyni', 0, False)]`` is a broken link). This extension adds an ``Examples``
heading before the first doctest line of a docstring that has none, so the example is
rendered as code, and shows Sphinx roles as code; the source is not changed.
"""
from __future__ import annotations

import re

from griffe import Extension

_FIRST_DOCTEST = re.compile(r"^(\s*)>>> ", re.M)
#: Sphinx roles (:mod:`x`, :func:`~a.b`) that markdown would show raw: shown as code.
_ROLE = re.compile(r":(?:mod|func|class|data|meth|attr|obj|exc):`~?([^`]+)`")


class DoctestsAsExamples(Extension):
    def _fix(self, obj) -> None:
        doc = obj.docstring
        if doc is None:
            return
        doc.value = _ROLE.sub(r"`\1`", doc.value)
        if "\nExamples\n--------" in doc.value or not _FIRST_DOCTEST.search(doc.value):
            return
        match = _FIRST_DOCTEST.search(doc.value)
        start = match.start()
        doc.value = doc.value[:start].rstrip() + "\n\nExamples\n--------\n" + doc.value[start:].lstrip("\n")

    def on_instance(self, *, obj, **kwargs) -> None:  # noqa: ARG002 -- griffe's hook signature
        self._fix(obj)
