# Bench speed from 20 to 70 km/h (the Leyni course keeps >= 0.5 s of flat road before
# the first bump up to 72 km/h), both suspensions with their template values.
description: Both suspensions on the Leyni bench from 20 to 70 km/h.
suspensions: [reference, eccentric]
scenario: leyni
design:
  method: full_factorial
  factors:
    scenario.speed_kmh: {start: 20, stop: 70, num: 6}
execution: {timeout_s: 900}
