suspensions: [reference, eccentric]
scenario: leyni
design:
  factors:
    eccentric.damper.match: [none, wheel, shaft]
    eccentric.damper.scale: [1.0, 0.0]
