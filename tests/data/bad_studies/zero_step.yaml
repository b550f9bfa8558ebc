suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: {start: 30, stop: 60, step: 0}
