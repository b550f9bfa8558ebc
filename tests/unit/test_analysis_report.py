"""The HTML report of small synthetic results folders (contract of the store)."""
from __future__ import annotations

import argparse
import base64
import json
import math
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from suspension.core import names
from suspension.study.store.curve_records import curves_records
from suspension.analysis.report import write_report
from suspension.commands import report as report_command
from suspension.core.errors import UsageError
from suspension.study.design.points import expand

RATE, SPEED, FG = "eccentric.spring.rate_N_per_mm", "scenario.speed_kmh", "eccentric.geometry.FG_mm"
PNG = b"\x89PNG\r\n\x1a\n"


def _row(run_id, point, suspension, factors, acc, status="ok"):
    ok = status == "ok"
    return {"run_id": run_id, "point": point, "suspension": suspension, **factors,
            "wheel_acc_max_ms2": acc if ok else np.nan, "wheel_rise_max_mm": 20 + 0.3 * acc if ok else np.nan,
            # not a function of acc alone: two responses ranking the runs alike make no front
            "tire_load_min_N": 2000 - 40 * acc + 150 * math.sin(3 * point) if ok else np.nan, "status": status,
            "error": None if ok else "integration failed: step size too small <t=0.31 s>", "wall_s": 2.0}


def _write(folder: Path, rows, design, curves=None, ts=None) -> Path:
    folder.mkdir(parents=True)
    pd.DataFrame(rows).to_parquet(folder / "runs.parquet", index=False)
    (folder / "manifest.json").write_text(json.dumps(
        {"study": {"description": f"Synthetic {design['method']} study & <check>", "design": design}}))
    if curves:
        pd.DataFrame(curves).to_parquet(folder / "curves.parquet", index=False)
    if ts:
        pd.DataFrame(ts).to_parquet(folder / "timeseries.parquet", index=False)
    return folder


def grid_results(root: Path) -> Path:
    """spring_rate_speed-like: rate (eccentric only) x speed, both suspensions, 2 lost runs."""
    design = {"method": "full_factorial", "factors": {RATE: [80.0, 90.4, 100.0], SPEED: [30, 45, 60]}}
    rows, curves, ts = [], [], []
    t = np.linspace(0.0, 1.0, 101)
    for p, pt in enumerate(expand(design)):
        for s in ("reference", "eccentric"):
            # The reference run does not depend on the eccentric rate: one run_id for 3 points.
            rid = f"ecc-{p}" if s == "eccentric" else f"ref-{pt[SPEED]}"
            rate = pt[RATE] if s == "eccentric" else 90.0
            status = {(8, "eccentric"): "failed", (5, "eccentric"): "infeasible"}.get((p, s), "ok")
            factors = {RATE: pt[RATE] if s == "eccentric" else np.nan, SPEED: pt[SPEED]}
            rows.append(_row(rid, p, s, factors, 5 + 0.1 * pt[SPEED] + 0.02 * rate, status))
            if status != "infeasible":
                wt = np.linspace(0.0, 160.0, 17)
                curves += curves_records(rid, p, s, {"wt_mm": wt, "lever_ratio": 2 + 0 * wt,
                                                     "wheel_load_N": 900 + rate * wt / 8,
                                                     "wheel_rate_N_per_mm": rate / 8 + 0 * wt})
            if p == 0:
                for sig, v in (("wheel_y_mm", 320 + 15 * np.sin(9 * t)), ("wheel_ay_ms2", 40 * np.cos(9 * t))):
                    ts += [{"run_id": rid, "t_s": a, "signal": sig, "value": b} for a, b in zip(t, v)]
    return _write(root / "spring_rate_speed", rows, design, curves, ts)


def saltelli_results(root: Path) -> Path:
    """eccentric_sobol-like: saltelli over two eccentric dimensions, one lost run."""
    design = {"method": "saltelli", "samples": 16, "seed": 3, "calc_second_order": False,
              "factors": {FG: {"low": 6.0, "high": 12.0}, RATE: {"low": 80.0, "high": 100.0}}}
    rows = []
    for p, pt in enumerate(expand(design)):
        acc = 3.0 + math.sin(pt[FG]) + 0.05 * pt[RATE]
        rows.append(_row(f"e-{p}", p, "eccentric", pt, acc, "infeasible" if p == 6 else "ok"))
        rows.append(_row(f"r-{p}", p, "reference", {FG: np.nan, RATE: np.nan}, 9.0))
    return _write(root / "eccentric_sobol", rows, design)


def lhs_results(root: Path) -> Path:
    """eccentric_geometry_lhs-like: latin hypercube, quadratic law."""
    design = {"method": "latin_hypercube", "samples": 30, "seed": 2,
              "factors": {FG: {"low": 6.0, "high": 12.0}, RATE: {"low": 80.0, "high": 100.0}}}
    rows = [_row(f"e-{p}", p, "eccentric", pt, 1 + 0.3 * (pt[FG] - 9) ** 2 + 0.04 * pt[RATE])
            for p, pt in enumerate(expand(design))]
    return _write(root / "eccentric_geometry_lhs", rows, design)


def html_tables(page: str) -> list[pd.DataFrame]:
    """The tables of a page as DataFrames of text, numbers where they parse (no HTML parser needed)."""
    out = []
    for body in re.findall(r"<table.*?</table>", page, flags=re.S):
        rows = [re.findall(r"<t[hd][^>]*>(.*?)</t[hd]>", tr, flags=re.S)
                for tr in re.findall(r"<tr[^>]*>(.*?)</tr>", body, flags=re.S)]
        frame = pd.DataFrame(rows[1:], columns=rows[0])
        for col in frame.columns:
            numbers = pd.to_numeric(frame[col], errors="coerce")
            if numbers.notna().all():
                frame[col] = numbers
        out.append(frame)
    return out


def sections(page: str) -> list[str]:
    return re.findall(r"<h2>(.*?)</h2>", page)


def images_exist(index: Path) -> list[str]:
    """The alt texts of the page's images, each checked to be an embedded PNG (one-file report)."""
    page = index.read_text()
    imgs = re.findall(r'<img src="([^"]+)" alt="([^"]+)"', page)
    assert imgs, "report references no image"
    for src, _ in imgs:
        assert src.startswith("data:image/png;base64,"), src[:40]  # embedded, no file, no network
        assert base64.b64decode(src.split(",", 1)[1])[:8] == PNG
    text = re.sub(r'src="data:[^"]+"', "", page)  # base64 can spell anything
    assert "http" not in text.replace("http-equiv", "")
    return [alt for _, alt in imgs]


def test_grid_report_sections_images_and_counts(tmp_path):
    index = Path(write_report(grid_results(tmp_path)))
    assert index == tmp_path / "spring_rate_speed" / "report" / "index.html"
    page = index.read_text()
    assert sections(page) == ["Suspensions compared", "Study", "Runs by status", "Main effects", "Interactions",
                              "Response surface", "Pareto front", "Kinetostatic curves"]
    srcs = images_exist(index)
    assert {"main_effects_wheel_acc_max_ms2", "interactions_wheel_acc_max_ms2", "pareto",
            f"curves_wheel_load_{RATE}"} <= set(srcs)
    assert any(s.startswith("Point 0: wheel-centre height") for s in srcs), "stored series overlaid"
    assert "<h3>Peak wheel-centre acceleration [m/s²]</h3>" in page   # a heading per response
    assert "Synthetic full_factorial study &amp; &lt;check&gt;" in page   # escaped, not raw
    assert "&lt;t=0.31 s&gt;" in page                                    # error message shown, escaped
    assert "excluded: status=failed 1, status=infeasible 1" in page      # lost runs are reported
    assert "Failure rates per factor level" in page
    for s in ("eccentric", "reference"):                                 # main effects for both
        assert f"<td>{s}</td>" in page


def test_saltelli_report_has_sensitivity_and_reports_lost_blocks(tmp_path):
    index = Path(write_report(saltelli_results(tmp_path), ["wheel_acc_max_ms2"]))
    page = index.read_text()
    assert sections(page) == ["Suspensions compared", "Study", "Runs by status", "Main effects", "Sensitivity"]
    assert "sobol_wheel_acc_max_ms2" in images_exist(index)
    assert "Some runs were lost, so only the complete base samples are analysed" in page
    assert "eccentric: 15 of 16" in page          # the complete base samples that were analysed
    assert "confidence intervals" in page          # S1 against ST, judged within their intervals
    assert "missing=" not in page                  # CLI terms only


def test_lhs_report_has_surface_and_pareto(tmp_path):
    index = Path(write_report(lhs_results(tmp_path)))
    page = index.read_text()
    assert "Response surface" in sections(page) and "Pareto front" in sections(page)
    assert "order 2: R² = 1.0000" in page
    assert "surface_wheel_acc_max_ms2_eccentric" in images_exist(index)


def test_unknown_response_and_missing_folder(tmp_path):
    folder = lhs_results(tmp_path)
    with pytest.raises(Exception, match="unknown response"):
        write_report(folder, ["wheel_acc_max_m_s2"])
    parser = argparse.ArgumentParser()
    report_command.add_arguments(parser)
    with pytest.raises(UsageError, match="no results"):
        report_command.run(parser.parse_args(["nothing", "--results", str(tmp_path)]))


def test_report_command(tmp_path, capsys):
    lhs_results(tmp_path)
    parser = argparse.ArgumentParser()
    report_command.add_arguments(parser)
    args = parser.parse_args(["eccentric_geometry_lhs", "--results", str(tmp_path),
                              "--response", "wheel_acc_max_ms2", "--response", "tire_load_min_N"])
    assert report_command.run(args) == 0
    out = capsys.readouterr().out.strip()
    assert out.endswith("report/index.html") and Path(out).exists()
    assert ("responses analysed: Peak wheel-centre acceleration [m/s²], Minimum tire load [N]"
            in Path(out).read_text())


def test_the_studys_declared_responses_are_the_default(tmp_path):
    folder = saltelli_results(tmp_path)
    manifest = json.loads((folder / "manifest.json").read_text())
    manifest["resolved_study"] = {**manifest["study"], "responses": ["tire_load_min_N"]}
    (folder / "manifest.json").write_text(json.dumps(manifest))
    page = Path(write_report(folder)).read_text()
    assert "responses analysed: Minimum tire load [N]<" in page
    assert ("responses analysed: Peak wheel-centre acceleration" in
            Path(write_report(folder, ["wheel_acc_max_ms2"])).read_text())


def test_the_studys_limits_keep_rows_off_the_front_and_are_counted(tmp_path):
    """eccentric_geometry_lhs ships kin_max_error_pct <= 3.8: no front or best row may break it."""
    folder = lhs_results(tmp_path)
    runs = pd.read_parquet(folder / "runs.parquet")
    # The error grows away from FG 9 mm: the runs with the lowest acceleration lie near FG 9, but a
    # few of them are made to break the limit, so an unconstrained front would hold them.
    runs["kin_max_error_pct"] = 1.0 + 0.9 * (runs[FG] - 9.0) ** 2
    best = runs.nsmallest(3, "wheel_acc_max_ms2").index
    runs.loc[best, "kin_max_error_pct"] = 12.1
    runs.to_parquet(folder / "runs.parquet", index=False)
    manifest = json.loads((folder / "manifest.json").read_text())
    manifest["resolved_study"] = {**manifest["study"], "responses": ["wheel_acc_max_ms2", "tire_load_min_N"],
                                  "analysis": {"constraints": {"kin_max_error_pct": "<= 3.8",
                                                               "safety_factor_worst": ">= 3"}}}
    (folder / "manifest.json").write_text(json.dumps(manifest))
    page = Path(write_report(folder)).read_text()
    breaking = int((runs["kin_max_error_pct"] > 3.8).sum())
    assert f"removed: breaks kin_max_error_pct &lt;= 3.8 {breaking}" in page
    assert f"{len(runs) - breaking} of {len(runs)} ok rows meet them" in page
    assert "Not applied (no such column in this table): safety_factor_worst &gt;= 3" in page
    front_html = page[page.index('id="pareto_front"'):]
    front, best_rows = html_tables(front_html)[:2]
    assert len(front) and (front["kin_max_error_pct"] <= 3.8).all()
    assert (best_rows["kin_max_error_pct"] <= 3.8).all() and set(best_rows["run_id"]) <= set(front["run_id"])
    assert "Peak wheel-centre acceleration: lower is better, Minimum tire load: higher is better" in page


def test_the_default_front_skips_a_response_that_ranks_the_runs_alike(tmp_path):
    """contact_map: the load ratio and the load in N are one question; the front takes the next one."""
    folder = lhs_results(tmp_path)
    runs = pd.read_parquet(folder / "runs.parquet")
    runs["tire_load_min_ratio"] = runs["tire_load_min_N"] / 2500.0
    runs.to_parquet(folder / "runs.parquet", index=False)
    manifest = json.loads((folder / "manifest.json").read_text())
    manifest["resolved_study"] = {**manifest["study"],
                                  "responses": ["tire_load_min_ratio", "tire_load_min_N", "wheel_acc_max_ms2"]}
    (folder / "manifest.json").write_text(json.dumps(manifest))
    page = Path(write_report(folder)).read_text()
    assert ("Minimum tire load over static load: higher is better, Peak wheel-centre acceleration: "
            "lower is better") in page
    assert "Not on the default front: Minimum tire load (ranks the runs as minimum tire load over static " \
           "load does)" in page


def test_limits_that_no_row_meets_say_so_and_how_near(tmp_path):
    folder = lhs_results(tmp_path)
    runs = pd.read_parquet(folder / "runs.parquet")
    runs["kin_max_error_pct"] = 6.284 + runs.index * 0.5
    runs.to_parquet(folder / "runs.parquet", index=False)
    manifest = json.loads((folder / "manifest.json").read_text())
    manifest["resolved_study"] = {**manifest["study"], "responses": ["wheel_acc_max_ms2", "tire_load_min_N"],
                                  "analysis": {"constraints": {"kin_max_error_pct": "<= 3.8"}}}
    (folder / "manifest.json").write_text(json.dumps(manifest))
    page = Path(write_report(folder)).read_text()
    assert page.count("No ok row meets the limits") == 2       # Study section and Pareto front
    assert "Nearest: kin_max_error_pct 6.284 (limit &lt;= 3.8)" in page


def test_a_factor_that_changes_no_curve_is_named_not_drawn(tmp_path):
    """WL/WT by damper scale would draw one curve per level on top of each other."""
    damper = "eccentric.damper.scale"
    design = {"method": "full_factorial", "factors": {RATE: [80.0, 100.0], damper: [1.0, 1.5]}}
    rows, curves = [], []
    for p, pt in enumerate(expand(design)):
        rid = f"e{p}"
        rows.append(_row(rid, p, "eccentric", pt, 5 + 0.02 * pt[RATE] + pt[damper]))
        wt = np.linspace(0.0, 160.0, 17)
        curves += curves_records(rid, p, "eccentric", {"wt_mm": wt, "lever_ratio": 2 + 0 * wt,
                                                        "wheel_load_N": 900 + pt[RATE] * wt / 8,
                                                        "wheel_rate_N_per_mm": pt[RATE] / 8 + 0 * wt})
    index = Path(write_report(_write(tmp_path / "damper", rows, design, curves)))
    page = index.read_text()
    assert "No effect on the wheel load curve (the same curve at every level, not drawn): Damper scale" in page
    assert "Wheel load against wheel travel, by Spring rate, eccentric" in page
    assert not any("damper" in name for name in images_exist(index))


def _drawn(monkeypatch):
    """Figures as they are saved (the report's own files are still written)."""
    from matplotlib.figure import Figure

    saved, original = {}, Figure.savefig

    def keep(fig, path, *args, **kwargs):
        # Figures are saved to memory, then written by out_files: the buffer's name is the file's.
        saved[Path(str(getattr(path, "name", path))).name] = fig
        return original(fig, path, *args, **kwargs)
    monkeypatch.setattr(Figure, "savefig", keep)
    return saved


def test_effect_figures_draw_no_flat_panel_and_coinciding_lines_once(tmp_path, monkeypatch):
    """kin_max_error_pct cannot depend on the speed: no panel for it, and one line for its levels."""
    saved = _drawn(monkeypatch)
    design = {"method": "full_factorial", "factors": {RATE: [80.0, 90.0, 100.0], SPEED: [30, 45, 60]}}
    rows = []
    for p, pt in enumerate(expand(design)):
        row = _row(f"e{p}", p, "eccentric", pt, 5 + 0.02 * pt[RATE] + 0.1 * pt[SPEED])
        rows.append({**row, "kin_max_error_pct": 1.0 + 0.05 * (pt[RATE] - 90.0) ** 2})
    folder = _write(tmp_path / "grid", rows, design)
    write_report(folder, ["kin_max_error_pct", "wheel_acc_max_ms2"])
    me = saved["main_effects_kin_max_error_pct.png"]
    assert [ax.get_xlabel() for ax in me.axes] == [names.label(RATE)]
    assert "no effect on max wheel-load error vs reference: Bench speed" in " ".join(
        t.get_text() for t in me.texts).replace("\n", " ")
    inter = saved["interactions_kin_max_error_pct.png"]
    labels = [line.get_label() for line in inter.axes[0].get_lines()]
    assert labels == ["Bench speed = 30, 45, 60"]
    acc = saved["interactions_wheel_acc_max_ms2.png"]
    assert len(acc.axes[0].get_lines()) == 3           # parallel, not coinciding: three lines


def test_each_response_opens_with_its_anova_and_the_adjusted_means(tmp_path):
    page = Path(write_report(grid_results(tmp_path))).read_text()
    section = page[page.index('id="main_effects"'):page.index('id="interactions"')]
    first = section.index("<h3>Peak wheel-centre acceleration [m/s²]</h3>")
    anova_at = section.index("Analysis of variance", first)
    figure_at = section.index('alt="main_effects_wheel_acc_max_ms2"', first)
    assert anova_at < figure_at                                   # the ANOVA comes first
    assert "Least-squares means of an additive model" in section and "raw_mean" in section
    assert re.search(r"R² \d\.\d{3} \(eccentric\)", section)
