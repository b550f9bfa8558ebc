"""The shipped studies' reports, run with the runner's test simulate (no Exudyn): labels and legends.

Every figure a report draws is recorded as it is saved: each axis label must be
a display label of :mod:`suspension.core.names` (never a raw column name), every
axes says what it shows, and no legend has more than 10 entries (a legend of
levels covers the plot; continuous factors get a colour bar instead).
The same reports feed the headless-browser test (test_report_browser.py).
"""
from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd
import pytest
import test_runner_support as fake
from matplotlib.figure import Figure

from suspension.core import names
from suspension.analysis.report import write_report
from suspension.core.folders import shipped
from suspension.signals.metrics import METRIC_NAMES
from suspension.api.studies import execute
from suspension.study.run.series import run_signals, store_of

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from figure_text import texts_outside  # noqa: E402

#: eccentric_sobol_10k is eccentric_sobol's report at 36 times the runs (9216, minutes here): left out.
STUDIES = sorted(p.stem for p in shipped("studies").glob("*.yaml") if p.stem != "eccentric_sobol_10k")
#: The small ones, in the default run (the sampled designs take minutes of matplotlib on 2 cores).
FAST = ["leyni", "speed_sweep", "swingarm_pivot"]


@pytest.fixture(scope="module", params=[pytest.param(FAST, id="small"),
                                        pytest.param(STUDIES, id="all", marks=pytest.mark.slow)])
def shipped_reports(request, tmp_path_factory, monkeypatch_session):
    studies = request.param
    root = tmp_path_factory.mktemp("shipped")
    seen: dict[str, list] = {}
    clipped: list[str] = []
    original = Figure.savefig

    def recording(fig, path, *args, **kwargs):
        # Figures are saved to memory, then written by out_files: the buffer's name is the file's.
        name = Path(str(getattr(path, "name", path))).name
        seen.setdefault(current[0], []).append((name, _describe(fig)))
        result = original(fig, path, *args, **kwargs)
        for text in texts_outside(fig):
            clipped.append(f"{current[0]}/{name}: {text[:80]!r}")
        return result

    current = [""]
    monkeypatch_session.setattr(Figure, "savefig", recording)
    monkeypatch_session.setenv(fake.DELAY_ENV, "0")
    pages = {}
    for name in studies:
        current[0] = name
        execute(shipped("studies", f"{name}.yaml"), executor="serial", results_dir=root, _simulate=fake.TARGET,
                   stream=open("/dev/null", "w"))
        folder = root / name
        ts = pd.read_parquet(folder / "timeseries.parquet") if (folder / "timeseries.parquet").exists() else None
        store = store_of(folder)
        pages[name] = write_report(folder, series=lambda ids, s=store, t=ts: run_signals(s, ids, t, fake.TARGET))
    return pages, seen, root, clipped


@pytest.fixture(scope="module")
def monkeypatch_session():
    mp = pytest.MonkeyPatch()
    yield mp
    mp.undo()


def test_no_text_leaves_its_figure(shipped_reports):
    """Titles are wrapped and legends placed so that nothing is clipped at a figure's edge."""
    clipped = shipped_reports[3]
    assert not clipped, "\n".join(clipped)


def _describe(fig: Figure) -> list[dict]:
    out = []
    for ax in fig.axes:
        legend = ax.get_legend()
        out.append({"x": ax.get_xlabel(), "y": ax.get_ylabel(),
                    "legend": 0 if legend is None else len(legend.get_texts())})
    return out


def _allowed(root: Path, studies) -> set[str]:
    cols = set(METRIC_NAMES) | set(names.RESULTS) | set(names.SIGNALS) | set(names.CURVES) | set(names.OTHER)
    for name in studies:
        cols |= set(pd.read_parquet(root / name / "runs.parquet").columns)
    from suspension.analysis.report_optimisation import delta_label

    return {names.label(c) for c in cols} | {delta_label(c) for c in cols}


def test_every_shipped_study_has_a_report_with_figures(shipped_reports):
    pages, seen, _, _ = shipped_reports
    for name in pages:
        assert Path(pages[name]).is_file()
        assert seen.get(name), f"{name}: the report drew no figure"


def test_axis_labels_come_from_the_display_table_and_legends_stay_short(shipped_reports):
    pages, seen, root, _ = shipped_reports
    allowed = _allowed(root, pages)
    problems = []
    for study, figures in seen.items():
        for fname, axes in figures:
            for i, ax in enumerate(axes):
                if not (ax["x"] or ax["y"]):
                    problems.append(f"{study}/{fname} axes {i}: no label")
                for which in ("x", "y"):
                    if ax[which] and ax[which] not in allowed:
                        problems.append(f"{study}/{fname} axes {i}: {which} label {ax[which]!r} "
                                        "is not from suspension.core.names")
                if ax["legend"] > 10:
                    problems.append(f"{study}/{fname} axes {i}: legend of {ax['legend']} entries")
    assert not problems, "\n".join(problems)


def test_comparison_comes_first_when_a_study_has_two_suspensions(shipped_reports):
    pages, _, root, _ = shipped_reports
    for name in pages:
        html = Path(pages[name]).read_text()
        runs = pd.read_parquet(root / name / "runs.parquet")
        two = runs["suspension"].nunique() > 1
        first = html.index("<section")
        if "trial" in runs:  # an optimisation compares its best designs with the reference in its own sections
            assert not html[first:].startswith('<section id="suspensions_compared"'), name
            continue
        assert (html[first:].startswith('<section id="suspensions_compared"')) == two, name
        if two:
            assert "Δ %" in html and "compare_point" not in html  # embedded, not a file reference


def test_messages_are_in_cli_terms(shipped_reports):
    pages, _, _, _ = shipped_reports
    for page in pages.values():
        assert "missing=" not in Path(page).read_text(), "a CLI user cannot pass Python arguments"
