suspensions: [eccentric]
scenario: leyni
design:
  replicates: 3
  factors:
    eccentric.spring.rate_N_per_mm: [80.0, 100.0]
