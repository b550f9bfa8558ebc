suspensions: [eccentric]
scenario: leyni
design:
  factors:
    speed_kmh: [30, 45]
