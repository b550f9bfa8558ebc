"""A tire template: its keys with units and bounds, and its file read and checked.

The one home of what a tire file may say (:data:`TIRE_SCHEMA`); a scenario
may override any of these keys as ``tire.<key>`` (``config.scenarios``), and
the law that turns them into forces is :mod:`suspension.tire.law`.
"""
from __future__ import annotations

from typing import Any

from suspension.core.fields import Field, raise_if, validate
from suspension.core.folders import find_template
from suspension.core.yamlio import flatten, load_yaml

_POS: dict[str, Any] = dict(low=0.0, low_open=True)

TIRE_SCHEMA = {
    "radius_m": Field(float, "m", low=0.1, high=1.0, doc="unloaded radius R0"),
    "vertical.stiffness_N_per_m": Field(float, "N/m", **_POS, doc="radial stiffness"),
    "vertical.damping_N_s_per_m": Field(float, "N s/m", low=0.0, doc="radial damping"),
    "contact.model": Field(str, choices=("tandem", "single_point"), doc="enveloping tandem cams or a point follower"),
    "contact.cam_a_m": Field(float, "m", **_POS, doc="cam half length a"),
    "contact.cam_b_m": Field(float, "m", **_POS, doc="cam half height b"),
    "contact.cam_exponent": Field(float, "", low=1.0, high=10.0, low_open=True, doc="cam exponent c"),
    "contact.cam_spacing_m": Field(float, "m", **_POS, doc="distance ls between the two cams"),
    "contact.table_step_mm": Field(float, "mm", low=0.0, high=10.0, low_open=True,
                                   doc="grid of the tabulated effective road"),
    "magic_formula.Fz0_N": Field(float, "N", **_POS, doc="nominal load"),
    "magic_formula.pcx1": Field(float, "", **_POS, doc="shape factor C"),
    "magic_formula.pdx1": Field(float, "", **_POS, doc="peak friction coefficient"),
    "magic_formula.pkx1": Field(float, "", **_POS, doc="slip stiffness / Fz at Fz0"),
    "magic_formula.pkx2": Field(float, "", doc="slip stiffness load dependence"),
    "magic_formula.pkx3": Field(float, "", doc="slip stiffness exponential load dependence"),
    "magic_formula.pex1": Field(float, "", high=1.0, doc="curvature factor E"),
    "slip.min_speed_m_per_s": Field(float, "m/s", **_POS, doc="speed below which the slip ratio is regularised"),
}


def load_tire(name_or_path: str, overrides: dict | None = None, *, override_where: str = "--set",
              near: str | None = None) -> tuple[str, dict]:
    """(name, flat params) of a tire template with scenario overrides applied."""
    path = find_template(name_or_path, "tires", near=near)
    doc = load_yaml(path)
    doc.pop("sources", None)
    flat, lines = flatten(doc), dict(doc.lines)
    values, problems = validate(flat, TIRE_SCHEMA, file=str(path), lines=lines)
    raise_if(problems)
    for key, value in (overrides or {}).items():
        values[key] = value  # already checked against SCENARIO_SCHEMA's tire.* fields
    return path.stem, values
