suspensions: [eccentric]
scenario: leyni
design:
  factors:
    scenario.speed_kmh: [-10, 45]
