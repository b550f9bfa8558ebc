suspensions:
  eccentric:
    template: eccentric
    set: {spring.rate_N_per_mm: -1, geometry.FG_mm: 0x10}
scenario: leyni
scenario: leyni
execution: {workers: 0}
design:
  factors:
    scenario.speed_kmh: [20, 100]
tags: nightly
