suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: {start: 40, stop: 200, num: 2}
