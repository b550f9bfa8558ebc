"""suspension: parametric kinetostatic and multibody studies of motorcycle rear suspensions."""
from __future__ import annotations

__version__ = "0.1.0"
