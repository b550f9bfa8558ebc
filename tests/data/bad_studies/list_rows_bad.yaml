suspensions: [eccentric]
scenario: leyni
design:
  method: list
  rows:
    - {scenario.speed_kmh: 30, eccentric.geometry.FG_mm: 8.0}
    - {scenario.speed_kmh: 45, eccentric.geometry.FG_m: 9.0}
    - {scenario.speed_kmh: 45, eccentric.geometry.FG_mm: -9.0}
