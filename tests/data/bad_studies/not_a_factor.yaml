suspensions: [eccentric]
scenario: leyni
design:
  factors:
    eccentric.kind: [reference, eccentric]
