suspensions: [eccentric]
scenario: leyni
design:
  factors:
    eccentric.geometry.FG_mm: [8.0, 9.0]
    eccentric.geometry.FG_mm: [10.0]
