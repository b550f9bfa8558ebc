suspensions:
  short_link:
    template: eccentric
    set:
      geometry:
        FG_mm: 0.0
scenario: {template: leyni, set: {speed_kmh: 200}}
