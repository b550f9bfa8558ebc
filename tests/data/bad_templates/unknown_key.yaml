extends: eccentric
geometry:
  FG_nm: 8.8
