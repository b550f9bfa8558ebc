suspensions: [eccentric]
scenario: leyni
design:
  method: full_factorial
  factors:
    eccentric.geometry.FG_mm: [8.8, -2.0]
