"""The suspensions side by side: Δ % against the reference at the same point, verdicts, CLI."""
from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest

from suspension.analysis.side_by_side import (SAME, compare, default_points, describe_point, point_table,
                                         reference_name)
from suspension.analysis.table import AnalysisError
from suspension.api.comparison import comparison_lines
from suspension.cli import main

SPEED = "scenario.speed_kmh"


def _table():
    rows = []
    for p, speed in enumerate((30, 45)):
        for s, acc, rise, tload in (("reference", 200.0, 37.0, 100.0), ("eccentric", 186.0, 37.05, 120.0)):
            rows.append({"run_id": f"{s}-{p}", "point": p, "suspension": s, SPEED: speed,
                         "wheel_acc_max_ms2": acc * (1 + p), "wheel_rise_max_mm": rise,
                         "tire_load_min_N": tload, "sag_mm": 96.0, "frame_vdv_ms175": np.nan,
                         "status": "ok", "error": "", "wall_s": 1.0})
    rows.append({"run_id": "eccentric-2", "point": 2, "suspension": "eccentric", SPEED: 60,
                 "wheel_acc_max_ms2": 1.0, "status": "ok"})
    rows.append({"run_id": "reference-2", "point": 2, "suspension": "reference", SPEED: 60,
                 "status": "failed", "error": "boom"})
    return pd.DataFrame(rows)


def test_delta_is_against_the_reference_row_of_the_same_point():
    cmp = compare(_table())
    acc = cmp[cmp["metric"] == "wheel_acc_max_ms2"].set_index("point")
    # Point 1: 372 against 400 -> -7 %, the paper's number for this metric.
    assert acc.loc[1, "delta_pct"] == pytest.approx(100 * (372.0 - 400.0) / 400.0)
    assert acc.loc[0, "delta_pct"] == pytest.approx(-7.0)
    assert (acc["verdict"] == "better").all()
    assert cmp.attrs["excluded"] == {"points without an ok reference row": 1}
    assert "frame_vdv_ms175" not in set(cmp["metric"]), "a metric without values is not compared"


def test_direction_and_accuracy_decide_the_verdict():
    cmp = compare(_table()).set_index(["point", "metric"])
    assert cmp.loc[(0, "tire_load_min_N"), "verdict"] == "better"     # higher is better
    assert cmp.loc[(0, "wheel_rise_max_mm"), "verdict"] == SAME       # 0.05 mm < 0.1 mm accuracy
    assert cmp.loc[(0, "sag_mm"), "verdict"] == SAME                  # equal
    table = point_table(compare(_table()), 0).set_index("metric")
    assert table.loc["Peak wheel-centre acceleration [m/s²]", "eccentric"].endswith("✓")
    assert table.loc["Peak wheel-centre rise above static [mm]", "Δ % eccentric"] == SAME


def test_the_summary_sentence_names_wins_losses_and_ties():
    text = describe_point(compare(_table()), 0)[0]
    assert text.startswith("Point 0 (Bench speed 30 km/h): eccentric against reference: better on 2")
    assert "the same within accuracy on 2" in text


def test_reference_choice_and_refusals():
    runs = _table()
    assert reference_name(runs) == "reference"
    assert compare(runs, reference="eccentric").attrs["reference"] == "eccentric"
    with pytest.raises(AnalysisError, match="not a suspension"):
        compare(runs, reference="nope")
    with pytest.raises(AnalysisError, match="one suspension"):
        compare(runs[runs["suspension"] == "reference"])


def test_default_points_spread_over_the_design():
    cmp = pd.DataFrame({"point": range(27)})
    assert default_points(cmp, 4) == [0, 9, 17, 26]
    assert default_points(cmp.head(3), 4) == [0, 1, 2]


def test_cli_prints_the_table_and_refuses_an_unknown_point(tmp_path, capsys):
    folder = tmp_path / "x"
    folder.mkdir()
    _table().to_parquet(folder / "runs.parquet", index=False)
    assert main(["compare", str(folder), "--out", str(tmp_path / "c.csv")]) == 0
    out = capsys.readouterr().out
    assert "Δ % eccentric" in out and "-7.0 %" in out and "Point 1 (Bench speed 45 km/h)" in out
    assert len(pd.read_csv(tmp_path / "c.csv")) > 0
    assert main(["compare", str(folder), "--point", "7"]) == 2
    assert "--point 7: no compared point" in capsys.readouterr().err
    assert main(["compare", "nothing_here", "--results", str(tmp_path)]) == 2


def test_the_comparison_text_shows_an_overview_for_many_points():
    rows = []
    for p in range(6):
        for s, v in (("reference", 10.0), ("eccentric", 11.0)):
            rows.append({"run_id": f"{s}{p}", "point": p, "suspension": s, SPEED: p, "wheel_acc_max_ms2": v,
                         "status": "ok"})
    text = "\n".join(comparison_lines(compare(pd.DataFrame(rows))))
    assert text.startswith("Δ % over all compared points") and "+10.0 %" in text
    assert math.isclose(compare(pd.DataFrame(rows))["delta_pct"].iloc[0], 10.0)


def test_replicates_of_a_point_are_averaged_before_the_delta():
    rows = [{"run_id": f"{s}{k}", "point": 0, "suspension": s, "replicate": k, "wheel_acc_max_ms2": v,
             "status": "ok"}
            for s, values in (("reference", (100.0, 110.0)), ("eccentric", (90.0, 120.0)))
            for k, v in enumerate(values)]
    cmp = compare(pd.DataFrame(rows))
    assert cmp["value"].iloc[0] == 105.0 and cmp["reference_value"].iloc[0] == 105.0
    assert cmp["verdict"].iloc[0] == SAME
