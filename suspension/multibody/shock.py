"""The shock absorber as one Exudyn spring-damper with a compiled force law.

Spring + gas + stops come from ``kinetostatics.shock_law`` (a hinge sum in the
compression s, mm) and the damper from the hinge sum of the curve it runs
(the template's, scaled and matched: ``kinetostatics.damper``) in the
compression velocity (m/s). Evaluating the very same coefficients here keeps
kinetostatics and multibody in agreement by construction. The law is compiled
with ``exudyn.symbolic`` (20-40 % faster than a Python callback, identical
results) -- so it may only use the operations that module converts: +, *, max.
"""
from __future__ import annotations

from typing import Any, Mapping

import exudyn as exu
from exudyn.advancedUtilities import CreateSymbolicUserFunction
import exudyn.itemInterface as eii
esym = exu.symbolic

from ..kinetostatics.shock_force import hinge_coefficients
from ..kinetostatics import shock_law
from ..kinetostatics.damper import effective_curve


def _hinge(a, b, knots, changes, x, hinge_max):
    out = a + b * x
    for k, c in zip(knots, changes):
        out = out + c * hinge_max(x - k, 0.0)
    return out


def shock_coefficients(params: dict, curve: Mapping[str, Any], damper_on: bool = True, match_k: float = 1.0):
    """(spring hinge in mm -> N, damper hinge in m/s -> N) coefficient tuples.

    The damper is the template curve with ``damper.scale`` and the resolved
    ``damper.match`` factor ``match_k`` applied (``kinetostatics.damper``).
    """
    law = shock_law(params)
    spring = (law.a_N, law.b_N_per_mm, law.knots_mm, law.slope_changes_N_per_mm)
    if not damper_on:
        return spring, (0.0, 0.0, (), ())
    run = effective_curve(curve["velocity_m_per_s"], curve["force_N"], params.get("damper.scale", 1.0), match_k)
    return spring, hinge_coefficients(run["velocity_m_per_s"], run["force_N"])


def shock_force_N(spring, damper, s_mm, v_m_per_s, hinge_max=max):
    """Force pushing the eyes apart at compression ``s_mm`` and compression speed ``v_m_per_s``."""
    return _hinge(*spring, s_mm, hinge_max) + _hinge(*damper, v_m_per_s, hinge_max)


def add_shock(mbs, marker_lower, marker_upper, extended_length_m: float, spring, damper):
    """Add the shock between its two eyes; returns (object index, keep-alive handle).

    Exudyn's spring-damper force is positive in tension with deltaL = L - L0;
    with L0 the extended length, the compression is s = -1000 deltaL mm.
    """
    def _esym_max(x, y):
        return esym.max(x, esym.Real(y))

    def force(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, force):
        return -shock_force_N(spring, damper, -1000.0 * deltaL, -deltaL_t, _esym_max)

    handle = CreateSymbolicUserFunction(mbs, force, "springForceUserFunction",
                                        itemTypeName="ObjectConnectorSpringDamper")
    oShock = mbs.AddObject(eii.ObjectConnectorSpringDamper(
        markerNumbers=[marker_lower, marker_upper], referenceLength=extended_length_m,
        stiffness=0.0, damping=0.0, springForceUserFunction=handle))
    return oShock, handle


__all__ = ["add_shock", "shock_coefficients", "shock_force_N", "exu"]
