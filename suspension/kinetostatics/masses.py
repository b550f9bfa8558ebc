"""Masses, centres of mass and planar inertias of the links (paper section 2.3).

The paper took these from CAD; we compute them from the same template the
kinematics use: each link is one or more straight prismatic bars of its
section (sections.py) and the template's material density. A bar spans two
pin centres and ends in an eye boss of its own depth, counted as a straight
extension of depth/2 beyond each pin. The swing arm, a cast or welded part no
bar describes, takes ``masses.swingarm_*`` from the template. Any link can be
overridden with ``links.<link>.mass_kg`` and ``links.<link>.inertia_kg_m2``;
a mass override alone scales the computed inertia (same shape, other
density).

``link_properties(params)`` is what the multibody model calls. Centres of
mass are in frame coordinates (x forward, y up, mm, origin at the swing-arm
pivot) with the suspension fully extended (WT = 0), next to the link's own
joint points in the same configuration, so a body frame can be placed on any
of them. Inertias are about the centre of mass, about the out-of-plane axis.
"""
from __future__ import annotations

from typing import Sequence

import numpy as np
from numpy.typing import ArrayLike

from suspension.core.value_keys import Memo
from suspension.kinetostatics import positions

#: Link tables remembered per process (:func:`link_properties`).
MEMO_LINKS = 1024
_LINKS = Memo(MEMO_LINKS)
from suspension.kinetostatics.sections import LINKS, Section, material, section

# Joint points of each link (names of solve's points; "O" is the pivot at the origin).
LINK_POINTS = {
    "eccentric": {"swingarm": ("O", "B", "C"), "damper_lower": ("C", "D", "H"), "damper_upper": ("G", "H"),
                  "eccentric": ("F", "E", "G"), "rod": ("D", "E")},
    "reference": {"swingarm": ("O", "B", "C"), "shock": ("A", "C")},
}
#: Share of the reference shock's mass on its lower (swing-arm) body when the
#: dynamics split it in two (a prismatic pair): the body with the spring seat
#: and oil; the same split as the eccentric's damper bodies (1.2 of 2.1 kg).
SHOCK_LOWER_SHARE = 1.2 / 2.1
# The bars a link is made of, as pairs of its points.
_BARS = {"damper_lower": (("C", "H"),), "damper_upper": (("G", "H"),), "eccentric": (("F", "E"), ("F", "G")),
         "rod": (("D", "E"),), "shock": (("A", "C"),)}


def bar_properties(length_mm: float, sec: Section, density_kg_per_m3: float) -> tuple[float, float]:
    """Mass (kg) and inertia about the centre (kg m^2) of a straight prismatic bar.

    I = m L^2 / 12 + rho L I_section: the first term is the slender bar, the
    second the spread of the section across the bar's axis (m h^2/12 for a
    solid rectangle of depth h, m r^2/4 for a solid round bar).
    """
    mass = density_kg_per_m3 * sec.area_mm2 * length_mm * 1e-9
    inertia = mass * length_mm**2 * 1e-6 / 12 + density_kg_per_m3 * length_mm * sec.second_moment_mm4 * 1e-15
    return mass, inertia


def combine(parts: Sequence[tuple[float, ArrayLike, float]]) -> tuple[float, np.ndarray, float]:
    """(mass, cg, inertia about cg) of rigidly joined parts [(m kg, cg mm, I kg m^2 about own cg)]."""
    m = float(sum(p[0] for p in parts))
    cg = np.sum([p[0] * np.asarray(p[1], float) for p in parts], axis=0) / m
    inertia = float(sum(p[2] + p[0] * float(np.sum((np.asarray(p[1]) - cg) ** 2)) * 1e-6 for p in parts))
    return m, cg, inertia


def _points_extended(params: dict, span_mm) -> dict:
    sol = positions(params, [0.0], span_mm)
    pts = {k: np.asarray(v[0], float) for k, v in sol["points"].items()}
    pts["O"] = np.zeros(2)
    return pts


def _bar_link(pts, bars, sec, rho):
    parts = []
    for a, b in bars:
        eye_to_eye = float(np.hypot(*(pts[b] - pts[a])))
        m, i = bar_properties(eye_to_eye + sec.depth_mm, sec, rho)
        parts.append((m, 0.5 * (pts[a] + pts[b]), i))
    return combine(parts)


def _swingarm(params: dict, pts: dict):
    b = pts["B"]
    cg = b * params["masses.swingarm_cg_from_pivot_mm"] / np.hypot(*b)
    return params["masses.swingarm_kg"], cg, params["masses.swingarm_inertia_kg_m2"]


def link_properties(params: dict, span_mm: tuple[float, float] | None = None) -> dict:
    """{link: {mass_kg, cg_mm (x, y), inertia_kg_m2, points_mm {joint: (x, y)}, source}} at WT = 0.

    ``span_mm``: as ``kinetostatics.positions``'s (the travel span for a
    geometry known to close over it: the run's model and the wheel columns
    pass it, so the table comes from the travel's coarse curve, not a scan of
    its own). Remembered by value per process (the study pre-pass's wheel
    columns and the run's model ask for one geometry's table); each call gets
    its own copy, link by link (every value below is a float, str or tuple).
    """
    table = _LINKS.get(params, lambda: _link_properties(params, span_mm), span_mm)
    return {name: {**link, "points_mm": dict(link["points_mm"])} for name, link in table.items()}


def forget() -> None:
    """Forget the remembered link tables (tests)."""
    _LINKS.clear()


def _link_properties(params: dict, span_mm) -> dict:
    pts = _points_extended(params, span_mm)
    rho = material(params).density_kg_per_m3
    out = {}
    for link in LINKS[params["kind"]]:
        if link == "swingarm":
            m, cg, inertia = _swingarm(params, pts)
            source = "template masses.swingarm_*"
        else:
            m, cg, inertia = _bar_link(pts, _BARS[link], section(params, link), rho)
            source = "section and density"
        m_over = params.get(f"links.{link}.mass_kg")
        i_over = params.get(f"links.{link}.inertia_kg_m2")
        if m_over is not None:
            inertia, m, source = inertia * m_over / m, float(m_over), "template override"
        if i_over is not None:
            inertia, source = float(i_over), "template override"
        out[link] = {"mass_kg": float(m), "cg_mm": (float(cg[0]), float(cg[1])), "inertia_kg_m2": float(inertia),
                     "points_mm": {j: (float(pts[j][0]), float(pts[j][1])) for j in LINK_POINTS[params["kind"]][link]},
                     "source": source}
    return out
