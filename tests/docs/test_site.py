"""The documentation site builds strictly, holds the API pages, and renders offline in a real browser.

``mkdocs build --strict`` (what ``make docs`` runs) fails on a broken link, a missing
API reference or a generated table that cannot be made. The built getting-started page
is then opened from a file:// URL in headless Chromium, with a probe script appended
(as tests/integration/test_report_browser.py does for the report) that lists every
resource the page fetched and every image's decoded size: nothing may come from the
network. Skipped only when no Chromium exists (`.ci/run` installs it).
"""
from __future__ import annotations

import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BROWSER = next((shutil.which(b) for b in ("chromium", "chromium-browser", "google-chrome") if shutil.which(b)),
               None)
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--no-first-run", "--disable-sync", "--disable-extensions"]
_PROBE = """<script>
window.addEventListener("load", function () {
  var imgs = Array.prototype.slice.call(document.images);
  var out = {images: imgs.map(function (i) { return [i.getAttribute("src"), i.complete, i.naturalWidth]; }),
             fetched: performance.getEntriesByType("resource").map(function (e) { return e.name; }),
             h1: (document.querySelector("h1") || {}).textContent,
             theme: getComputedStyle(document.documentElement).getPropertyValue("--md-primary-fg-color").trim(),
             header: (document.querySelector(".md-header") || {offsetHeight: 0}).offsetHeight};
  var pre = document.createElement("pre"); pre.id = "probe"; pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
</script>"""


@pytest.fixture(scope="module")
def site(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("site")
    mkdocs = Path(sys.executable).parent / "mkdocs"
    r = subprocess.run([str(mkdocs), "build", "--strict", "--site-dir", str(out)], cwd=ROOT, capture_output=True,
                       text=True, timeout=600, env={"NO_MKDOCS_2_WARNING": "1", "PATH": "/usr/bin:/bin"})
    assert r.returncode == 0, r.stderr[-3000:]
    return out


@pytest.mark.slow
def test_api_pages_hold_the_facade_and_the_analysis(site):
    facade = (site / "api" / "facade.html").read_text(encoding="utf-8")
    for name in ("api.simulation.simulate", "api.studies.run_study", "study.store.results.open_results",
                 "study.store.reading.load_results", "api.nightly_gate.run_nightly"):
        assert f'id="suspension.{name}"' in facade, name
    analysis = (site / "api" / "analysis.html").read_text(encoding="utf-8")
    for name in ("main_effects", "pareto.pareto", "sensitivity.sensitivity", "interactions", "fit_surface",
                 "replicate_summary", "anova", "uncertainty_summary", "tolerance_contributions", "paired_difference"):
        assert f'id="suspension.analysis.{name}"' in analysis, name
    # a function that shares its module's name is the function, not the module's members
    assert 'id="suspension.analysis.pareto.non_dominated"' not in analysis
    # the docstrings' Parameters sections are rendered as tables, not left as text
    assert "wheel_acc_max_ms2" in analysis and "Parameters" in analysis


@pytest.mark.slow
def test_no_page_loads_anything_from_the_network(site):
    for page in site.rglob("*.html"):
        html = page.read_text(encoding="utf-8")
        assets = re.findall(r'<(?:script|img|link)\b[^>]*\b(?:src|href)="([^"]+)"', html)
        remote = [a for a in assets if a.startswith(("http:", "https:", "//"))]
        assert not remote, f"{page.relative_to(site)} loads {remote[:3]}"
        assert "fonts.googleapis" not in html and "googletagmanager" not in html, page


@pytest.mark.slow
@pytest.mark.skipif(BROWSER is None, reason="no chromium on PATH (.ci/run installs it)")
def test_getting_started_renders_offline_in_chromium(site, tmp_path):
    page = site / "getting-started.html"
    probe = page.with_name("probe-getting-started.html")
    probe.write_text(page.read_text(encoding="utf-8").replace("</body>", _PROBE + "</body>"), encoding="utf-8")
    done = subprocess.run([BROWSER, *FLAGS, "--virtual-time-budget=10000", "--dump-dom", probe.as_uri()],
                          capture_output=True, text=True, timeout=120)
    found = re.search(r'<pre id="probe">(.*?)</pre>', done.stdout, re.S)
    assert found, f"no probe output; stderr: {done.stderr[-800:]}"
    result = json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    assert result["h1"].startswith("Getting started"), result["h1"]
    # The theme's stylesheet (from site/assets) applied: its colour variable is set and the header laid out.
    assert result["theme"] and result["header"] > 20, result
    # Resource Timing lists every fetch over a network (file:// reads are not entries): none.
    assert [u for u in result["fetched"] if not u.startswith("file://")] == [], result["fetched"]
    report = [i for i in result["images"] if i[0].endswith("first-report.png")]
    assert report and all(ok and width > 500 for _, ok, width in report), result["images"]
    shot = tmp_path / "getting-started.png"
    subprocess.run([BROWSER, *FLAGS, "--hide-scrollbars", f"--screenshot={shot}", "--window-size=1300,1600",
                    page.as_uri()], capture_output=True, timeout=120)
    assert shot.is_file() and shot.stat().st_size > 10_000
