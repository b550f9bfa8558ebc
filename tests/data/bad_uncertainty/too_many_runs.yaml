suspensions: [reference, eccentric]
scenario: leyni
execution: {max_runs: 100}
uncertainty:
  samples: 64
  seed: 1
  inputs:
    eccentric.geometry.FG_mm: {uniform: 0.05}
