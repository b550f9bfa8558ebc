"""Paper Fig. 10 (wheel-centre height) and Fig. 11 (wheel-centre vertical acceleration).

Reference lines as in the paper: the road under the axle lifted by R0, the
unloaded tire radius R0 above the flat road (where the axle would be without tire
deflection) and R0 above the bump tops; the static axle height sits below R0
by the tire deflection. Bump passages (the wheel centre over each bump) are
shaded. Each suspension keeps its colour of :func:`suspension.core.names.colour`.

Built on :class:`matplotlib.figure.Figure` (no pyplot state), so reports can be
drawn from several threads or processes.
"""
from __future__ import annotations

from typing import Callable

import numpy as np
from matplotlib.figure import Figure

from suspension.core import names
from suspension.road.profile import bump_windows_m, build_road, road_section
from suspension.core.out_files import write_figure


def _road(scenario: dict) -> tuple[dict, list, Callable[[np.ndarray], np.ndarray] | None]:
    """(road section, bump windows [s], road height under the axle as a function of t [mm])."""
    road = road_section(scenario)
    speed = scenario["speed_kmh"] / 3.6
    if not road or speed <= 0.0:
        return road, [], None
    windows = [(x0 / speed, x1 / speed) for x0, x1 in bump_windows_m(road, where="scenario.road")]
    profile = build_road(road, where="scenario.road")
    # The axle starts above x = 0 and moves at the bench speed.
    return road, windows, lambda t: 1000.0 * profile.height_m(speed * np.asarray(t, dtype=float))


def _panel(ax, signal: str, series: dict, scenario: dict | None, r0_mm: float | None,
           window: tuple[float, float] | None = None) -> None:
    """One signal of every run (``window``: only that time span, a zoom on one bump)."""
    road: dict = {}
    bumps: list = []
    height: Callable[[np.ndarray], np.ndarray] | None = None
    if scenario:
        road, bumps, height = _road(scenario)
    for t0, t1 in bumps:
        ax.axvspan(t0, t1, color="0.92", lw=0)
    t_all = np.concatenate([np.asarray(sig["t_s"]) for _, sig in series.values()])
    for k, (label, (suspension, sig)) in enumerate(series.items()):
        # The first (the reference) wider underneath, so nearly equal runs both stay visible.
        ax.plot(sig["t_s"], sig[signal], lw=2.2 if k == 0 and len(series) > 1 else 1.0,
                color=names.colour(suspension), label=label)
    if signal == "wheel_y_mm" and r0_mm is not None:
        if height is not None and t_all.size:
            t = np.linspace(t_all.min(), t_all.max(), 4000)
            # The road lifted by R0: where a rigid wheel of radius R0 would carry the axle.
            ax.plot(t, r0_mm + height(t), color="0.35", lw=0.9, label="road + R0")
        ax.axhline(r0_mm, color="k", ls="--", lw=0.8, label=f"R0 ({r0_mm:.0f} mm)")
        if road.get("kind") in ("bumps", "step"):
            top = r0_mm + road["height_mm"]
            ax.axhline(top, color="k", ls=":", lw=0.8, label=f"R0 + {road['height_mm']:g} mm")
    if window is not None:
        ax.set_xlim(*window)
        inside = np.concatenate([np.asarray(sig[signal])[(np.asarray(sig["t_s"]) >= window[0])
                                                          & (np.asarray(sig["t_s"]) <= window[1])]
                                 for _, sig in series.values()])
        if inside.size:
            lo, hi = float(inside.min()), float(inside.max())
            pad = 0.08 * (hi - lo) if hi > lo else 1.0
            ax.set_ylim(lo - pad, hi + pad)
    ax.set(xlabel=names.label("t_s"), ylabel=names.label(signal))
    ax.grid(True, alpha=0.3)


def _deltas(series: dict, signal: str) -> dict:
    """label -> (suspension, t, run − first run) on the first run's time grid (no first: empty)."""
    items = list(series.items())
    if len(items) < 2:
        return {}
    _, (_, base) = items[0]
    t = np.asarray(base["t_s"], dtype=float)
    y0 = np.asarray(base[signal], dtype=float)
    out = {}
    for label, (suspension, sig) in items[1:]:
        y = np.interp(t, np.asarray(sig["t_s"], dtype=float), np.asarray(sig[signal], dtype=float))
        out[f"{label} − {items[0][0]}"] = (suspension, t, y - y0)
    return out


def zoom_window(series: dict, signal: str, scenario: dict | None) -> tuple[float, float] | None:
    """A time span around the bump where the runs differ most (the whole bump, a little margin).

    Without bumps (a random road), 10 % of the run around the largest difference;
    with one run, around its largest value.
    """
    deltas = _deltas(series, signal)
    if deltas:
        _, t, d = next(iter(deltas.values()))
        at = float(t[int(np.argmax(np.abs(d)))])
    else:
        _, sig = next(iter(series.values()))
        t = np.asarray(sig["t_s"], dtype=float)
        at = float(t[int(np.argmax(np.abs(np.asarray(sig[signal], dtype=float))))])
    if t.size < 2:
        return None
    bumps = _road(scenario)[1] if scenario else []
    for t0, t1 in bumps:
        margin = 0.6 * (t1 - t0)
        if t0 - margin <= at <= t1 + margin:
            return t0 - margin, t1 + margin
    half = 0.05 * float(t[-1] - t[0])
    return max(float(t[0]), at - half), min(float(t[-1]), at + half)


def overlay_figure(series: dict, scenario: dict | None, r0_mm: float | None, path, title: str,
                   signals=("wheel_y_mm", "wheel_ay_ms2")) -> str:
    """Fig. 10 and Fig. 11 of several runs overlaid: the whole run and a zoom on one bump.

    Per signal, the whole run (left) and the bump where the runs differ most
    (right); with two or more runs, below each the difference to the first run
    (the reference), so that a 1 % difference, invisible under the lines, can
    be read. Legends sit right of the zoom, outside the data; the title is
    wrapped to the figure's width.

    Parameters
    ----------
    series : dict
        legend label -> (suspension name, signals dict with ``t_s`` and ``signals``);
        the first is the reference of the differences.
    scenario : dict or None
        The runs' resolved scenario (a run spec's ``scenario``): speed and road;
        None draws no road.
    r0_mm : float or None
        Unloaded tire radius [mm]; None draws no R0 lines.
    path : path
        PNG to write.
    title : str
        Figure title (people's words: suspension and conditions, not a run id).

    Returns
    -------
    str
        ``path``.
    """
    import textwrap

    several = len(series) > 1
    rows = [(sig, kind) for sig in signals for kind in (("run", "delta") if several else ("run",))]
    ratios = [3.0 if kind == "run" else 1.3 for _, kind in rows]
    fig = Figure(figsize=(13, sum(ratios) * 1.25 + 0.9))
    grid = fig.add_gridspec(len(rows), 2, width_ratios=[2.3, 1.0], height_ratios=ratios)
    for i, (sig, kind) in enumerate(rows):
        window = zoom_window(series, sig, scenario)
        whole, zoom = fig.add_subplot(grid[i, 0]), fig.add_subplot(grid[i, 1])
        if kind == "run":
            _panel(whole, sig, series, scenario, r0_mm)
            _panel(zoom, sig, series, scenario, r0_mm, window)
            zoom.set_title("zoom: the bump where the runs differ most" if several else "zoom", fontsize=9)
            zoom.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
            continue
        for ax in (whole, zoom):
            for label, (suspension, t, d) in _deltas(series, sig).items():
                ax.plot(t, d, color=names.colour(suspension), lw=1.0, label=label)
            ax.axhline(0.0, color="k", lw=0.6)
            ax.set(xlabel=names.label("t_s"), ylabel=names.label(f"delta_{sig}"))
            ax.grid(True, alpha=0.3)
        if window is not None:
            zoom.set_xlim(*window)
        zoom.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    fig.suptitle(textwrap.fill(title, 150), fontsize=10.5)
    fig.tight_layout()
    write_figure(fig, path, 90)
    return str(path)


def dynamics_figures(results: dict, specs: dict, out_dir) -> list:
    """Write fig10_wheel_height.png and fig11_wheel_acceleration.png; return their paths.

    ``results`` and ``specs`` map suspension name -> simulate() result / run spec.
    """
    first = next(iter(specs.values()))
    scenario = first["scenario"]
    r0_mm = 1000.0 * first["tire"]["radius_m"]
    series = {name: (name, res["signals"]) for name, res in results.items()}
    where = f"{first['scenario_name']} at {scenario['speed_kmh']:g} km/h"
    paths = []
    for fname, signal, title in (
            ("fig10_wheel_height.png", "wheel_y_mm", "Wheel-centre height (paper Fig. 10)"),
            ("fig11_wheel_acceleration.png", "wheel_ay_ms2", "Wheel-centre vertical acceleration (paper Fig. 11)")):
        path = f"{out_dir}/{fname}"
        overlay_figure(series, scenario, r0_mm, path, f"{title}: {where}", signals=(signal,))
        paths.append(path)
    return paths
