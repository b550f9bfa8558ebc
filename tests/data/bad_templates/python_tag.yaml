extends: eccentric
geometry:
  FG_mm: !!python/object/apply:os.system ["echo owned"]
