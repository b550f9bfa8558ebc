suspensions: [reference, eccentric]
scenario: leyni
outputs: {multibody: false}
optimize:
  variables: {eccentric.geometry.FG_mm: {low: 8.0, high: 9.6}}
  objectives: {wheel_acc_max_ms2: min}
  trials: 10
  seed: 1
uncertainty:
  samples: 8
  seed: 1
  inputs: {}
