"""A study's scenario: loaded with the study's ``set:`` overrides, and the keys its factors may address.

Beside :mod:`.scenarios` rather than in it: that module is part of the model's
code hash (the worker imports it, see ``study.code_version``), so an edit there
gives every run a new run_id; these two only serve reading a study file.
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from suspension.config.scenarios import Scenario

#: Keys a factor may not vary: they change what a template *is*, not a value in it.
NOT_FACTORS = ("kind", "description")


def scenario_keys(study: Any) -> list[str]:
    """Keys a scenario factor of ``study`` (a :class:`.studies.Study`) may address.

    Returns
    -------
    list of str
        The scenario schema's keys, then the ``road.*`` keys of this study's scenario.
    """
    from suspension.config.scenarios import SCENARIO_SCHEMA

    road = [k for k in getattr(study.scenario, "params", {}) if k.startswith("road.")]
    return [k for k in SCENARIO_SCHEMA if k not in NOT_FACTORS] + road


def load_scenario_with(name: str, overrides: dict, where: str) -> Scenario:
    """``load_scenario`` with overrides, called the way its signature allows.

    Parameters
    ----------
    name : str
        Scenario template name or path.
    overrides : dict
        The study's ``set:`` values for the scenario (may be empty).
    where : str
        The study file, named in the override problems.
    """
    from suspension.config.scenarios import load_scenario

    return load_scenario(name, overrides or None, override_where=where)
