suspensions: [eccentric]
scenario: leyni
design:
  factors:
    eccentric.geometry.FG_mm: {start: 6, stop: 12, num: 1000}
    eccentric.geometry.CH_mm: {start: 50, stop: 60, num: 1000}
    scenario.speed_kmh: {start: 20, stop: 60, num: 1000}
