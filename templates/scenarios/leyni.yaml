# The paper's Leyni bench (section 3): suspension fully extended, frame lowered until the
# static tire-road load is reached (paper Eq. 2 from the suspension template, 2700 N for
# the shipped ones), then held at that height and moved at 45 km/h over four trapezoidal
# bumps 30 mm high.
# The paper gives neither the bump ramps nor their spacing: our choice, in metres so that
# the duration follows from the speed. Valid for every speed up to 72 km/h (the run-in check):
#   run-in 10 m  -> >= 0.5 s of flat road before the first bump (0.8 s at 45 km/h);
#   spacing 6 m  -> >= 0.3 s between bumps, ~4 periods of the 14 Hz wheel hop, which
#                   decays within that time on the held frame (0.48 s at 45 km/h);
#   run-out 6 m  -> the same decay after the last bump.
# Ramps 400 mm (4.3 deg) and a 100 mm top: the paper reports that both suspensions keep
# tire contact on every bump, which its ramps are not given to check. 400 mm is the
# shortest ramp of the contact map (studies/contact_map.yaml, `suspension report
# contact_map`, section "Tire contact") at which the minimum tire load stays >= 15 % of
# the static load at 45 km/h for both shipped suspensions, also at -10 % and +10 %
# spring rate, and at every longer ramp of the map: worst case 576 N (21 %, reference
# at -10 %); at 350 mm the same case keeps only 170 N (6 %), at 300 mm both lift off.
# Margin against speed: at 60 km/h 400 mm ramps lift off again (500 mm keep 7 %).
# `leyni_sharp` is the same course with the earlier 50 mm ramps (tire lifts off).
kind: leyni
description: Paper's Leyni bench, 45 km/h over four 30 mm trapezoidal bumps (400 mm ramps), frame height held.
speed_kmh: 45.0
road:
  kind: bumps
  height_mm: 30.0
  ramp_mm: 400.0        # ramp up = ramp down (the contact map's choice, above)
  top_mm: 100.0
  spacing_m: 6.0
  count: 4
  run_in_m: 10.0
  run_out_m: 6.0
