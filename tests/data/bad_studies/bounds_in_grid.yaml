suspensions: [eccentric]
scenario: leyni
design:
  method: full_factorial
  factors:
    eccentric.geometry.FG_mm: {low: 7.0, high: 10.0}
