"""The compiled shock law equals the kinetostatic hinge law plus the damper table."""
import numpy as np
import pytest

exu = pytest.importorskip("exudyn")
import exudyn.itemInterface as eii  # noqa: E402

from suspension.damper.curve_file import load_damper_curve  # noqa: E402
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


def _compiled_damper(p, curve, match_k=1.0):
    """The compiled shock's force minus its spring part, at a few compression speeds."""
    spring, damper = shock_coefficients(p, curve, True, match_k)
    SC = exu.SystemContainer()
    mbs = SC.AddSystem()
    ground = mbs.AddObject(eii.ObjectGround())
    node = mbs.AddNode(eii.NodePoint(referenceCoordinates=[0.3, 0, 0]))
    body = mbs.AddObject(eii.MassPoint(nodeNumber=node, mass=1.0))
    m0 = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=ground))
    m1 = mbs.AddMarker(eii.MarkerBodyPosition(bodyNumber=body))
    _, handle = add_shock(mbs, m0, m1, 0.3, spring, damper)
    mbs.Assemble()
    law, s_mm = shock_law(p), 30.0
    speeds = (-1.5, -0.3, -0.07, 0.04, 0.2, 0.9, 1.8)
    return speeds, [-handle.Evaluate(mbs, 0.0, 0, -s_mm / 1000.0, -v, 0.0, 0.0, 0.0) - float(law.force_N(s_mm))
                    for v in speeds]


def test_damper_scale_multiplies_the_compiled_force():
    curve = load_damper_curve("damper")
    p = load_suspension("eccentric").params
    speeds, base = _compiled_damper(p, curve)
    _, scaled = _compiled_damper({**p, "damper.scale": 1.5}, curve)
    for v, f0, f1 in zip(speeds, base, scaled):
        assert f0 == pytest.approx(float(np.interp(v, curve["velocity_m_per_s"], curve["force_N"])), rel=1e-10)
        assert f1 == pytest.approx(1.5 * f0, rel=1e-10)


def test_damper_match_k_gives_k_f_of_kv():
    curve = load_damper_curve("damper")
    p = load_suspension("eccentric").params
    k = 1.0787
    speeds, got = _compiled_damper({**p, "damper.scale": 1.5}, curve, k)
    for v, f in zip(speeds, got):
        want = 1.5 * k * float(np.interp(k * v, curve["velocity_m_per_s"], curve["force_N"]))
        assert f == pytest.approx(want, rel=1e-10)
