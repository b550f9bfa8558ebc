suspensions: [eccentric]
scenario: leyni
design:
  method: factorial
  factors:
    eccentric.geometry.FG_mm: [8.0, 9.0]
