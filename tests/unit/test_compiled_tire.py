"""The compiled tire law (multibody/compiled_tire.c) is the Python law, bit for bit.

Exact equality, not a tolerance: the C code repeats the Python arithmetic operation by
operation (no fused multiply-add), so any difference is a transcription error -- and it
would move every result of a run by more than the Newton tolerance hides.
"""
import math
import shutil

import numpy as np
import pytest

from suspension.config.scenarios import load_scenario, load_tire
from suspension.tire import law as tire_module
from suspension.tire.law import TireForce
from suspension.road.profile import build_road

compiled = tire_module.compiled_tire
needs_build = pytest.mark.skipif(compiled is None, reason="package built without a C compiler")

ARM_COM_M, AXLE_LOCAL_M = (0.12, 0.31), (0.38, -0.02)


def test_built_where_a_compiler_is():
    """setup.py's extension is optional; on a machine with gcc a silent build failure is a bug."""
    if shutil.which("gcc") or shutil.which("cc"):
        assert compiled is not None, "C compiler found but suspension.multibody.compiled_tire was not built"


def _tire(model="tandem", damping=True):
    p = dict(load_tire("rear_190_55_17")[1], **{"contact.model": model})
    road = build_road(load_scenario("leyni_sharp").road)
    return TireForce(p, road, speed_m_per_s=12.5, x_ref_m=0.0, x_start_m=-0.2, damping_on=damping)


def _states(n=3000, seed=5):
    """Arm displacements and rates: contact and flight, both table ends, the road at rest and moving."""
    rng = np.random.default_rng(seed)
    t = rng.uniform(-0.2, 3.5, n)
    q = np.column_stack([rng.normal(0.0, 0.02, n), rng.uniform(-0.07, 0.04, n), rng.normal(0.0, 0.05, n),
                         rng.normal(0.0, 3.0, n)])
    qt = np.column_stack([rng.normal(0.0, 0.5, n), rng.normal(0.0, 1.0, n), rng.normal(0.0, 2.0, n),
                          -12.5 / 0.31 * rng.uniform(0.8, 1.2, n)])
    return t, q, qt


@needs_build
@pytest.mark.parametrize("model", ["tandem", "single_point"])
@pytest.mark.parametrize("moving,slip_on", [(True, True), (True, False), (False, False), (False, True)])
def test_solver_function_is_bit_identical_to_the_python_one(model, moving, slip_on):
    tire = _tire(model)
    fast, slow = (tire.user_function(ARM_COM_M, AXLE_LOCAL_M, python=p) for p in (False, True))
    assert isinstance(fast, compiled.ArmTire) and not isinstance(slow, compiled.ArmTire)
    tire.moving, tire.slip_on = moving, slip_on  # after creation: the switch must reach the compiled law
    t, q, qt = _states()
    got = np.array([fast(None, ti, 0, list(qi), list(qti)) for ti, qi, qti in zip(t, q, qt)])
    want = np.array([slow(None, ti, 0, list(qi), list(qti)) for ti, qi, qti in zip(t, q, qt)])
    assert np.array_equal(got, want)
    assert (got[:, 1] != 0.0).sum() > 300 and (got[:, 1] == 0.0).sum() > 300  # contact and flight both seen
    if slip_on:
        assert (got[:, 3] != 0.0).sum() > 300


@needs_build
def test_wheel_centre_law_is_the_python_law_including_the_table_ends():
    """law() at the wheel centre; X in (-1, 0) grid cells truncates to cell 0 as Python's int() does."""
    tire = _tire()
    law_c = tire.user_function(ARM_COM_M, AXLE_LOCAL_M)
    tire.moving = tire.slip_on = True
    x_first = tire.x_lo - tire.x_start + tire.x_ref  # X = x_lo at t = 0
    cases = [(0.0, x_first - 0.5 / tire.inv_dx, 0.30, 0.1, -0.3, -40.0),
             (0.0, x_first - 3.0 / tire.inv_dx, 0.30, 0.0, 0.0, -40.0),
             (10.0, 0.0, 0.30, 0.0, 0.0, -40.0)]  # far beyond the end of the table
    t, q, qt = _states(500, seed=9)
    cases += [(ti, qi[0], 0.30 + qi[1], qti[0], qti[1], qti[3]) for ti, qi, qti in zip(t, q, qt)]
    for case in cases:
        assert law_c.law(*case) == tire.force(*case)


@needs_build
def test_errors_are_exceptions_not_crashes():
    tire = _tire()
    law_c = tire.user_function(ARM_COM_M, AXLE_LOCAL_M)
    with pytest.raises(ValueError, match="not finite"):
        law_c(None, 0.0, 0, [math.nan, 0.0, 0.0, 0.0], [0.0] * 4)
    with pytest.raises(ValueError, match="4 coordinates"):
        law_c(None, 0.0, 0, [0.0, 0.0, 0.0], [0.0] * 4)
    with pytest.raises(ValueError, match="float64"):
        compiled.ArmTire(np.zeros(10, np.float32), np.zeros(10), [0.0] * compiled.N_CONSTANTS)
    with pytest.raises(ValueError, match="constants"):
        compiled.ArmTire(np.zeros(10), np.zeros(10), [0.0] * 3)
    with pytest.raises(TypeError, match="not initialised"):
        compiled.ArmTire.__new__(compiled.ArmTire).law(0.0, 0.0, 0.3, 0.0, 0.0, 0.0)


@needs_build
def test_a_run_is_the_same_without_the_compiled_law(monkeypatch):
    """The fallback (no C compiler) gives the very same run: metrics equal, not close."""
    from suspension.config.runspec import resolve
    from suspension.config.templates import load_suspension
    from suspension.multibody.simulate import simulate

    spec = resolve(load_suspension("eccentric"), load_scenario("leyni_sharp"))
    fast = simulate(spec)
    monkeypatch.setattr(tire_module, "compiled_tire", None)
    slow = simulate(spec)
    assert fast["metrics"].keys() == slow["metrics"].keys() and fast["checks"] == slow["checks"]
    for name, value in fast["metrics"].items():
        assert value == slow["metrics"][name] or (math.isnan(value) and math.isnan(slow["metrics"][name])), name


@needs_build
def test_a_stale_build_is_not_used():
    """A build from another source (an edited law, no `make install` since) must not run under this source's hash."""
    import types

    assert tire_module.is_current_build(compiled)  # the one imported matches its source
    stale = types.ModuleType("compiled_tire")
    stale.__file__, stale.SOURCE_DIGEST = compiled.__file__, "0000000000000000"
    assert not tire_module.is_current_build(stale)
    stale.__dict__.pop("SOURCE_DIGEST")  # a build from before the digest existed
    assert not tire_module.is_current_build(stale)


@needs_build
def test_the_table_ends_exactly():
    """X exactly on the first grid point's left cell edge (f = -1) and on the last point (f = n - 1)."""
    tire = _tire()
    law_c = tire.user_function(ARM_COM_M, AXLE_LOCAL_M)
    x_first = tire.x_lo - tire.x_start + tire.x_ref
    for f in (-1.0, 0.0, float(tire.n - 2), float(tire.n - 1), float(tire.n)):
        case = (0.0, x_first + f / tire.inv_dx, 0.30, 0.05, -0.2, -40.0)
        assert law_c.law(*case) == tire.force(*case), f
