suspensions: [eccentric]
scenario: leyni
execution: {workers: 100000}
