extends: eccentric
geometry:
  FG_mm: 8.8
   EF_mm: 42.2
