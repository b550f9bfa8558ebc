suspensions: [eccentric]
scenario: leyni
design:
  method: morris
  seed: 1
  trajectories: 1000000000
  factors:
    eccentric.geometry.FG_mm: {low: 6, high: 12}
