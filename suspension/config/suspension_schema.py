"""The keys of a suspension template: type, unit, range and meaning.

Units are in the key names, in the paper's units (mm, deg, N, N/mm, kg).
Frame coordinates: x forward, y up, origin at the swing-arm pivot; swing-arm
points are given at full extension (WT = 0).
"""
from __future__ import annotations

from typing import Any

from suspension.core.fields import Field

_POS: dict[str, Any] = dict(low=0.0, low_open=True)
_NONNEG: dict[str, Any] = dict(low=0.0)

COMMON = {
    "kind": Field(str, choices=("reference", "eccentric"), doc="which mechanism"),
    "description": Field(str, required=False, default="", doc="free text"),
    "swingarm.length_mm": Field(float, "mm", **_POS, high=2000.0, doc="pivot to wheel axle B"),
    "swingarm.C_x_mm": Field(float, "mm", doc="damper lower eye C on the swing arm, x at full extension"),
    "swingarm.C_y_mm": Field(float, "mm", doc="damper lower eye C on the swing arm, y at full extension"),
    "travel.wo_extended_mm": Field(float, "mm", doc="wheel ordinate WO (axle y) at full extension"),
    # Motocross bikes travel ~320 mm; the curves are sampled every mm, so the bound bounds their size.
    "travel.wheel_travel_mm": Field(float, "mm", **_POS, high=1000.0,
                                    doc="wheel travel from full extension to full bump"),
    "spring.preload_mm": Field(float, "mm", **_NONNEG, doc="spring compression at full extension"),
    "spring.gas_force_N": Field(float, "N", **_NONNEG, doc="damper gas force (constant)"),
    "damper.curve": Field(str, doc="force-velocity curve: a name under templates/curves/ or a CSV path"),
    "damper.stroke_mm": Field(float, "mm", **_POS, high=1000.0,
                              doc="shock compression from full extension to the bump stop"),
    "damper.scale": Field(float, "", low=0.0, high=10.0, low_open=True, required=False, default=1.0,
                          doc="multiplies the curve's force at every speed"),
    "damper.match": Field(str, choices=("none", "wheel"), required=False, default="none",
                          doc="wheel: the reference's damping at the wheel, G(v) = k F(k v), k = LR / LR_ref at sag"),
    "stops.topout_rate_N_per_mm": Field(float, "N/mm", **_POS, doc="top-out stop rate below full extension"),
    "stops.bumpstop_rate_N_per_mm": Field(float, "N/mm", **_POS, doc="bump-stop rate beyond the stroke"),
    "masses.wheel_kg": Field(float, "kg", **_POS, doc="wheel, tire, brake disc and hub"),
    "masses.wheel_inertia_kg_m2": Field(float, "kg m^2", **_POS, doc="wheel spin inertia"),
    "masses.swingarm_kg": Field(float, "kg", **_POS, doc="swing arm"),
    "masses.swingarm_cg_from_pivot_mm": Field(float, "mm", **_POS, doc="swing-arm centre of mass from the pivot, along O-B"),
    "masses.swingarm_inertia_kg_m2": Field(float, "kg m^2", **_POS, doc="swing-arm inertia about its centre of mass"),
    "vehicle.wheelbase_mm": Field(float, "mm", **_POS, doc="wheelbase i (Eq. 2)"),
    "vehicle.mass_kg": Field(float, "kg", **_POS, doc="motorcycle mass, weight F_p (Eq. 2)"),
    "vehicle.cg_from_rear_mm": Field(float, "mm", **_POS, doc="p: centre of mass from the rear contact (Eq. 2)"),
    "vehicle.payload_kg": Field(float, "kg", **_NONNEG, doc="rider, passenger and luggage, F_pr (Eq. 2)"),
    "vehicle.payload_from_rear_mm": Field(float, "mm", **_NONNEG, doc="a: payload from the rear contact (Eq. 2)"),
    "tire": Field(str, required=False, default="rear_190_55_17", doc="tire: a name under templates/tires/ or a path"),
}

REFERENCE = {
    "frame.A_x_mm": Field(float, "mm", doc="shock upper eye A on the frame, x"),
    "frame.A_y_mm": Field(float, "mm", doc="shock upper eye A on the frame, y"),
    "spring.rate1_N_per_mm": Field(float, "N/mm", **_POS, doc="first spring rate"),
    "spring.rate2_N_per_mm": Field(float, "N/mm", **_POS, doc="second spring rate"),
    "spring.rate_change_mm": Field(float, "mm", **_POS, doc="shock compression where the rate changes"),
}

ECCENTRIC = {
    "geometry.CH_mm": Field(float, "mm", **_POS, doc="damper lower body: C to H (Table 1)"),
    "geometry.DH_mm": Field(float, "mm", **_POS, doc="rod eye D on the lower body, from H towards C (Table 1)"),
    "geometry.DE_mm": Field(float, "mm", **_POS, doc="connecting rod D-E (Table 1)"),
    "geometry.EF_mm": Field(float, "mm", **_POS, doc="eccentric: pivot F to rod eye E (Table 1)"),
    "geometry.FG_mm": Field(float, "mm", **_POS, doc="eccentric: pivot F to damper head G (Table 1)"),
    "geometry.omega_deg": Field(float, "deg", low=0.0, high=180.0, low_open=True, high_open=True,
                                doc="angle E-F-G at F; E lies omega counter-clockwise from G (Table 1)"),
    "geometry.branch": Field(int, choices=(1, -1), doc="assembly closure: sign of the crank-rod transmission"),
    "frame.F_x_mm": Field(float, "mm", doc="eccentric pivot F on the frame, x"),
    "frame.F_y_mm": Field(float, "mm", doc="eccentric pivot F on the frame, y"),
    "spring.rate_N_per_mm": Field(float, "N/mm", **_POS, doc="spring rate K (Table 1)"),
    "limits.transmission_min_deg": Field(float, "deg", low=0.0, high=90.0, low_open=True, required=False,
                                         default=20.0, doc="smallest crank-rod angle allowed over the travel"),
}


def _link(name: str, section: str, depth_mm: float, width_mm: float, wall_mm: float, what: str) -> dict:
    """Optional keys of one link's cross-section and mass overrides (kinetostatics/sections.py, masses.py).

    Optional with defaults, so that templates written before these keys
    existed still load; the shipped templates set every one with a source.
    """
    k = f"links.{name}."
    opt: dict[str, Any] = dict(required=False)
    return {
        k + "section": Field(str, choices=("rect", "round"), default=section, **opt,
                             doc=f"{what}: cross-section shape (rect, or round; hollow when wall_mm > 0)"),
        k + "depth_mm": Field(float, "mm", **_POS, default=depth_mm, **opt,
                              doc=f"{what}: in-plane section size (rect height, round outer diameter)"),
        k + "width_mm": Field(float, "mm", **_NONNEG, default=width_mm, **opt,
                              doc=f"{what}: out-of-plane section size (rect only)"),
        k + "wall_mm": Field(float, "mm", **_NONNEG, default=wall_mm, **opt, doc=f"{what}: wall, 0 = solid"),
        k + "mass_kg": Field(float, "kg", **_POS, **opt, doc=f"{what}: mass override (default: from section)"),
        k + "inertia_kg_m2": Field(float, "kg m^2", **_POS, **opt,
                                   doc=f"{what}: inertia about its centre of mass, override (default: from section)"),
    }


# Avional 14 (Al 2014-T6): paper section 2.3 for E and yield; density of 2014 alloy.
MATERIAL = {
    "material.name": Field(str, required=False, default="Avional 14 (Al 2014-T6)", doc="link material"),
    "material.E_MPa": Field(float, "MPa", **_POS, required=False, default=72500.0, doc="Young's modulus"),
    "material.yield_MPa": Field(float, "MPa", **_POS, required=False, default=345.0, doc="yield stress"),
    "material.density_kg_per_m3": Field(float, "kg/m^3", **_POS, required=False, default=2800.0, doc="density"),
    "structure.safety_factor_min": Field(float, "", **_POS, required=False, default=3.0,
                                         doc="smallest safety factor a link may have (paper: > 3)"),
}
# Chain drive and the laden centre of gravity (kinetostatics/chain_drive.py): optional and
# without defaults, so a template without them keeps its run spec (and run_id); a template
# sets all six or none (cross_checks). Bounds: road-motorcycle sprockets and chains.
_CHAIN: dict[str, Any] = dict(required=False)
DRIVE = {
    "chain.front_teeth": Field(int, "", low=9, high=30, **_CHAIN, doc="countershaft (front) sprocket teeth"),
    "chain.rear_teeth": Field(int, "", low=20, high=70, **_CHAIN, doc="rear sprocket teeth (sprocket on the axle B)"),
    "chain.pitch_mm": Field(float, "mm", low=9.0, high=20.0, **_CHAIN,
                            doc="chain pitch (15.875 for 520/525/530)"),
    "chain.sprocket_x_mm": Field(float, "mm", low=-200.0, high=400.0, **_CHAIN,
                                 doc="countershaft sprocket centre S on the frame, x"),
    "chain.sprocket_y_mm": Field(float, "mm", low=-200.0, high=200.0, **_CHAIN,
                                 doc="countershaft sprocket centre S on the frame, y"),
    "vehicle.cg_height_mm": Field(float, "mm", low=200.0, high=1500.0, **_CHAIN,
                                  doc="laden centre of gravity above the ground at static sag (anti-squat)"),
}
COMMON.update(MATERIAL)
COMMON.update(DRIVE)
COMMON.update(_link("swingarm", "rect", 110.0, 60.0, 4.0, "swing arm O-B, box section"))
REFERENCE.update(_link("shock", "round", 46.0, 0.0, 3.0, "shock body A-C"))
ECCENTRIC.update(_link("rod", "round", 14.0, 0.0, 0.0, "connecting rod D-E"))
ECCENTRIC.update(_link("eccentric", "rect", 26.0, 12.0, 0.0, "eccentric plate EFG, each arm from F"))
ECCENTRIC.update(_link("damper_lower", "round", 40.0, 0.0, 5.0, "damper lower body C-D-H"))
ECCENTRIC.update(_link("damper_upper", "round", 46.0, 0.0, 3.0, "damper upper body G-H"))

SCHEMAS = {"reference": {**COMMON, **REFERENCE}, "eccentric": {**COMMON, **ECCENTRIC}}


def cross_checks(p: dict) -> list[tuple[str, str]]:
    """Problems between keys that each look fine alone: (key, message)."""
    out = []
    if abs(p.get("travel.wo_extended_mm", 0.0)) >= p.get("swingarm.length_mm", float("inf")):
        out.append(("travel.wo_extended_mm", "must be smaller in size than swingarm.length_mm"))
    if p.get("kind") == "eccentric" and p.get("geometry.DH_mm", 0) >= p.get("geometry.CH_mm", float("inf")):
        out.append(("geometry.DH_mm", f"must be < geometry.CH_mm ({p['geometry.CH_mm']:g}): D lies on the lower body"))
    if p.get("kind") == "reference" and p.get("spring.rate_change_mm", 0) >= p.get("damper.stroke_mm", float("inf")):
        out.append(("spring.rate_change_mm", "must be < damper.stroke_mm"))
    given = [k for k in DRIVE if k in p]
    if given and len(given) < len(DRIVE):
        missing = ", ".join(k for k in DRIVE if k not in p)
        out.append((given[0], f"the chain drive needs all of its keys: also set {missing}"))
    return out
