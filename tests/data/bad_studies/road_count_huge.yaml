suspensions: [eccentric]
scenario: {template: leyni, set: {road.count: 1000000000}}
