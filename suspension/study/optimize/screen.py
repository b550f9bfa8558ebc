"""The cheap half of a trial: what the kinetostatics says before any Exudyn run.

For one suspension's params: can the geometry move over its travel (the
study pre-pass of :mod:`..runner`), and if so its curves (stored like every
study run's), its wheel-load error against the study's reference
(``kin_max_error_pct``, the function of :mod:`..kin_error`), its sag as a share
of the travel and its worst link safety factor (:mod:`suspension.kinetostatics.structure`).
A small fraction of a multibody run's cost:
a trial that breaks a constraint on these is rejected here.
"""
from __future__ import annotations

import math

from suspension import kinetostatics
from suspension.kinetostatics.chain_drive import COLUMNS as DRIVE_COLUMNS, drive_quantities
from suspension.kinetostatics.structure import worst_safety_factor
from suspension.study.store import curve_records as curves
from suspension.study.store import kin_error

from suspension.study.design.constraints import CHEAP, COLUMNS  # noqa: F401 -- the pre-pass's columns, named where judged


def evaluate(params: dict, reference_curve: dict | None, tire: dict | None = None) -> dict:
    """The pre-pass of one suspension.

    Parameters
    ----------
    params : dict
        Flat, resolved suspension params.
    reference_curve : dict or None
        The study's reference curve in stored form (``kin_error.reference_curve``).
    tire : dict or None
        The run spec's flat tire, for the chain drive's columns (anti-squat needs
        the loaded radius); None leaves them NaN.

    Returns
    -------
    dict
        ``reason`` (why the geometry cannot move, or None), ``curve`` (stored
        form, None when infeasible) and ``values``: ``kin_max_error_pct`` (%,
        NaN for a reference-kind suspension), ``sag_travel_pct`` (static sag in
        % of the wheel travel), ``safety_factor_worst`` (-) and the chain drive's
        (``kinetostatics.chain_drive.COLUMNS``, NaN without a chain drive or a tire),
        all NaN when infeasible.
    """
    reason, curve = curves.judged_curve(params)
    values = dict.fromkeys(CHEAP, math.nan)
    if reason is not None or curve is None:
        return {"reason": reason or "curves not finite", "curve": None, "values": values}
    if params.get("kind") != kin_error.REFERENCE_KIND:
        values["kin_max_error_pct"] = kin_error.max_error_pct(reference_curve, curve)
    sag = kinetostatics.sag_mm(params)
    values["sag_travel_pct"] = 100.0 * sag / float(params["travel.wheel_travel_mm"])
    values["safety_factor_worst"] = worst_safety_factor(params)
    if tire is not None:
        try:
            values.update(drive_quantities(params, tire, sag))
        except ValueError:  # a chain that cannot run (one pitch circle holds the other): NaN, as in a study row
            pass
    return {"reason": None, "curve": curve, "values": values}


#: The pre-pass as an executor target (see :func:`task`): trials are judged on the workers.
TARGET = "suspension.study.optimize.screen:task"


def task(spec: dict) -> dict:
    """:func:`evaluate` in the shape of a simulate target, so that executors run it in parallel.

    ``spec`` is ``{"params", "run_spec", "reference_curve", "cheap"}``; the
    values come back as metrics, the curve as signals (float arrays) and the
    run spec's wheel-referenced columns (:mod:`..wheel_columns`) as static; an
    infeasible geometry as :class:`InfeasibleError` (the worker's
    ``infeasible`` record). The wheel columns are about half the pre-pass:
    they are computed here, on the workers, and only for a trial that meets
    the cheap constraints ``cheap`` (:func:`.constraints.as_data`), the rest
    being rejected without them.
    """
    from suspension.core.errors import InfeasibleError
    from suspension.study.store.wheel_columns import of_spec
    from suspension.study.design.constraints import broken
    from suspension.study.design.optimize_schema import Constraint, Quantity

    run_spec = spec.get("run_spec")
    out = evaluate(spec["params"], spec["reference_curve"], run_spec["tire"] if run_spec is not None else None)
    if out["reason"] is not None:
        raise InfeasibleError(out["reason"])
    cheap = [(Constraint(Quantity(d["column"], d["delta"]), d["op"], float(d["bound"])), d["reference"])
             for d in spec.get("cheap", ())]
    rejected = any(broken([c], out["values"], {c.quantity.column: ref}, {}) for c, ref in cheap)
    # A rejected trial keeps the chain drive's columns (a constraint on them may be what rejected
    # it): the evaluator reads them back from here when it judges a stored trial again.
    wheel = of_spec(run_spec) if run_spec is not None and not rejected else \
        {c: out["values"][c] for c in DRIVE_COLUMNS if math.isfinite(out["values"][c])}
    return {"metrics": out["values"], "signals": out["curve"], "static": wheel}


def from_record(record: dict) -> dict:
    """A :func:`task` record back in :func:`evaluate`'s form, with ``wheel`` (a failed one keeps its error)."""
    if record["status"] != "ok":
        return {"reason": record["error"] or record["status"], "curve": None,
                "values": dict.fromkeys(CHEAP, math.nan), "status": record["status"], "wheel": {}}
    curve = {k: v.tolist() if hasattr(v, "tolist") else [float(x) for x in v] for k, v in record["signals"].items()}
    return {"reason": None, "curve": curve, "values": {c: record["metrics"].get(c, math.nan) for c in CHEAP},
            "wheel": dict(record["static"])}
