suspensions: [eccentric
scenario: leyni
