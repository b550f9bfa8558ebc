"""The mechanism film: frames where the tire meets a bump, the wheel where the run has it."""
from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from suspension.cli import main
from suspension.config.runspec import resolve
from suspension.config.scenarios import load_scenario
from suspension.config.templates import load_suspension
from suspension.figures import animation
from suspension.figures.mechanism import LINKS, frame_points, points_at

#: A one-bump Leyni course, short enough for a film in a few seconds.
ONE_BUMP = {"road.count": 1, "road.run_in_m": 7.0, "road.run_out_m": 1.0}


def _spec(name, scenario="leyni", overrides=None):
    return resolve(load_suspension(name), load_scenario(scenario, overrides))


@pytest.mark.parametrize("speed_kmh", [20.0, 45.0, 72.0])
def test_every_bump_passage_gets_enough_frames(speed_kmh):
    spec = _spec("eccentric", overrides={"speed_kmh": speed_kmh})
    windows = animation.slow_windows_s(spec)
    assert len(windows) == 4  # the four Leyni bumps
    times = animation.frame_times_s(spec["scenario"]["duration_s"], windows)
    for t0, t1, _ in windows:
        assert np.count_nonzero((times >= t0) & (times <= t1)) >= 10
    # Real time elsewhere: no gap between frames longer than one film frame.
    assert np.diff(times).max() <= 1.0 / animation.FPS + 1e-9


def test_without_slow_motion_a_passage_is_about_one_frame():
    # the sharp bench: a 0.2 m bump plus the tire's reach passes in 0.038 s at 45 km/h,
    # under one 25 fps frame (leyni's 0.9 m bumps take 0.094 s, three frames)
    spec = _spec("eccentric", "leyni_sharp")
    windows = animation.slow_windows_s(spec)
    times = animation.frame_times_s(spec["scenario"]["duration_s"], windows, slow_motion=False)
    t0, t1, _ = windows[0]
    assert np.count_nonzero((times >= t0) & (times <= t1)) <= 2


def test_contact_reach_is_the_chord_of_the_unloaded_tire():
    # r = 0.32 m meets a 30 mm edge at sqrt(2 r h - h^2) ahead of the centre.
    assert animation.contact_reach_m(0.32, 0.03) == pytest.approx(np.sqrt(0.0192 - 0.0009))
    assert animation.contact_reach_m(0.32, 0.0) == 0.0


@pytest.mark.parametrize("name", ["reference", "eccentric"])
def test_shock_length_inverts_to_the_wheel_travel(name):
    p = load_suspension(name).params
    wt = np.linspace(0.0, p["travel.wheel_travel_mm"], 37)
    from suspension import kinetostatics

    length = kinetostatics.positions(p, wt)["shock_length_mm"]
    # 0.5 mm table, linear inverse: the error is the curvature's, far below a pixel.
    assert np.abs(animation.wt_from_shock_length(p, length) - wt).max() < 0.01


@pytest.mark.parametrize("name", ["reference", "eccentric"])
def test_links_keep_their_length_and_the_frame_joints_stay(name):
    p = load_suspension(name).params
    pts = points_at(p, np.linspace(0.0, p["travel.wheel_travel_mm"], 9))
    for a, b in LINKS[name]:
        if (a, b) in {("C", "A"), ("H", "G")}:  # the damper's stroke: what the travel changes
            continue
        length = np.hypot(*(pts[a] - pts[b]).T)
        assert np.ptp(length) < 1e-6, (a, b)
    assert "O" in frame_points(pts) and "B" not in frame_points(pts)


@pytest.mark.parametrize("name", ["reference", "eccentric"])
def test_the_drawn_frame_is_held_on_the_leyni_bench(name):
    """Mechanism from the run's shock length + the run's wheel height -> the pivot's height.

    The Leyni bench holds the frame, so a right reconstruction gives a constant
    pivot height; 0.5 mm protects against a wrong inversion or a swapped point
    (either moves it by the ~60 mm wheel travel of a bump).
    """
    from suspension.multibody.simulate import simulate

    spec = _spec(name, overrides=ONE_BUMP)
    tr = animation.track(spec, simulate(spec)["signals"])
    assert np.ptp(tr.wt_mm) > 20.0  # the bump moved the mechanism
    assert np.ptp(tr.pivot_y_mm) < 0.5


def test_animate_writes_a_gif_with_slow_bump_frames(tmp_path, capsys):
    out = tmp_path / "e.gif"
    sets = [f"--set=scenario.{k}={v}" for k, v in ONE_BUMP.items()]
    assert main(["animate", "eccentric", "--scenario", "leyni", *sets, "--out", str(out)]) == 0
    frames = Image.open(out).n_frames
    spec = _spec("eccentric", overrides=ONE_BUMP)
    expected = animation.frame_times_s(spec["scenario"]["duration_s"], animation.slow_windows_s(spec)).size
    assert frames == expected
    assert f"({frames} frames)" in capsys.readouterr().err


@pytest.mark.parametrize("args, message", [
    (["--out", "x.avi"], "--out: must end in .gif or .mp4, got x.avi"),
    (["--out", "x.gif", "--scenario", "static_sweep"], "a static sweep has no motion to draw"),
])
def test_animate_bad_input_is_one_line_exit_2(tmp_path, capsys, args, message):
    assert main(["animate", "eccentric", *args]) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and len(err.splitlines()) == 1


def test_mp4_without_ffmpeg_says_so(monkeypatch, capsys):
    monkeypatch.setattr(animation.shutil, "which", lambda name: None)
    assert main(["animate", "eccentric", "--out", "x.mp4"]) == 2
    assert "needs ffmpeg" in capsys.readouterr().err


def test_the_view_holds_the_whole_tire_and_leaves_no_blank_band():
    """The film once cut off the rear half of the tire and left a blank band above the drawing."""
    spec = _spec("eccentric", overrides=ONE_BUMP)
    p = spec["params"]
    pts = points_at(p, np.linspace(0.0, p["travel.wheel_travel_mm"], 9))
    r0 = 1000.0 * spec["tire"]["radius_m"]
    x_lo, x_hi, y_lo, y_hi = animation.view_box(pts, r0)
    b = pts["B"]
    assert x_lo < (b[:, 0] - r0).min() and x_hi > (b[:, 0] + r0).max() and y_hi > (b[:, 1] + r0).max()
    assert y_lo < 0.0 < y_hi
    height, m = animation.frame_layout(x_hi - x_lo, y_hi - y_lo, 8.0)
    axes_w, axes_h = 8.0 * (m["right"] - m["left"]), height * (m["top"] - m["bottom"])
    # equal aspect: the axes box has the drawing's proportions, so matplotlib shrinks nothing
    assert axes_h / axes_w == pytest.approx((y_hi - y_lo) / (x_hi - x_lo), rel=1e-12)
