extends: eccentric
geometry:
  FG_mm: -1.0
  EF_mm: 0
  omega_deg: abc
spring:
  rate_N_per_m: 90.4
