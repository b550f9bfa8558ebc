"""Paper Fig. 10 (wheel-centre height) and Fig. 11 (wheel-centre vertical acceleration).

Reference lines as in the paper: the road under the axle lifted by R0, the
unloaded tire radius R0 above the flat road (where the axle would be without tire
deflection) and R0 above the bump tops; the static axle height sits below R0
by the tire deflection. Bump passages (the wheel centre over each bump) are
shaded. Each suspension keeps its colour of :func:`suspension.names.colour`.

Built on :class:`matplotlib.figure.Figure` (no pyplot state), so reports can be
drawn from several threads or processes.
"""
from __future__ import annotations

from typing import Callable

import numpy as np
from matplotlib.figure import Figure

from .. import names
from ..road import bump_windows_m, build_road, road_section
from ..out_files import write_figure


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


def _panel(ax, signal: str, series: dict, scenario: dict | None, r0_mm: float | None) -> None:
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
            t = np.linspace(t_all.min(), t_all.max(), 2000)
            # The road lifted by R0: where a rigid wheel of radius R0 would carry the axle.
            ax.plot(t, r0_mm + height(t), color="0.35", lw=0.9, label="road + R0")
        ax.axhline(r0_mm, color="k", ls="--", lw=0.8, label=f"R0 ({r0_mm:.0f} mm)")
        if road.get("kind") in ("bumps", "step"):
            top = r0_mm + road["height_mm"]
            ax.axhline(top, color="k", ls=":", lw=0.8, label=f"R0 + {road['height_mm']:g} mm")
    ax.set(xlabel=names.label("t_s"), ylabel=names.label(signal))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="upper right", ncol=2)


def overlay_figure(series: dict, scenario: dict, r0_mm: float, path, title: str,
                   signals=("wheel_y_mm", "wheel_ay_ms2")) -> str:
    """Fig. 10 and Fig. 11 of several runs overlaid, one panel per signal.

    Parameters
    ----------
    series : dict
        legend label -> (suspension name, signals dict with ``t_s`` and ``signals``).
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
    fig = Figure(figsize=(10, 3.6 * len(signals) + 0.5))
    axes = [fig.add_subplot(len(signals), 1, i + 1) for i in range(len(signals))]
    for ax, sig in zip(axes, signals):
        _panel(ax, sig, series, scenario, r0_mm)
    fig.suptitle(title, fontsize=10.5)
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
