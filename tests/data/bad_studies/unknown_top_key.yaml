suspensions: [eccentric]
scenario: leyni
desription: typo in a top-level key
