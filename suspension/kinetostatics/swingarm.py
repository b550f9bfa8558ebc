"""Swing-arm kinematics shared by both suspensions.

Frame coordinates: x forward, y up, origin at the swing-arm pivot, mm. The
template gives swing-arm points at full extension (WT = 0); at wheel ordinate
WO (the axle's y) the arm has turned about the pivot by the rotation that
takes the extended axle B0 to B(WO). Written without atan2/abs so that every
function accepts complex arguments: derivatives come from the complex step,
exact to round-off, instead of finite differences.
"""
from __future__ import annotations

from typing import Callable, Sequence

import numpy as np
from numpy.typing import ArrayLike


def axle_extended_mm(length_mm: float, wo_extended_mm: float) -> np.ndarray:
    """Axle B at full extension: behind the pivot at ``length_mm``."""
    return np.array([-np.sqrt(length_mm**2 - wo_extended_mm**2), wo_extended_mm])


def axle_mm(length_mm: float, wo_mm: ArrayLike) -> np.ndarray:
    """Axle position (x, y) at wheel ordinate ``wo_mm`` (arrays along axis 0)."""
    wo = np.asarray(wo_mm)
    return np.stack([-np.sqrt(length_mm**2 - wo**2), wo], axis=-1)


def rotate_with_arm(point_extended_mm: Sequence[float] | np.ndarray, length_mm: float, wo_extended_mm: float,
                    wo_mm: ArrayLike) -> np.ndarray:
    """Position at ``wo_mm`` of a swing-arm point given at full extension."""
    b0 = axle_extended_mm(length_mm, wo_extended_mm)
    b = axle_mm(length_mm, wo_mm)
    # cos and sin of the arm's rotation from the dot and cross products of B0 and B.
    c = (b[..., 0] * b0[0] + b[..., 1] * b0[1]) / length_mm**2
    s = (b0[0] * b[..., 1] - b0[1] * b[..., 0]) / length_mm**2
    px, py = point_extended_mm
    return np.stack([c * px - s * py, s * px + c * py], axis=-1)


def norm(v: np.ndarray) -> np.ndarray:
    """Euclidean length over the last axis, complex-step safe (no abs)."""
    return np.sqrt(v[..., 0] ** 2 + v[..., 1] ** 2)


def cross(u: np.ndarray, v: np.ndarray) -> np.ndarray:
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


def complex_step(fun: Callable[[np.ndarray], np.ndarray], x: ArrayLike, h: float = 1e-30) -> np.ndarray:
    """df/dx of a real-analytic ``fun`` at real ``x``, exact to round-off."""
    return np.imag(fun(np.asarray(x, dtype=complex) + 1j * h)) / h
