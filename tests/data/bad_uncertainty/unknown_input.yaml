suspensions: [eccentric]
scenario: leyni
uncertainty:
  samples: 8
  seed: 1
  inputs:
    eccentric.geometry.FG_m: {normal: 0.05}
    eccentirc.geometry.CH_mm: {normal: 0.05}
