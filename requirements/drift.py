"""Print how the running environment differs from requirements/lock.txt; exit 1 if it does.

``make test-latest`` installs the newest releases into .venv-latest, runs this,
and then the tests, so that a release that would break a fresh machine is seen
before the lock is refreshed (``make lock``).
"""
from __future__ import annotations

import re
import sys
from importlib import metadata
from pathlib import Path

LOCK = Path(__file__).with_name("lock.txt")
PIN = re.compile(r"^(?P<name>[A-Za-z0-9_.\-]+)==(?P<version>\S+)")


def _norm(name: str) -> str:
    return re.sub(r"[-_.]+", "-", name).lower()


def main() -> int:
    locked = {}
    for line in LOCK.read_text(encoding="utf-8").splitlines():
        m = PIN.match(line.strip())
        if m:
            locked[_norm(m["name"])] = m["version"]
    installed = {_norm(d.metadata["Name"]): d.version for d in metadata.distributions() if d.metadata["Name"]}
    changed = [f"{name}: {locked[name]} in the lock, {installed[name]} installed"
               for name in sorted(locked) if name in installed and installed[name] != locked[name]]
    missing = [f"{name}: {locked[name]} in the lock, not installed" for name in sorted(locked) if name not in installed]
    for line in changed + missing:
        print(line)
    print(f"{len(changed)} of {len(locked)} locked packages at another version, {len(missing)} not installed")
    return 1 if changed or missing else 0


if __name__ == "__main__":
    sys.exit(main())
