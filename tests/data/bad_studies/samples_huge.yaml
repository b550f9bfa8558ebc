suspensions: [eccentric]
scenario: leyni
design:
  method: latin_hypercube
  seed: 1
  samples: 1000000000
  factors:
    eccentric.geometry.FG_mm: {low: 6, high: 12}
