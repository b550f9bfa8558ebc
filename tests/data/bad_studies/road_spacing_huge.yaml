suspensions: [eccentric]
scenario: {template: leyni, set: {road.spacing_m: 1.0e9}}
