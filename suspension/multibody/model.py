"""Assemble one suspension on its bench as an Exudyn system (SI units, world frame).

World: x forward, y up, the flat road at y = 0; the frame's swing-arm pivot O
starts at height ``frame_y_m``. On the bench (and in the static sweep) the
frame is held still, a ground object: the static preload lifts it to the
height at which the tire carries the scenario's static load
(``simulate._preload``). In the quarter vehicle it is a body that moves only
vertically (its x and rotation held), whose weight is a constant force: the
static load less the parts' weight (gravity on), so its static tire load is
the static load too, and its mass is that force over g. The bench stands
still in x and the road moves under the wheel at the scenario speed: the same
relative motion, without a growing coordinate.
"""
from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Iterator

import numpy as np
import exudyn as exu
import exudyn.itemInterface as eii

from suspension.config.runspec import RunSpec
from suspension.core.errors import ConfigError
from suspension.multibody import kinetostatic_cache
from suspension.multibody.bodies import Planar
from suspension.multibody.linkages import BUILDERS
from suspension.road.profile import build_road, road_section
from suspension.multibody.shock import add_shock, shock_coefficients
from suspension.tire.law import TireForce

G_M_PER_S2 = 9.81
OVT = exu.OutputVariableType


@dataclass
class Model:
    SC: object
    mbs: Any  # exudyn.MainSystem
    planar: Planar
    spec: RunSpec
    frame_y_m: float
    points_m: dict
    extended_length_m: float
    spring: tuple
    damper: tuple
    tire: TireForce | None = None
    holds: dict = field(default_factory=dict)
    sensors: dict = field(default_factory=dict)
    keep: list = field(default_factory=list)      # symbolic functions must outlive the system
    axle_load: int | None = None
    loop_markers: list = field(default_factory=list)
    parts_mass_kg: float = 0.0
    frame_mass_kg: float = 0.0

    def node(self, name: str) -> Any:
        return self.planar.bodies[name]["node"]

    def axle_local_m(self) -> list:
        """The axle B in the swing arm's body coordinates (the wheel's centre rides there)."""
        return self.planar.local("swingarm", self.points_m["B"])

    def axle_position_m(self, configuration: exu.ConfigurationType = exu.ConfigurationType.Current) -> np.ndarray:
        """(x, y) of the wheel centre B [m]."""
        arm = self.planar.bodies["swingarm"]["object"]
        return self.mbs.GetObjectOutputBody(arm, OVT.Position, localPosition=self.axle_local_m(),
                                            configuration=configuration)[:2]

    def lift_frame(self, dy_m: float) -> None:
        """Lift a held frame, and every body with it, by ``dy_m`` (the static preload's step)."""
        self.planar.move_fixed("frame", dy_m)
        self.frame_y_m += dy_m


def world_points(params: dict, wt_mm: float, frame_y_m: float) -> dict:
    """Kinetostatic points at ``wt_mm`` in world metres (pivot O at height ``frame_y_m``)."""
    points, _ = kinetostatic_cache.positions_mm(params, wt_mm)
    pts = {k: np.array([v[0] / 1000.0, v[1] / 1000.0 + frame_y_m]) for k, v in points.items()}
    pts["O"] = np.array([0.0, frame_y_m])
    return pts


@contextmanager
def freeing_systems() -> Iterator[None]:
    """Empty every system built inside the block when it ends (``SystemContainer.Reset``).

    A system holds our Python user functions, and they hold the model that
    holds the system: a cycle through C++ that Python's collector cannot see,
    so each run kept ~0.6 MB for the life of its process (bench/memory.py:
    0.60 MB per run without this, 0.00 with it). ``simulate`` runs inside it,
    so its systems go whether the run succeeded or not; a model built outside
    (a test inspecting one) is left alone.
    """
    mine: list = []
    _LIVE.append(mine)
    try:
        yield
    finally:
        _LIVE.remove(mine)
        for sc in mine:
            sc.Reset()


#: One list per open :func:`freeing_systems` block; systems are added to the innermost.
_LIVE: list[list] = []


def build(spec: RunSpec, *, wt0_mm: float, frame_y_m: float, mode: str = "bench") -> Model:
    """Build the system at wheel travel ``wt0_mm``; ``mode`` 'bench' (tire, road) or 'sweep' (axle load)."""
    p, sc = spec["params"], spec["scenario"]
    bench = mode == "bench"
    gravity = G_M_PER_S2 if bench and sc.get("model.gravity_enabled", True) else 0.0
    SC = exu.SystemContainer()
    if _LIVE:
        _LIVE[-1].append(SC)
    mbs = SC.AddSystem()
    pl = Planar(mbs, gravity)
    pts = world_points(p, wt0_mm, frame_y_m)
    # The frame is held on the bench and in the sweep; only the quarter vehicle's moves.
    free_frame = bench and sc["kind"] == "quarter_vehicle"
    if free_frame:
        pl.body("frame", pts["O"], 1.0, 1.0, weight=False)  # mass set below once the parts are known
        holds = {"frame_x": pl.hold("frame", 0), "frame_phi": pl.hold("frame", 2)}
    else:
        pl.fixed("frame", pts["O"])
        holds = {}
    mech = BUILDERS[spec["kind"]](pl, p, pts, weight=gravity > 0.0)
    # Sweep: the arm's angle is prescribed and its reaction read (see simulate.static_sweep).
    # Not on the bench: even an inactive constraint is evaluated at every residual.
    if not bench:
        holds["arm"] = pl.hold("swingarm", 2)
    l_ext = kinetostatic_cache.positions_mm(p, 0.0)[1] / 1000.0
    spring, damper = shock_coefficients(p, spec["damper_curve"], sc.get("model.damper_enabled", True) if bench else False,
                                        spec.get("damper_match_k", 1.0))
    lower_eye, upper_eye = mech["shock_markers"]
    o_shock, handle = add_shock(mbs, lower_eye, upper_eye, l_ext, spring, damper)
    model = Model(SC, mbs, pl, spec, frame_y_m, pts, l_ext, spring, damper, holds=holds, keep=[handle],
                  loop_markers=mech["loop"])
    model.parts_mass_kg = sum(b["mass"] for n, b in pl.bodies.items() if n != "frame")
    if bench:
        load_N = sc["static_load_N"]
        frame_force = load_N - model.parts_mass_kg * gravity
        if frame_force <= 0.0:
            raise ConfigError(f"scenario.static_load_N: {load_N:g} N does not exceed the parts' own weight "
                              f"{model.parts_mass_kg * gravity:.0f} N")
        model.frame_mass_kg = frame_force / G_M_PER_S2
        if free_frame:
            mbs.SetObjectParameter(pl.bodies["frame"]["object"], "mass", model.frame_mass_kg)
            # The frame's node is at O, where its weight acts: a load on its y coordinate (the cheapest load).
            m_frame_y = mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=model.node("frame"), coordinate=1))
            mbs.AddLoad(eii.LoadCoordinate(markerNumber=m_frame_y, load=-frame_force))
        _add_tire(model)
    else:
        model.axle_load = mbs.AddLoad(eii.LoadForceVector(markerNumber=pl.marker("swingarm", pts["B"]),
                                                          loadVector=[0.0, 0.0, 0.0]))
    holds["spin"] = pl.hold("wheel", 0)  # statics: the spin is singular, lock it (released for dynamics)
    _add_sensors(model, o_shock)
    mbs.Assemble()
    return model


def _add_tire(model: Model) -> None:
    spec, sc, mbs = model.spec, model.spec["scenario"], model.mbs
    road = build_road(road_section(sc), where="scenario.road")
    model.tire = TireForce(spec["tire"], road, speed_m_per_s=sc["speed_kmh"] / 3.6, x_ref_m=model.points_m["B"][0],
                           damping_on=sc.get("model.tire_damping_enabled", True),
                           slip_on=sc.get("model.slip_enabled", True))
    arm, wheel = model.planar.bodies["swingarm"], model.planar.bodies["wheel"]
    uf = model.tire.user_function(arm["com"], model.axle_local_m()[:2])
    model.keep.append(uf)
    # A force on the arm's and the spin's coordinates: the implicit solver differentiates it
    # numerically like a connector, at a third of a connector's call cost.
    zero = np.zeros((4, 4))
    model.sensors["tire_object"] = mbs.AddObject(eii.ObjectGenericODE2(
        nodeNumbers=[arm["node"], wheel["node"]], massMatrix=zero, stiffnessMatrix=zero, dampingMatrix=zero,
        forceUserFunction=uf))


def _sensor(mbs, **kw):
    kind = (eii.SensorBody if "bodyNumber" in kw else eii.SensorNode if "nodeNumber" in kw else
            eii.SensorMarker if "markerNumber" in kw else eii.SensorObject)
    return mbs.AddSensor(kind(storeInternal=True, writeToFile=False, **kw))


def _add_sensors(model: Model, o_shock: int) -> None:
    mbs, s = model.mbs, model.sensors
    arm, axle, frame = model.planar.bodies["swingarm"]["object"], model.axle_local_m(), model.node("frame")
    s["wheel_pos"] = _sensor(mbs, bodyNumber=arm, localPosition=axle, outputVariableType=OVT.Position)
    s["wheel_vel"] = _sensor(mbs, bodyNumber=arm, localPosition=axle, outputVariableType=OVT.Velocity)
    s["wheel_acc"] = _sensor(mbs, bodyNumber=arm, localPosition=axle, outputVariableType=OVT.Acceleration)
    s["wheel_spin"] = _sensor(mbs, nodeNumber=model.node("wheel"), outputVariableType=OVT.Coordinates_t)
    if frame is not None:  # the quarter vehicle's; a held frame does not accelerate
        s["frame_acc"] = _sensor(mbs, nodeNumber=frame, outputVariableType=OVT.Acceleration)
    s["shock_length"] = _sensor(mbs, objectNumber=o_shock, outputVariableType=OVT.Distance)
    s["loop"] = [(_sensor(mbs, markerNumber=a, outputVariableType=OVT.Position),
                  _sensor(mbs, markerNumber=b, outputVariableType=OVT.Position)) for a, b in model.loop_markers]
    if model.spec["solver"].get("record_energy"):
        s["energy"] = {name: (_sensor(mbs, nodeNumber=b["node"], outputVariableType=OVT.Position),
                              _sensor(mbs, nodeNumber=b["node"], outputVariableType=OVT.Velocity),
                              _sensor(mbs, nodeNumber=b["node"], outputVariableType=OVT.AngularVelocity))
                       for name, b in model.planar.bodies.items()
                       if b["node"] is not None and not b.get("spin")}  # a held frame does no work; the spin: wheel_spin
