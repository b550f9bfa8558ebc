extends: eccentric
geometry:
  omega_deg: 190.0
