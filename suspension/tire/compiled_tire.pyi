# Stub of the C extension compiled_tire.c (built by setup.py where a C compiler is).
from typing import Any, Sequence

N_CONSTANTS: int
SOURCE_DIGEST: str

class ArmTire:
    moving: bool
    slip_on: bool
    def __init__(self, w: Any, s: Any, constants: Sequence[float]) -> None: ...
    def __call__(self, mbs: Any, t: float, itemNumber: int, q: Sequence[float], q_t: Sequence[float]) -> list[float]: ...
    def law(self, t: float, x: float, y: float, vx: float, vy: float, wz: float) -> tuple[float, float, float, float, float]: ...
