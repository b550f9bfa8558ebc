"""Imported by the process pool's fork server only: hash the worker's code once, before any fork.

Every worker the server forks inherits the cached versions instead of hashing
the code again (CPU at every worker start, repeated at every recycling).
They describe the modules the server imported, which is the code its workers
run: a file edited after the server started makes its workers refuse the
driver's tasks rather than compute them with the old code under a new run_id.
"""
from suspension.study.store import code_version

code_version.versions()
