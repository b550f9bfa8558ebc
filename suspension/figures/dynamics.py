"""Paper Fig. 10 (wheel-centre height) and Fig. 11 (wheel-centre vertical acceleration).

Reference lines as in the paper: the unloaded tire radius above the flat road
(where the axle would be without tire deflection) and the same above the bump
tops; the static axle height sits below the first by the tire deflection.
Bump passages (the wheel centre over each bump) are shaded.
"""
from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from ..road import bump_windows_m, road_section  # noqa: E402


def _bumps_s(scenario: dict):
    road = road_section(scenario)
    speed = scenario["speed_kmh"] / 3.6
    if not road or speed <= 0.0:
        return road, []
    return road, [(x0 / speed, x1 / speed) for x0, x1 in bump_windows_m(road, where="scenario.road")]


def dynamics_figures(results: dict, specs: dict, out_dir) -> list:
    """Write fig10_wheel_height.png and fig11_wheel_acceleration.png; return their paths.

    ``results`` and ``specs`` map suspension name -> simulate() result / run spec.
    """
    first = next(iter(specs.values()))
    scenario = first["scenario"]
    road, bumps = _bumps_s(scenario)
    r0_mm = 1000.0 * first["tire"]["radius_m"]
    paths = []
    for fname, signal, ylabel, title in (
            ("fig10_wheel_height.png", "wheel_y_mm", "wheel-centre height above the flat road [mm]",
             "Wheel-centre height (paper Fig. 10)"),
            ("fig11_wheel_acceleration.png", "wheel_ay_ms2", "wheel-centre vertical acceleration [m/s$^2$]",
             "Wheel-centre vertical acceleration (paper Fig. 11)")):
        fig, ax = plt.subplots(figsize=(10, 4.8))
        for t0, t1 in bumps:
            ax.axvspan(t0, t1, color="0.9", lw=0)
        for name, res in results.items():
            sig = res["signals"]
            ax.plot(sig["t_s"], sig[signal], lw=1.0, label=name)
        if signal == "wheel_y_mm":
            ax.axhline(r0_mm, color="k", ls="--", lw=0.8, label=f"road + R0 ({r0_mm:.0f} mm)")
            if road.get("kind") in ("bumps", "step"):
                top = r0_mm + road["height_mm"]
                ax.axhline(top, color="k", ls=":", lw=0.8, label=f"bump top + R0 ({top:.0f} mm)")
        ax.set(xlabel="time [s]", ylabel=ylabel,
               title=f"{title}: {first['scenario_name']} at {scenario['speed_kmh']:g} km/h")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8, loc="upper right")
        fig.tight_layout()
        path = f"{out_dir}/{fname}"
        fig.savefig(path, dpi=110)
        plt.close(fig)
        paths.append(path)
    return paths
