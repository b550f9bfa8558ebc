suspensions: [eccentric]
scenario: leyni
execution: {workers: 0x10, timeout_s: 1:30}
outputs: {timeseries: yes}
design:
  factors:
    eccentric.spring.rate_N_per_mm: [0o17, 1_000]
