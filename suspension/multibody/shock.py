"""The shock absorber as one Exudyn spring-damper with a compiled force law.

Spring + gas + stops come from ``kinetostatics.shock_law`` (a hinge sum in the
compression s, mm) and the damper from the hinge sum of the curve it runs
(the template's, scaled and matched: ``kinetostatics.damper``) in the
compression velocity (m/s). Evaluating the very same coefficients here keeps
kinetostatics and multibody in agreement by construction. The law is compiled
with ``exudyn.symbolic`` (20-40 % faster than a Python callback, identical
results to round-off) -- so it may only use the operations that module converts.
Compiled, each hinge sum is a balanced tree of ``IfThenElse`` over its linear
pieces: ``exudyn.symbolic`` evaluates only the branch taken, so a call costs
log2(n) comparisons instead of n hinges (the shock law runs at every residual).
"""
from __future__ import annotations

from typing import TYPE_CHECKING, Any, Callable, Mapping

import exudyn as exu
from exudyn.advancedUtilities import CreateSymbolicUserFunction
import exudyn.itemInterface as eii
if TYPE_CHECKING:  # the stub Exudyn ships for its compiled symbolic module
    import exudyn.symbolic as esym
else:
    esym = exu.symbolic

from suspension.kinetostatics.shock_force import hinge_coefficients
from suspension.kinetostatics import shock_law
from suspension.damper.law import effective_curve

# A hinge sum's coefficients (a, b, knots, slope changes): f(x) = a + b x + sum c_i max(x - k_i, 0).
Hinge = tuple[float, float, tuple, tuple]

def _hinge(a, b, knots, changes, x, hinge_max):
    out = a + b * x
    for k, c in zip(knots, changes):
        out = out + c * hinge_max(x - k, 0.0)
    return out


def _pieces(a, b, knots, changes):
    """The hinge sum as linear pieces: (sorted knots, [(a_j, b_j)]), piece j right of knot j - 1."""
    order = sorted(range(len(knots)), key=lambda i: knots[i])
    pieces = [(a, b)]
    for i in order:
        a, b = a - changes[i] * knots[i], b + changes[i]
        pieces.append((a, b))
    return [knots[i] for i in order], pieces


def _symbolic_hinge(a, b, knots, changes, x):
    """The hinge sum of ``x`` as a compiled binary search over its linear pieces."""
    ks, pieces = _pieces(a, b, knots, changes)

    def tree(lo, hi):
        if lo == hi:
            a_j, b_j = pieces[lo]
            return esym.Real(a_j) + b_j * x
        mid = (lo + hi + 1) // 2  # pieces[mid:] lie right of knot mid - 1
        return esym.IfThenElse(x < esym.Real(ks[mid - 1]), tree(lo, mid - 1), tree(mid, hi))

    return tree(0, len(pieces) - 1)


def shock_coefficients(params: dict, curve: Mapping[str, Any], damper_on: bool = True,
                       match_k: float = 1.0) -> tuple[Hinge, Hinge]:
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


def shock_force_N(spring: Hinge, damper: Hinge, s_mm: Any, v_m_per_s: Any,
                  hinge_max: Callable[[Any, float], Any] = max) -> Any:
    """Force pushing the eyes apart at compression ``s_mm`` and compression speed ``v_m_per_s``.

    Floats, or arrays with ``hinge_max=np.maximum``.
    """
    return _hinge(*spring, s_mm, hinge_max) + _hinge(*damper, v_m_per_s, hinge_max)


def add_shock(mbs: exu.MainSystem, marker_lower: int, marker_upper: int, extended_length_m: float,
              spring: Hinge, damper: Hinge) -> tuple[Any, Any]:
    """Add the shock between its two eyes; returns (object index, keep-alive handle).

    Exudyn's spring-damper force is positive in tension with deltaL = L - L0;
    with L0 the extended length, the compression is s = -1000 deltaL mm.
    """
    def force(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, force):
        return -(_symbolic_hinge(*spring, -1000.0 * deltaL) + _symbolic_hinge(*damper, -deltaL_t))

    handle = CreateSymbolicUserFunction(mbs, force, "springForceUserFunction",
                                        itemTypeName="ObjectConnectorSpringDamper")
    oShock = mbs.AddObject(eii.ObjectConnectorSpringDamper(
        markerNumbers=[marker_lower, marker_upper], referenceLength=extended_length_m,
        stiffness=0.0, damping=0.0, springForceUserFunction=handle))
    return oShock, handle


__all__ = ["add_shock", "shock_coefficients", "shock_force_N", "exu"]
