suspensions: [eccentric]
scenario: leyni
design:
  method: saltelli
  seed: 1
  samples: 1048576
  factors:
    eccentric.geometry.FG_mm: {low: 6, high: 12}
    eccentric.geometry.CH_mm: {low: 50, high: 60}
