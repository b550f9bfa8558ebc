suspensions: [reference, eccentric]
scenario: leyni
design:
  method: latin_hypercube
  seed: -1
  samples: 0
  factors:
    eccentric.geometry.FG_mm: {low: 6.0, high: 12.0}
    eccentric.geometry.omega_deg: {low: 60.0, high: 190.0}
    reference.spring.rate_N_per_m: [80.0]
tags: nightly
