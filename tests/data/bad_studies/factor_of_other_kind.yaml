suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    reference.spring.rate_N_per_mm: [80.0, 90.0]
