"""The display-name table: every quantity a figure or table shows has a name, a unit and a direction."""
from __future__ import annotations

import pytest

from suspension.core import names
from suspension.config.responses import RESULT_COLUMNS
from suspension.signals.metrics import METRIC_NAMES, METRIC_UNITS
from suspension.study.store.curve_records import QUANTITIES


def test_every_metric_result_signal_and_curve_quantity_has_an_entry():
    for col in (*METRIC_NAMES, *RESULT_COLUMNS):
        assert col in names.RESULTS, f"{col}: no display name (add it to suspension.core.names.RESULTS)"
    for sig in ("t_s", "wheel_y_mm", "wheel_ay_ms2", "tire_fz_N", "shock_length_mm", "frame_ay_ms2"):
        assert sig in names.SIGNALS
    for q in ("wt_mm", *QUANTITIES):
        assert q in names.CURVES


def test_units_agree_with_the_metric_units():
    # The display unit is the metric's own unit written for people (m/s^2 -> m/s²).
    shown = {"m/s^2": "m/s²", "1": ""}
    for col, unit in METRIC_UNITS.items():
        assert names.unit(col) == shown.get(unit, unit), col


def test_labels_read_like_the_issue():
    assert names.label("wheel_acc_max_ms2") == "Peak wheel-centre acceleration [m/s²]"
    assert names.label("tire_load_dlc") == "Dynamic load coefficient"
    assert names.label("scenario.speed_kmh") == "Bench speed [km/h]"
    assert names.label("eccentric.spring.rate_N_per_mm") == "Spring rate, eccentric [N/mm]"
    assert names.label("eccentric.geometry.FG_mm") == "FG (eccentricity), eccentric [mm]"
    # A key the table does not know still gets words and the unit of its suffix.
    assert names.label("eccentric.damper.scale_pct") == "Damper scale, eccentric [%]"
    assert names.split_unit("rate_N_per_mm") == ("rate", "N/mm")


def test_the_two_sags_say_which_is_which():
    assert "multibody" in names.name("sag_mm") and "kinetostatic" in names.name("sag_kin_mm")


@pytest.mark.parametrize("metric,better", [("wheel_acc_max_ms2", "lower"), ("tire_load_min_N", "higher"),
                                           ("sag_mm", None), ("shock_travel_max_mm", None)])
def test_directions(metric, better):
    assert names.better(metric) == better


def test_accuracy_is_relative_for_forces_and_absolute_for_displacements():
    # 0.2 % of 200 m/s² (bench: 0.12 % acceleration error, rounded up).
    assert names.accuracy("wheel_acc_max_ms2", 200.0) == pytest.approx(0.4)
    assert names.accuracy("wheel_rise_max_mm", 37.0) == names.DISPLACEMENT_MM
    assert names.accuracy("wheel_acc_max_ms2") is None  # relative, without a reference value


def test_each_suspension_keeps_one_colour():
    assert names.colour("reference") != names.colour("eccentric")
    assert names.colour("my_variant") == names.colour("my_variant")
