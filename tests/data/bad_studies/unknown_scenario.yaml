suspensions: [eccentric]
scenario: leyny
