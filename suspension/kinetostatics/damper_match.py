"""k of ``damper.match: wheel``: the lever ratios at sag of this suspension and the reference.

``k = LR_this / LR_ref`` (both at their kinetostatic sags) turns the template's
curve into the one that gives the reference's damping at the wheel
(:func:`suspension.damper.law.effective_curve`).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the package imports this module's users; the type only for checkers
    from suspension.kinetostatics import KinematicSolution

from suspension.core.errors import InfeasibleError
import math

from suspension.damper.law import MATCH_CHOICES


def at_sag(params: dict) -> tuple[float, KinematicSolution]:
    """(sag WT in mm, ``solve`` at the sag) of a suspension; InfeasibleError without a sag."""
    from suspension.kinetostatics import sag_solution, solve, travel_span_mm

    sag, sol = sag_solution(params)
    if not math.isfinite(sag):
        raise InfeasibleError("no static sag within the travel (the full travel does not carry the static load)")
    if sol is not None:  # the solve that found the sag (read-only arrays)
        return sag, sol
    # Finite: the sag's solve over the whole travel closed, so the sag's own solve follows its coarse curve.
    return sag, solve(params, [sag], span_mm=travel_span_mm(params))


def lever_ratio_at_sag(params: dict) -> tuple[float, float]:
    """(sag WT in mm, lever ratio dWO/dl there) of a suspension; InfeasibleError without a sag."""
    sag, sol = at_sag(params)
    return sag, float(sol["lever_ratio"][0])


def match_k(params: dict, reference_params: dict | None) -> float:
    """k of ``damper.match`` for ``params``: 1 for ``none``, LR_this / LR_reference at sag for ``wheel``.

    Raises
    ------
    InfeasibleError
        ``wheel`` and either suspension has no static sag within its travel.
    ValueError
        ``wheel`` without a reference.
    """
    match = params.get("damper.match", "none")
    if match == "none":
        return 1.0
    if match != "wheel":
        raise ValueError(f"damper.match: must be one of {', '.join(MATCH_CHOICES)}; got {match!r}")
    if reference_params is None:
        raise ValueError("damper.match: wheel needs a reference suspension")
    try:
        _, lr_this = lever_ratio_at_sag(params)
    except InfeasibleError as err:
        raise InfeasibleError(f"damper.match: wheel: {err.reason}") from None
    try:
        _, lr_ref = lever_ratio_at_sag(reference_params)
    except InfeasibleError as err:
        raise InfeasibleError(f"damper.match: wheel: the reference has {err.reason}") from None
    return lr_this / lr_ref


__all__ = ["at_sag", "lever_ratio_at_sag", "match_k"]
