extends: eccentric
geometry:
  FG_mm: eight
