"""The "Ride comfort (random roads)" report section on a small synthetic replicated study."""
from __future__ import annotations

import base64
import json
import re

import numpy as np
import pandas as pd

from suspension.analysis.report import write_report
from suspension.analysis import html as h
from suspension.analysis.report_comfort import TITLE, applies, comfort_section

CLASS, SPEED = "scenario.road.class", "scenario.speed_kmh"
METRICS = ("frame_acc_wk_rms_ms2", "frame_vdv_ms175", "tire_load_dlc", "shock_travel_max_mm")


def replicated(folder, n_rep=4, with_spectra=True):
    rng = np.random.default_rng(5)
    road = np.exp(0.3 * rng.standard_normal(n_rep))
    rows, spectra, point = [], [], 0
    f = np.linspace(0.0, 50.0, 206)
    for cls, scale in (("A", 0.5), ("B", 1.0)):
        for speed in (30.0, 60.0):
            for k in range(n_rep):
                for susp, better in (("reference", 1.0), ("eccentric", 0.96)):
                    rid = f"{point}-{k}-{susp}"
                    failed = (point, k, susp) == (1, 2, "eccentric")
                    value = np.nan if failed else scale * road[k] * speed / 30 * better * (
                        1 + 0.01 * rng.standard_normal())
                    rows.append({"run_id": rid, "point": point, "suspension": susp, "replicate": k,
                                 "road_seed": 10 + k, CLASS: cls, SPEED: speed,
                                 **{m: value * (i + 1) for i, m in enumerate(METRICS)},
                                 "status": "failed" if failed else "ok", "error": "x" if failed else "",
                                 "wall_s": 1.0})
                    if not failed:
                        body = 1.2 + 0.1 * better  # the two suspensions' peaks differ a little
                        for sig, f0 in (("frame_ay_ms2", body), ("wheel_ay_ms2", 14.0)):
                            psd = scale / (1 + ((f - f0) / 0.3) ** 2) + 1e-4
                            spectra.append(pd.DataFrame({"run_id": rid, "f_hz": f, "signal": sig, "psd": psd}))
            point += 1
    folder.mkdir(parents=True)
    pd.DataFrame(rows).to_parquet(folder / "runs.parquet", index=False)
    if with_spectra:
        pd.concat(spectra).to_parquet(folder / "spectra.parquet", index=False)
    design = {"method": "full_factorial", "replicates": n_rep, "factors": {CLASS: ["A", "B"], SPEED: [30, 60]}}
    (folder / "manifest.json").write_text(json.dumps({"resolved_study": {
        "description": "synthetic comfort", "design": design, "responses": list(METRICS[:2])}}))
    return folder


def test_section_with_paired_deltas_and_spectra(tmp_path):
    html = open(write_report(replicated(tmp_path / "c")), encoding="utf-8").read()
    section = html[html.index('<section id="ride_comfort_random_roads"'):]
    assert section.count("Δ % paired ± CI") == len(METRICS), "one table per comfort response"
    # every class x speed has a row: 4 points per table
    assert len(re.findall(r"<tr>\s*<td>A</td>", section)) == 2 * len(METRICS)
    assert "(1)" in section, "the failed replicate is counted in n (failed)"
    # a paired Δ of about -4 % for every point, with an interval
    paired = [(float(d), float(e)) for d, e in re.findall(r"<td>([-+]\d+\.\d) ± (\d+\.\d)</td>", section)]
    assert len(paired) >= 2 * 4 * len(METRICS), "paired and unpaired Δ % for each point and response"
    assert all(abs(d + 4.0) < 3.0 for d, _ in paired[::2]), paired
    images = dict((alt, src) for src, alt in re.findall(r'<img src="([^"]+)" alt="([^"]+)"', section))
    assert {"comfort_delta_pct", "spectra_class_A", "spectra_class_B"} <= set(images), sorted(images)
    for name, src in images.items():  # embedded (one-file report), and the PNG also left beside it
        assert base64.b64decode(src.split(",", 1)[1])[:4] == b"\x89PNG", name
        assert (tmp_path / "c" / "report" / f"{name}.png").read_bytes()[:4] == b"\x89PNG"


class _Writer:
    """The part of report._Writer the section uses; figures are only named, not drawn."""

    def __init__(self, runs):
        self.runs, self.page, self.figures = runs, h.Page("t"), []

    def figure(self, parts, name, draw, *args, **kwargs):
        self.figures.append(name)


def test_section_without_spectra_says_so_and_other_studies_skip_it(tmp_path):
    folder = replicated(tmp_path / "c", with_spectra=False)
    runs = pd.read_parquet(folder / "runs.parquet")
    w = _Writer(runs)
    comfort_section(w, folder)
    [(_, title, parts)] = w.page.sections
    assert title == TITLE and w.figures == ["comfort_delta_pct"]
    assert any("No spectra stored (outputs: {spectra: true} stores them)." in p for p in parts)
    assert applies(runs) and not applies(runs.drop(columns="replicate"))
    assert not applies(runs.assign(frame_acc_wk_rms_ms2=np.nan)), "the Leyni bench has no frame comfort"
    w = _Writer(runs.drop(columns="replicate"))
    comfort_section(w, folder)
    assert w.page.sections == [], "a study without replicates gets no section"


def test_comparison_figure_repeats_one_replicate_road_per_suspension_and_names_its_class(tmp_path):
    # Repeating every replicate for a figure that shows one run made the shipped report
    # repeat 80 runs; and the base scenario's name is wrong where road.class is a factor.
    from suspension.analysis.report_compare import comparison_section

    runs = pd.read_parquet(replicated(tmp_path / "c") / "runs.parquet")
    asked = []

    def series(ids):
        asked.append(sorted(ids))
        t = np.linspace(0, 1, 50)
        return {r: {"t_s": t, "wheel_y_mm": 300 + np.sin(t), "wheel_ay_ms2": np.cos(t)} for r in ids}, {}

    w = _Writer(runs)
    w.out = tmp_path
    comparison_section(w, series=series, points=[0, 3])
    assert asked == [["0-0-eccentric", "0-0-reference"], ["3-0-eccentric", "3-0-reference"]]
    html = "".join(str(p) for _, _, parts in w.page.sections for p in parts)
    assert "ISO 8608 road class B" in html and "replicate road 0" in html
