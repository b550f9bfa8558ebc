"""Nightly sweeps with a regression gate: run tagged studies, compare with baselines."""
