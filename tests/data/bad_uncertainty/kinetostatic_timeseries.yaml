suspensions: [eccentric]
scenario: leyni
outputs: {multibody: false, timeseries: true}
uncertainty:
  samples: 8
  seed: 1
  inputs:
    eccentric.geometry.FG_mm: {uniform: 0.05}
