suspensions: [eccentric]
scenario: leyni
design:
  method: latin_hypercube
  samples: 8
  factors:
    eccentric.geometry.FG_mm: {low: 7.0, high: 10.0}
