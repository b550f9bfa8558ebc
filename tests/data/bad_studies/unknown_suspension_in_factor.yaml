suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    eccentirc.spring.rate_N_per_mm: [80.0, 90.0]
