suspensions: [eccentric]
scenario: leyni
design:
  method: sobol
  seed: 3
  samples: 16
  factors:
    eccentric.geometry.FG_mm: {low: 12.0, high: 6.0}
