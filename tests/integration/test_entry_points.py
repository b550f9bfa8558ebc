"""run_study works however Python was started: a script without a main guard, stdin, -c, -i, a notebook.

The process pool's workers are started by ``multiprocessing``, which hands each
child (and the fork server) the parent's ``__main__`` to import again. A user's
script without ``if __name__ == "__main__":`` then started the study once more
in every worker ("another run of this study is in progress"), and a script fed
on stdin made them look for a file named ``<stdin>``: every row came back
``failed / worker died``. Each test runs the kind of script docs/api/facade.md describes from one
entry and checks that the process pool gave ok rows.
"""
from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import pytest

SCRIPT = textwrap.dedent("""\
    import json
    import suspension as s
    r = s.run_study("leyni", executor="process", workers=2, results=RESULTS)
    print("ROWS " + json.dumps(sorted(r.runs["status"].tolist())))
    """)


def _rows(out: subprocess.CompletedProcess) -> list[str]:
    assert out.returncode == 0, out.stdout + out.stderr
    lines = [ln for ln in out.stdout.splitlines() if ln.startswith("ROWS ")]
    assert lines, out.stdout + out.stderr
    return json.loads(lines[-1][5:])


def _script(tmp_path) -> str:
    return SCRIPT.replace("RESULTS", repr(str(tmp_path / "results")))


def test_a_script_without_a_main_guard(tmp_path):
    path = tmp_path / "example.py"
    path.write_text(_script(tmp_path), encoding="utf-8")
    out = subprocess.run([sys.executable, str(path)], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert _rows(out) == ["ok", "ok"]
    assert "another run of this study is in progress" not in out.stderr


def test_a_script_fed_on_stdin(tmp_path):
    out = subprocess.run([sys.executable, "-"], input=_script(tmp_path), cwd=tmp_path, capture_output=True,
                         text=True, timeout=300)
    assert _rows(out) == ["ok", "ok"]


@pytest.mark.slow
def test_python_c_and_an_interactive_session(tmp_path):
    out = subprocess.run([sys.executable, "-c", _script(tmp_path)], cwd=tmp_path, capture_output=True, text=True,
                         timeout=300)
    assert _rows(out) == ["ok", "ok"]
    # -i reads the lines as typed at the prompt; the study is cached by now, so force a fresh run.
    typed = _script(tmp_path).replace('results=', 'force=True, results=') + "\n"
    out = subprocess.run([sys.executable, "-i", "-q"], input=typed, cwd=tmp_path, capture_output=True, text=True,
                         timeout=300)
    assert _rows(out) == ["ok", "ok"]


@pytest.mark.slow
def test_a_jupyter_notebook(tmp_path):
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(_script(tmp_path))])
    nbclient.NotebookClient(nb, timeout=300, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
                            ).execute()
    text = "".join(o.get("text", "") for o in nb.cells[0].outputs if o.get("output_type") == "stream")
    rows = [ln for ln in text.splitlines() if ln.startswith("ROWS ")]
    assert rows and json.loads(rows[-1][5:]) == ["ok", "ok"], text
