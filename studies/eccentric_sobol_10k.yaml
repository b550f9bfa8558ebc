# eccentric_sobol at 64 times its size: first-order and total Sobol indices (Saltelli design,
# SALib) of the eccentric's Table 1 dimensions and its spring rate, on the Leyni bench, with
# confidence intervals narrow enough to read beyond a ranking. 1024 base samples x (7 + 2) =
# 9216 runs (second-order indices off: they would double the runs). The same box as
# eccentric_sobol (see its comment for the bounds and the few geometries below the 20 deg
# transmission limit); an incomplete Saltelli block is dropped by the report, which says how many.
description: Sobol indices of the eccentric's dimensions and spring rate (Saltelli, N = 1024, 9216 runs).
suspensions: [eccentric]
scenario: leyni
design:
  method: saltelli
  seed: 1
  samples: 1024
  calc_second_order: false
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
