suspensions: [eccentric]
scenario: leyni
design:
  method: zip
  factors:
    eccentric.geometry.FG_mm: [8.0, 9.0, 10.0]
    scenario.speed_kmh: [30, 45]
