"""The draws of a study's ``uncertainty:`` block and the rows they make (see :mod:`.uncertainty`).

:func:`planned` is what :func:`.plan.iter_plan` makes rows of when a study
has an uncertainty block: per design point, the nominal point itself
(``sample`` -1, kept for reference; the statistics use samples 0..n-1) and
then draws 0..n-1, each with the scattered values in the run's point (so in
its spec and run_id) and in the table's factor columns. A drawn value that
its key's schema refuses (a length <= 0, an angle >= 180 deg) makes that
suspension's row ``infeasible`` with the reason, not a crash (:func:`finish`).
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Iterator

import numpy as np

from suspension.study.design.points import unit_sample
from suspension.study.design.uncertainty import WIDTH_PREFIX, Uncertainty, require

if TYPE_CHECKING:
    from suspension.config.study.parse import Study

#: Row key carrying (table factors, {suspension or "scenario": reason}) from :func:`planned` to :func:`finish`.
DRAW = "_uncertainty_draw"
#: Sample number of the nominal point's row.
NOMINAL = -1
#: Unit samples are kept this far inside (0, 1): the normal's inverse CDF is +-inf at the ends,
#: and 1e-12 maps to 7.03 standard deviations, a tail no sample size here reaches.
_EDGE = 1e-12


def deviates(u: Uncertainty) -> np.ndarray:
    """``(samples, inputs)`` standard deviates: N(0, 1) for normal inputs, U(-1, 1) for uniform ones.

    Column j is input j in file order; row k is draw k, a prefix of the same
    sequence for any larger ``samples`` (same seed, method and inputs).
    """
    from scipy.stats import norm

    unit = unit_sample(u.method, u.samples, len(u.inputs), u.seed)
    z = np.empty_like(unit)
    for j, inp in enumerate(u.inputs):
        if inp.shape == "normal":
            z[:, j] = norm.ppf(np.clip(unit[:, j], _EDGE, 1.0 - _EDGE))
        else:
            z[:, j] = 2.0 * unit[:, j] - 1.0
    return z


def nominal(study: Study, key: str, point: dict) -> float:
    """The value ``key`` has at ``point`` before any scatter: the point's level, else the study's template's."""
    if key in point:
        return float(point[key])
    head, _, rest = key.partition(".")
    if head == "scenario":
        return float(study.scenario.params[rest])
    return float(study.members[head].template.params[rest])


def scattered(nominal_value: float, width: float, relative: bool, z: float) -> float:
    """One drawn value: ``nominal + width z``, or ``nominal (1 + width/100 z)`` for a % width."""
    return nominal_value * (1.0 + width / 100.0 * z) if relative else nominal_value + width * z


def planned(study: Study, points: list[dict]) -> Iterator[tuple[int, dict, dict, dict]]:
    """``(point index, run point, scenario overrides, row keys)`` per design point and sample, point-major.

    The run point is the design point without its width factors and with the
    inputs at their drawn values; the row keys are ``sample`` and :data:`DRAW`.
    """
    u = require(study)
    z = deviates(u)
    for index, point in enumerate(points):
        widths = [float(point.get(WIDTH_PREFIX + inp.key, inp.width)) for inp in u.inputs]
        design = {k: v for k, v in point.items() if not k.startswith(WIDTH_PREFIX)}
        base = [nominal(study, inp.key, point) for inp in u.inputs]
        for k in range(NOMINAL, u.samples):
            values = {inp.key: (base[j] if k == NOMINAL else scattered(base[j], widths[j], inp.relative, z[k, j]))
                      for j, inp in enumerate(u.inputs)}
            yield index, {**design, **values}, {}, {"sample": k, DRAW: ({**point, **values}, _refused(study, values))}


def _refused(study, values: dict) -> dict[str, str]:
    """``{suspension or "scenario": reason}`` for drawn values their key's schema refuses."""
    out: dict[str, str] = {}
    for key, value in values.items():
        text = study.check_value(key, value)
        if text:
            head = key.partition(".")[0]
            out[head] = (out[head] + "; " if head in out else "") + f"drawn {key} = {value:.6g}: {text}"
    return out


def finish(row: dict) -> dict:
    """A planned row of a drawn point: its table factors, and ``infeasible`` when a drawn value is refused."""
    table, refused = row.pop(DRAW)
    row["factors"] = table
    reason = "; ".join(r for r in (refused.get(row["suspension"]), refused.get("scenario")) if r)
    if reason:
        row.update(status="infeasible", error=reason, spec=None, kit=None)
    return row


def input_columns(study: Study) -> list[str]:
    """The inputs' factor columns (none without an uncertainty block)."""
    if getattr(study, "uncertainty", None) is None:
        return []
    return [inp.key for inp in require(study).inputs]
