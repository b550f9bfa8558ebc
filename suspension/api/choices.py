"""What a command line offers as choices, found without parsing a template or a study.

Light on purpose: the commands read these while argparse builds ``--help``, which
must load neither numpy nor YAML (``tests/unit/test_cli_help.py``).
"""
from __future__ import annotations


def scenario_names() -> list[str]:
    """The scenario templates shipped with the package, by name (read from the folder, not parsed).

    >>> from suspension.api.choices import scenario_names
    >>> {"leyni", "static_sweep"} <= set(scenario_names())
    True
    """
    from suspension.core.folders import shipped_names

    return shipped_names("scenarios")


def max_workers() -> int:
    """The largest number of worker processes a study may ask for (``--workers``, ``execution.workers``).

    >>> from suspension.api.choices import max_workers
    >>> max_workers() >= 64
    True
    """
    from suspension.config.study.keys import MAX_WORKERS

    return MAX_WORKERS
