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
# Ramps 50 mm (31 deg) and a 100 mm top: a short, sharp obstacle, shorter than the ~110 mm
# contact patch, where the enveloping tire matters.
kind: leyni
description: Paper's Leyni bench, 45 km/h over four 30 mm trapezoidal bumps, frame height held.
speed_kmh: 45.0
road:
  kind: bumps
  height_mm: 30.0
  ramp_up_mm: 50.0
  top_mm: 100.0
  ramp_down_mm: 50.0
  spacing_m: 6.0
  count: 4
  run_in_m: 10.0
  run_out_m: 6.0
