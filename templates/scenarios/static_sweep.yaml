# Multibody static equilibrium at a list of vertical axle loads, frame fixed, no tire,
# the parts' own weight off: comparable with the massless kinetostatic WL/WT curve.
# Loads span the travel of the shipped templates (about 700 N at full extension to
# about 4700 N at full bump).
kind: static_sweep
description: Static wheel travel under axle loads, for comparison with the kinetostatics.
loads_N: [1000.0, 1800.0, 2500.0, 3200.0, 4000.0]
