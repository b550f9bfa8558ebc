"""Fig. 10/11 overlay: the zoom finds the bump where the runs differ, the difference trace is exact,
and no text leaves the figure."""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from suspension.figures import dynamics

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from figure_text import texts_outside  # noqa: E402


def runs():
    t = np.linspace(0.0, 2.0, 2001)
    ref = 300.0 + 20.0 * np.sin(8 * t)
    # the eccentric 1 % higher only near t = 1.3 s: invisible under the lines, plain in the difference
    ecc = ref * (1.0 + 0.01 * np.exp(-((t - 1.3) / 0.02) ** 2))
    t_ecc = t[::2]                                   # another time grid: the difference interpolates
    return {"reference": ("reference", {"t_s": t, "wheel_y_mm": ref, "wheel_ay_ms2": np.gradient(ref)}),
            "eccentric": ("eccentric", {"t_s": t_ecc, "wheel_y_mm": ecc[::2], "wheel_ay_ms2": np.gradient(ecc)[::2]})}, t, ref, ecc


def test_zoom_and_difference_trace(tmp_path, monkeypatch):
    series, t, ref, ecc = runs()
    lo, hi = dynamics.zoom_window(series, "wheel_y_mm", None)
    assert lo < 1.3 < hi and hi - lo < 0.25
    saved = []
    monkeypatch.setattr(Figure, "savefig", lambda fig, path, **kw: saved.append(fig))
    title = "Point 0: wheel-centre height (Fig. 10) and acceleration (Fig. 11), a very long condition text " * 3
    dynamics.overlay_figure(series, None, 320.0, tmp_path / "x.png", title)
    fig = saved[0]
    assert len(fig.axes) == 8                         # per signal: run and zoom, difference and its zoom
    line = next(l for l in fig.axes[2].get_lines() if l.get_label() == "eccentric − reference")
    expect = np.interp(t, t[::2], ecc[::2]) - ref
    np.testing.assert_allclose(line.get_ydata(), expect, atol=1e-9)
    assert np.max(np.abs(expect)) == pytest.approx(0.01 * np.interp(1.3, t, ref), rel=0.02)
    assert texts_outside(fig) == []


def test_one_run_has_no_difference_panels(tmp_path, monkeypatch):
    series, *_ = runs()
    saved = []
    monkeypatch.setattr(Figure, "savefig", lambda fig, path, **kw: saved.append(fig))
    dynamics.overlay_figure({"reference": series["reference"]}, None, None, tmp_path / "x.png", "one run",
                            signals=("wheel_y_mm",))
    assert len(saved[0].axes) == 2 and texts_outside(saved[0]) == []
