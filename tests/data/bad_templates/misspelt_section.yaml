extends: eccentric
sprung:
  rate_N_per_mm: 90.0
