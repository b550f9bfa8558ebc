extends: eccentric
spring:
  rate_N_per_mm: true
