"""Rear tire: radial spring-damper over an enveloping contact, Magic Formula Fx.

Python and numpy (no Exudyn): the force law here is wrapped into an Exudyn
force user function (on the swing arm's node and the wheel's spin) by
``suspension.multibody.model``. The solver's copy of the law is compiled
(``compiled_tire.c``, the same arithmetic in the same order: bit-identical) where
the package was built with a C compiler, else it is the Python law below.

Contact (2D tandem-cam enveloping model, Schmeitz 2004, as in PAC2002): two
elliptical cams (|x|/a)^c + (|z|/b)^c = 1, spaced ``ls``, slide over the road;
each rests on the highest point of the road under it. Their mean height is the
effective road height w, their height difference over ``ls`` the effective slope.
The cams depend only on the road and on where along it the wheel is, not on the
wheel's height, so w(X) and slope(X) are tabulated once per road
(vectorised numpy) and the per-step evaluation is two table look-ups in plain
Python: the contact is called several times per time step. The road's rates
dw/dX and ds/dX are the tables' cell slopes, so the deflection rate
(including the tilt of the effective plane) is the deflection's time derivative.

The radial force acts along the normal of the effective plane through the
wheel centre: on a rising bump edge it also pushes the wheel backwards. No
adhesion (the normal force never pulls) and the wheel may lift off. The
longitudinal force along the plane comes from the slip ratio by the Magic
Formula (Pacejka, pure longitudinal slip), proportional to the normal load.
"""
from __future__ import annotations

from typing import Any, Sequence

import hashlib
import math
from functools import lru_cache
from pathlib import Path
from types import ModuleType

import numpy as np
from numpy.typing import ArrayLike

compiled_tire: ModuleType | None
try:
    from suspension.tire import compiled_tire
except ImportError:  # built without a C compiler (setup.py's extension is optional)
    compiled_tire = None


def is_current_build(module: ModuleType) -> bool:
    """The extension was built from the C source beside it (the one the model version hashes).

    A build left over from an edited source would run a law the run_id does not
    describe; then the Python law runs until ``make install`` rebuilds.
    """
    source = Path(module.__file__ or "").with_name("compiled_tire.c")
    if not source.is_file():  # an install without the source: nothing to compare
        return True
    return getattr(module, "SOURCE_DIGEST", None) == hashlib.sha256(source.read_bytes()).hexdigest()[:16]


if compiled_tire is not None and not is_current_build(compiled_tire):
    compiled_tire = None

#: The slip stiffness Kx(Fz) = Fz (pkx1 + pkx2 dfz) exp(pkx3 dfz) is a fit over the
#: loads its tire was measured at; with the shipped 180/55 set (pkx2 < 0) it turns
#: negative above 7.1 Fz0 (11.4 kN), a sharp bump's peak load. Kx takes its load
#: clamped to this multiple of Fz0 (the fit's range); the peak force D = pdx1 Fz
#: still scales with the whole load.
KX_LOAD_MAX_FZ0 = 3.0

#: Road length beyond the course ends that the tables cover [m] (cams look ahead and back).
_TABLE_MARGIN_M = 1.0


# ------------------------------------------------------------ cam envelope

def _cam_g(u, a, c):
    """Upper cam profile g(u) = (1 - (|u|/a)^c)^(1/c), 0 outside |u| <= a."""
    r = np.clip(np.abs(u) / a, 0.0, 1.0)
    return (1.0 - r ** c) ** (1.0 / c)


def _cam_dg(u, a, c):
    """dg/du; bounded near the cam's ends (where it matters only for cliffs)."""
    r = np.clip(np.abs(u) / a, 0.0, 1.0 - 1e-9)
    return -np.sign(u) / a * r ** (c - 1.0) * (1.0 - r ** c) ** (1.0 / c - 1.0)


def cam_height_exact(x_m: np.ndarray, y_m: np.ndarray, xc: float, a: float, b: float, c: float) -> float:
    """Height of one cam's base (centre height - b) resting on the road at ``xc``.

    Reference implementation by brute force over a dense sampling of the cam
    window; used by the tests to check the tabulated envelope.
    """
    xs = np.linspace(xc - a, xc + a, 20001)
    road = np.interp(xs, x_m, y_m)
    return float(np.max(road + b * _cam_g(xs - xc, a, c)) - b)


def cam_envelope(x_m: np.ndarray, y_m: np.ndarray, xc: np.ndarray, a: float, b: float,
                 c: float) -> tuple[np.ndarray, np.ndarray]:
    """Cam base height w(xc) and its derivative dw/dxc for an array of cam positions.

    w(xc) = max over road points x in the cam window of road(x) + b g(x - xc) - b.
    On each straight segment the function is concave in x, so the maximum is at
    a vertex or at the segment's stationary point m + b g'(u) = 0, which has
    the closed form (|u|/a)^c = K / (1 + K), K = |m a / b|^(c / (c - 1)).
    dw/dxc follows from the envelope theorem: -b g'(u) at the maximiser.
    """
    xc = np.asarray(xc, dtype=float)
    best = np.full(xc.shape, -np.inf)
    slope = np.zeros(xc.shape)
    # Beyond the polyline the road continues flat: extend it by one vertex each side.
    x = np.concatenate([[min(x_m[0], xc.min()) - 2 * a], x_m, [max(x_m[-1], xc.max()) + 2 * a]])
    y = np.concatenate([[y_m[0]], y_m, [y_m[-1]]])

    def consider(idx, value, deriv):
        better = value > best[idx]
        best[idx[better]] = value[better]
        slope[idx[better]] = deriv[better]

    for i in range(x.size):  # vertices inside the window
        lo, hi = np.searchsorted(xc, [x[i] - a, x[i] + a])
        if hi > lo:
            idx = np.arange(lo, hi)
            u = x[i] - xc[idx]
            consider(idx, y[i] + b * _cam_g(u, a, c) - b, -b * _cam_dg(u, a, c))
    for j in range(x.size - 1):  # stationary point of each segment
        m = (y[j + 1] - y[j]) / (x[j + 1] - x[j])
        k = abs(m * a / b) ** (c / (c - 1.0))
        u_star = math.copysign(a * (k / (1.0 + k)) ** (1.0 / c), m) if m != 0.0 else 0.0
        # the stationary point x = xc + u_star must lie on the segment
        lo, hi = np.searchsorted(xc, [x[j] - u_star, x[j + 1] - u_star])
        if hi > lo:
            idx = np.arange(lo, hi)
            xs = xc[idx] + u_star
            consider(idx, y[j] + m * (xs - x[j]) + b * float(_cam_g(u_star, a, c)) - b, np.full(idx.size, m))
    return best, slope


@lru_cache(maxsize=32)
def _tables(x_key: tuple, y_key: tuple, model: str, a: float, b: float, c: float, ls: float, dx: float):
    """Effective height and slope on a uniform grid in X (cached per road): (X0, w, s, w array, s array).

    Their X-derivatives are not tabulated: the tire takes them as each cell's
    difference quotient, the exact derivative of the linear interpolation it uses
    for the values, so the deflection rate is the time derivative of the deflection.
    """
    x_m, y_m = np.array(x_key), np.array(y_key)
    grid = np.arange(x_m[0] - _TABLE_MARGIN_M, x_m[-1] + _TABLE_MARGIN_M + dx, dx)
    if model == "single_point":
        w = np.interp(grid, x_m, y_m)
        s = np.zeros_like(grid)  # a point follower pushes vertically only
    else:
        wf, _ = cam_envelope(x_m, y_m, grid + 0.5 * ls, a, b, c)
        wr, _ = cam_envelope(x_m, y_m, grid - 0.5 * ls, a, b, c)
        w, s = 0.5 * (wf + wr), (wf - wr) / ls
    w.flags.writeable = s.flags.writeable = False  # shared by every tire on this road
    # Lists of Python floats for the solver's scalar law (numpy scalars are far slower per
    # operation), arrays for the vectorised post-processing: both once per road.
    return float(grid[0]), w.tolist(), s.tolist(), w, s


# ------------------------------------------------------------ force law

class _Switch:
    """A flag of :class:`TireForce` that its compiled laws follow (each keeps its own copy, read per call)."""

    def __init__(self, doc: str):
        self.__doc__ = doc

    def __set_name__(self, owner, name: str) -> None:
        self.name = name

    def __get__(self, tire, owner=None):
        return self if tire is None else tire.__dict__[self.name]

    def __set__(self, tire, on) -> None:
        tire.__dict__[self.name] = bool(on)
        for law in tire._compiled:
            setattr(law, self.name, bool(on))


class TireForce:
    """The tire's force on the wheel as a function of the wheel's planar state.

    ``p`` is the flat tire template (see ``suspension.tire.file.TIRE_SCHEMA``).
    Positions are world metres with the flat road at y = 0; X, the wheel
    centre's position along the road, is ``x_start_m + speed * t + (x - x_ref)``.
    """

    def __init__(self, p: dict, road, *, speed_m_per_s: float, x_ref_m: float, x_start_m: float = 0.0,
                 damping_on: bool = True, slip_on: bool = True):
        self.r0 = p["radius_m"]
        self.k = p["vertical.stiffness_N_per_m"]
        self.c = p["vertical.damping_N_s_per_m"] if damping_on else 0.0
        dx = p["contact.table_step_mm"] / 1000.0
        self.x_lo, self.w, self.s, w_np, s_np = _tables(
            tuple(road.x_m.tolist()), tuple(road.y_m.tolist()), p["contact.model"], p["contact.cam_a_m"],
            p["contact.cam_b_m"], p["contact.cam_exponent"], p["contact.cam_spacing_m"], dx)
        self.inv_dx, self.n = 1.0 / dx, len(self.w)
        self._tables_np = (w_np, s_np)
        self.fz0 = p["magic_formula.Fz0_N"]
        self.kx_load_max = KX_LOAD_MAX_FZ0 * self.fz0
        self.pcx1, self.pdx1 = p["magic_formula.pcx1"], p["magic_formula.pdx1"]
        self.pkx1, self.pkx2, self.pkx3 = p["magic_formula.pkx1"], p["magic_formula.pkx2"], p["magic_formula.pkx3"]
        self.pex1 = p["magic_formula.pex1"]
        self.v_min = p["slip.min_speed_m_per_s"]
        self.speed, self.x_ref, self.x_start = float(speed_m_per_s), float(x_ref_m), float(x_start_m)
        self.slip_on_config = slip_on
        self._compiled: list = []  # the solver's compiled laws, switched with moving and slip_on
        self.moving = False
        self.slip_on = False
        self._law = _scalar_law(self)

    #: Switched by the simulation: statics holds the road still and the slip force off.
    moving = _Switch("The road moves under the wheel at the bench speed (off in statics).")
    slip_on = _Switch("The Magic Formula's longitudinal force is on (off in statics).")

    def road_at(self, X: float) -> tuple[float, float, float, float]:
        """Effective height w [m], slope s [-], dw/dX [-] and ds/dX [1/m] at road position X.

        Linear between the table's grid points, the derivatives each cell's difference
        quotient (a kink is smeared over one table step); beyond the tables the road is
        flat and still.
        """
        f = (X - self.x_lo) * self.inv_dx
        i = int(f)
        if i < 0:
            return self.w[0], self.s[0], 0.0, 0.0
        if i >= self.n - 1:
            return self.w[-1], self.s[-1], 0.0, 0.0
        f -= i
        w0, s0 = self.w[i], self.s[i]
        dw, ds = self.w[i + 1] - w0, self.s[i + 1] - s0
        return w0 + f * dw, s0 + f * ds, dw * self.inv_dx, ds * self.inv_dx

    def force(self, t: float, x: float, y: float, vx: float, vy: float,
              wz: float) -> tuple[float, float, float, float, float]:
        """(Fx, Fy, Mz, Fn, rho): road force on the wheel (world), torque, normal load, deflection."""
        return self._law(t, x, y, vx, vy, wz)

    def force_array(self, t: ArrayLike, x: ArrayLike, y: ArrayLike, vx: ArrayLike, vy: ArrayLike,
                    wz: ArrayLike) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`force` for arrays of states (post-processing: signals, peaks, lift-off).

        The same law, vectorised; the solver calls the scalar one (tests keep both equal).
        """
        t, x, y, vx, vy, wz = np.broadcast_arrays(*(np.asarray(v, float) for v in (t, x, y, vx, vy, wz)))
        if self.moving:
            X, Xdot = self.x_start + self.speed * t + (x - self.x_ref), self.speed + vx
        else:
            X, Xdot = self.x_start + (x - self.x_ref), vx
        f = (X - self.x_lo) * self.inv_dx
        i = np.trunc(f).astype(int)  # as int() in road_at
        still = (i < 0) | (i >= self.n - 1)
        j = np.clip(i, 0, self.n - 2)
        f = np.where(i < 0, 0.0, np.where(still, 1.0, f - j))
        (w0, w1), (s0, s1) = ((v[j], v[j + 1]) for v in self._tables_np)
        w, s = w0 + f * (w1 - w0), s0 + f * (s1 - s0)
        dw = np.where(still, 0.0, (w1 - w0) * self.inv_dx)
        ds = np.where(still, 0.0, (s1 - s0) * self.inv_dx)
        cos_b = 1.0 / np.sqrt(1.0 + s * s)
        h = y - w
        rho = self.r0 - h * cos_b
        rho_dot = (-(vy - dw * Xdot) + h * s * cos_b * cos_b * ds * Xdot) * cos_b
        fn = self.k * rho + self.c * rho_dot
        touch = (rho > 0.0) & (fn > 0.0)
        fn = np.where(touch, fn, 0.0)
        fx = np.zeros_like(fn)
        if self.slip_on and np.any(touch):
            fn_t = fn[touch]
            re = self.r0 - rho[touch] / 3.0
            v_x = Xdot[touch]
            kappa = (-wz[touch] * re - v_x) / np.maximum(np.abs(v_x), self.v_min)
            d = self.pdx1 * fn_t
            fz_k = np.minimum(fn_t, self.kx_load_max)
            dfz = (fz_k - self.fz0) / self.fz0
            bk = fz_k * (self.pkx1 + self.pkx2 * dfz) * np.exp(self.pkx3 * dfz) / (self.pcx1 * d) * kappa
            fx[touch] = d * np.sin(self.pcx1 * np.arctan(bk - self.pex1 * (bk - np.arctan(bk))))
        force_x = (-s * fn + fx) * cos_b
        force_y = (fn + s * fx) * cos_b
        return force_x, force_y, fx * (self.r0 - rho), fn, rho

    def rolling_spin(self, rho: float, v_x: float) -> float:
        """Spin rate wz [rad/s] (negative = rolling forward) for zero slip."""
        return -v_x / (self.r0 - rho / 3.0)

    def user_function(self, arm_com_m: Sequence[float], axle_local_m: Sequence[float], *,
                      python: bool = False) -> Any:
        """The force user function of an ``ObjectGenericODE2`` on the swing arm's node and the wheel's spin.

        The wheel's centre B rides on the arm (``linkages``): Exudyn passes the arm
        node's displacements (x, y, phi) from its reference position ``arm_com_m``
        (reference rotation 0) and the spin angle, q, and their rates q_t. B sits at
        ``axle_local_m`` in the arm's body coordinates. The road force (Fx, Fy) acts at
        B, so the arm gets it and its moment about the arm's centre of mass; the
        rolling torque Mz acts on the spin. Two short lists cross from C++ per call
        instead of a connector's twelve arguments (two 6x6 and two 3x3 matrices),
        which makes each call cheaper. Compiled unless ``python`` (or the build had no compiler).
        """
        x0, y0 = float(arm_com_m[0]), float(arm_com_m[1])
        ax, ay = float(axle_local_m[0]), float(axle_local_m[1])
        if compiled_tire is not None and not python:
            law_c = compiled_tire.ArmTire(*self._tables_np, [
                self.x_lo, self.inv_dx, self.r0, self.k, self.c, self.speed, self.x_ref, self.x_start, self.fz0,
                self.kx_load_max, self.v_min, self.pcx1, self.pdx1, self.pkx1, self.pkx2, self.pkx3, self.pex1,
                x0, y0, ax, ay])
            law_c.moving, law_c.slip_on = self.moving, self.slip_on
            self._compiled.append(law_c)
            return law_c
        law = self._law
        cos, sin = math.cos, math.sin

        def uf(mbs, t, itemNumber, q, q_t):
            c, s, w = cos(q[2]), sin(q[2]), q_t[2]
            bx, by = c * ax - s * ay, s * ax + c * ay  # B from the arm's centre of mass, world axes
            fx, fy, mz, _, _ = law(t, x0 + q[0] + bx, y0 + q[1] + by, q_t[0] - w * by, q_t[1] + w * bx, q_t[3])
            return [fx, fy, bx * fy - by * fx, mz]

        return uf


def _scalar_law(tire: TireForce):
    """:meth:`TireForce.force` as one closure over the tire's constants.

    The solver calls it several times a step (a large share of a bench run), so
    the table look-up and the Magic Formula are written out inline on local
    names: no attribute look-ups or nested calls. Only ``moving`` and ``slip_on``
    are read at call time (the simulation switches them after statics). The
    arithmetic is :meth:`TireForce.road_at` and the Magic Formula in the same order,
    so results are bit-identical to them (tests compare with ``force_array``).
    """
    r0, k, c = tire.r0, tire.k, tire.c
    x_lo, inv_dx, last = tire.x_lo, tire.inv_dx, tire.n - 1
    w_tab, s_tab = tire.w, tire.s
    w_first, s_first, w_end, s_end = w_tab[0], s_tab[0], w_tab[-1], s_tab[-1]
    speed, x_ref, x_start = tire.speed, tire.x_ref, tire.x_start
    fz0, kx_load_max, v_min = tire.fz0, tire.kx_load_max, tire.v_min
    pcx1, pdx1, pkx1, pkx2, pkx3, pex1 = tire.pcx1, tire.pdx1, tire.pkx1, tire.pkx2, tire.pkx3, tire.pex1
    sqrt, exp, sin, atan = math.sqrt, math.exp, math.sin, math.atan

    def law(t, x, y, vx, vy, wz):
        if tire.moving:
            X, Xdot = x_start + speed * t + (x - x_ref), speed + vx
        else:
            X, Xdot = x_start + (x - x_ref), vx
        f = (X - x_lo) * inv_dx
        i = int(f)
        if i < 0:
            w, s, dw, ds = w_first, s_first, 0.0, 0.0
        elif i >= last:
            w, s, dw, ds = w_end, s_end, 0.0, 0.0
        else:
            f -= i
            w0, s0 = w_tab[i], s_tab[i]
            dw, ds = w_tab[i + 1] - w0, s_tab[i + 1] - s0
            w, s, dw, ds = w0 + f * dw, s0 + f * ds, dw * inv_dx, ds * inv_dx
        cos_b = 1.0 / sqrt(1.0 + s * s)
        h = y - w
        rho = r0 - h * cos_b
        if rho <= 0.0:
            return 0.0, 0.0, 0.0, 0.0, rho
        # d/dt of r0 - (y - w) cos(beta): the height term and the tilt of the effective
        # plane, d(cos beta)/dt = -s cos^3(beta) ds/dX dX/dt.
        rho_dot = (-(vy - dw * Xdot) + h * s * cos_b * cos_b * ds * Xdot) * cos_b
        fn = k * rho + c * rho_dot
        if fn <= 0.0:  # no adhesion: the damper may not pull the wheel down
            return 0.0, 0.0, 0.0, 0.0, rho
        if tire.slip_on:  # Magic Formula, pure longitudinal slip
            re = r0 - rho / 3.0  # effective rolling radius of a radial tire
            a_x = -Xdot if Xdot < 0.0 else Xdot
            kappa = (-wz * re - Xdot) / (a_x if a_x > v_min else v_min)
            d = pdx1 * fn
            fz_k = fn if fn < kx_load_max else kx_load_max  # see KX_LOAD_MAX_FZ0
            dfz = (fz_k - fz0) / fz0
            bk = fz_k * (pkx1 + pkx2 * dfz) * exp(pkx3 * dfz) / (pcx1 * d) * kappa
            fx = d * sin(pcx1 * atan(bk - pex1 * (bk - atan(bk))))
        else:
            fx = 0.0
        # normal (-s, 1) and tangent (1, s) of the effective plane, both times cos_b
        return (-s * fn + fx) * cos_b, (fn + s * fx) * cos_b, fx * (r0 - rho), fn, rho

    return law
