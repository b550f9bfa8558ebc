"""Test doubles for the runner tests (no Exudyn), importable by worker processes.

``simulate`` is deterministic in its spec and injects a fault when the
suspension's ``spring.gas_force_N`` (a real template key, so a study can make
it a factor) takes one of the values in FAULTS. Its metrics are computed from
the kinetostatics, so distinct specs give distinct numbers. Nothing here
ships: the runner's default simulate is the multibody model.
"""
from __future__ import annotations

import os
import signal
import time

import numpy as np

from suspension import kinetostatics

TARGET = "test_runner_support:simulate"
FAULT_KEY = "spring.gas_force_N"
FAULTS = {1.0: "raise", 2.0: "hang", 3.0: "exit", 4.0: "segv"}
#: Seconds each healthy run takes (the kill -9 and Ctrl-C tests need slow runs).
DELAY_ENV = "FAKE_SIMULATE_S"


def simulate(spec: dict) -> dict:
    p = spec["params"]
    fault = FAULTS.get(p.get(FAULT_KEY))
    if fault == "raise":
        raise RuntimeError("injected failure")
    if fault == "hang":
        time.sleep(3600)
    if fault == "exit":
        os._exit(3)
    if fault == "segv":
        os.kill(os.getpid(), signal.SIGSEGV)
    time.sleep(float(os.environ.get(DELAY_ENV, "0.01")))
    speed = float(spec["scenario"]["speed_kmh"])
    sag = kinetostatics.sag_mm(p)
    t = np.linspace(0.0, 1.0, 101)
    y = sag * np.sin(2 * np.pi * speed / 10.0 * t)
    return {"metrics": {"sag_mm": sag, "wheel_rise_max_mm": float(y.max()), "wheel_acc_max_ms2": speed * sag / 100},
            "signals": {"t_s": t, "wheel_y_mm": y, "tire_fz_N": 2700 + y},
            "static": {"sag_mm": sag}}
