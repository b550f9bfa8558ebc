"""`suspension curves` and `describe` as a user runs them."""
from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from suspension.cli import main


def test_curves_csv_has_tidy_columns_full_precision(tmp_path, capsys):
    out = tmp_path / "c.csv"
    assert main(["curves", "reference", "eccentric", "--out", str(out), "--step-mm", "2"]) == 0
    err = capsys.readouterr().err
    assert "eccentric vs reference: max wheel-load error" in err
    df = pd.read_csv(out)
    for col in ["suspension", "wt_mm", "wo_mm", "shock_length_mm", "lever_ratio", "spring_force_N",
                "wheel_load_N", "wheel_rate_N_per_mm"]:
        assert col in df.columns
    for p in "BCDEFGH":
        assert f"{p}_x_mm" in df.columns and f"{p}_y_mm" in df.columns
    assert {"A_x_mm", "A_y_mm"} <= set(df.columns)
    assert df.groupby("suspension").size().to_dict() == {"eccentric": 86, "reference": 86}
    ecc = df[df.suspension == "eccentric"]
    assert np.isnan(df[df.suspension == "reference"]["D_x_mm"]).all()
    # full precision: the CSV round-trips the float exactly
    text = out.read_text().splitlines()[1]
    assert len(text.split(",")[3]) > 12
    assert ecc.wt_mm.iloc[-1] == 170.0


def test_curves_parquet_and_plot(tmp_path):
    out, png = tmp_path / "c.parquet", tmp_path / "c.png"
    assert main(["curves", "eccentric", "--out", str(out), "--plot", str(png)]) == 0
    assert len(pd.read_parquet(out)) == 171
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.mark.parametrize("argv, message", [
    (["curves", "eccentirc"], "unknown suspension template 'eccentirc'; did you mean 'eccentric'?"),
    (["curves", "eccentric", "--step-mm", "0"], "--step-mm: must be > 0, got 0"),
    (["curves", "eccentric", "--out", "x.txt"], "--out: must end in .csv or .parquet, got x.txt"),
    (["curves", "eccentric", "--step-mm", "abc"], "suspension curves: argument --step-mm: invalid float value: 'abc'"),
    (["curves"], "suspension curves: the following arguments are required: NAME_OR_PATH"),
    (["nope"], "suspension: argument COMMAND: invalid choice: 'nope'"),
])
def test_bad_arguments_one_line_exit_2(argv, message, capsys):
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(message)


def test_describe_lists_units_ranges_values_sources(capsys):
    assert main(["describe", "eccentric"]) == 0
    out = capsys.readouterr().out
    line = next(l for l in out.splitlines() if l.startswith("geometry.FG_mm"))
    # (0, 5000]: > 0 and its bound by meaning (config.schema.PHYSICAL_LIMITS)
    assert "mm" in line and "(0, 5000]" in line and "8.8" in line and "paper Table 1" in line


def test_curves_have_the_chain_drive_and_the_summary_says_it(tmp_path, capsys):
    out = tmp_path / "c.csv"
    assert main(["curves", "reference", "eccentric", "--out", str(out), "--step-mm", "2"]) == 0
    err = capsys.readouterr().err
    df = pd.read_csv(out)
    for col in ("contact_x_mm", "contact_y_mm", "squat_point_x_mm", "squat_point_y_mm", "anti_squat_pct",
                "chain_growth_mm", "B_x_mm", "B_y_mm"):
        assert df[col].notna().all(), col
    # P directly below the axle, at the loaded radius (320 mm less 2700 N on 160 N/mm).
    assert np.allclose(df.contact_x_mm, df.B_x_mm, rtol=0, atol=1e-12)
    assert np.allclose(df.B_y_mm - df.contact_y_mm, 320.0 - 2700.0 / 160.0, rtol=0, atol=0.01)
    assert df.chain_growth_mm[df.wt_mm == 0].abs().max() < 1e-9
    for name in ("reference", "eccentric"):
        line = next(l for l in err.splitlines() if l.startswith(f"{name}: static rear load"))
        assert "anti-squat at sag" in line and "chain growth over the travel" in line and "progression" in line


def test_describe_lists_the_chain_keys(capsys):
    assert main(["describe", "reference"]) == 0
    out = capsys.readouterr().out
    line = next(l for l in out.splitlines() if l.startswith("chain.pitch_mm"))
    assert "mm" in line and "[9, 20]" in line and "15.875" in line and "525 chain" in line
    line = next(l for l in out.splitlines() if l.startswith("vehicle.cg_height_mm"))
    assert "estimate" in line and "650" in line
