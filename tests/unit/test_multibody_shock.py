"""The compiled shock law equals the kinetostatic hinge law plus the damper table."""
import numpy as np
import pytest

exu = pytest.importorskip("exudyn")
import exudyn.itemInterface as eii  # noqa: E402

from suspension.config.damper_curve import load_damper_curve  # noqa: E402
from suspension.config.templates import load_suspension  # noqa: E402
from suspension.kinetostatics import shock_law  # noqa: E402
from suspension.multibody.shock import add_shock, shock_coefficients  # noqa: E402


@pytest.mark.parametrize("name", ["reference", "eccentric"])
def test_symbolic_shock_matches_numpy(name):
    p = load_suspension(name).params
    curve = load_damper_curve("damper")
    spring, damper = shock_coefficients(p, curve)
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    ground = mbs.AddObject(eii.ObjectGround())
    node = mbs.AddNode(eii.NodePoint(referenceCoordinates=[0.3, 0, 0]))
    body = mbs.AddObject(eii.MassPoint(nodeNumber=node, mass=1.0))
    m0 = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=ground))
    m1 = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=body))
    _, handle = add_shock(mbs, m0, m1, 0.3, spring, damper)
    mbs.Assemble()
    law = shock_law(p)
    for s_mm in (-0.5, 0.0, 20.0, 70.0, 85.0):
        for v in (-1.5, -0.07, 0.0, 0.2, 2.5):
            got = handle.Evaluate(mbs, 0.0, 0, -s_mm / 1000.0, -v, 0.0, 0.0, 0.0)
            damp = float(np.interp(v, curve["velocity_m_per_s"], curve["force_N"]))
            if not -2.0 <= v <= 2.0:
                continue
            assert -got == pytest.approx(float(law.force_N(s_mm)) + damp, rel=1e-12, abs=1e-9)
