"""suspension list: the studies there are and the state of their results."""
from __future__ import annotations

from pathlib import Path

HELP = "list the studies (./studies and the shipped ones) and the state of their results"


def add_arguments(p) -> None:
    p.add_argument("--results", metavar="DIR", help="results folder (default: $SUSPENSION_RESULTS, else ./results)")


def _state(root: Path, file: Path) -> str:
    import hashlib

    from ..errors import UsageError
    from ..study.store import Store

    try:
        store = Store(root)
    except UsageError as err:  # a file whose name cannot name a results folder
        return f"cannot run: {err}"
    manifest = store.manifest()
    if manifest is None:
        return "no results"
    counts = manifest.get("status_counts", {})
    text = ", ".join(f"{n} {s}" for s, n in counts.items() if n)
    state = "interrupted" if manifest.get("interrupted") else "done"
    if manifest.get("study_sha256") != hashlib.sha256(file.read_bytes()).hexdigest():
        state += ", study edited since (run again to update)"
    return f"{state}: {manifest.get('rows', '?')} rows ({text or 'none'}), last run {manifest.get('end', '?')}"


def run(args) -> int:
    from ..config.studies import study_files
    from ..folders import user_folder

    files = study_files()  # local studies shadow shipped ones, as in `run`
    root = user_folder("results", args.results)
    width = max((len(n) for n in files), default=4)
    for name, file in sorted(files.items()):
        print(f"{name.ljust(width)}  {_state(root / name, file)}")
    return 0
