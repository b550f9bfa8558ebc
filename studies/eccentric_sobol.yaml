# Sobol indices (Saltelli design, SALib) of the eccentric's Table 1 dimensions and its
# spring rate: which of them drive the peak wheel acceleration on the Leyni bench, and
# which move the wheel-load curve away from the reference it was fitted to
# (kin_max_error_pct, the paper's fit error; about 3 % at the paper's values).
# 16 base samples x (2 x 7 + 2) = 256 runs (second-order indices on), a few minutes.
# N = 16 gives indices with wide confidence intervals: a ranking, not three digits.
#
# Bounds: around the paper's values (CH 57, DH 36.2, DE 258.4, EF 42.2, FG 8.8 mm,
# omega 85.1 deg, 90.4 N/mm), shifted away from the dead points. Measured with the
# study pre-pass (kinetostatics.check over the 170 mm travel) on this design, seed 1:
# 253 of 256 samples (98.8 %) assemble, 14 of the 16 Saltelli blocks are complete
# (1011 of 1024, 98.7 %, with samples: 64). The 3 lost samples combine EF near 42 mm,
# DH near 35 mm and DE above 259 mm: transmission angle 19.0-19.8 deg, just below the
# 20 deg limit. The eccentric_geometry_lhs box would give 84 % here,
# which would leave almost no complete Saltelli block (a block needs all its 16 runs).
# The report drops incomplete blocks and says how many; the spring rate changes no
# geometry, hence no feasibility.
description: Sobol indices of the eccentric's dimensions and spring rate (Saltelli, N = 16, 256 runs).
suspensions: [eccentric]
scenario: leyni
design:
  method: saltelli
  seed: 1
  samples: 16
  factors:
    eccentric.geometry.CH_mm: {low: 56.0, high: 58.0}
    eccentric.geometry.DH_mm: {low: 35.0, high: 37.0}
    eccentric.geometry.DE_mm: {low: 257.5, high: 259.5}
    eccentric.geometry.EF_mm: {low: 42.0, high: 46.0}
    eccentric.geometry.FG_mm: {low: 7.5, high: 10.0}
    eccentric.geometry.omega_deg: {low: 80.0, high: 90.0}
    eccentric.spring.rate_N_per_mm: {low: 80.0, high: 100.0}
responses: [wheel_acc_max_ms2, kin_max_error_pct]
execution: {timeout_s: 900}
# The paper's limit on the design (section 3: the wheel-load curve within about 3.8 % of the
# reference's): the report's Pareto front and best rows use only the rows meeting it and say how
# many it removed. (The paper's other limit, link safety factors > 3, is checked by the
# optimisation's pre-pass; a DoE table has no safety_factor_worst column to hold it to.)
analysis:
  constraints: {kin_max_error_pct: "<= 3.8"}
