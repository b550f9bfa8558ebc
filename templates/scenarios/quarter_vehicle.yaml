# Quarter vehicle: the Leyni road with the frame free vertically. The frame's mass is
# the static load over g less the suspension parts (about 253 kg for 2700 N), so the
# static tire load is the same as on the bench. Ride metrics (ISO 2631-1 Wk RMS, VDV,
# MTVV) apply to the frame. The body mode (~1.3 Hz) decays more slowly than the
# 0.48 s between bumps at 45 km/h: the bumps' responses overlap, as on a real road.
kind: quarter_vehicle
description: Leyni road at 45 km/h with the frame free vertically (quarter vehicle).
speed_kmh: 45.0
road:
  kind: bumps
  height_mm: 30.0
  ramp_mm: 50.0         # ramp up = ramp down (ramp_up_mm / ramp_down_mm set one alone)
  top_mm: 100.0
  spacing_m: 6.0
  count: 4
  run_in_m: 10.0
  run_out_m: 6.0
