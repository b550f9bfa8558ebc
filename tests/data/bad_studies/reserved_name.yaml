suspensions:
  scenario: {template: eccentric}
scenario: leyni
outputs: {timeseries: maybe}
