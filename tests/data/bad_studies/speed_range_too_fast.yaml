suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: {start: 40, stop: 100, num: 4}
