"""The cheap half of a trial: what the kinetostatics says before any Exudyn run.

For one suspension's params: can the geometry move over its travel (the
study pre-pass of :mod:`..runner`), and if so its curves (stored like every
study run's), its wheel-load error against the study's reference
(``kin_max_error_pct``, the function of :mod:`..kin_error`), its sag as a share
of the travel and its worst link safety factor (:mod:`suspension.kinetostatics.structure`).
Milliseconds to a few hundred of them, against ~1 s for a multibody run:
a trial that breaks a constraint on these is rejected here.
"""
from __future__ import annotations

import math

from ... import kinetostatics
from ...kinetostatics.structure import worst_safety_factor
from .. import curve_records as curves, kin_error

from .constraints import CHEAP, COLUMNS  # noqa: F401 -- the pre-pass's columns, named where judged


def evaluate(params: dict, reference_curve: dict | None) -> dict:
    """The pre-pass of one suspension.

    Parameters
    ----------
    params : dict
        Flat, resolved suspension params.
    reference_curve : dict or None
        The study's reference curve in stored form (``kin_error.reference_curve``).

    Returns
    -------
    dict
        ``reason`` (why the geometry cannot move, or None), ``curve`` (stored
        form, None when infeasible) and ``values``: ``kin_max_error_pct`` (%,
        NaN for a reference-kind suspension), ``sag_travel_pct`` (static sag in
        % of the wheel travel) and ``safety_factor_worst`` (-), all NaN when infeasible.
    """
    reason, curve = curves.judged_curve(params)
    values = dict.fromkeys(CHEAP, math.nan)
    if reason is not None or curve is None:
        return {"reason": reason or "curves not finite", "curve": None, "values": values}
    if params.get("kind") != kin_error.REFERENCE_KIND:
        values["kin_max_error_pct"] = kin_error.max_error_pct(reference_curve, curve)
    values["sag_travel_pct"] = 100.0 * kinetostatics.sag_mm(params) / float(params["travel.wheel_travel_mm"])
    values["safety_factor_worst"] = worst_safety_factor(params)
    return {"reason": None, "curve": curve, "values": values}


#: The pre-pass as an executor target (see :func:`task`): trials are judged on the workers.
TARGET = "suspension.study.optimize.prepass:task"


def task(spec: dict) -> dict:
    """:func:`evaluate` in the shape of a simulate target, so that executors run it in parallel.

    ``spec`` is ``{"params", "run_spec", "reference_curve", "cheap"}``; the
    values come back as metrics, the curve as signals (float arrays) and the
    run spec's wheel-referenced columns (:mod:`..wheel_columns`) as static; an
    infeasible geometry as :class:`InfeasibleError` (the worker's
    ``infeasible`` record). The wheel columns cost ~45 ms, half the pre-pass:
    they are computed here, on the workers, and only for a trial that meets
    the cheap constraints ``cheap`` (:func:`.constraints.as_data`), the rest
    being rejected without them.
    """
    from ...errors import InfeasibleError
    from ..wheel_columns import of_spec
    from .constraints import broken
    from .schema import Constraint, Quantity

    out = evaluate(spec["params"], spec["reference_curve"])
    if out["reason"] is not None:
        raise InfeasibleError(out["reason"])
    cheap = [(Constraint(Quantity(d["column"], d["delta"]), d["op"], float(d["bound"])), d["reference"])
             for d in spec.get("cheap", ())]
    rejected = any(broken([c], out["values"], {c.quantity.column: ref}, {}) for c, ref in cheap)
    wheel = of_spec(spec["run_spec"]) if spec.get("run_spec") is not None and not rejected else {}
    return {"metrics": out["values"], "signals": out["curve"], "static": wheel}


def from_record(record: dict) -> dict:
    """A :func:`task` record back in :func:`evaluate`'s form, with ``wheel`` (a failed one keeps its error)."""
    if record["status"] != "ok":
        return {"reason": record["error"] or record["status"], "curve": None,
                "values": dict.fromkeys(CHEAP, math.nan), "status": record["status"], "wheel": {}}
    curve = {k: v.tolist() if hasattr(v, "tolist") else [float(x) for x in v] for k, v in record["signals"].items()}
    return {"reason": None, "curve": curve, "values": {c: record["metrics"].get(c, math.nan) for c in CHEAP},
            "wheel": dict(record["static"])}
