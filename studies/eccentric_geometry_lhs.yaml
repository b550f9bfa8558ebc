# Latin hypercube over the eccentric mechanism's Table 1 dimensions around the paper's
# values (CH 57, DH 36.2, DE 258.4, EF 42.2, FG 8.8 mm, omega 85.1 deg). The mechanism is
# tight: the connecting rod DE moves the loop towards a dead point within a few mm, so its
# range is narrow and the others are wider. Some corners of this box cannot move over the
# 170 mm travel (transmission angle below the 20 deg limit, loop that does not close):
# they come out as `infeasible` rows from the kinetostatic pre-pass, with no multibody run
# (7 of the 64 samples with this seed).
description: Latin hypercube over the eccentric's Table 1 dimensions, 64 samples, some infeasible.
suspensions: [eccentric]
scenario: leyni
design:
  method: latin_hypercube
  seed: 1
  samples: 64
  factors:
    eccentric.geometry.CH_mm: {low: 54.0, high: 58.0}
    eccentric.geometry.DH_mm: {low: 35.0, high: 39.0}
    eccentric.geometry.DE_mm: {low: 255.0, high: 259.0}
    eccentric.geometry.EF_mm: {low: 41.0, high: 48.0}
    eccentric.geometry.FG_mm: {low: 7.0, high: 11.0}
    eccentric.geometry.omega_deg: {low: 75.0, high: 95.0}
execution: {timeout_s: 900}
tags: [nightly]
# The paper's limit on the design (section 3: the wheel-load curve within about 3.8 % of the
# reference's): the report's Pareto front and best rows use only the rows meeting it and say how
# many it removed. (The paper's other limit, link safety factors > 3, is checked by the
# optimisation's pre-pass; a DoE table has no safety_factor_worst column to hold it to.)
analysis:
  constraints: {kin_max_error_pct: "<= 3.8"}
