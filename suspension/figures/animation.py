"""The mechanism in motion: a multibody run drawn frame by frame as GIF (or MP4).

The linkage is one degree of freedom with rigid links, so the run's shock
length fixes every point: each frame inverts the kinetostatic shock length
l(WT) and places the mechanism with ``kinetostatics.positions``, the same
solution the multibody model starts from. The frame's height comes from the
run's wheel-centre height less the axle's height above the pivot, so the wheel
sits exactly where the multibody run has it; on the held-frame Leyni bench
that height is constant, which ``pivot_height_mm`` lets a test check.

A bump passage at 45 km/h lasts ~30 ms, less than one frame of a real-time
film, so time runs slower inside each passage (``slow_windows_s``): the
default gives every passage at least ``MIN_FRAMES_PER_PASSAGE`` frames.
"""
from __future__ import annotations

import math
import shutil
from dataclasses import dataclass

import numpy as np

from suspension import kinetostatics
from suspension.core.errors import UsageError
from suspension.core.names import label
from suspension.road.profile import build_road, bump_windows_m, road_section
from suspension.figures.mechanism import LinkageArtist, frame_points, points_at

#: Playback rate of the film [frames per second of film].
FPS = 25
#: Frames each bump passage gets at least (tire touching to tire leaving the bump).
MIN_FRAMES_PER_PASSAGE = 16
#: Film time after each passage still shown in slow motion [s of run]: the landing and wheel hop.
AFTER_PASSAGE_S = 0.045
#: Most frames one film may have (a GIF of ~15 MB at the default size).
MAX_FRAMES = 1500


@dataclass(frozen=True)
class Track:
    """What every frame needs, at the run's output samples."""

    t_s: np.ndarray
    wt_mm: np.ndarray            # wheel travel from full extension
    wheel_y_mm: np.ndarray       # wheel-centre height above the flat road
    tire_fz_N: np.ndarray
    pivot_y_mm: np.ndarray       # swing-arm pivot height above the flat road


def wt_from_shock_length(params: dict, shock_length_mm) -> np.ndarray:
    """Wheel travel [mm] at each shock length [mm], by inverting the kinetostatic l(WT).

    l(WT) falls monotonically over the travel of a feasible geometry; lengths
    beyond the table (the stops' compliance) are clipped to the travel's ends.
    """
    sol = kinetostatics.solve(params, step_mm=0.5)
    wt, length = sol["wt_mm"], sol["shock_length_mm"]
    order = np.argsort(length)
    return np.interp(np.asarray(shock_length_mm, dtype=float), length[order], wt[order])


def track(spec: dict, signals: dict) -> Track:
    """The mechanism's state at every sample of one run (``multibody.simulate`` output)."""
    p = spec["params"]
    wt = wt_from_shock_length(p, signals["shock_length_mm"])
    b_y = kinetostatics.positions(p, wt)["points"]["B"][:, 1]
    y = np.asarray(signals["wheel_y_mm"], dtype=float)
    return Track(np.asarray(signals["t_s"], dtype=float), wt, y,
                 np.asarray(signals["tire_fz_N"], dtype=float), y - b_y)


def contact_reach_m(radius_m: float, height_m: float) -> float:
    """How far ahead of the wheel centre an unloaded tire first touches an edge of ``height_m``."""
    h = min(abs(height_m), radius_m)
    return math.sqrt(max(2.0 * radius_m * h - h * h, 0.0))


def slow_windows_s(spec: dict) -> list[tuple[float, float, float]]:
    """``(t_touch, t_leave, t_end)`` of each bump passage [s]: tire on the bump, then the landing."""
    sc = spec["scenario"]
    speed = sc["speed_kmh"] / 3.6
    road = road_section(sc)
    if speed <= 0.0 or not road:
        return []
    height = max(abs(road.get("height_mm", 0.0)), abs(road.get("amplitude_mm", 0.0))) / 1000.0
    reach = contact_reach_m(spec["tire"]["radius_m"], height)
    out = []
    for x0, x1 in bump_windows_m(road, where="scenario.road"):
        t0, t1 = (x0 - reach) / speed, (x1 + reach) / speed
        out.append((max(t0, 0.0), t1, t1 + AFTER_PASSAGE_S))
    return out


def frame_times_s(end_s: float, windows, *, slow_motion: bool = True) -> np.ndarray:
    """Run instants to draw: real time at ``FPS`` outside the passages, slower inside.

    Inside each window the step is the passage's duration over
    ``MIN_FRAMES_PER_PASSAGE``, so every passage, whatever the speed, gets
    enough frames to see the tire meet the bump.
    """
    real = 1.0 / FPS
    times: list[float] = []
    t = 0.0
    for t0, t1, t2 in (windows if slow_motion else []):
        if t0 > t:
            times.extend(np.arange(t, t0, real))
        step = min(real, (t1 - t0) / MIN_FRAMES_PER_PASSAGE)
        start = max(t, t0)
        times.extend(np.arange(start, min(t2, end_s), step))
        t = max(t, min(t2, end_s))
    if t < end_s:
        times.extend(np.arange(t, end_s, real))
    out = np.unique(np.clip(np.asarray(times, dtype=float), 0.0, end_s))
    if out.size > MAX_FRAMES:
        raise UsageError(f"animate: the run needs {out.size} frames, more than {MAX_FRAMES}; "
                         f"pass --no-slow-motion or a shorter scenario")
    return out


def writer_for(path: str):
    """A matplotlib movie writer for ``path`` (.gif through Pillow, .mp4 through ffmpeg)."""
    from matplotlib import animation

    if path.endswith(".gif"):
        return animation.PillowWriter(fps=FPS)
    if path.endswith(".mp4"):
        if shutil.which("ffmpeg") is None:
            raise UsageError(f"--out {path}: an MP4 needs ffmpeg on the PATH (apt-get install ffmpeg); "
                             f"write a .gif instead")
        return animation.FFMpegWriter(fps=FPS)
    raise UsageError(f"--out: must end in .gif or .mp4, got {path}")


#: Room around the drawing [mm], and below the flat road for the ground [mm].
MARGIN_MM = 40.0
GROUND_MM = 40.0
#: Figure margins [in]: the title and the three-line corner text above, the x label below.
_TOP_IN, _BOTTOM_IN, _LEFT, _RIGHT = 1.15, 0.6, 0.1, 0.97


def view_box(pts: dict[str, np.ndarray], r0_mm: float) -> tuple[float, float, float, float]:
    """``(x_lo, x_hi, y_lo, y_hi)`` [mm] holding every point and the whole tire in every frame.

    ``pts``: ``{name: (frames, 2)}`` world coordinates (flat road at y = 0), the
    wheel centre ``B`` among them. Below the road, :data:`GROUND_MM` of ground.
    """
    xy = np.concatenate(list(pts.values()))
    b = pts["B"]
    x_lo = min(float(xy[:, 0].min()), float((b[:, 0] - r0_mm).min())) - MARGIN_MM
    x_hi = max(float(xy[:, 0].max()), float((b[:, 0] + r0_mm).max())) + MARGIN_MM
    y_hi = max(float(xy[:, 1].max()), float((b[:, 1] + r0_mm).max())) + MARGIN_MM
    return x_lo, x_hi, -GROUND_MM, y_hi


def frame_layout(span_x_mm: float, span_y_mm: float, width_in: float) -> tuple[float, dict]:
    """Figure height [in] and ``subplots_adjust`` margins that fit an equal-aspect axes exactly.

    The axes' width is the figure's less the side margins; its height follows
    from the drawing's aspect, and the figure is that plus the top and bottom
    margins: no blank band above or below the drawing.
    """
    axes_h = width_in * (_RIGHT - _LEFT) * span_y_mm / span_x_mm
    height = axes_h + _TOP_IN + _BOTTOM_IN
    return height, {"left": _LEFT, "right": _RIGHT, "bottom": _BOTTOM_IN / height, "top": 1.0 - _TOP_IN / height}


def animate_run(spec: dict, signals: dict, path: str, *, slow_motion: bool = True, dpi: int = 80,
                progress=None) -> int:
    """Write the film of one run to ``path``; returns the number of frames.

    Parameters
    ----------
    spec : dict
        The run spec (``config.runspec.resolve``).
    signals : dict
        The run's signals (``t_s, wheel_y_mm, shock_length_mm, tire_fz_N``).
    path : str
        ``.gif`` or ``.mp4``.
    slow_motion : bool
        Slow down inside bump passages (see module doc).
    progress : file, optional
        Where a bar of frames written / total goes (drawing takes tens of seconds); None: none.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    writer = writer_for(path)
    tr = track(spec, signals)
    times = frame_times_s(float(tr.t_s[-1]), slow_windows_s(spec), slow_motion=slow_motion)
    at = {name: np.interp(times, tr.t_s, getattr(tr, name)) for name in ("wt_mm", "wheel_y_mm", "tire_fz_N",
                                                                          "pivot_y_mm")}
    p, sc = spec["params"], spec["scenario"]
    pts = points_at(p, at["wt_mm"])
    for v in pts.values():
        v[:, 1] += at["pivot_y_mm"]  # frame coordinates -> world (flat road at y = 0)
    road = build_road(road_section(sc), where="scenario.road") if road_section(sc) else None
    speed = sc["speed_kmh"] / 3.6
    r0_mm = 1000.0 * spec["tire"]["radius_m"]
    # The model is built at the kinetostatic sag: its axle x there is the road reference (multibody.model).
    sag = kinetostatics.sag_mm(p)
    b_ref_x = float(points_at(p, [sag if math.isfinite(sag) else 0.5 * p["travel.wheel_travel_mm"]])["B"][0, 0])
    x_lo, x_hi, y_lo, y_hi = view_box(pts, r0_mm)
    width_in, (height_in, margins) = 8.0, frame_layout(x_hi - x_lo, y_hi - y_lo, 8.0)

    fig, ax = plt.subplots(figsize=(width_in, height_in))
    fig.subplots_adjust(**margins)
    ax.set(xlim=(x_lo, x_hi), ylim=(y_lo, y_hi), aspect="equal",
           xlabel=label("pivot_x_mm"), ylabel=label("road_y_mm"),
           title=f"{spec['suspension']} on {spec.get('scenario_name', sc['kind'])} at {sc['speed_kmh']:g} km/h")
    ax.grid(True, alpha=0.25)
    linkage = LinkageArtist(ax, spec["kind"])
    fixed = frame_points(points_at(p, [0.0, p["travel.wheel_travel_mm"]]))
    (ground,) = ax.plot([], [], "^", ms=11, color="0.6", zorder=2)
    wheel = plt.Circle((0.0, 0.0), r0_mm, fill=False, lw=2.0, color="0.15", zorder=3)
    ax.add_patch(wheel)
    xs = np.linspace(x_lo, x_hi, 600)
    (road_line,) = ax.plot([], [], color="saddlebrown", lw=2.0, zorder=2)
    ground_fill = plt.Polygon(np.zeros((2 * xs.size, 2)), closed=True, color="tan", alpha=0.4, lw=0, zorder=1)
    ax.add_patch(ground_fill)
    corner = fig.text(0.02, 0.975, "", va="top", family="monospace", fontsize=9)
    windows = slow_windows_s(spec) if slow_motion else []

    from tqdm import tqdm

    bar = tqdm(total=int(times.size), desc="frames", unit="frame", file=progress,
               disable=progress is None, mininterval=1.0)
    with writer.saving(fig, path, dpi=dpi), bar:
        for i, t in enumerate(times):
            now = {k: v[i] for k, v in pts.items()}
            linkage.update(now)
            ground.set_data([now[n][0] for n in fixed], [now[n][1] for n in fixed])
            wheel.center = (now["B"][0], now["B"][1])
            # Road position under the wheel centre, as the tire sees it (multibody.tire).
            x_road_m = speed * t + (now["B"][0] - b_ref_x) / 1000.0
            heights = 1000.0 * road.height_m(x_road_m + (xs - now["B"][0]) / 1000.0) if road else 0.0 * xs
            road_line.set_data(xs, heights)
            ground_fill.set_xy(np.column_stack([np.r_[xs, xs[::-1]], np.r_[heights, np.full(xs.size, y_lo)]]))
            slow = next((1.0 / FPS / ((t1 - t0) / MIN_FRAMES_PER_PASSAGE) for t0, t1, t2 in windows
                         if t0 <= t < t2 and (t1 - t0) / MIN_FRAMES_PER_PASSAGE < 1.0 / FPS), 1.0)
            corner.set_text(f"t = {t:6.3f} s{'   slow motion x' + format(slow, '.0f') if slow > 1.0 else ''}\n"
                            f"wheel centre {at['wheel_y_mm'][i]:6.1f} mm above the road\n"
                            f"wheel travel {at['wt_mm'][i]:6.1f} mm   tire load {at['tire_fz_N'][i] / 1000:5.2f} kN")
            writer.grab_frame()
            bar.update()
    plt.close(fig)
    return int(times.size)
