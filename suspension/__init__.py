"""suspension: parametric kinetostatic and multibody studies of motorcycle rear suspensions."""
from __future__ import annotations

__version__ = "0.1.0"
__all__ = ["load_results", "__version__"]


def __getattr__(name: str):
    # Lazy, so that `import suspension` stays light (no pandas until results are read).
    if name == "load_results":
        from .results import load_results

        return load_results
    raise AttributeError(f"module 'suspension' has no attribute {name!r}")
