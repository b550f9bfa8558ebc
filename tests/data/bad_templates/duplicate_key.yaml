extends: eccentric
geometry:
  FG_mm: 8.8
  FG_mm: 9.0
