suspensions: [eccentric]
scenario: leyni
uncertainty:
  samples: 8
  seed: 1
  inputs:
    eccentric.geometry.FG_mm: {normal: -0.05}
    eccentric.spring.rate_N_per_mm: {uniform_pct: two}
