"""The one-file report in a real browser: every image decodes, the page requests nothing.

Headless Chromium opens a copy of ``index.html`` from a file:// URL with one
inline script appended that, after the load event, writes into the page each
image's decoded width and every resource the page fetched (Resource Timing;
data URIs are not fetches). ``--dump-dom`` returns that page. A screenshot of
the untouched report is saved beside it. Skipped only when no Chromium exists
(`.ci/run` installs it).
"""
from __future__ import annotations

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest
import test_runner_support as fake

from suspension.analysis.report import write_report
from suspension.core.folders import shipped
from suspension.study.run import runner
from suspension.study.run.series import run_signals, store_of

BROWSER = next((shutil.which(b) for b in ("chromium", "chromium-browser", "google-chrome") if shutil.which(b)),
               None)
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--no-first-run", "--disable-sync", "--disable-extensions"]

_PROBE = """<script>
window.addEventListener("load", function () {
  var imgs = Array.prototype.slice.call(document.images);
  var out = {images: imgs.map(function (i) { return [i.complete, i.naturalWidth, i.naturalHeight]; }),
             fetched: performance.getEntriesByType("resource").map(function (e) { return e.name; })};
  var pre = document.createElement("pre"); pre.id = "probe"; pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
});
</script>"""


@pytest.fixture(scope="module")
def leyni_report(tmp_path_factory, monkeypatch_module):
    root = tmp_path_factory.mktemp("browser")
    monkeypatch_module.setenv(fake.DELAY_ENV, "0")
    runner.run(shipped("studies", "leyni.yaml"), executor="serial", results_dir=root, _simulate=fake.TARGET,
               stream=open("/dev/null", "w"))
    store = store_of(root / "leyni")
    return Path(write_report(root / "leyni", series=lambda ids: run_signals(store, ids, None, fake.TARGET)))


@pytest.fixture(scope="module")
def monkeypatch_module():
    mp = pytest.MonkeyPatch()
    yield mp
    mp.undo()


def _chromium(*args, timeout=120):
    return subprocess.run([BROWSER, *FLAGS, *args], capture_output=True, text=True, timeout=timeout)


@pytest.mark.skipif(BROWSER is None, reason="no chromium on PATH (.ci/run installs it)")
def test_report_renders_offline_with_every_image_decoded(leyni_report, tmp_path):
    html = leyni_report.read_text(encoding="utf-8")
    # Nothing in the page points outside it: images are data URIs, links are anchors.
    refs = re.findall(r'(?:src|href)="([^"]*)"', html)
    assert refs and all(r.startswith(("data:image/png;base64,", "#")) for r in refs), refs[:5]
    n_images = html.count("<img ")
    assert n_images >= 2, "the leyni report draws the comparison and the curves"

    probe = tmp_path / "probe.html"
    probe.write_text(html.replace("</body>", _PROBE + "</body>"), encoding="utf-8")
    done = _chromium("--virtual-time-budget=10000", "--dump-dom", probe.as_uri())
    found = re.search(r'<pre id="probe">(.*?)</pre>', done.stdout, re.S)
    assert found, f"no probe output; stderr: {done.stderr[-800:]}"
    result = json.loads(found.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    assert len(result["images"]) == n_images
    assert all(ok and w > 100 and h > 100 for ok, w, h in result["images"]), result["images"]
    assert result["fetched"] == [], "the page itself must request nothing"

    shot = leyni_report.with_name("screenshot.png")
    _chromium(f"--screenshot={shot}", "--window-size=1300,2000", leyni_report.as_uri())
    from matplotlib.image import imread

    pixels = imread(shot)[..., :3]
    # Mostly white; the figures' coloured lines must be there (a broken image would be blank).
    assert ((pixels.max(axis=2) - pixels.min(axis=2)) > 0.3).mean() > 0.001
