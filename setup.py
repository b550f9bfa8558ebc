"""Only the compiled tire law lives here; the rest of the metadata is in setup.cfg.

The extension is optional: where no C compiler is found the build goes on without
it and ``suspension.multibody.tire`` runs its Python law (bit-identical, slower).
"""
import hashlib
from pathlib import Path

from setuptools import Extension, setup

SOURCE = "suspension/multibody/compiled_tire.c"
# The build records which source it was made from; tire.py uses the extension only when
# that is the source beside it, so an edited law never runs from a stale build.
DIGEST = hashlib.sha256((Path(__file__).resolve().parent / SOURCE).read_bytes()).hexdigest()[:16]

setup(ext_modules=[Extension(
    "suspension.multibody.compiled_tire", [SOURCE],
    define_macros=[("SOURCE_DIGEST", f'"{DIGEST}"')],
    # no fused multiply-add: the results must round as Python's separate * and + do
    extra_compile_args=["-O2", "-ffp-contract=off"], optional=True)])
