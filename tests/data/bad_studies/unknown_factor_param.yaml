suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    eccentric.spring.rate_N_per_m: [80.0, 90.0]
