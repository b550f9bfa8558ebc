"""Link cross-sections and material, read from a template (flat dotted params).

A section is either ``rect`` (in-plane depth x out-of-plane width, a box when
``wall_mm`` > 0) or ``round`` (outer diameter = depth, a tube when ``wall_mm``
> 0). "In-plane" is the mechanism's plane: bending from the planar joint
forces bends a link about the out-of-plane axis, so ``second_moment_mm4`` is
taken about that axis and ``extreme_fibre_mm`` is half the depth.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

LINKS = {"eccentric": ("swingarm", "damper_lower", "damper_upper", "eccentric", "rod"),
         "reference": ("swingarm", "shock")}


@dataclass(frozen=True)
class Section:
    kind: str            # "rect" | "round"
    depth_mm: float      # in-plane size: rect height, round outer diameter
    width_mm: float = 0.0  # out-of-plane size of a rect (unused for round)
    wall_mm: float = 0.0   # 0: solid

    def _hollow(self) -> bool:
        return self.wall_mm > 0.0

    @property
    def area_mm2(self) -> float:
        h, b, t = self.depth_mm, self.width_mm, self.wall_mm
        if self.kind == "round":
            d_in = h - 2 * t if self._hollow() else 0.0
            return np.pi / 4 * (h**2 - d_in**2)
        return b * h - ((b - 2 * t) * (h - 2 * t) if self._hollow() else 0.0)

    @property
    def second_moment_mm4(self) -> float:
        """About the out-of-plane axis: in-plane bending."""
        h, b, t = self.depth_mm, self.width_mm, self.wall_mm
        if self.kind == "round":
            d_in = h - 2 * t if self._hollow() else 0.0
            return np.pi / 64 * (h**4 - d_in**4)
        return (b * h**3 - ((b - 2 * t) * (h - 2 * t) ** 3 if self._hollow() else 0.0)) / 12

    @property
    def min_second_moment_mm4(self) -> float:
        """Smallest of the two principal second moments: what buckling uses."""
        if self.kind == "round":
            return self.second_moment_mm4
        flipped = Section("rect", self.width_mm, self.depth_mm, self.wall_mm)
        return min(self.second_moment_mm4, flipped.second_moment_mm4)

    @property
    def extreme_fibre_mm(self) -> float:
        return self.depth_mm / 2

    def text(self) -> str:
        hollow = f" wall {self.wall_mm:g}" if self._hollow() else ""
        if self.kind == "round":
            return f"{'tube' if hollow else 'round'} D{self.depth_mm:g}{hollow}"
        return f"{'box' if hollow else 'rect'} {self.depth_mm:g}x{self.width_mm:g}{hollow}"


@dataclass(frozen=True)
class Material:
    name: str
    E_MPa: float
    yield_MPa: float
    density_kg_per_m3: float


def section(params: dict, link: str) -> Section:
    """The section of ``link`` from keys ``links.<link>.{section,depth_mm,width_mm,wall_mm}``."""
    k = f"links.{link}."
    return Section(params[k + "section"], float(params[k + "depth_mm"]), float(params.get(k + "width_mm", 0.0)),
                   float(params.get(k + "wall_mm", 0.0)))


def material(params: dict) -> Material:
    return Material(params["material.name"], float(params["material.E_MPa"]), float(params["material.yield_MPa"]),
                    float(params["material.density_kg_per_m3"]))
