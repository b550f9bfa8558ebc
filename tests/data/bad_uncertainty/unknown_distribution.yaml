suspensions: [eccentric]
scenario: leyni
uncertainty:
  samples: 8
  seed: 1
  inputs:
    eccentric.geometry.FG_mm: {normall: 0.05}
    eccentric.geometry.CH_mm: {triangular: 0.1}
