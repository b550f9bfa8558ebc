suspensions:
  eccentric:
    template: eccentric
    set: {kind: reference}
scenario: {template: leyni, set: {kind: static_sweep}}
