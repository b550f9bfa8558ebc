"""Files a template names (its tire, its damper curve): they must load and pass their own schema.

``validate`` must refuse what ``run`` would fail on: a tire or curve is read
when a run is resolved, so a bad one would otherwise turn every row into a
``failed`` one (``set: {tire: /etc/passwd}`` validated).
"""
from __future__ import annotations

from suspension.core.errors import ConfigError, Problem
from suspension.damper.curve_file import load_damper_curve
from suspension.config.scenarios import load_tire

#: Template keys that name another file, which must load and pass its own schema.
FILE_KEYS = ("tire", "damper.curve")


def referenced_files(params: dict, near: str) -> list[tuple[str, Problem]]:
    """(key, problem) for every tire or damper curve named in ``params`` that does not load.

    Parameters
    ----------
    params : dict
        Flat template params (``tire``, ``damper.curve`` are read).
    near : str
        The template's file: names are also looked up beside it.

    Returns
    -------
    list of (str, Problem)
    """
    out = []
    for key, load in (("tire", lambda v: load_tire(v, near=near)),
                      ("damper.curve", lambda v: load_damper_curve(v, near=near))):
        value = params.get(key)
        if not isinstance(value, str):
            continue
        try:
            load(value)
        except ConfigError as err:
            out += [(key, p) for p in err.problems]
    return out
