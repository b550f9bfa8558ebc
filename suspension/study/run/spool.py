"""The rows a study will run, from its planning pass to its executor, on disk instead of in memory."""
from __future__ import annotations

import pickle
import tempfile


class Spool:
    """The rows to run, written once by the first pass and read back by the second.

    An anonymous temporary file (no name, so nothing to follow or collide
    with), each row pickled: the plan is resolved once, and its specs live on
    disk (~1.5 kB a row, the spec already compressed as the index stores it), not in memory.
    """

    def __init__(self):
        self._fh = None

    def put(self, row: dict) -> None:
        if self._fh is None:
            self._fh = tempfile.TemporaryFile()
        data = pickle.dumps(row, protocol=pickle.HIGHEST_PROTOCOL)
        self._fh.write(len(data).to_bytes(4, "little") + data)

    def __iter__(self):
        if self._fh is None:
            return
        self._fh.flush()
        self._fh.seek(0)
        while True:
            head = self._fh.read(4)
            if len(head) < 4:
                return
            yield pickle.loads(self._fh.read(int.from_bytes(head, "little")))

    def close(self) -> None:
        if self._fh is not None:
            self._fh.close()
            self._fh = None
