"""What lies where in a study's store, read without writing: the folder, the run index, the parts.

The floor of the store: :class:`~suspension.study.store.store.Store` builds on
it, and its helpers (:mod:`.damage`, :mod:`.tables`) read through it, so
that no helper calls back into the store that called it.
"""
from __future__ import annotations

from pathlib import Path

from suspension.core.errors import UsageError
from suspension.core.safe_io import SafeDir, check_name
from suspension.study.store import index as run_index

#: Folder of the per-run time-series parts.
TS_DIR = "timeseries"
#: Folder of the per-run spectra parts (see suspension.signals.spectra).
SPECTRA_DIR = "spectra"


class StoreFiles:
    """The study folder ``root`` (through :class:`SafeDir`), its index opened on first use, its parts."""

    def __init__(self, root: str | Path):
        self.root = Path(root)
        check_name(self.root.name)
        self.dir = SafeDir(self.root)
        self.ts_dir = self.root / TS_DIR
        self.curves_path = self.root / "curves.parquet"
        self.table_path = self.root / "runs.parquet"
        self.timeseries_path = self.root / "timeseries.parquet"
        self.spectra_path = self.root / "spectra.parquet"
        self.manifest_path = self.root / "manifest.json"
        self.index_path = self.root / run_index.FILE
        self._index: run_index.RunIndex | None = None

    @property
    def index(self) -> run_index.RunIndex:
        if self._index is None:
            for name in (run_index.FILE, *run_index.SIDE_FILES):
                self.dir.check_plain(name)  # sqlite would follow a planted symlink
            try:
                self._index = run_index.RunIndex(self.index_path)
            except run_index.CorruptIndex as err:
                raise UsageError(f"{self.index_path}: unreadable run index ({err}); "
                                 f"`suspension run` moves it aside and runs the study again") from None
        return self._index

    def has_index(self) -> bool:
        """Whether the run index exists (open, or a file on disk): asking never creates it."""
        return self._index is not None or self.index_path.is_file()

    def close(self) -> None:
        if self._index is not None:
            self._index.close()
            self._index = None

    def timeseries_ids(self) -> set[str]:
        return self.part_ids(TS_DIR)

    def spectra_ids(self) -> set[str]:
        return self.part_ids(SPECTRA_DIR)

    def part_ids(self, folder: str) -> set[str]:
        """Run ids with a part in ``folder`` (``timeseries/``, ``spectra/``)."""
        return {n[:-8] for n in self.dir.listdir(folder) if n.endswith(".parquet") and not n.startswith(".")}
