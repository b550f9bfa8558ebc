"""Designs made for variance-based and screening sensitivity analysis (SALib).

``design.expand`` dispatches ``method: saltelli`` and ``method: morris`` here.
Both need continuous factors (``{low, high}``); scalar constants are carried
through unchanged and use no sample dimension. Explicit level lists are
refused: Sobol indices and elementary effects are defined on a continuous
input space, and silently treating levels as ranges would change the question.

``saltelli``
    ``samples`` = N base samples (a power of two, so the scrambled Sobol' base
    sequence keeps its balance), ``seed``, ``calc_second_order`` (default
    ``True``, as SALib). N * (D + 2) points, or N * (2D + 2) with second
    order, in SALib's order: for each base sample j the block
    ``A_j, AB_j1 .. AB_jD, [BA_j1 .. BA_jD], B_j``. The analysis relies on
    this block layout (it deletes incomplete blocks, never single rows).
``morris``
    ``trajectories`` = r, ``levels`` = p (even, default 4), ``seed``.
    r * (D + 1) points; each consecutive (D + 1) rows are one trajectory that
    moves one factor at a time by p / (2 (p - 1)) of its range.

The seed goes straight to SALib, so the same block always gives the same
points (SALib 1.5+ takes ``seed`` as a numpy Generator seed).
"""
from __future__ import annotations

import warnings

import numpy as np

from suspension.study.design.factors import factor_bounds, factor_levels, is_int, plain



def _int_option(method: str, design: dict, key: str, minimum: int, default=None) -> int:
    """An integer option of the design block, validated."""
    value = plain(design.get(key, default))
    if not is_int(value) or value < minimum:
        raise ValueError(f"{method} design: {key} must be an integer >= {minimum}, got {value!r}")
    return int(value)


def salib_problem(method: str, factors: dict) -> tuple[dict, dict]:
    """SALib ``problem`` of the sampled factors, and the constants.

    Returns
    -------
    problem : dict
        ``num_vars``, ``names`` (file order), ``bounds`` ([low, high] each).
    constants : dict
        ``name -> value`` of scalar factors.
    """
    names, bounds, constants = [], [], {}
    for name, spec in factors.items():
        spec = plain(spec)
        if isinstance(spec, dict) and set(spec) == {"low", "high"}:
            names.append(name)
            bounds.append(list(factor_bounds(name, spec)))
        elif isinstance(spec, (list, tuple, dict)):
            raise ValueError(
                f"{method} design: factor {name!r} must be continuous {{low, high}} bounds; "
                "sensitivity designs do not sample level lists")
        else:
            constants[name] = factor_levels(spec, name)[0]
    if not names:
        raise ValueError(f"{method} design: needs at least one {{low, high}} factor")
    return {"num_vars": len(names), "names": names, "bounds": bounds}, constants


def second_order(design: dict) -> bool:
    """The ``calc_second_order`` option of a saltelli block (default True)."""
    value = plain(design.get("calc_second_order", True))
    if not isinstance(value, (bool, np.bool_)):
        raise ValueError(f"saltelli design: calc_second_order must be true or false, got {value!r}")
    return bool(value)


def salib_matrix(method: str, design: dict) -> tuple[np.ndarray, dict, dict]:
    """The raw SALib sample ``(n, D)``, its problem and the constants."""
    from SALib.sample import morris as morris_sample
    from SALib.sample import sobol as sobol_sample

    problem, constants = salib_problem(method, design.get("factors") or {})
    seed = _int_option(method, design, "seed", 0)
    if method == "saltelli":
        n = _int_option(method, design, "samples", 1)
        if n & (n - 1):
            lo = 1 << (n.bit_length() - 1)
            raise ValueError(f"saltelli design: samples must be a power of two (Sobol' balance), "
                             f"got {n}; try {lo} or {2 * lo}")
        with warnings.catch_warnings():
            # scipy's qmc warns about its own `seed` keyword; the value is what matters.
            warnings.simplefilter("ignore", DeprecationWarning)
            x = sobol_sample.sample(problem, n, calc_second_order=second_order(design), seed=seed)
    elif method == "morris":
        r = _int_option(method, design, "trajectories", 2)
        levels = _int_option(method, design, "levels", 2, default=4)
        if levels % 2:
            raise ValueError(f"morris design: levels must be even (symmetric step), got {levels}")
        x = morris_sample.sample(problem, r, num_levels=levels, seed=seed)
    else:
        raise ValueError(f"unknown SALib design method {method!r}")
    return np.asarray(x, dtype=float), problem, constants


def salib_points(method: str, design: dict, factors: dict) -> list[dict]:
    """Design points of a saltelli or morris block, factors in file order."""
    x, problem, constants = salib_matrix(method, {**design, "factors": factors})
    # Clip: SALib scales with low + u*(high-low), which can overshoot by an ulp.
    lows = np.array([b[0] for b in problem["bounds"]])
    highs = np.array([b[1] for b in problem["bounds"]])
    x = np.clip(x, lows, highs)
    column = {name: j for j, name in enumerate(problem["names"])}
    return [{name: (float(row[column[name]]) if name in column else constants[name])
             for name in factors} for row in x]
