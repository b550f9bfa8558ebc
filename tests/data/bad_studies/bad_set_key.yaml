suspensions:
  reference: {}
  eccentric:
    template: eccentric
    set:
      spring.rate_N_per_m: 80.0
scenario: leyni
