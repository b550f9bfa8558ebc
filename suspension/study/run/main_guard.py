"""Start child processes without the user's ``__main__``.

``multiprocessing`` (spawn and forkserver alike) hands every child the path of
the parent's main module, and the child runs that file again to rebuild it.
For a user's script without an ``if __name__ == "__main__":`` guard that
means the study starts once more in every worker (and in the fork server),
and for ``python - < script.py`` the child looks for a file named
``<stdin>`` and dies. Workers here run only the package's own code on plain
data, so they need nothing from the user's main module: while a child is
started, ``__main__`` is a blank module of ours, and the child prepares from
nothing.
"""
from __future__ import annotations

import sys
import threading
import types
from contextlib import contextmanager
from typing import Iterator

_LOCK = threading.Lock()
_BLANK = types.ModuleType("__main__", "stands in for the user's main module while a worker starts")
_BLANK.__spec__ = None  # no module name, no file: multiprocessing then passes no main to the child


@contextmanager
def without_user_main() -> Iterator[None]:
    """Within this block, processes started by ``multiprocessing`` do not import ``__main__``."""
    with _LOCK:
        saved = sys.modules.get("__main__")
        sys.modules["__main__"] = _BLANK
        try:
            yield
        finally:
            if saved is not None:
                sys.modules["__main__"] = saved
