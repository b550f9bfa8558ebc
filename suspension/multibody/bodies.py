"""Planar Exudyn building blocks: rigid bodies, markers, joints, coordinate constraints.

Every body's node sits at its centre of mass with reference rotation 0 in the
initial configuration, so a point's body-local position is simply its world
position minus the node's: no angles to get wrong, and the closed loop of the
eccentric starts exactly as the kinetostatics closed it.
"""
from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike
import exudyn as exu
import exudyn.itemInterface as eii

class Planar:
    """Adds planar items to ``mbs``; positions in world metres (x forward, y up)."""

    def __init__(self, mbs, gravity_m_per_s2: float):
        self.mbs = mbs
        self.g = gravity_m_per_s2
        self.ground = mbs.AddObject(eii.ObjectGround())
        self.ground_node = mbs.AddNode(eii.NodePointGround(referenceCoordinates=[0.0, 0.0, 0.0]))
        self.bodies: dict[str, dict] = {}

    def body(self, name: str, com_m: ArrayLike, mass_kg: float, inertia_kg_m2: float, *, weight: bool = True) -> dict:
        """A rigid body with its node at ``com_m``; gravity added when ``weight``."""
        com = np.asarray(com_m, float)
        node = self.mbs.AddNode(eii.NodeRigidBody2D(referenceCoordinates=[com[0], com[1], 0.0],
                                                    initialVelocities=[0.0, 0.0, 0.0]))
        obj = self.mbs.AddObject(eii.ObjectRigidBody2D(nodeNumber=node, mass=mass_kg, inertia=inertia_kg_m2))
        if weight and self.g != 0.0 and mass_kg > 0.0:
            # The node is the centre of mass, so the weight is a force on its y coordinate alone;
            # a coordinate load skips the mass-proportional load's per-residual Jacobian product.
            m_y = self.mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=node, coordinate=1))
            self.mbs.AddLoad(eii.LoadCoordinate(markerNumber=m_y, load=-mass_kg * self.g))
        self.bodies[name] = {"node": node, "object": obj, "com": com, "mass": mass_kg, "inertia": inertia_kg_m2}
        return self.bodies[name]

    def spin(self, name: str, point_m: ArrayLike, inertia_kg_m2: float) -> dict:
        """A part that only turns about ``point_m`` of another body: one coordinate, its angle.

        For the wheel: its centre is carried by the swing arm (its mass is part of the
        arm's, see ``linkages``), so only its spin is a coordinate of its own. Exactly
        the kinetic energy of a wheel body hinged at the axle, without the body's two
        translations and the hinge's two constraints.
        """
        node = self.mbs.AddNode(eii.Node1D(referenceCoordinates=[0.0], initialCoordinates=[0.0],
                                           initialVelocities=[0.0]))
        obj = self.mbs.AddObject(eii.ObjectRotationalMass1D(nodeNumber=node, inertia=inertia_kg_m2))
        self.bodies[name] = {"node": node, "object": obj, "com": np.asarray(point_m, float), "mass": 0.0,
                             "inertia": inertia_kg_m2, "spin": True}
        return self.bodies[name]

    def fixed(self, name: str, origin_m: ArrayLike) -> dict:
        """A part held still: a ground object at ``origin_m`` (no coordinates, no constraints).

        Cheaper than a body held by three coordinate constraints: on the Leyni bench
        the held frame cost 15 % of the solver's instructions (its node, three
        constraints, a system three rows wider for every factorisation).
        """
        origin = np.asarray(origin_m, float)
        obj = self.mbs.AddObject(eii.ObjectGround(referencePosition=[origin[0], origin[1], 0.0]))
        self.bodies[name] = {"node": None, "object": obj, "com": origin, "mass": 0.0, "inertia": 0.0}
        return self.bodies[name]

    def move_fixed(self, name: str, dy_m: float) -> None:
        """Lift a :meth:`fixed` part and every body by ``dy_m``, in the initial configuration.

        The joints stay closed (everything moves together), so a static solve from
        here starts next to its answer.
        """
        part = self.bodies[name]
        part["com"] = part["com"] + np.array([0.0, dy_m])
        self.mbs.SetObjectParameter(part["object"], "referencePosition", [part["com"][0], part["com"][1], 0.0])
        sd, initial = self.mbs.systemData, exu.ConfigurationType.Initial
        q = sd.GetODE2Coordinates(configuration=initial)
        for body in self.bodies.values():
            if body["node"] is not None and not body.get("spin"):  # an angle does not move with the frame
                q[self.mbs.GetNodeODE2Index(body["node"]) + 1] += dy_m
        sd.SetODE2Coordinates(q, configuration=initial)

    def local(self, name: str, point_m: ArrayLike) -> list[float]:
        return (np.asarray(point_m, float) - self.bodies[name]["com"]).tolist() + [0.0]

    def marker(self, name: str, point_m: ArrayLike, rigid: bool = False) -> Any:
        cls = eii.MarkerBodyRigid if rigid else eii.MarkerBodyPosition
        return self.mbs.AddMarker(cls(bodyNumber=self.bodies[name]["object"], localPosition=self.local(name, point_m)))

    def revolute(self, name0: str, name1: str, point_m: ArrayLike) -> tuple[Any, Any]:
        """Hinge of two bodies at a world point; returns its two markers."""
        m0, m1 = self.marker(name0, point_m), self.marker(name1, point_m)
        self.mbs.AddObject(eii.ObjectJointRevolute2D(markerNumbers=[m0, m1]))
        return m0, m1

    def prismatic(self, name0: str, point0_m: ArrayLike, name1: str, point1_m: ArrayLike) -> tuple[Any, Any]:
        """Slider: body 1's point stays on the line of body 0 through both points, rotation locked."""
        p0, p1 = np.asarray(point0_m, float), np.asarray(point1_m, float)
        u = (p1 - p0) / np.linalg.norm(p1 - p0)
        m0, m1 = self.marker(name0, p0, rigid=True), self.marker(name1, p1, rigid=True)
        self.mbs.AddObject(eii.ObjectJointPrismatic2D(markerNumbers=[m0, m1], axisMarker0=[u[0], u[1], 0.0],
                                                      normalMarker1=[-u[1], u[0], 0.0], constrainRotation=True))
        return m0, m1

    def hold(self, name: str, coordinate: int, offset: float = 0.0, active: bool = True) -> Any:
        """Constrain one coordinate of a body's (or a spin's) node to ``offset`` (its displacement)."""
        m_ground = self.mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=self.ground_node, coordinate=0))
        m_body = self.mbs.AddMarker(eii.MarkerNodeCoordinate(nodeNumber=self.bodies[name]["node"],
                                                             coordinate=coordinate))
        return self.mbs.AddObject(eii.ObjectConnectorCoordinate(markerNumbers=[m_ground, m_body], offset=offset,
                                                                activeConnector=active))


__all__ = ["Planar", "exu"]
