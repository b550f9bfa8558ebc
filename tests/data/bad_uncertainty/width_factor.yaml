suspensions: [eccentric]
scenario: leyni
design:
  factors:
    uncertainty.eccentric.geometry.FG_mm: [0.05, -0.1]
    uncertainty.eccentric.geometry.CH_mm: [0.1]
uncertainty:
  samples: 8
  seed: 1
  inputs:
    eccentric.geometry.FG_mm: {uniform: 0.05}
