suspensions: 42
scenario: leyni
design:
  factors:
    eccentric.spring.rate_N_per_mm: [80, 90]
