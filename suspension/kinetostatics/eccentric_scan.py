"""Where the eccentric loop closes on its branch at coarse wheel travels: the scan and its windowed shortcut.

:func:`scanned_roots` is the solver's original bracketing (2026-12-22): the
rod-length residual over 721 angles at every coarse WT, the branch's closure
followed from full extension, and every failure worded. :func:`windowed_roots`
gives the same roots from about a quarter of the residuals and returns None
whenever it cannot vouch for that; :func:`branch_roots` takes it when it can.
"""
from __future__ import annotations

import numpy as np

from suspension.core.errors import InfeasibleError
from suspension.kinetostatics.eccentric_loop import GRID, SCAN_POINTS, STEP_RAD, Loop

MAX_JUMP_RAD = np.deg2rad(20.0)
#: The windowed scan: its predictor scans every 8th angle (4 deg), whose linear
#: interpolation misses a root by far less than _PREDICTION_DEG; each window then
#: covers 20 deg, the prediction's allowance and a cell for rounding on either side.
_PREDICTION_STRIDE = 8
_PREDICTION_DEG = 4.0
_WINDOW_CELLS = int(np.ceil((np.rad2deg(MAX_JUMP_RAD) + _PREDICTION_DEG) / np.rad2deg(STEP_RAD))) + 2
_WINDOW_OFFSETS = np.arange(-_WINDOW_CELLS, _WINDOW_CELLS + 1)
_ALL_NODES = np.arange(SCAN_POINTS)[None, :]


def branch_roots(loop: Loop, wt_c: np.ndarray, first: float | None = None) -> np.ndarray:
    """Closure roots on the template's branch at each coarse WT, followed in WT (see :func:`scanned_roots`).

    :func:`windowed_roots` when it can vouch for giving the same roots, else
    the full scan, which also words every failure. ``first``: the root at
    ``wt_c[0]`` = 0 if known (another call's; the row every call starts from).
    """
    psi = windowed_roots(loop, wt_c, first)
    return psi if psi is not None else scanned_roots(loop, wt_c, GRID)


def both_ways_roots(loop: Loop, up, down) -> tuple[np.ndarray, np.ndarray]:
    """:func:`branch_roots` of ``up`` (from WT 0 up) and of ``[0, *down]`` (from WT 0 down, without row 0).

    One windowed evaluation for both chains when it vouches for them (the
    same roots as two calls: each row is computed on its own); else the two
    calls, in which the full scan words any failure.
    """
    psi = windowed_roots(loop, up, down=down)
    if psi is not None:
        return psi[:up.size], psi[up.size:]
    psi_up = branch_roots(loop, up)
    return psi_up, branch_roots(loop, np.concatenate([[0.0], down]), first=float(psi_up[0]))[1:]


def _on_branch_cells(loop: Loop, cx, cy, k):
    """Sign changes of the residual between neighbouring grid nodes ``k`` (rows, nodes) of each row of C.

    ``k`` may run past the grid's ends (it wraps). Returns (row, candidate psi,
    whether on the branch) of every bracketed closure, the candidate
    interpolated linearly in its cell as in the scan.
    """
    res = loop.residual_on_grid(cx[:, None], cy[:, None], k)
    rows, j = np.nonzero(np.sign(res[:, :-1]) * np.sign(res[:, 1:]) < 0)
    kk = np.broadcast_to(k, res.shape)
    psi0, psi1 = GRID[0] + kk[rows, j] * STEP_RAD, GRID[0] + kk[rows, j + 1] * STEP_RAD
    r0, r1 = res[rows, j], res[rows, j + 1]
    cand = psi0 - r0 * (psi1 - psi0) / (r1 - r0)
    on_branch = np.sign(loop.sin_transmission(loop.state(cx[rows], cy[rows], cand))) == loop.branch
    return rows, cand, on_branch


def windowed_roots(loop: Loop, wt_c: np.ndarray, first: float | None = None,
                   down: np.ndarray | None = None) -> np.ndarray | None:
    """The full scan's roots, from a fraction of its residuals; None where it cannot vouch for them.

    The scan follows, from WT row to WT row, the branch's closure nearest the
    previous one, and fails when that is more than 20 deg away. So only the
    grid cells within 20 deg of the previous root can matter: those are
    evaluated, in a window of :data:`_WINDOW_CELLS` either side of a predicted
    previous root (a scan 8 times coarser), on the scan's own grid angles.
    Vouched for when each window holds exactly one closure on the branch
    (then it is the nearest one of the whole row: any other is outside the
    window, more than 20 deg away), it is at most 20 deg from the previous
    root, and each prediction was within :data:`_PREDICTION_DEG` of the root
    it predicted (so the window did hold every cell within 20 deg). Row 0
    (full extension) is scanned whole, as its first closure on the branch
    defines the branch. Anything else (a dead point near, a loop that does not
    close, two closures in one cell of the coarse scan) goes to the full scan.

    ``down``: WTs below ``wt_c[0]`` (descending), followed from row 0 as a
    second chain in the same evaluations (a geometry's span starts just below
    full extension); then the roots of ``[*wt_c, *down]`` come back. Every row
    is computed on its own, so each chain's roots are those of a call of its own.
    """
    up_n = wt_c.size
    rows_wt = wt_c if down is None or not len(down) else np.concatenate([wt_c, down])
    cx, cy, _, _ = loop.c(loop.wo0 + rows_wt)
    if first is None:
        rows, cand, on = _on_branch_cells(loop, cx[:1], cy[:1], _ALL_NODES)
        if not np.any(on):
            return None
        first = cand[on][0]
    psi0 = first
    if rows_wt.size == 1:
        return np.array([psi0])
    cx, cy = cx[1:], cy[1:]
    n = cx.size
    # The prediction: the one closure on the branch in each row of the coarse scan.
    rows, cand, on = _on_branch_cells(loop, cx, cy, _ALL_NODES[:, ::_PREDICTION_STRIDE])
    rows, cand = rows[on], cand[on]
    if rows.size != n or np.any(rows != np.arange(n)):
        return None
    # Row i's window is about the previous row's root of its chain (row 0's for each chain's first).
    chains = (slice(0, up_n - 1), slice(up_n - 1, n))
    centre = np.concatenate([np.concatenate([[psi0], cand[c][:-1]]) for c in chains if c.stop > c.start])
    k0 = np.rint((centre - GRID[0]) / STEP_RAD).astype(int)
    rows, cand, on = _on_branch_cells(loop, cx, cy, k0[:, None] + _WINDOW_OFFSETS[None, :])
    rows, cand = rows[on], cand[on]
    if rows.size != n or np.any(rows != np.arange(n)):
        return None
    out = [np.array([psi0])]
    for c in chains:
        if c.stop <= c.start:
            continue
        gap = np.angle(np.exp(1j * np.diff(np.concatenate([[psi0], cand[c]]))))
        psi = psi0 + np.concatenate([[0.0], np.cumsum(gap)])
        missed = np.angle(np.exp(1j * (psi[:-1] - centre[c])))
        if np.any(np.abs(gap) > MAX_JUMP_RAD) or np.any(np.abs(missed) > np.deg2rad(_PREDICTION_DEG)):
            return None
        out.append(psi[1:])
    return np.concatenate(out)


def scanned_roots(loop: Loop, wt_c: np.ndarray, psi_grid: np.ndarray) -> np.ndarray:
    """Closure roots on the template's branch at each coarse WT, followed in WT.

    One vectorised evaluation of the residual over (WT, psi) brackets every
    closure; among those with the branch's transmission sign we follow the one
    nearest the previous WT's. Cheaper than sequential continuation and it
    finds the extended assembly the same way as every other position.
    """
    cx, cy, _, _ = loop.c(loop.wo0 + wt_c)
    res = loop.residual(cx[:, None], cy[:, None], psi_grid[None, :])
    rows, k = np.nonzero(np.sign(res[:, :-1]) * np.sign(res[:, 1:]) < 0)
    r0, r1 = res[rows, k], res[rows, k + 1]
    cand = psi_grid[k] - r0 * (psi_grid[k + 1] - psi_grid[k]) / (r1 - r0)
    branch = loop.branch
    on_branch = np.sign(loop.sin_transmission(loop.state(cx[rows], cy[rows], cand))) == branch
    psi = np.empty(wt_c.size)
    for i in range(wt_c.size):
        here = cand[(rows == i) & on_branch]
        if not here.size:
            closes = np.any(rows == i)
            reason = (f"no closure on assembly branch {branch:+d}" if closes and i == 0
                      else "the eccentric loop does not close")
            raise InfeasibleError(reason, float(wt_c[i]))
        if i == 0:
            psi[i] = here[0]
            continue
        gap = np.angle(np.exp(1j * (here - psi[i - 1])))
        j = int(np.argmin(np.abs(gap)))
        if abs(gap[j]) > MAX_JUMP_RAD:
            raise InfeasibleError("the loop passes a dead point (branch change)", float(wt_c[i]))
        psi[i] = psi[i - 1] + gap[j]
    return psi
