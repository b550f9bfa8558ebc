suspensions: [reference, eccentric]
scenario: leyni
execution: {max_runs: 10}
design:
  factors:
    scenario.speed_kmh: [20, 30, 40, 50, 60, 70]
