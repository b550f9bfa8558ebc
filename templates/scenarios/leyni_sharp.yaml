# The Leyni bench with the sharp bumps this project used before issue 10: 50 mm ramps
# (31 deg) and a 100 mm top, shorter than the ~110 mm contact patch. Both shipped
# suspensions lose tire contact at every bump at 45 km/h (liftoff_s ~0.09 s in four
# intervals): kept as the harsh case where the enveloping tire and unsprung mass matter.
# `leyni` is the same course with the contact-keeping ramps chosen from the contact map
# (studies/contact_map.yaml). Course lengths as in `leyni` (see its comments).
kind: leyni
description: Leyni bench with sharp 50 mm ramps, 45 km/h over four 30 mm bumps, frame height held; tire lifts off.
speed_kmh: 45.0
road:
  kind: bumps
  height_mm: 30.0
  ramp_mm: 50.0         # ramp up = ramp down
  top_mm: 100.0
  spacing_m: 6.0
  count: 4
  run_in_m: 10.0
  run_out_m: 6.0
