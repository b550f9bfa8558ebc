# What the workshop builds of the Table 1 eccentric: every link of the eccentric mechanism
# (CH, DH, DE, EF, FG) within +-0.05 mm, uniformly, and the spring rate within +-2 %.
# How often does the wheel-load curve leave the paper's 3.8 % band around the reference's,
# how often does a link fall below a safety factor of 3, and which tolerance matters?
# Kinetostatic responses only (outputs.multibody: false): no Exudyn run, tens of ms a draw.
#
# Design points (a list of tolerance widths, each an uncertainty.<input> factor):
#   0  the named tolerances (spring +-2 %);
#   1  the same with a matched spring (springs sorted by measured rate: +-0 %);
#   2-5  the matched spring and FG's tolerance widened to 0.075, 0.1, 0.2, 0.3 mm: the largest
#        FG tolerance whose probability of leaving the band stays under 1 %.
# Every point draws the same 256 deviates (common random numbers, scrambled Sobol, seed 1),
# so the widths compare draw by draw; every point's nominal design is the same run.
# The eccentric_optimum front design is not a point here: its values are not in the
# repository (export it with `suspension export eccentric_optimum --trial N` and add a
# suspension or a design row).
description: Manufacturing tolerances of the Table 1 eccentric (+-0.05 mm links, +-2 % spring), 256 draws a point, kinetostatics only.
suspensions: [eccentric]
scenario: leyni
outputs: {multibody: false}
design:
  method: list
  rows:
    - {uncertainty.eccentric.spring.rate_N_per_mm: 2.0, uncertainty.eccentric.geometry.FG_mm: 0.05}
    - {uncertainty.eccentric.spring.rate_N_per_mm: 0.0, uncertainty.eccentric.geometry.FG_mm: 0.05}
    - {uncertainty.eccentric.spring.rate_N_per_mm: 0.0, uncertainty.eccentric.geometry.FG_mm: 0.075}
    - {uncertainty.eccentric.spring.rate_N_per_mm: 0.0, uncertainty.eccentric.geometry.FG_mm: 0.1}
    - {uncertainty.eccentric.spring.rate_N_per_mm: 0.0, uncertainty.eccentric.geometry.FG_mm: 0.2}
    - {uncertainty.eccentric.spring.rate_N_per_mm: 0.0, uncertainty.eccentric.geometry.FG_mm: 0.3}
uncertainty:
  samples: 256
  seed: 1
  method: sobol
  inputs:
    eccentric.geometry.CH_mm: {uniform: 0.05}
    eccentric.geometry.DH_mm: {uniform: 0.05}
    eccentric.geometry.DE_mm: {uniform: 0.05}
    eccentric.geometry.EF_mm: {uniform: 0.05}
    eccentric.geometry.FG_mm: {uniform: 0.05}
    eccentric.spring.rate_N_per_mm: {uniform_pct: 2}
  limits:
    kin_max_error_pct: "<= 3.8"
    safety_factor_worst: ">= 3"
responses: [kin_max_error_pct]     # and the limits' responses (safety_factor_worst)
