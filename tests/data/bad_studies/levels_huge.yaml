suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: {start: 20, stop: 60, num: 1000000000}
