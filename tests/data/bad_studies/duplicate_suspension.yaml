suspensions: [eccentric, reference, eccentric]
scenario: leyni
