"""Bare Exudyn: a Python user function that refers back to its system keeps the system alive.

The model's user functions (tire, shock) are bound methods of objects that hold
the model, which holds the SystemContainer, which holds the user functions: a
reference cycle through C++ that Python's garbage collector cannot see, so no
system is ever freed. ``SystemContainer.Reset()`` breaks it. This script shows
the effect without any project code:

    python bench/exudyn_leak.py [--runs 300]

prints the RSS growth per system with the cycle, with the cycle and Reset(),
and without the cycle.
"""
from __future__ import annotations

import argparse
import gc

import exudyn as exu
import exudyn.itemInterface as eii
import numpy as np


def _rss_mb() -> float:
    import os

    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


class Holder:
    """Holds the system and gives Exudyn one of its bound methods: the cycle."""

    def __init__(self, cycle: bool):
        self.SC = exu.SystemContainer()
        self.mbs = self.SC.AddSystem()
        self.payload = np.ones(50_000)  # 0.4 MB (touched, so resident) that should go with the system
        ground = self.mbs.AddObject(eii.ObjectGround())
        node = self.mbs.AddNode(eii.NodePoint(referenceCoordinates=[1.0, 0.0, 0.0]))
        mass = self.mbs.AddObject(eii.MassPoint(mass=1.0, nodeNumber=node))
        m0 = self.mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=ground))
        m1 = self.mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=mass))
        force = self.force if cycle else _free_force
        self.mbs.AddObject(eii.ObjectConnectorSpringDamper(markerNumbers=[m0, m1], referenceLength=1.0,
                                                           stiffness=100.0, springForceUserFunction=force))
        self.mbs.Assemble()

    def force(self, mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, offset):
        return stiffness * deltaL


def _free_force(mbs, t, itemNumber, deltaL, deltaL_t, stiffness, damping, offset):
    return stiffness * deltaL


def growth(runs: int, cycle: bool, reset: bool) -> float:
    """MB per system after the first 20, with ``gc.collect()`` before each reading."""
    exu.config.printToConsole = False
    readings = []
    for i in range(runs):
        h = Holder(cycle)
        if reset:
            h.SC.Reset()
        del h
        gc.collect()
        if i in (19, runs - 1):
            readings.append(_rss_mb())
    return (readings[1] - readings[0]) / (runs - 20)


def main(argv=None) -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--runs", type=int, default=300)
    runs = parser.parse_args(argv).runs
    for cycle, reset, what in ((True, False, "user function refers to its system"),
                               (True, True, "the same, SystemContainer.Reset() at the end"),
                               (False, False, "user function without a reference back")):
        print(f"  {what}: {growth(runs, cycle, reset):.3f} MB per system")


if __name__ == "__main__":
    main()
