extends: eccentric
geometry:
  DH_mm: 60.0
