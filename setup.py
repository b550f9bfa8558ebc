"""The compiled tire law and the shipped data's copy; the rest of the metadata is in setup.cfg.

The extension is optional: where no C compiler is found the build goes on without
it and ``suspension.tire.law`` runs its Python law (bit-identical, slower).

The shipped studies and templates live at the top of the repository (``studies/``,
``templates/``), where users of a checkout find them. A built package carries a
copy as ``suspension/data/`` (what ``suspension.core.folders`` reads when
installed): the files git tracks there, so a study someone keeps in the
checkout's ``studies/`` never becomes package data; without git (an sdist) every
``.yaml`` and ``.csv`` there.
"""
import hashlib
import subprocess
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent
SHIPPED = ("studies", "templates")
SOURCE = "suspension/tire/compiled_tire.c"
# The build records which source it was made from; tire.py uses the extension only when
# that is the source beside it, so an edited law never runs from a stale build.
DIGEST = hashlib.sha256((HERE / SOURCE).read_bytes()).hexdigest()[:16]


def shipped_files() -> list[str]:
    """Paths (relative to the repository) of the shipped studies and templates."""
    try:
        out = subprocess.run(["git", "-C", str(HERE), "ls-files", "--", *SHIPPED], capture_output=True, text=True,
                             timeout=30)
        tracked = out.stdout.split() if out.returncode == 0 else []
    except (OSError, subprocess.TimeoutExpired):
        tracked = []
    if not tracked:
        tracked = [p.relative_to(HERE).as_posix() for kind in SHIPPED for p in sorted((HERE / kind).rglob("*"))
                   if p.suffix in (".yaml", ".csv")]
    return [f for f in tracked if f.endswith((".yaml", ".csv"))]


class BuildWithData(build_py):
    """build_py, then the shipped studies and templates copied into the package as ``data/``."""

    def run(self):
        super().run()
        for rel in shipped_files():
            target = Path(self.build_lib) / "suspension" / "data" / rel
            target.parent.mkdir(parents=True, exist_ok=True)
            self.copy_file(str(HERE / rel), str(target))


setup(cmdclass={"build_py": BuildWithData}, ext_modules=[Extension(
    "suspension.tire.compiled_tire", [SOURCE],
    define_macros=[("SOURCE_DIGEST", f'"{DIGEST}"')],
    # no fused multiply-add: the results must round as Python's separate * and + do
    extra_compile_args=["-O2", "-ffp-contract=off"], optional=True)])
