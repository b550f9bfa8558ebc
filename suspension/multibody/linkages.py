"""The two mechanisms (paper Fig. 3) as planar bodies and joints on a frame body.

Both share the swing arm (hinged on the frame at the pivot O), the wheel
(its centre carried by the arm at the axle B, free to spin) and a two-body damper whose
lower body is hinged on the arm at C and whose upper body slides along the
line of the lower one (prismatic pair, rotation locked). The reference's upper
body is hinged on the frame at A; the eccentric's at G on the eccentric EFG,
which turns about F on the frame and is driven by the rod DE from D on the
damper's lower body. Gruebler: 1 suspension DOF + wheel spin, no redundant
constraints.

``pts`` are world points in metres at the initial configuration, from the
kinetostatic position solution, so every joint starts closed. Masses, centres
of mass and inertias come from ``kinetostatics.masses.link_properties``, the
numbers ``suspension check`` prints: one source for structure and dynamics.
"""
from __future__ import annotations

import numpy as np

from suspension.kinetostatics.masses import SHOCK_LOWER_SHARE
from suspension.multibody.bodies import Planar
from suspension.multibody.kinetostatic_cache import link_properties


def _carried_cg_m(props: dict, pts: dict) -> np.ndarray:
    """A link's centre of mass moved rigidly with its first two joints from WT = 0 to ``pts``.

    link_properties gives it at full extension; the model starts elsewhere
    (at sag), so we express it in the frame of two of the link's own points.
    """
    (n0, p0), (n1, p1) = list(props["points_mm"].items())[:2]
    p0, p1, cg = (np.asarray(v, float) / 1000.0 for v in (p0, p1, props["cg_mm"]))
    u0 = (p1 - p0) / np.linalg.norm(p1 - p0)
    local = np.array([np.dot(cg - p0, u0), u0[0] * (cg - p0)[1] - u0[1] * (cg - p0)[0]])
    q0, q1 = pts[n0], pts[n1]
    u = (q1 - q0) / np.linalg.norm(q1 - q0)
    return q0 + local[0] * u + local[1] * np.array([-u[1], u[0]])


def _link_body(pl: Planar, name: str, props: dict, pts: dict, weight: bool, mass_share: float = 1.0):
    pl.body(name, _carried_cg_m(props, pts), mass_share * props["mass_kg"], mass_share * props["inertia_kg_m2"],
            weight=weight)


def _arm_with_wheel(arm: dict, pts: dict, wheel_kg: float):
    """(centre of mass [m], mass [kg], inertia about it [kg m^2]) of the arm carrying the wheel's mass at B.

    A wheel hinged frictionless at B has the kinetic energy of a point mass at B
    riding on the arm plus its own spin: so the arm takes the wheel's mass (and
    its weight) at B, and the spin alone stays a coordinate (``Planar.spin``).
    """
    cg, b = _carried_cg_m(arm, pts), pts["B"]
    m_arm = arm["mass_kg"]
    mass = m_arm + wheel_kg
    com = (m_arm * cg + wheel_kg * b) / mass
    inertia = arm["inertia_kg_m2"] + m_arm * float(np.sum((cg - com) ** 2)) + wheel_kg * float(np.sum((b - com) ** 2))
    return com, mass, inertia


def _common(pl: Planar, p: dict, pts: dict, weight: bool, links: dict):
    com, mass, inertia = _arm_with_wheel(links["swingarm"], pts, p["masses.wheel_kg"])
    pl.body("swingarm", com, mass, inertia, weight=weight)
    pl.spin("wheel", pts["B"], p["masses.wheel_inertia_kg_m2"])
    pl.revolute("frame", "swingarm", pts["O"])


def reference(pl: Planar, p: dict, pts: dict, weight: bool) -> dict:
    """Shock straight from C on the swing arm to A on the frame."""
    links = link_properties(p)
    _common(pl, p, pts, weight, links)
    c, a = pts["C"], pts["A"]
    shock = links["shock"]
    # One shock link in the structure check, two bodies here (the prismatic pair):
    # each takes the share of the mass on its side of the shock's centre.
    m, (pc, pa) = shock["mass_kg"], (np.asarray(shock["points_mm"][k], float) for k in "CA")
    # Each body's centre of mass is carried with its own hinge (the lower body's with C,
    # the upper body's with A: _carried_cg_m uses the first point listed), so over the
    # travel each keeps its full-extension distance from its hinge.
    lower = {**shock, "mass_kg": m * LOWER_SHARE, "inertia_kg_m2": shock["inertia_kg_m2"] * LOWER_SHARE / 4,
             "points_mm": {"C": tuple(pc), "A": tuple(pa)}, "cg_mm": tuple(0.75 * pc + 0.25 * pa)}
    upper = {**shock, "mass_kg": m * (1 - LOWER_SHARE), "inertia_kg_m2": shock["inertia_kg_m2"] * (1 - LOWER_SHARE) / 4,
             "points_mm": {"A": tuple(pa), "C": tuple(pc)}, "cg_mm": tuple(0.25 * pc + 0.75 * pa)}
    _link_body(pl, "damper_lower", lower, pts, weight)
    _link_body(pl, "damper_upper", upper, pts, weight)
    pl.revolute("swingarm", "damper_lower", c)
    pl.revolute("frame", "damper_upper", a)
    pl.prismatic("damper_lower", c, "damper_upper", a)
    return {"shock_markers": (pl.marker("damper_lower", c), pl.marker("damper_upper", a)), "loop": []}


def eccentric(pl: Planar, p: dict, pts: dict, weight: bool) -> dict:
    """Damper C-H-G with the eccentric EFG and the rod DE closing the loop."""
    links = link_properties(p)
    _common(pl, p, pts, weight, links)
    c, d, e, f, g, h = (pts[k] for k in "CDEFGH")
    for name in ("damper_lower", "damper_upper", "eccentric", "rod"):
        _link_body(pl, name, links[name], pts, weight)
    pl.revolute("swingarm", "damper_lower", c)
    pl.prismatic("damper_lower", c, "damper_upper", g)
    pl.revolute("frame", "eccentric", f)
    pl.revolute("eccentric", "damper_upper", g)
    loop_d = pl.revolute("damper_lower", "rod", d)
    loop_e = pl.revolute("rod", "eccentric", e)
    return {"shock_markers": (pl.marker("damper_lower", c), pl.marker("damper_upper", g)),
            "loop": [loop_d, loop_e]}


#: Share of the reference shock's mass on its lower body (one number for the
#: dynamics and the kinetostatic unsprung mass).
LOWER_SHARE = SHOCK_LOWER_SHARE

BUILDERS = {"reference": reference, "eccentric": eccentric}
