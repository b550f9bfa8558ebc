"""``import suspension`` stays light: the facade imports its parts when a name is first used."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

import suspension


def _loaded_after(code: str) -> set[str]:
    out = subprocess.run([sys.executable, "-c", code + "\nimport sys; print(' '.join(sys.modules))"],
                         capture_output=True, text=True, check=True)
    return set(out.stdout.split())


def test_import_loads_neither_pandas_nor_exudyn():
    loaded = _loaded_after("import suspension")
    assert not {"pandas", "exudyn", "numpy", "scipy", "matplotlib"} & loaded


def test_a_kinetostatic_name_loads_pandas_but_not_exudyn():
    # Curves are numpy/scipy/pandas: reaching for them must not pay Exudyn's import.
    loaded = _loaded_after("import suspension as s; s.curves")
    assert "exudyn" not in loaded and "suspension.api.kinematics" in loaded


def test_no_exported_name_is_also_a_subpackage():
    # Importing suspension.X sets the attribute X on the package, which would hide a facade function X.
    names = {p.stem if p.suffix else p.name for p in Path(suspension.__file__).parent.iterdir()}
    assert set(suspension.__all__) & names == set()


def test_every_exported_name_resolves_and_unknown_names_fail():
    for name in suspension.__all__:
        assert getattr(suspension, name) is not None
    with pytest.raises(AttributeError, match="no attribute 'simulat'"):
        suspension.simulat  # noqa: B018 -- the lookup is the test
