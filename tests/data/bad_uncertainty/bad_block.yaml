suspensions: [eccentric]
scenario: leyni
uncertainty:
  sample: 8
  seed: -1
  method: halton
  inputs:
    eccentric.geometry.branch: {normal: 1}
    eccentric.geometry.FG_mm: 0.05
  limits:
    kin_max_eror_pct: "<= 3.8"
    safety_factor_worst: "> 3"
