# Spring rate against speed, both suspensions, full factorial. The reference is a
# dual-rate spring: its first rate is the factor. Each suspension's factor only
# changes that suspension, so the 27 points need 9 + 9 simulations, not 54.
description: Spring rates of both suspensions against the bench speed (full factorial).
suspensions: [reference, eccentric]
scenario: leyni
design:
  method: full_factorial
  factors:
    reference.spring.rate1_N_per_mm: [75.0, 85.0, 95.0]
    eccentric.spring.rate_N_per_mm: [80.0, 90.4, 100.0]
    scenario.speed_kmh: [30, 45, 60]
execution: {timeout_s: 900}
tags: [nightly]
