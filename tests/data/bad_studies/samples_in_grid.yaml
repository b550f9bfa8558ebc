suspensions: [eccentric]
scenario: leyni
design:
  method: full_factorial
  samples: 10
  factors:
    scenario.speed_kmh: [30, 45]
