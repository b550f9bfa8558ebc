"""Only the compiled tire law lives here; the rest of the metadata is in setup.cfg.

The extension is optional: where no C compiler is found the build goes on without
it and ``suspension.multibody.tire`` runs its Python law (bit-identical, slower).
"""
from setuptools import Extension, setup

setup(ext_modules=[Extension(
    "suspension.multibody.compiled_tire", ["suspension/multibody/compiled_tire.c"],
    # no fused multiply-add: the results must round as Python's separate * and + do
    extra_compile_args=["-O2", "-ffp-contract=off"], optional=True)])
